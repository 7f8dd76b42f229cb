#include "behaviour/candidate_tree.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "model/channels.hpp"

namespace coil {

namespace {

// The standard normal quantile by bisection on erfc (as the arena's tree
// peer computes it, so that the two agree to the bit).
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

// C4.5's pessimistic estimate: the errors to add to `e` observed among `n`
// cases, the upper limit of the binomial at CandidateTree::kConfidence
// (Weka's Stats.addErrs).
double extra_errors(double n, double e) {
  const double cf = CandidateTree::kConfidence;
  if (n <= 0.0) return 0.0;
  if (e < 1.0) {
    const double base = n * (1.0 - std::pow(cf, 1.0 / n));
    if (e == 0.0) return base;
    return base + e * (extra_errors(n, 1.0) - base);
  }
  if (e + 0.5 >= n) return std::max(n - e, 0.0);
  static const double z = normal_upper_quantile(cf);
  const double f = (e + 0.5) / n;
  const double r =
      (f + z * z / (2.0 * n) + z * std::sqrt(f / n - f * f / n + z * z / (4.0 * n * n))) /
      (1.0 + z * z / n);
  return r * n - e;
}

std::uint32_t pow2_at_least(std::uint64_t n) {
  std::uint32_t size = 2;
  while (size < n) size *= 2;
  return size;
}

std::uint64_t hash_labels(const Label* x, std::uint32_t n) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (std::uint32_t i = 0; i < n; ++i) h = (h ^ x[i]) * 0xBF58476D1CE4E5B9ull;
  return h ^ (h >> 31);
}

}  // namespace

bool CandidateTree::init(Arena& arena, std::uint32_t capacity, std::uint32_t perceptions,
                         std::uint32_t actions, Limits limits) {
  capacity_ = capacity;
  np_ = perceptions;
  na_ = actions;
  max_nodes_ = limits.nodes_per_case * capacity + 1;
  max_rows_ = limits.rows_per_case * capacity + 8;
  work_per_case_ = limits.work_per_case;
  const std::uint32_t table = pow2_at_least(2 * std::uint64_t(capacity));
  class_mask_ = table - 1;
  const bool ok = carve_nodes(arena, max_nodes_, max_nodes_, std::size_t(capacity) * actions);
  cases_ = classes_ = nodes_ = children_ = 0;
  return arena.measuring_only() || ok;
}

bool CandidateTree::carve_nodes(Arena& arena, std::uint32_t nodes, std::uint32_t children,
                                std::size_t class_labels) {
  class_actions_ = arena.alloc_array_uninit<Label>(class_labels);
  node_channel_ = arena.alloc_array_uninit<std::uint8_t>(nodes);
  node_first_ = arena.alloc_array_uninit<std::uint32_t>(nodes);
  node_count_ = arena.alloc_array_uninit<std::uint16_t>(nodes);
  node_class_ = arena.alloc_array_uninit<std::uint32_t>(nodes);
  node_cases_ = arena.alloc_array_uninit<double>(nodes);
  node_agreeing_ = arena.alloc_array_uninit<double>(nodes);
  child_label_ = arena.alloc_array_uninit<std::uint8_t>(children);
  child_node_ = arena.alloc_array_uninit<std::uint32_t>(children);
  return class_actions_ && node_channel_ && node_cases_ && node_agreeing_ && node_first_ &&
         node_count_ && node_class_ && child_label_ && child_node_;
}

bool CandidateTree::carve_growth(Arena& scratch) {
  const std::size_t table = std::size_t(class_mask_) + 1;
  case_labels_ = scratch.alloc_array_uninit<std::uint8_t>(std::size_t(capacity_) * np_);
  case_class_ = scratch.alloc_array_uninit<std::uint32_t>(capacity_);
  class_table_ = scratch.alloc_array_uninit<std::uint32_t>(table);
  case_table_ = scratch.alloc_array_uninit<std::uint32_t>(table);
  case_batch_ = scratch.alloc_array_uninit<std::uint32_t>(table);
  rows_ = scratch.alloc_array_uninit<Row>(max_rows_);
  hist_ = scratch.alloc_array<double>(capacity_);
  touched_ = scratch.alloc_array_uninit<std::uint32_t>(capacity_);
  order_ = scratch.alloc_array_uninit<std::uint32_t>(max_rows_);
  label_rows_ = scratch.alloc_array<std::uint32_t>(256);
  labels_touched_ = scratch.alloc_array_uninit<std::uint8_t>(256);
  splits_ = scratch.alloc_array_uninit<Split>(np_);
  return case_labels_ && case_class_ && class_table_ && case_table_ && case_batch_ && rows_ &&
         hist_ && touched_ && order_ && label_rows_ && labels_touched_ && splits_;
}

