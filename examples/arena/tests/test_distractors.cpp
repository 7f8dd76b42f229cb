// The distractor channels and the scoring across their values: the random
// process's statistics (hold durations, labels, independence of sampling
// rate, of other channels and of other trials), the enumeration and
// sampling of combinations, that one empty context scores exactly as the
// paper's scoring did, and the channels the options declare.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include "channel_layout.hpp"
#include "check.hpp"
#include "combinations.hpp"
#include "distractors.hpp"
#include "features.hpp"
#include "rng.hpp"
#include "scoring.hpp"
#include "scoring_across.hpp"
#include "task2.hpp"
#include "world.hpp"

using namespace arena;

namespace {

// ------------------------------------------------------------ the process

void test_hold_statistics() {
  DistractorProcess p(3, 0.5, 3.0, 12345);
  const double dt = 0.01, horizon = 20000.0;
  double last_since = -1.0;
  double sum = 0.0, lo = 1e9, hi = 0.0;
  int holds = 0, repeats = 0;
  double last_label = -1.0;
  int per_label[3] = {0, 0, 0};
  for (int k = 0; k * dt < horizon; ++k) {
    const double v = p.value_at(k * dt);
    CHECK(v == 0.0 || v == 1.0 || v == 2.0);
    if (p.held_since() == last_since) continue;
    // A new hold: its duration and label.
    last_since = p.held_since();
    const double d = p.held_until() - p.held_since();
    sum += d;
    lo = std::fmin(lo, d);
    hi = std::fmax(hi, d);
    ++holds;
    ++per_label[static_cast<int>(v)];
    repeats += v == last_label ? 1 : 0;
    last_label = v;
  }
  CHECK(lo >= 0.5 && hi <= 3.0);
  CHECK(lo < 0.52 && hi > 2.98);  // the whole range is used
  const double mean = sum / holds;
  CHECK(std::fabs(mean - 1.75) < 0.03);
  for (int n : per_label) CHECK(std::fabs(n / static_cast<double>(holds) - 1.0 / 3.0) < 0.02);
  // A redraw may give the same label again (probability 1/3).
  CHECK(std::fabs(repeats / static_cast<double>(holds) - 1.0 / 3.0) < 0.03);
}

void test_sampling_rate_free() {
  // The same seed gives the same label at the same time, however often it
  // is sampled in between.
  DistractorProcess fast(3, 0.5, 3.0, 77), slow(3, 0.5, 3.0, 77);
  bool same = true;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * 0.05;
    const double f = fast.value_at(t);
    if (k % 5 == 0) same = same && f == slow.value_at(t);
  }
  CHECK(same);
}

void test_independence() {
  DistractorParams one, three;
  one.count = 1;
  three.count = 3;
  Distractors a(one, 99), b(three, 99), other_trial(three, 100);
  std::vector<double> va, vb, vo;
  bool first_same = true, other_differs = false;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int n = 0;
  for (int k = 0; k < 100000; ++k) {
    const double t = k * 0.1;
    va.clear();
    vb.clear();
    vo.clear();
    a.sample(t, va);
    b.sample(t, vb);
    other_trial.sample(t, vo);
    // Channel 0 does not depend on how many others there are.
    first_same = first_same && va[0] == vb[0];
    other_differs = other_differs || vo[0] != vb[0];
    // Channels 0 and 1 of one trial are uncorrelated.
    const double x = vb[0], y = vb[1];
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    sxy += x * y;
    ++n;
  }
  CHECK(first_same);
  CHECK(other_differs);
  const double cov = sxy / n - (sx / n) * (sy / n);
  const double corr =
      cov / std::sqrt((sxx / n - (sx / n) * (sx / n)) * (syy / n - (sy / n) * (sy / n)));
  CHECK(std::fabs(corr) < 0.05);
  CHECK(distractor_seed(99, 0) != distractor_seed(99, 1));
  CHECK(distractor_seed(99, 0) != distractor_seed(100, 0));
}

void test_labels_option() {
  DistractorProcess p(5, 0.5, 3.0, 3);
  std::set<double> seen;
  for (int k = 0; k < 20000; ++k) seen.insert(p.value_at(k * 0.1));
  CHECK(seen.size() == 5 && *seen.begin() == 0.0 && *seen.rbegin() == 4.0);
}

