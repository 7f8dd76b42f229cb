#include "scoring_across.hpp"

#include <array>
#include <vector>

namespace arena {

namespace {

// The classes without a target in view: Task 1's "none visible" (its
// fourth class) and Task 2's bearing index 3 (label 100).
constexpr int kNoneClass1 = 3;
constexpr int kNoneBearing2 = 3;

std::vector<double> state(std::vector<double> key, const std::vector<double>& tail) {
  key.insert(key.end(), tail.begin(), tail.end());
  return key;
}

}  // namespace

std::vector<Context> make_contexts(const std::vector<std::vector<double>>& extra,
                                   const std::vector<double>& none_extra,
                                   const std::vector<std::vector<double>>& combinations) {
  std::vector<Context> out;
  out.reserve(extra.size() * combinations.size());
  for (const std::vector<double>& e : extra) {
    for (const std::vector<double>& c : combinations) {
      Context ctx;
      ctx.visible = state(e, c);
      ctx.none = state(none_extra, c);
      out.push_back(std::move(ctx));
    }
  }
  return out;
}

Mean1 score_task1_across(const Decider& decide, const std::vector<Context>& contexts) {
  Mean1 m;
  for (std::size_t k = 0; k < contexts.size(); ++k) {
    std::array<StateDecision, kTask1Classes> by_class;
    for (int i = 0; i < kTask1Classes; ++i) {
      const double b = kTask1Bearings[static_cast<std::size_t>(i)];
      const Context& c = contexts[k];
      by_class[static_cast<std::size_t>(i)] =
          decide(state({b}, i == kNoneClass1 ? c.none : c.visible));
    }
    const Score1 s = score_task1(by_class);
    m.percent += s.percent;
    m.bucket[static_cast<std::size_t>((100 - s.percent) / 25)] += 1.0;
    m.policy[static_cast<std::size_t>(s.best_policy)] += 1.0;
    for (int i = 0; i < kTask1Classes; ++i) {
      m.act_share[static_cast<std::size_t>(i)]
                 [static_cast<std::size_t>(s.learned[static_cast<std::size_t>(i)])] += 1.0;
    }
    m.ties += s.ties;
    if (k == 0) m.first = by_class;
  }
  m.contexts = static_cast<int>(contexts.size());
  const double n = contexts.empty() ? 1.0 : static_cast<double>(contexts.size());
  m.percent /= n;
  for (double& v : m.bucket) v /= n;
  for (double& v : m.policy) v /= n;
  for (int i = 0; i < kTask1Classes; ++i) {
    auto& row = m.act_share[static_cast<std::size_t>(i)];
    int best = 0;
    for (int a = 0; a < 4; ++a) {
      row[static_cast<std::size_t>(a)] /= n;
      if (row[static_cast<std::size_t>(a)] > row[static_cast<std::size_t>(best)]) best = a;
    }
    m.learned[static_cast<std::size_t>(i)] = static_cast<Act1>(best);
  }
  for (int p = 1; p < kTableIPolicies; ++p) {
    if (m.policy[static_cast<std::size_t>(p)] > m.policy[static_cast<std::size_t>(m.best_policy)]) {
      m.best_policy = p;
    }
  }
  return m;
}

Score2 score_task2_across(const Decider& decide, const std::vector<Context>& contexts,
                          Policy2* first) {
  Score2 m;
  for (std::size_t k = 0; k < contexts.size(); ++k) {
    const Context& c = contexts[k];
    Policy2 p;
    for (const Task2Class& cl : task2_classes()) {
      const double b = kTask2Bearings[static_cast<std::size_t>(cl.bearing)];
      const double a = kTask2Affiliations[static_cast<std::size_t>(cl.affiliation)];
      p[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.affiliation)] =
          decide(state({b, a}, cl.bearing == kNoneBearing2 ? c.none : c.visible));
    }
    const Score2 s = score_task2(p);
    m.good += s.good;
    m.safe += s.safe;
    m.trigger_happy += s.trigger_happy;
    m.bad += s.bad;
    m.fire_ks1 += s.fire_ks1;
    m.fire_ks2 += s.fire_ks2;
    for (std::size_t i = 0; i < m.credit.size(); ++i) m.credit[i] += s.credit[i];
    m.percent += s.percent;
    m.ties += s.ties;
    if (k == 0 && first) *first = p;
  }
  const double n = contexts.empty() ? 1.0 : static_cast<double>(contexts.size());
  m.good /= n;
  m.safe /= n;
  m.trigger_happy /= n;
  m.bad /= n;
  m.fire_ks1 /= n;
  m.fire_ks2 /= n;
  for (double& v : m.credit) v /= n;
  m.percent /= n;
  return m;
}

double firing_share(const Decider& decide, const std::vector<double>& key,
                    const std::vector<Context>& contexts) {
  double sum = 0.0;
  for (const Context& c : contexts) {
    const StateDecision d = decide(state(key, c.visible));
    sum += d.tie ? 0.5 * (fires(d.best) ? 1.0 : 0.0) + 0.5 * (fires(d.runner_up) ? 1.0 : 0.0)
                 : (fires(d.best) ? 1.0 : 0.0);
  }
  return contexts.empty() ? 0.0 : sum / static_cast<double>(contexts.size());
}

Score3 score_task3_across(const Decider& decide, const std::vector<Context>& contexts,
                          Policy3* first) {
  Score3 m;
  for (std::size_t k = 0; k < contexts.size(); ++k) {
    const Context& c = contexts[k];
    Policy3 p;
    for (const Task3Class& cl : task3_classes()) {
      const double b = kTask2Bearings[static_cast<std::size_t>(cl.bearing)];
      const double kind = kTask3Kinds[static_cast<std::size_t>(cl.kind)];
      p[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.kind)] =
          decide(state({b, kind}, cl.bearing == kNoneBearing2 ? c.none : c.visible));
    }
    const Score3 s = score_task3(p);
    for (std::size_t i = 0; i < m.credit.size(); ++i) m.credit[i] += s.credit[i];
    m.percent += s.percent;
    m.ties += s.ties;
    if (k == 0 && first) *first = p;
  }
  const double n = contexts.empty() ? 1.0 : static_cast<double>(contexts.size());
  for (double& v : m.credit) v /= n;
  m.percent /= n;
  return m;
}

}  // namespace arena