std::size_t CandidateTree::fit_scratch_bytes(std::uint32_t capacity, std::uint32_t perceptions,
                                             Limits limits) {
  CandidateTree probe;
  Arena none = Arena::measuring();
  probe.init(none, capacity, perceptions, 0, limits);
  Arena measure = Arena::measuring();
  probe.carve_growth(measure);
  return measure.used();
}

double CandidateTree::fit_steps(double capacity, double perceptions, double actions) {
  // Reading the cases (a nearest label per channel, up to 255 labels each),
  // the row visits of the work budget, a node's per-channel overhead, and
  // past the budget the unseen labels' votes along one path (at most P
  // nodes, each its rows twice and its subtree).
  const double rows = double(kLimits.rows_per_case) * capacity + 8.0;
  const double nodes = double(kLimits.nodes_per_case) * capacity + 1.0;
  return capacity * (perceptions + actions) * 255.0 +
         double(kLimits.work_per_case) * capacity * (perceptions + 1.0) +
         nodes * perceptions * 4.0 + perceptions * (2.0 * rows + nodes);
}

void CandidateTree::fit(const Mtm& mtm, const SideSpace& actions, const SideSpace& perceptions,
                        Span usable, std::uint32_t min_candidates, Arena& scratch) {
  cases_ = classes_ = nodes_ = children_ = 0;
  splits_dropped_ = duplicates_ = 0;
  work_ = 0;
  used_ = 0;
  usable_ = usable;
  if (capacity_ == 0) return;
  const Arena::Mark mark = scratch.mark();
  if (carve_growth(scratch)) grow_from(mtm, actions, perceptions, min_candidates);
  // What decide() reads is in the nodes; the cases go with the scratch.
  scratch.release(mark);
  case_labels_ = nullptr;
  case_class_ = nullptr;
  class_table_ = case_table_ = case_batch_ = nullptr;
  rows_ = nullptr;
  hist_ = nullptr;
  touched_ = order_ = label_rows_ = nullptr;
  labels_touched_ = nullptr;
  splits_ = nullptr;
}

void CandidateTree::grow_from(const Mtm& mtm, const SideSpace& actions,
                              const SideSpace& perceptions, std::uint32_t min_candidates) {
  const Span usable = usable_;
  for (std::uint32_t i = 0; i <= class_mask_; ++i) class_table_[i] = case_batch_[i] = 0;
  std::uint32_t batch = 0;  // the current A-event's number (from 1)
  const std::uint32_t n = std::min(mtm.size(), capacity_);
  std::uint32_t usable_count = 0;
  for (std::uint32_t p = 0; p < np_; ++p) usable_count += (usable >> p) & 1;
  Label vec[kMaxChannels];
  std::uint32_t informative = 0;  // candidates over a usable channel
  for (std::uint32_t i = 0; i < n; ++i) informative += (mtm.at(i).p_span & usable) != 0;
  if (informative < min_candidates) return;
  for (std::uint32_t i = 0; i < n; ++i) {
    const CandidateRef c = mtm.at(i);
    if (i == 0 || mtm.batch_start(i)) ++batch;
    // A candidate over none of the usable channels says nothing about them.
    if ((c.p_span & usable) == 0) continue;
    std::uint8_t* labels = case_labels_ + std::size_t(cases_) * np_;
    for (std::uint32_t p = 0; p < np_; ++p)
      labels[p] = ((c.p_span & usable) >> p) & 1
                      ? static_cast<std::uint8_t>(perceptions.nearest_label(p, c.p))
                      : kUnknown;
    for (std::uint32_t a = 0; a < na_; ++a)
      vec[a] = (c.a_span >> a) & 1 ? static_cast<Label>(actions.nearest_label(a, c.a))
                                   : static_cast<Label>(actions.slots[a].rest_index);
    // The class of this action vector (equal vectors share one).
    std::uint32_t slot = static_cast<std::uint32_t>(hash_labels(vec, na_)) & class_mask_;
    std::uint32_t klass = 0;
    for (;;) {
      const std::uint32_t e = class_table_[slot];
      if (e == 0) {
        klass = classes_++;
        std::memcpy(class_actions_ + std::size_t(klass) * na_, vec, na_);
        class_table_[slot] = klass + 1;
        break;
      }
      if (std::memcmp(class_actions_ + std::size_t(e - 1) * na_, vec, na_) == 0) {
        klass = e - 1;
        break;
      }
      slot = (slot + 1) & class_mask_;
    }
    if (taken_before(labels, klass, batch)) {
      ++duplicates_;
      continue;
    }
    case_class_[cases_] = klass;
    rows_[cases_] = Row{cases_, 1.0};
    ++cases_;
  }
  if (cases_ == 0) return;
  max_work_ = std::uint64_t(work_per_case_) * cases_ * (usable_count + 1);
  grow(0, cases_);
}