// ------------------------------------------------------- the combinations

void test_enumeration() {
  Combinations none = distractor_combinations(0, 3, kMaxCombinations, 1);
  CHECK(none.values.size() == 1 && none.values[0].empty() && !none.sampled);

  Combinations two = distractor_combinations(2, 3, kMaxCombinations, 1);
  CHECK(two.values.size() == 9 && !two.sampled);
  // Odometer order: the last varies fastest.
  CHECK((two.values[0] == std::vector<double>{0, 0}));
  CHECK((two.values[1] == std::vector<double>{0, 1}));
  CHECK((two.values[3] == std::vector<double>{1, 0}));
  CHECK((two.values[8] == std::vector<double>{2, 2}));

  Combinations six = distractor_combinations(6, 3, kMaxCombinations, 1);
  CHECK(six.values.size() == 729 && !six.sampled);
  std::set<std::vector<double>> distinct(six.values.begin(), six.values.end());
  CHECK(distinct.size() == 729);

  // 9^3 = 729: still every combination.
  Combinations nine = distractor_combinations(3, 9, kMaxCombinations, 1);
  CHECK(nine.values.size() == 729 && !nine.sampled);
}

void test_sampling() {
  Combinations a = distractor_combinations(7, 3, kMaxCombinations, 5);
  Combinations b = distractor_combinations(7, 3, kMaxCombinations, 5);
  Combinations c = distractor_combinations(7, 3, kMaxCombinations, 6);
  CHECK(a.sampled && a.values.size() == 729 && a.total == 2187.0);
  CHECK(a.values == b.values);  // fixed by the seed
  CHECK(a.values != c.values);
  std::set<std::vector<double>> distinct(a.values.begin(), a.values.end());
  CHECK(distinct.size() == 729);
  int per_label[3] = {0, 0, 0};
  for (const auto& row : a.values) {
    CHECK(row.size() == 7);
    for (double v : row) {
      CHECK(v == 0.0 || v == 1.0 || v == 2.0);
      if (v >= 0.0 && v <= 2.0) ++per_label[static_cast<int>(v)];
    }
  }
  for (int n : per_label) CHECK(std::fabs(n / (729.0 * 7) - 1.0 / 3.0) < 0.03);
  // Many channels: a sample, no overflow.
  Combinations big = distractor_combinations(60, 3, kMaxCombinations, 5);
  CHECK(big.sampled && big.values.size() == 729 && big.values[0].size() == 60);
}

// ------------------------------------------------ scoring across contexts

StateDecision decision(Rng& r) {
  static const double rot[] = {-1, 0, 1}, second[] = {0, 1};
  StateDecision d;
  d.best.decided = r.uniform() < 0.9;
  d.best.actions = {rot[r.below(3)], second[r.below(2)]};
  if (d.best.decided && r.uniform() < 0.2) {
    d.tie = true;
    d.runner_up.decided = true;
    d.runner_up.actions = {rot[r.below(3)], second[r.below(2)]};
  }
  return d;
}

bool same_score1(const Mean1& m, const Score1& s) {
  bool ok = m.percent == s.percent && m.best_policy == s.best_policy && m.learned == s.learned &&
            m.ties == s.ties && m.contexts == 1;
  for (int b = 0; b < 5; ++b) ok = ok && m.bucket[b] == (b == (100 - s.percent) / 25 ? 1.0 : 0.0);
  for (int p = 0; p < kTableIPolicies; ++p)
    ok = ok && m.policy[p] == (p == s.best_policy ? 1.0 : 0.0);
  return ok;
}

bool same_score2(const Score2& a, const Score2& b) {
  return a.good == b.good && a.safe == b.safe && a.trigger_happy == b.trigger_happy &&
         a.bad == b.bad && a.fire_ks1 == b.fire_ks1 && a.fire_ks2 == b.fire_ks2 &&
         a.credit == b.credit && a.percent == b.percent && a.ties == b.ties;
}

