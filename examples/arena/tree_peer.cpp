#include "tree_peer.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace arena {

namespace {

// The standard normal quantile by bisection on erfc: only called with
// fixed confidences, so speed does not matter.
double normal_upper_quantile(double p) {
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (0.5 * std::erfc(mid / std::sqrt(2.0)) > p)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

using Counts = std::map<std::vector<double>, double>;

double entropy(const Counts& counts, double n) {
  double h = 0.0;
  for (const auto& kv : counts) {
    if (kv.second <= 0) continue;
    const double p = kv.second / n;
    h -= p * std::log2(p);
  }
  return h;
}

// The most frequent action vector (the smallest one among equals: std::map
// order), its count, and the runner-up's.
struct Majority {
  const std::vector<double>* best = nullptr;
  const std::vector<double>* second = nullptr;
  double best_n = -1, second_n = -1;
};

Majority majority(const Counts& counts) {
  Majority m;
  for (const auto& [action, n] : counts) {
    if (n > m.best_n) {
      m.second = m.best;
      m.second_n = m.best_n;
      m.best = &action;
      m.best_n = n;
    } else if (n > m.second_n) {
      m.second = &action;
      m.second_n = n;
    }
  }
  return m;
}

double total(const Counts& counts) {
  double n = 0;
  for (const auto& kv : counts) n += kv.second;
  return n;
}

}  // namespace

double pessimistic_extra_errors(double n, double e, double cf) {
  if (n <= 0.0) return 0.0;
  if (e < 1.0) {
    const double base = n * (1.0 - std::pow(cf, 1.0 / n));
    if (e == 0.0) return base;
    return base + e * (pessimistic_extra_errors(n, 1.0, cf) - base);
  }
  if (e + 0.5 >= n) return std::max(n - e, 0.0);
  const double z = normal_upper_quantile(cf);
  const double f = (e + 0.5) / n;
  const double r =
      (f + z * z / (2.0 * n) + z * std::sqrt(f / n - f * f / n + z * z / (4.0 * n * n))) /
      (1.0 + z * z / n);
  return r * n - e;
}

void TreeCloner::record(const std::vector<double>& perception, const std::vector<double>& actions,
                        double weight) {
  x_.push_back(perception);
  y_.push_back(actions);
  w_.push_back(weight);
}

void TreeCloner::fit(bool prune_tree) {
  nodes_.clear();
  if (x_.empty()) return;
  std::vector<Row> rows(x_.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = {i, w_[i]};
  std::vector<bool> used(x_[0].size(), false);
  grow(rows, used);
  if (prune_tree) prune(0);
}

int TreeCloner::grow(const std::vector<Row>& rows, std::vector<bool>& used) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  for (const Row& r : rows) nodes_[std::size_t(index)].counts[y_[r.at]] += r.weight;
  const Counts counts = nodes_[std::size_t(index)].counts;
  const double n = total(counts);
  if (counts.size() < 2 || n < 2 * kMinTicksPerBranch) return index;

  // Candidate splits: each unused channel, by its labels at this node
  // among the cases that know it.
  struct Candidate {
    int channel;
    double gain, ratio;
  };
  std::vector<Candidate> candidates;
  for (std::size_t c = 0; c < used.size(); ++c) {
    if (used[c]) continue;
    std::map<double, Counts> by_label;
    Counts known;
    for (const Row& r : rows) {
      const double v = x_[r.at][c];
      if (std::isnan(v)) continue;
      by_label[v][y_[r.at]] += r.weight;
      known[y_[r.at]] += r.weight;
    }
    if (by_label.size() < 2) continue;
    const double k = total(known);
    int big_branches = 0;
    double rest = 0.0, split_info = 0.0;
    for (const auto& [label, sub] : by_label) {
      const double m = total(sub);
      big_branches += m >= kMinTicksPerBranch;
      rest += m / k * entropy(sub, m);
      const double w = m / n;
      split_info -= w * std::log2(w);
    }
    if (k < n) split_info -= (n - k) / n * std::log2((n - k) / n);  // the unknown "branch"
    if (big_branches < 2) continue;
    const double gain = k / n * (entropy(known, k) - rest);
    if (!(gain > 1e-12) || !(split_info > 0.0)) continue;
    candidates.push_back({static_cast<int>(c), gain, gain / split_info});
  }
  if (candidates.empty()) return index;
  double mean_gain = 0.0;
  for (const Candidate& k : candidates) mean_gain += k.gain;
  mean_gain /= double(candidates.size());
  const Candidate* best = nullptr;
  for (const Candidate& k : candidates) {
    if (k.gain + 1e-12 < mean_gain) continue;
    if (best == nullptr || k.ratio > best->ratio) best = &k;
  }
  const std::size_t channel = std::size_t(best->channel);
  std::map<double, std::vector<Row>> parts;
  std::map<double, double> part_weight;
  double known_weight = 0.0;
  for (const Row& r : rows) {
    const double v = x_[r.at][channel];
    if (std::isnan(v)) continue;
    parts[v].push_back(r);
    part_weight[v] += r.weight;
    known_weight += r.weight;
  }
  for (const Row& r : rows) {  // an unknown value goes down every branch
    if (!std::isnan(x_[r.at][channel])) continue;
    nodes_[std::size_t(index)].unknown[y_[r.at]] += r.weight;
    for (auto& [label, sub] : parts)
      sub.push_back({r.at, r.weight * part_weight[label] / known_weight});
  }
  nodes_[std::size_t(index)].channel = best->channel;
  used[channel] = true;
  for (const auto& [label, sub] : parts) {
    const int child = grow(sub, used);
    nodes_[std::size_t(index)].child[label] = child;
  }
  used[channel] = false;
  return index;
}

double TreeCloner::prune(int node) {
  Node& nd = nodes_[std::size_t(node)];
  const double n = double(total(nd.counts));
  const Majority m = majority(nd.counts);
  const double leaf_errors = n - double(m.best_n);
  const double as_leaf = leaf_errors + pessimistic_extra_errors(n, leaf_errors, kConfidence);
  if (nd.channel < 0) return as_leaf;
  double subtree = 0.0;
  for (const auto& kv : nd.child) subtree += prune(kv.second);
  // Subtree replacement: a leaf that would do no worse (plus C4.5's 0.1
  // tolerance) replaces the subtree.
  if (as_leaf <= subtree + 0.1) {
    nd.channel = -1;  // prune() adds no node, so nd is still valid
    nd.child.clear();
    return as_leaf;
  }
  return subtree;
}

StateDecision TreeCloner::decide(const std::vector<double>& perception) const {
  StateDecision d;
  if (nodes_.empty()) return d;
  int at = 0;
  for (;;) {
    const Node& nd = nodes_[std::size_t(at)];
    if (nd.channel < 0) break;
    auto it = nd.child.find(perception[std::size_t(nd.channel)]);
    if (it == nd.child.end()) {  // a label this split never saw: this node decides
      if (unseen_ == Unseen::NodeMajority) break;
      const std::vector<double>* tied = nullptr;
      d.best.decided = true;
      d.best.actions = *situations(at, &tied);
      if (tied != nullptr) {
        d.tie = true;
        d.runner_up.decided = true;
        d.runner_up.actions = *tied;
      }
      return d;
    }
    at = it->second;
  }
  const Majority m = majority(nodes_[std::size_t(at)].counts);
  if (m.best == nullptr) return d;
  d.best.decided = true;
  d.best.actions = *m.best;
  if (m.second && m.second_n == m.best_n) {
    d.tie = true;
    d.runner_up.decided = true;
    d.runner_up.actions = *m.second;
  }
  return d;
}

const std::vector<double>* TreeCloner::situations(int node,
                                                  const std::vector<double>** tied) const {
  // C4.5's estimate of a leaf's accuracy (libcoil's CandidateTree::confidence).
  auto confidence = [](const Counts& counts) {
    const double n = total(counts);
    if (!(n > 0.0)) return 0.0;
    const double errors = n - majority(counts).best_n;
    const double upper = (errors + pessimistic_extra_errors(n, errors, kConfidence)) / n;
    return std::min(std::max(1.0 - upper, 0.0), 1.0);
  };
  std::vector<std::pair<const std::vector<double>*, double>> votes;  // in the order met
  auto vote = [&](const std::vector<double>* klass, double v) {
    for (auto& kv : votes)
      if (*kv.first == *klass) {
        kv.second += v;
        return;
      }
    votes.push_back({klass, v});
  };
  const Node& top = nodes_[std::size_t(node)];
  if (!top.unknown.empty()) vote(majority(top.unknown).best, confidence(top.unknown));
  std::vector<int> stack;
  for (auto it = top.child.rbegin(); it != top.child.rend(); ++it) stack.push_back(it->second);
  while (!stack.empty()) {  // preorder, children in label order
    const Node& nd = nodes_[std::size_t(stack.back())];
    stack.pop_back();
    if (nd.channel < 0) {
      vote(majority(nd.counts).best, confidence(nd.counts));
      continue;
    }
    for (auto it = nd.child.rbegin(); it != nd.child.rend(); ++it) stack.push_back(it->second);
  }
  const std::vector<double>* best = majority(top.counts).best;
  double best_v = 0.0;
  for (const auto& kv : votes)
    if (*kv.first == *best) best_v = kv.second;
  for (const auto& kv : votes)
    if (kv.second > best_v) {
      best = kv.first;
      best_v = kv.second;
    }
  *tied = nullptr;
  for (const auto& kv : votes)
    if (*kv.first != *best && std::fabs(kv.second - best_v) < 1e-12) *tied = kv.first;
  return best;
}

std::size_t TreeCloner::leaves() const {
  if (nodes_.empty()) return 0;
  std::size_t n = 0;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& nd = nodes_[std::size_t(stack.back())];
    stack.pop_back();
    if (nd.channel < 0) {
      ++n;
      continue;
    }
    for (const auto& kv : nd.child) stack.push_back(kv.second);
  }
  return n;
}

std::vector<int> TreeCloner::split_channels() const {
  std::set<int> seen;
  if (!nodes_.empty()) {
    std::vector<int> stack{0};
    while (!stack.empty()) {
      const Node& nd = nodes_[std::size_t(stack.back())];
      stack.pop_back();
      if (nd.channel < 0) continue;
      seen.insert(nd.channel);
      for (const auto& kv : nd.child) stack.push_back(kv.second);
    }
  }
  return {seen.begin(), seen.end()};
}

}  // namespace arena