bool CandidateTree::taken_before(const std::uint8_t* labels, std::uint32_t klass,
                                 std::uint32_t batch) {
  std::uint32_t slot =
      static_cast<std::uint32_t>(hash_labels(labels, np_) ^ (klass * 0x9E3779B9u)) & class_mask_;
  for (;;) {
    if (case_batch_[slot] != batch) {  // free for this A-event: take the case
      case_batch_[slot] = batch;
      case_table_[slot] = cases_;
      return false;
    }
    const std::uint32_t j = case_table_[slot];
    if (case_class_[j] == klass &&
        std::memcmp(case_labels_ + std::size_t(j) * np_, labels, np_) == 0)
      return true;
    slot = (slot + 1) & class_mask_;
  }
}

bool CandidateTree::better_class(std::uint32_t a, double wa, std::uint32_t b, double wb) const {
  if (wa != wb) return wa > wb;
  // A tie: the action labels declared first.
  return std::memcmp(class_actions_ + std::size_t(a) * na_, class_actions_ + std::size_t(b) * na_,
                     na_) < 0;
}

double CandidateTree::tally(const std::uint32_t* order, std::uint32_t n, double* entropy,
                            std::uint32_t* best, std::uint32_t* touched) {
  std::uint32_t t = 0;
  double total = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Row& r = rows_[order[i]];
    const std::uint32_t c = case_class_[r.at];
    if (hist_[c] == 0.0) touched_[t++] = c;
    hist_[c] += r.weight;
    total += r.weight;
  }
  double h = 0.0;
  std::uint32_t top = t > 0 ? touched_[0] : 0;
  for (std::uint32_t k = 0; k < t; ++k) {
    const std::uint32_t c = touched_[k];
    const double p = hist_[c] / total;
    if (p > 0.0) h -= p * std::log2(p);
    if (k > 0 && better_class(c, hist_[c], top, hist_[top])) top = c;
  }
  if (entropy != nullptr) *entropy = h;
  if (best != nullptr) *best = top;
  if (touched != nullptr) *touched = t;
  return total;
}

void CandidateTree::untally(std::uint32_t touched) {
  for (std::uint32_t k = 0; k < touched; ++k) hist_[touched_[k]] = 0.0;
}

