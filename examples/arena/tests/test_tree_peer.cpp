// The tree peer (tree_peer.hpp): C4.5's pessimistic error estimate against
// hand-computed values, a tree that splits only on the channel the action
// depends on and generalises to unseen combinations of the others, pruning
// of splits on noise, unseen labels and ties, unknown values and weights;
// the SVII-A tree on symbolic candidates.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "candidate_peer.hpp"
#include "check.hpp"
#include "tree_peer.hpp"

using namespace arena;

namespace {

bool near(double a, double b, double tol) { return std::fabs(a - b) <= tol; }

// A fixed pseudo-random stream (64-bit LCG, top bits).
struct Lcg {
  std::uint64_t s;
  int below(int n) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((s >> 33) % static_cast<std::uint64_t>(n));
  }
};

// Weka's Stats.addErrs: with no error, N (1 - CF^(1/N)); otherwise the upper
// limit of the normal approximation with continuity correction, z the
// 75 % point 0.6744898.
//   N = 6, e = 0: 6 (1 - 0.25^(1/6)) = 1.2377968
//   N = 10, e = 2: f = 0.25, r = (f + z^2/20 + z sqrt(f/10 - f^2/10 +
//   z^2/400)) / (1 + z^2/10) = 0.3518578, r N - e = 1.5185775
//   e + 0.5 >= N: N - e
void test_pessimistic_errors() {
  CHECK(near(pessimistic_extra_errors(6, 0, 0.25), 1.2377968, 1e-6));
  CHECK(near(pessimistic_extra_errors(10, 2, 0.25), 1.5185775, 1e-6));
  CHECK(near(pessimistic_extra_errors(3, 3, 0.25), 0.0, 1e-12));
  // Between 0 and 1 error: linear between the two.
  const double base = pessimistic_extra_errors(8, 0, 0.25);
  const double one = pessimistic_extra_errors(8, 1, 0.25);
  CHECK(near(pessimistic_extra_errors(8, 0.5, 0.25), base + 0.5 * (one - base), 1e-12));
}

// The expert's action depends on channel 0 only: rotation -1 / 0 / 1 for
// labels 0 / 1 / 2.  Channels 1 and 2 are noise of 3 and 5 labels.
std::vector<double> act_for(double c0) { return {c0 - 1.0}; }

void test_splits_only_on_the_relevant_channel() {
  TreeCloner t;
  Lcg r{7};
  for (int k = 0; k < 600; ++k) {
    const double c0 = r.below(3), c1 = r.below(3), c2 = r.below(5);
    t.record({c0, c1, c2}, act_for(c0));
  }
  t.fit();
  CHECK(t.split_channels() == std::vector<int>{0});
  CHECK(t.leaves() == 3);
  // Combinations never recorded (labels 7 and 9 never occur) are decided by
  // channel 0 alone.
  for (double c0 = 0; c0 < 3; ++c0) {
    const StateDecision d = t.decide({c0, 7.0, 9.0});
    CHECK(d.best.decided && d.best.actions == act_for(c0) && !d.tie);
  }
}

// 10 % of the ticks carry a random action: the grown tree splits the impure
// leaves on noise, and pruning takes those splits back.
void test_pruning_removes_splits_on_noise() {
  TreeCloner t, grown;
  Lcg r{11};
  for (int k = 0; k < 2000; ++k) {
    const double c0 = r.below(3), c1 = r.below(3);
    std::vector<double> a = act_for(c0);
    if (r.below(10) == 0) a = {double(r.below(3)) - 1.0};
    t.record({c0, c1}, a);
    grown.record({c0, c1}, a);
  }
  grown.fit(false);
  CHECK((grown.split_channels() == std::vector<int>{0, 1}));
  CHECK(grown.leaves() > 3);
  t.fit();
  CHECK(t.split_channels() == std::vector<int>{0});
  CHECK(t.leaves() == 3);
  for (double c0 = 0; c0 < 3; ++c0) CHECK(t.decide({c0, 1.0}).best.actions == act_for(c0));
}