void test_k0_equals_paper_scoring() {
  const std::vector<Context> one = make_contexts({{}}, {}, {{}});
  CHECK(one.size() == 1 && one[0].visible.empty() && one[0].none.empty());
  Rng r(2024);
  for (int trial = 0; trial < 500; ++trial) {
    // Task 1: a random policy over the four bearing classes.
    std::array<StateDecision, kTask1Classes> p1;
    for (auto& d : p1) d = decision(r);
    const Decider d1 = [&](const std::vector<double>& s) {
      for (int i = 0; i < kTask1Classes; ++i) {
        if (s.size() == 1 && s[0] == kTask1Bearings[static_cast<std::size_t>(i)]) {
          return p1[static_cast<std::size_t>(i)];
        }
      }
      return StateDecision{};
    };
    CHECK(same_score1(score_task1_across(d1, one), score_task1(p1)));
    // Task 2: a random policy over bearing x affiliation.
    Policy2 p2;
    for (auto& row : p2)
      for (auto& d : row) d = decision(r);
    const Decider d2 = [&](const std::vector<double>& s) {
      for (int b = 0; b < kBearings; ++b)
        for (int a = 0; a < kAffiliations; ++a)
          if (s.size() == 2 && s[0] == kTask2Bearings[static_cast<std::size_t>(b)] &&
              s[1] == kTask2Affiliations[static_cast<std::size_t>(a)])
            return p2[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)];
      return StateDecision{};
    };
    Policy2 first;
    CHECK(same_score2(score_task2_across(d2, one, &first), score_task2(p2)));
    CHECK(first[1][2].best.actions == p2[1][2].best.actions);
  }
}

StateDecision make(double rot, double second) {
  StateDecision d;
  d.best.decided = true;
  d.best.actions = {rot, second};
  return d;
}

void test_mean_over_contexts() {
  // Optimal (O1) when distractor 0 is 0, nothing decided otherwise: one
  // context in three scores 100, the rest 0.
  const Combinations c = distractor_combinations(2, 3, kMaxCombinations, 1);
  const std::vector<Context> ctx = make_contexts({{}}, {}, c.values);
  CHECK(ctx.size() == 9);
  const Decider o1_if_zero = [](const std::vector<double>& s) {
    if (s.size() != 3 || s[1] != 0.0) return StateDecision{};
    if (s[0] == -1.0) return make(-1, 0);
    if (s[0] == 0.0) return make(0, 1);
    return make(1, 0);  // item CW, and none visible: turn CW
  };
  const Mean1 m = score_task1_across(o1_if_zero, ctx);
  CHECK(std::fabs(m.percent - 100.0 / 3.0) < 1e-9);
  CHECK(std::fabs(m.bucket[0] - 1.0 / 3.0) < 1e-9 && std::fabs(m.bucket[4] - 2.0 / 3.0) < 1e-9);
  CHECK(m.learned[1] == Act1::Other);  // "other" in 2/3 of the contexts

  // Task 2: fires at KS1 whatever the distractor; fires at KS2 only when
  // distractor 1 is 2: Good in 2/3, Trigger-happy in 1/3.
  const Decider d2 = [](const std::vector<double>& s) {
    if (s.size() != 4) return StateDecision{};
    if (s[0] == 0.0 && s[1] == 2.0) return make(0, 1);
    if (s[0] == 0.0 && s[1] == 1.0) return s[3] == 2.0 ? make(0, 1) : make(1, 0);
    return make(1, 0);
  };
  const Score2 s2 = score_task2_across(d2, ctx);
  CHECK(std::fabs(s2.good - 2.0 / 3.0) < 1e-9 && std::fabs(s2.trigger_happy - 1.0 / 3.0) < 1e-9);
  CHECK(std::fabs(s2.good + s2.safe + s2.trigger_happy + s2.bad - 1.0) < 1e-9);
  CHECK(std::fabs(firing_share(d2, {0.0, 1.0}, ctx) - 1.0 / 3.0) < 1e-9);

  // A context's "none" values replace the extra channel's (distance) with
  // its own; the distractors follow either way.
  const std::vector<Context> bands = make_contexts({{0}, {1}}, {4}, {{7, 8}});
  CHECK(bands.size() == 2);
  CHECK((bands[1].visible == std::vector<double>{1, 7, 8}));
  CHECK((bands[1].none == std::vector<double>{4, 7, 8}));
}

// ------------------------------------------------- channels and perception