CandidateTree::Split CandidateTree::evaluate(std::uint32_t begin, std::uint32_t end,
                                             std::uint32_t channel, double n) {
  Split s{0.0, 0.0, false};
  work_ += end - begin;
  // The rows that know the channel, grouped by label (ascending).
  std::uint32_t labels = 0, known = 0;
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint8_t l = case_labels_[std::size_t(rows_[i].at) * np_ + channel];
    if (l == kUnknown) continue;
    if (label_rows_[l] == 0) labels_touched_[labels++] = l;
    ++label_rows_[l];
    ++known;
  }
  if (labels >= 2) {
    std::sort(labels_touched_, labels_touched_ + labels);
    std::uint32_t at = 0;
    for (std::uint32_t k = 0; k < labels; ++k) {
      const std::uint8_t l = labels_touched_[k];
      const std::uint32_t count = label_rows_[l];
      label_rows_[l] = at;  // now the fill position
      at += count;
    }
    for (std::uint32_t i = begin; i < end; ++i) {
      const std::uint8_t l = case_labels_[std::size_t(rows_[i].at) * np_ + channel];
      if (l != kUnknown) order_[label_rows_[l]++] = i;
    }
    double h_known = 0.0;
    std::uint32_t t = 0;
    const double k = tally(order_, known, &h_known, nullptr, &t);
    untally(t);
    int big_branches = 0;
    double rest = 0.0, split_info = 0.0;
    std::uint32_t from = 0;
    for (std::uint32_t j = 0; j < labels; ++j) {
      const std::uint32_t to = label_rows_[labels_touched_[j]];
      double h = 0.0;
      const double m = tally(order_ + from, to - from, &h, nullptr, &t);
      untally(t);
      big_branches += m >= kMinBranchWeight;
      rest += m / k * h;
      const double w = m / n;
      split_info -= w * std::log2(w);
      from = to;
    }
    if (k < n) split_info -= (n - k) / n * std::log2((n - k) / n);  // the unknown "branch"
    const double gain = k / n * (h_known - rest);
    if (big_branches >= 2 && gain > 1e-12 && split_info > 0.0)
      s = Split{gain, gain / split_info, true};
  }
  for (std::uint32_t j = 0; j < labels; ++j) label_rows_[labels_touched_[j]] = 0;
  return s;
}