// A label the root never split on: the root's majority decides; a tie says
// so; nothing recorded, no decision.
void test_unseen_label_and_ties() {
  TreeCloner empty;
  empty.fit();
  CHECK(!empty.decide({0.0}).best.decided);

  TreeCloner t;
  for (int k = 0; k < 30; ++k) t.record({0.0}, {1.0});
  for (int k = 0; k < 10; ++k) t.record({1.0}, {-1.0});
  t.fit();
  CHECK(t.split_channels() == std::vector<int>{0});
  const StateDecision unseen = t.decide({5.0});
  CHECK(unseen.best.decided && unseen.best.actions == std::vector<double>{1.0});

  TreeCloner tie;
  for (int k = 0; k < 5; ++k) {
    tie.record({0.0}, {1.0});
    tie.record({0.0}, {-1.0});
  }
  tie.fit();
  const StateDecision d = tie.decide({0.0});
  CHECK(d.best.decided && d.tie);
  CHECK(d.best.actions == std::vector<double>{-1.0});  // the smaller action vector first
  CHECK(d.runner_up.actions == std::vector<double>{1.0});
}

// Unknown values (NaN) and weights, as C4.5 handles them.  Six cases say
// action A (1) at c0 = 0, six say B (-1) at c0 = 1, neither knows c1;
// four know only c1 = 0, with A.  c1 cannot split (one known label), so
// c0 does, and the four go down both branches with half their weight
// each: c0 = 0 holds A 6 + 2, c0 = 1 holds B 6 against A 2.  Weighted 5
// each, they bring A 10 to c0 = 1, which then outweighs B's 6.
void test_unknown_values_and_weights() {
  const double nan = std::nan("");
  auto grow = [&](double weight) {
    TreeCloner t;
    for (int k = 0; k < 6; ++k) {
      t.record({0.0, nan}, {1.0});
      t.record({1.0, nan}, {-1.0});
    }
    for (int k = 0; k < 4; ++k) t.record({nan, 0.0}, {1.0}, weight);
    t.fit(false);
    return t;
  };
  const TreeCloner even = grow(1.0);
  CHECK(even.split_channels() == std::vector<int>{0});
  CHECK(even.leaves() == 2);
  CHECK(even.decide({0.0, 0.0}).best.actions == std::vector<double>{1.0});
  const StateDecision b = even.decide({1.0, 0.0});
  CHECK(b.best.actions == std::vector<double>{-1.0} && !b.tie);
  const TreeCloner heavy = grow(5.0);
  CHECK(heavy.split_channels() == std::vector<int>{0});
  CHECK(heavy.decide({1.0, 0.0}).best.actions == std::vector<double>{1.0});
  // Weight 1.5 brings A 3 to c0 = 1 against B's 6; weight 3, A 6: a tie.
  CHECK(grow(1.5).decide({1.0, 0.0}).best.actions == std::vector<double>{-1.0});
  CHECK(grow(3.0).decide({1.0, 0.0}).tie);
}

// The SVII-A tree on symbolic candidates (candidate_peer.hpp): every
// candidate is a case, Motivation or Expectation, and a channel outside
// its P-span is unknown.  Six candidates fire at an enemy (affiliation 2,
// bearing outside the span); four turn right toward bearing 1 and four
// left toward -1, affiliation outside the span.  Affiliation has one known
// label, so bearing splits: gain 8/14 x 1 bit.  The six go down both
// branches with weight 3, outvoted there by the turns (4); at a bearing no
// candidate had, the root's majority (fire, 6) decides.
void test_candidate_tree() {
  const double nan = std::nan("");
  std::vector<SymbolicCandidate> cs;
  for (int k = 0; k < 6; ++k) cs.push_back({k % 2 == 0, {2.0, nan}, {0.0, 1.0}});
  for (int k = 0; k < 4; ++k) {
    cs.push_back({true, {nan, 1.0}, {1.0, 0.0}});
    cs.push_back({false, {nan, -1.0}, {-1.0, 0.0}});
  }
  CandidateTree t;
  t.fit(cs);
  CHECK(t.cases() == 14);
  CHECK(t.split_channels() == std::vector<int>{1});
  CHECK(t.leaves() == 2);
  CHECK(t.decide({2.0, 1.0}).best.actions == (std::vector<double>{1.0, 0.0}));
  CHECK(t.decide({2.0, -1.0}).best.actions == (std::vector<double>{-1.0, 0.0}));
  CHECK(t.decide({2.0, 0.0}).best.actions == (std::vector<double>{0.0, 1.0}));
  CandidateTree none;
  none.fit({});
  CHECK(none.cases() == 0 && !none.decide({2.0, 1.0}).best.decided);
}

}  // namespace

int main() {
  test_pessimistic_errors();
  test_splits_only_on_the_relevant_channel();
  test_pruning_removes_splits_on_noise();
  test_unseen_label_and_ties();
  test_unknown_values_and_weights();
  test_candidate_tree();
  return checks_exit_status("tree peer");
}