void test_layout() {
  ChannelOptions o;
  CHECK(task1_layout(o).size() == 3 && task2_layout(o).size() == 4);
  CHECK(max_distractors(1, o.perception) == 61 && max_distractors(2, o.perception) == 60);
  o.distractors.count = 2;
  o.distractors.role = COIL_ROLE_SEGMENT;
  o.perception.distance = o.perception.line_of_fire = true;
  const std::vector<ChannelSpec> t1 = task1_layout(o), t2 = task2_layout(o);
  CHECK(t1.size() == 6 && t1[3].name == "distance" && t1[4].name == "distractor0");
  CHECK(t1[5].name == "distractor1" && t1[5].role == COIL_ROLE_SEGMENT);
  CHECK(t1[5].scale == COIL_SCALE_NOMINAL && t1[5].labels.size() == 3);
  CHECK(t2.size() == 7 && t2[4].name == "friend_in_line");
  CHECK(max_distractors(1, o.perception) == 60 && max_distractors(2, o.perception) == 59);
  Task1Labels l1;
  l1.bearing = 0;
  l1.distance = kDistWithin5;
  CHECK((perception1(l1, o.perception, {2, 1}) == std::vector<double>{0, kDistWithin5, 2, 1}));
  CHECK((channels1(l1, PerceptionOptions{}, {}) == std::vector<double>{0, 0, 0}));
}

void test_distance_bands() {
  CHECK(distance_band(0.5) == kDistWithin2 && distance_band(2.0) == kDistWithin2);
  CHECK(distance_band(2.01) == kDistWithin5 && distance_band(5.0) == kDistWithin5);
  CHECK(distance_band(7.0) == kDistWithin10 && distance_band(10.5) == kDistFar);
}

void test_friend_in_line() {
  WorldParams w;
  w.friends = 2;
  w.enemies = 1;
  BotField f(w, 1, Vec2{0, 0});  // index 0 the enemy (enemies first), 1 and 2 friends
  CHECK(f.targets()[0].team == Team::Enemy && f.targets()[1].team == Team::Friend);
  Body me;
  me.x = 10.0;
  me.y = 7.0;
  me.heading = 0.0;
  const std::vector<int> index = {0, 1, 2};
  // The enemy 6 m ahead, a friend 3 m ahead on the line, another friend
  // off to the side.
  std::vector<double> xy = {16.0, 7.0, 13.0, 7.1, 13.0, 10.0};
  CHECK(friend_in_line(me, f, xy, index, 0, w) == 1.0);
  // Not when that friend is beyond the target, off the line, or nothing is
  // attended.
  xy[2] = 18.0;
  CHECK(friend_in_line(me, f, xy, index, 0, w) == 0.0);
  xy[2] = 13.0;
  xy[3] = 8.0;
  CHECK(friend_in_line(me, f, xy, index, 0, w) == 0.0);
  xy[3] = 7.1;
  CHECK(friend_in_line(me, f, xy, index, -1, w) == 0.0);
  // Attending the friend itself: no other friend nearer, so clear.
  CHECK(friend_in_line(me, f, xy, index, 1, w) == 0.0);
}

void test_physics_rate() {
  // The physics step stays 1/physics_hz whatever the sensor rate.
  WorldParams w;
  CHECK(w.physics_substeps == 10);
  CHECK(set_world_param(w, "sensor_hz", "4", nullptr) && w.physics_substeps == 25);
  CHECK(std::fabs(w.physics_dt() - 0.01) < 1e-12);
  CHECK(set_world_param(w, "sensor_hz", "20", nullptr) && w.physics_substeps == 5);
  CHECK(std::fabs(w.physics_dt() - 0.01) < 1e-12);
  WorldParams fixed;
  CHECK(set_world_param(fixed, "physics_substeps", "10", nullptr));
  CHECK(set_world_param(fixed, "sensor_hz", "4", nullptr) && fixed.physics_substeps == 10);
}

}  // namespace

int main() {
  test_hold_statistics();
  test_sampling_rate_free();
  test_independence();
  test_labels_option();
  test_enumeration();
  test_sampling();
  test_k0_equals_paper_scoring();
  test_mean_over_contexts();
  test_layout();
  test_distance_bands();
  test_friend_in_line();
  test_physics_rate();
  return checks_exit_status("arena distractors");
}