double CandidateTree::grow(std::uint32_t begin, std::uint32_t end) {
  const std::uint32_t node = nodes_++;
  node_channel_[node] = kLeaf;
  node_first_[node] = children_;
  node_count_[node] = 0;
  // This node's classes: its majority, and its errors as a leaf.
  for (std::uint32_t i = begin; i < end; ++i) order_[i - begin] = i;
  std::uint32_t best = 0, touched = 0;
  double h = 0.0;
  const double n = tally(order_, end - begin, &h, &best, &touched);
  const double best_weight = hist_[best];
  untally(touched);
  node_class_[node] = best;
  node_cases_[node] = n;
  node_agreeing_[node] = best_weight;
  const double errors = n - best_weight;
  const double as_leaf = errors + extra_errors(n, errors);
  if (touched < 2 || n < 2 * kMinBranchWeight) return as_leaf;

  // The split: among the channels with at least the mean gain, the best
  // gain ratio (the first of equals).
  std::uint32_t usable_left = 0;
  for (std::uint32_t p = 0; p < np_; ++p) usable_left += ((usable_ & ~used_) >> p) & 1;
  if (usable_left == 0) return as_leaf;
  if (work_ + std::uint64_t(usable_left) * (end - begin) > max_work_) {
    ++splits_dropped_;
    return as_leaf;
  }
  Split* splits = splits_;  // scratch: read only before the children grow
  double gain_sum = 0.0;
  std::uint32_t candidates = 0;
  for (std::uint32_t p = 0; p < np_; ++p) {
    splits[p] = Split{0.0, 0.0, false};
    if (!(((usable_ & ~used_) >> p) & 1)) continue;
    splits[p] = evaluate(begin, end, p, n);
    if (splits[p].valid) {
      gain_sum += splits[p].gain;
      ++candidates;
    }
  }
  if (candidates == 0) return as_leaf;
  const double mean_gain = gain_sum / double(candidates);
  std::int32_t chosen = -1;
  for (std::uint32_t p = 0; p < np_; ++p) {
    if (!splits[p].valid || splits[p].gain + 1e-12 < mean_gain) continue;
    if (chosen < 0 || splits[p].ratio > splits[std::uint32_t(chosen)].ratio)
      chosen = static_cast<std::int32_t>(p);
  }
  const std::uint32_t channel = static_cast<std::uint32_t>(chosen);

  // The branches: each label's known rows, then every unknown row with its
  // weight shared in proportion to the label's known weight.
  std::uint32_t labels = 0;
  double known_weight = 0.0;
  std::uint32_t unknown = 0;
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint8_t l = case_labels_[std::size_t(rows_[i].at) * np_ + channel];
    if (l == kUnknown) {
      ++unknown;
      continue;
    }
    if (label_rows_[l] == 0) labels_touched_[labels++] = l;
    ++label_rows_[l];
    known_weight += rows_[i].weight;
  }
  std::sort(labels_touched_, labels_touched_ + labels);
  std::uint32_t largest = 0;
  for (std::uint32_t j = 0; j < labels; ++j)
    largest = std::max(largest, label_rows_[labels_touched_[j]]);
  const bool room = nodes_ + labels <= max_nodes_ && children_ + labels <= max_nodes_ &&
                    std::uint64_t(end) + largest + unknown <= max_rows_ && labels <= 0xFFFF;
  if (!room) {
    for (std::uint32_t j = 0; j < labels; ++j) label_rows_[labels_touched_[j]] = 0;
    ++splits_dropped_;
    return as_leaf;
  }
  // The branches' labels, kept in the child slots past the children's
  // growth (which reuses the scratch).
  const std::uint32_t first = children_;
  children_ += labels;
  node_channel_[node] = static_cast<std::uint8_t>(channel);
  node_first_[node] = first;
  node_count_[node] = static_cast<std::uint16_t>(labels);
  for (std::uint32_t j = 0; j < labels; ++j) {
    const std::uint8_t l = labels_touched_[j];
    child_label_[first + j] = l;
    label_rows_[l] = 0;
  }
  used_ |= Span(1) << channel;
  double subtree = 0.0;
  for (std::uint32_t j = 0; j < labels; ++j) {
    const std::uint8_t l = child_label_[first + j];
    // The branch's known rows, and their weight summed in row order (the
    // scratch is the children's now, so it is summed here).
    double branch = 0.0;
    std::uint32_t top = end;
    for (std::uint32_t i = begin; i < end; ++i)
      if (case_labels_[std::size_t(rows_[i].at) * np_ + channel] == l) {
        branch += rows_[i].weight;
        rows_[top++] = rows_[i];
      }
    for (std::uint32_t i = begin; i < end; ++i)
      if (case_labels_[std::size_t(rows_[i].at) * np_ + channel] == kUnknown)
        rows_[top++] = Row{rows_[i].at, rows_[i].weight * branch / known_weight};
    work_ += end - begin;
    child_node_[first + j] = nodes_;
    subtree += grow(end, top);
  }
  used_ &= ~(Span(1) << channel);
  // Subtree replacement: a leaf that would do no worse (plus C4.5's 0.1
  // tolerance) replaces the subtree, and its storage is given back (every
  // node and child slot below was made after this one).
  if (as_leaf <= subtree + 0.1) {
    node_channel_[node] = kLeaf;
    node_count_[node] = 0;
    nodes_ = node + 1;
    children_ = first;
    return as_leaf;
  }
  decide_unseen(node, begin, end, channel);
  return subtree;
}

void CandidateTree::decide_unseen(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                                  std::uint32_t channel) {
  // The votes, into hist_ (touched_ lists the classes): first the node's
  // cases that do not know the channel, as one group; then each leaf of
  // the subtree, nodes (node, nodes_), made in preorder.  A vote is the
  // group's or the leaf's confidence in its majority; a vote of 0 is not
  // cast (it changes nothing, and would list its class again: there are
  // more leaves than touched_ has room for).
  std::uint32_t touched = 0;
  auto vote = [&](std::uint32_t klass, double v) {
    if (!(v > 0.0)) return;
    if (hist_[klass] == 0.0) touched_[touched++] = klass;
    hist_[klass] += v;
  };
  std::uint32_t unknown = 0;
  for (std::uint32_t i = begin; i < end; ++i)
    if (case_labels_[std::size_t(rows_[i].at) * np_ + channel] == kUnknown) order_[unknown++] = i;
  if (unknown > 0) {
    std::uint32_t klass = 0, t = 0;
    const double n = tally(order_, unknown, nullptr, &klass, &t);
    const double v = confidence(Leaf{0, n, hist_[klass]});
    untally(t);
    vote(klass, v);
  }
  for (std::uint32_t n = node + 1; n < nodes_; ++n)
    if (node_channel_[n] == kLeaf)
      vote(node_class_[n], confidence(Leaf{n + 1, node_cases_[n], node_agreeing_[n]}));
  // The most confidence; equal to the cases' majority's, the majority.
  std::uint32_t best = node_class_[node];
  for (std::uint32_t k = 0; k < touched; ++k)
    if (hist_[touched_[k]] > hist_[best]) best = touched_[k];
  untally(touched);
  // Its evidence: of the node's cases, the weight of those in its class.
  double agreeing = 0.0;
  for (std::uint32_t i = begin; i < end; ++i)
    if (case_class_[rows_[i].at] == best) agreeing += rows_[i].weight;
  node_class_[node] = best;
  node_agreeing_[node] = agreeing;
  work_ += 2 * (end - begin) + (nodes_ - node);
}

double CandidateTree::confidence(const Leaf& leaf) {
  if (!(leaf.cases > 0.0)) return 0.0;
  const double errors = std::max(leaf.cases - leaf.agreeing, 0.0);
  const double upper = (errors + extra_errors(leaf.cases, errors)) / leaf.cases;
  return std::min(std::max(1.0 - upper, 0.0), 1.0);
}

bool CandidateTree::decide(const Label* perception, Label* actions, Leaf* leaf) const {
  if (nodes_ == 0) return false;
  std::uint32_t at = 0;
  while (node_channel_[at] != kLeaf) {
    const Label l = perception[node_channel_[at]];
    const std::uint8_t* begin = child_label_ + node_first_[at];
    const std::uint8_t* end = begin + node_count_[at];
    const std::uint8_t* it = std::lower_bound(begin, end, l);
    if (it == end || *it != l) break;  // a label this split never saw: this node decides
    at = child_node_[node_first_[at] + std::uint32_t(it - child_label_ - node_first_[at])];
  }
  std::memcpy(actions, class_actions_ + std::size_t(node_class_[at]) * na_, na_);
  if (leaf != nullptr) *leaf = Leaf{at + 1, node_cases_[at], node_agreeing_[at]};
  return true;
}

std::uint32_t CandidateTree::leaves() const {
  std::uint32_t n = 0;
  for (std::uint32_t i = 0; i < nodes_; ++i) n += node_channel_[i] == kLeaf;
  return n;
}

bool CandidateTree::copy_of(Arena& arena, const CandidateTree& o) {
  np_ = o.np_;
  na_ = o.na_;
  nodes_ = o.nodes_;
  children_ = o.children_;
  classes_ = o.classes_;
  cases_ = o.cases_;
  capacity_ = o.nodes_;
  const std::uint32_t nodes = std::max(o.nodes_, 1u), kids = std::max(o.children_, 1u);
  const std::uint32_t classes = std::max(o.classes_, 1u);
  const bool ok = carve_nodes(arena, nodes, kids, std::size_t(classes) * std::max(na_, 1u));
  if (arena.measuring_only()) return true;
  if (!ok) return false;
  std::memcpy(node_channel_, o.node_channel_, o.nodes_);
  std::memcpy(node_first_, o.node_first_, sizeof(std::uint32_t) * o.nodes_);
  std::memcpy(node_count_, o.node_count_, sizeof(std::uint16_t) * o.nodes_);
  std::memcpy(node_class_, o.node_class_, sizeof(std::uint32_t) * o.nodes_);
  std::memcpy(node_cases_, o.node_cases_, sizeof(double) * o.nodes_);
  std::memcpy(node_agreeing_, o.node_agreeing_, sizeof(double) * o.nodes_);
  std::memcpy(child_label_, o.child_label_, o.children_);
  std::memcpy(child_node_, o.child_node_, sizeof(std::uint32_t) * o.children_);
  std::memcpy(class_actions_, o.class_actions_, std::size_t(o.classes_) * na_);
  return true;
}

}  // namespace coil
