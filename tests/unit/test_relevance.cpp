// Channel relevance (src/relevance/relevance.hpp): the standard normal
// quantile, the Wilson-Hilferty z-score of a chi-square statistic, and the
// per-channel onset test on hand-made streams.
#include "relevance/relevance.hpp"
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// ------------------------------------------------------------ quantile

// Known values of the standard normal quantile (Acklam: relative error
// below 1.2e-9), in the central region and in both tails.
void test_normal_quantile(void**) {
  assert_true(near(normal_quantile(0.975), 1.959963984540054, 1e-8));
  assert_true(near(normal_quantile(0.9), 1.2815515655446008, 1e-8));
  assert_true(near(normal_quantile(0.5), 0.0, 1e-12));
  assert_true(near(normal_quantile(0.01), -2.3263478740408408, 1e-8));  // lower tail
  assert_true(near(normal_quantile(0.999), 3.090232306167813, 1e-8));   // upper tail
  assert_true(near(normal_quantile(1e-6), -4.753424308822899, 1e-7));
  // Symmetric, increasing.
  assert_true(near(normal_quantile(0.025), -normal_quantile(0.975), 1e-12));
  assert_true(normal_quantile(0.3) < normal_quantile(0.31));
  // Outside (0, 1): the infinities.
  assert_true(normal_quantile(0.0) == -kInf);
  assert_true(normal_quantile(1.0) == kInf);
}

// chi_square_z(g, df) = (cbrt(g / df) - (1 - v)) / sqrt(v), v = 2 / (9 df).
//   The 95 % points of chi-square, 3.841459 (df 1), 18.307038 (df 10),
//   124.342 (df 100), come out near the normal 95 % point 1.645 (the
//   approximation is rough at df 1: 1.672).
//   g = 0: -(7/9) / sqrt(2/9) = -1.649916 at df 1.
//   g = df: sqrt(v) (df 1: 0.471405).
void test_chi_square_z(void**) {
  assert_true(near(chi_square_z(3.841459, 1), 1.672380, 1e-5));
  assert_true(near(chi_square_z(18.307038, 10), 1.647134, 1e-5));
  assert_true(near(chi_square_z(124.342, 100), 1.645001, 1e-5));
  assert_true(near(chi_square_z(0.0, 1), -1.649915822768611, 1e-12));
  assert_true(near(chi_square_z(1.0, 1), std::sqrt(2.0 / 9.0), 1e-12));
  assert_true(near(chi_square_z(4.0, 4), std::sqrt(2.0 / 36.0), 1e-12));
  // Increasing in g, decreasing in df for a fixed g.
  assert_true(chi_square_z(2.0, 1) < chi_square_z(2.1, 1));
  assert_true(chi_square_z(5.0, 2) < chi_square_z(5.0, 1));
}

// ------------------------------------------------------------ the test

// One action "act" (0/1, rest 0) and three perception channels (0/1):
//   copy  = act (the expert's action depends on it: relevant)
//   const = 0 always (tells nothing: never relevant)
//   indep = a pattern whose labels at act's onsets, and whose time while
//           each onset could happen, are balanced: no evidence
// Global indices 0 act, 1 copy, 2 const, 3 indep.  One cycle is eight
// records of 0.5 s, (act, copy, const, indep):
//   R0 (0,0,0,0) R1 (0,0,0,1) R2 (1,1,0,0) R3 (1,1,0,1)
//   R4 (0,0,0,1) R5 (0,0,0,0) R6 (1,1,0,1) R7 (1,1,0,0)
// each observed with the next record (after R7, R0 again), tick 0.1 s.
//
// The statistic (relevance.hpp): for each label x of act, the onsets into
// x spread over the channel's labels against the time each label held
// while act was not x; the tick an onset happened in is moved to the old
// action and the new perception.  G = sum over x of 2 sum_y n_y ln(n_y T /
// (N T_y)), df = sum over x of (labels with time - 1), z =
// chi_square_z(G, df); relevant when z clears normal_quantile(1 - alpha /
// (2 tests x 1 action x 3 perceptions)).  alpha 0.3: normal_quantile(0.95)
// = 1.644854.
//
// After n cycles (tau = 0.1 s):
//   copy: onsets into 1, 2n, all at copy = 1; time while act = 0: copy = 0
//   2n (1 - tau), copy = 1 2n tau (the onset ticks).  G_1 = 2 (2n) ln(1 /
//   tau), the same for x = 0: G = 8n ln 10, df 2.  n = 1: z = 3.623476 --
//   relevant.  Each onset opens a run of copy: no clustering (factor 1).
//   indep: onsets into 1 at R2 (indep 0) and R6 (indep 1), into 0 at R4
//   (1) and R0 (0); time while act = 0: indep 0 at R0 and R5, 1 at R1 and
//   R4 (the moved ticks cancel): every share 1/2, every count 1 of 2, G =
//   0 exactly, z = chi_square_z(0, 2) = -8/3 for every n.  Given the
//   anchor (copy, once relevant): within each stratum the same balance, G
//   = 0 again, df 2.
//   const: one label seen, no degrees of freedom: no score (-inf).
struct Stream {
  Channels ch{{action("act", {0, 1}, 0), perception("copy", {0, 1}, 0),
               perception("const", {0, 1}, 0), perception("indep", {0, 1}, 0)}};
  Memory mem{1 << 16};
  Relevance rel;
  std::vector<std::vector<Label>> cycle{{0, 0, 0, 0}, {0, 0, 0, 1}, {1, 1, 0, 0}, {1, 1, 0, 1},
                                        {0, 0, 0, 1}, {0, 0, 0, 0}, {1, 1, 0, 1}, {1, 1, 0, 0}};
  std::size_t at = 0;  // observations so far

  Stream(double alpha, std::uint32_t max_relevant) {
    if (!rel.init(mem.arena(), ch.set(), ch.defs(), ch.count(), alpha, max_relevant)) std::abort();
  }
  void observe(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k, ++at)
      rel.observe(cycle[at % 8].data(), 0.5, cycle[(at + 1) % 8].data(), 0.1);
  }
};

constexpr std::uint32_t kCopy = 0, kConst = 1, kIndep = 2;  // perception indices

void test_relevance_stream(void**) {
  Stream s(0.3, 6);
  s.rel.update();
  assert_int_equal(s.rel.relevant(), 0);  // no evidence yet
  for (std::uint32_t c = 0; c < 3; ++c) assert_true(s.rel.score(c) == -kInf);
  assert_int_equal(s.rel.anchor(), -1);
  // Collected (the strongest, up to max_relevant), though not relevant.
  assert_true((s.rel.collected() & bit(kCopy)) != 0);

  s.observe(8);  // one cycle
  s.rel.update();
  assert_true(near(s.rel.score(kCopy), chi_square_z(8.0 * std::log(10.0), 2), 1e-9));
  assert_true(near(s.rel.score(kCopy), 3.621825, 1e-6));
  assert_true(near(normal_quantile(0.95), 1.644854, 1e-6));
  assert_int_equal(s.rel.relevant(), bit(kCopy));
  assert_int_equal(s.rel.anchor(), static_cast<std::int32_t>(kCopy));
  assert_true(near(s.rel.score(kIndep), -8.0 / 3.0, 1e-9));
  assert_true(s.rel.score(kConst) == -kInf);
  assert_int_equal(s.rel.capped(), 0);

  for (int n = 2; n <= 50; ++n) {
    s.observe(8);
    s.rel.update();
    assert_true(near(s.rel.score(kCopy), chi_square_z(8.0 * n * std::log(10.0), 2), 1e-9));
    // Marginal and anchored tests of indep both find nothing.
    // (-8/3 up to rounding: the moved ticks cancel only to 1e-16, and the
    // cube root of the statistic magnifies that to 1e-5.)
    assert_true(near(s.rel.marginal_score(kIndep), -8.0 / 3.0, 1e-4));
    assert_true(near(s.rel.score(kIndep), -8.0 / 3.0, 1e-4));
    assert_true(s.rel.score(kConst) == -kInf);
    assert_int_equal(s.rel.relevant(), bit(kCopy));
  }
}

// An effect a marginal test cannot see: with key = 2 the expert never
// acts; otherwise act = 1 exactly when lock equals key.  Over the cycle
// (key, lock) = 00, 01, 21, 11, 10, 20, lock's onsets are balanced overall
// (act starts at lock 0 and at lock 1 alike), so only the test given the
// anchor (key, which passes alone) finds it; noise, a pseudo-random bit
// per record, stays out.
void test_relevance_given_anchor(void**) {
  Channels ch({action("act", {0, 1}, 0), perception("key", {0, 1, 2}, 0),
               perception("lock", {0, 1}, 0), perception("noise", {0, 1}, 0)});
  Memory mem(1 << 16);
  Relevance rel;
  assert_true(rel.init(mem.arena(), ch.set(), ch.defs(), ch.count(), 0.3, 6));
  const Label cycle[6][2] = {{0, 0}, {0, 1}, {2, 1}, {1, 1}, {1, 0}, {2, 0}};
  auto state = [&](int k, Label* out) {
    const Label* kl = cycle[k % 6];
    out[1] = kl[0];
    out[2] = kl[1];
    out[0] = kl[0] < 2 && kl[0] == kl[1] ? 1 : 0;
    // noise: a fixed pseudo-random bit per record (Knuth's LCG, top bit).
    out[3] = Label((std::uint64_t(k) * 6364136223846793005ull + 1442695040888963407ull) >> 63);
  };
  Label held[4], next[4];
  double lock_marginal = 0.0;
  for (int k = 0; k < 600; ++k) {
    state(k, held);
    state(k + 1, next);
    rel.observe(held, 1.0, next, 0.1);
    if (k % 30 == 29) rel.update();
    if (k == 29) lock_marginal = rel.marginal_score(1);
  }
  assert_int_equal(rel.anchor(), 0);  // key
  assert_true(rel.marginal_score(1) < normal_quantile(1.0 - 0.3 / 6.0));
  assert_true(lock_marginal < rel.score(1));
  assert_int_equal(rel.relevant(), bit(0) | bit(1));
}

// alpha = 1 admits every channel (no gate: the paper's behaviour), even
// the constant one; alpha = 0 none, however strong the evidence.
void test_relevance_alpha_bounds(void**) {
  Stream all(1.0, 6), none(0.0, 6);
  all.observe(40);
  none.observe(40);
  all.rel.update();
  none.rel.update();
  assert_int_equal(all.rel.relevant(), bit(kCopy) | bit(kConst) | bit(kIndep));
  assert_int_equal(none.rel.relevant(), 0);
  assert_true(none.rel.score(kCopy) > 4.0);  // 5 cycles: z = 8.087, still out
}

// max_relevant: only the strongest channels are collected; those that pass
// but are not collected count as capped.  Two channels both copying the
// action (equal scores: the first declared is kept) and max_relevant 1:
// one relevant, one capped.  With max_relevant 1 in the stream above, the
// copy (the strongest) is collected and relevant; indep, collected or
// not, never passes, so nothing is capped.
void test_relevance_cap(void**) {
  Channels ch({action("act", {0, 1}, 0), perception("a", {0, 1}, 0), perception("b", {0, 1}, 0)});
  Memory mem(1 << 16);
  Relevance rel;
  assert_true(rel.init(mem.arena(), ch.set(), ch.defs(), ch.count(), 0.3, 1));
  const Label on[3] = {1, 1, 1}, off[3] = {0, 0, 0};
  for (int k = 0; k < 10; ++k) {
    rel.observe(off, 1.0, on, 0.1);
    rel.observe(on, 1.0, off, 0.1);
  }
  rel.update();
  assert_true(rel.score(0) == rel.score(1));
  assert_true(rel.score(0) > normal_quantile(1.0 - 0.3 / 4.0));
  assert_int_equal(rel.relevant(), bit(0));
  assert_int_equal(rel.collected(), bit(0));
  assert_int_equal(rel.capped(), 1);

  Stream s(0.3, 1);
  s.observe(8);
  s.rel.update();
  assert_int_equal(s.rel.collected(), bit(kCopy));
  assert_int_equal(s.rel.relevant(), bit(kCopy));
  assert_int_equal(s.rel.capped(), 0);
}

// Observations of no duration carry no evidence.
void test_relevance_zero_seconds(void**) {
  Stream s(0.3, 6);
  for (int k = 0; k < 100; ++k)
    s.rel.observe(s.cycle[std::size_t(k) % 8].data(), 0.0, s.cycle[std::size_t(k + 1) % 8].data(),
                  0.1);
  s.rel.update();
  assert_int_equal(s.rel.relevant(), 0);
  assert_true(s.rel.score(kCopy) == -kInf);
}

// ------------------------------------------------------------ withheld

// Withheld actions (DESIGN.md "Withheld actions"): one action "fire"
// (0/1, rest 0) and two perception channels, "target" (0 none, 1 ahead)
// and "blocked" (0/1; a friend in the line of fire).  The expert fires at
// a target ahead unless blocked.  One cycle is seven records of 1 s
// (fire, target, blocked), each observed with the next, tick 0.1 s:
//   R0 (0,0,0) R1 (0,1,0) R2 (1,1,0) R3 (0,1,0) R4 (0,0,0) R5 (0,1,1) R6 (0,0,1)
// The tick of each onset is moved to the old action and the new labels:
// the onset into 1 (R1 -> R2) moves 0.1 s from firing to not, the offset
// (R2 -> R3, at the same labels) moves it back, so per cycle fire = 1 holds
// 1 s, at target 1 and blocked 0.
// On blocked: one onset into 1 per cycle, at 0; the time it could start
// (fire not 1): 4 s at 0 (R0, R1, R3, R4), 2 s at 1 (R5, R6), so p = 1/3
// of it at 1, where q = 0 of the onsets fell.  Each run of blocked = 0
// holds one onset in 4 s of open time, each run of 1 none: the counts
// match each label's rate, dispersion 1.  The bound: after N cycles, N
// KL(0 || p) = N ln(3/2) = N x 0.405465 against -ln(alpha / (2 tests x 1
// action x 2 perceptions)) = -ln(0.3 / 4) = 2.590267: withheld from N = 7
// (2.838), not at N = 6 (2.433).  The share of blocked = 1's time spent
// firing is 0, against 1 / 5 elsewhere: under 1 / kWithheldOccupancy of it.
// On target: the onsets all at 1; open time 3 s at 0 (R0, R4, R6) and 3 s
// at 1 (R1, R3, R5): p = 1/2, KL = ln 2 = 0.693147 per cycle: withheld at
// target = 0 from N = 4 (2.773), not at N = 3 (2.079).  (Runs of target
// = 1 hold 1 onset in 2 s and none in 1 s: Pearson 2/9 per onset, under
// 1, so dispersion 1.)
// Firing where it happens (q > p) and the rest label are never withheld.
struct Blocked {
  Channels ch{{action("fire", {0, 1}, 0), perception("target", {0, 1}, 0),
               perception("blocked", {0, 1}, 0)}};
  Memory mem{1 << 16};
  Relevance rel;
  std::vector<std::vector<Label>> cycle{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 1, 0},
                                        {0, 0, 0}, {0, 1, 1}, {0, 0, 1}};
  std::size_t at = 0;

  explicit Blocked(double alpha) {
    if (!rel.init(mem.arena(), ch.set(), ch.defs(), ch.count(), alpha, 6)) std::abort();
  }
  void cycles(std::size_t n) {
    for (std::size_t k = 0; k < 7 * n; ++k, ++at)
      rel.observe(cycle[at % 7].data(), 1.0, cycle[(at + 1) % 7].data(), 0.1);
    rel.update();
  }
  // Marginally withheld: fire = x while perception channel c holds y.
  bool withheld(std::uint32_t x, std::uint32_t c, std::uint32_t y) const {
    const WithheldTable t = rel.withheld();
    return t.cells != nullptr && t.withholds(0, x, c, 2, y, -1);
  }
};

constexpr std::uint32_t kTarget = 0, kBlocked = 1;

void test_withheld_actions(void**) {
  // The figures above.
  assert_true(near(std::log(1.5), 0.405465, 1e-6));
  assert_true(near(-std::log(0.3 / 4.0), 2.590267, 1e-6));
  Blocked b(0.3);
  b.cycles(3);
  assert_false(b.withheld(1, kTarget, 0));
  assert_false(b.withheld(1, kBlocked, 1));
  b.cycles(1);  // 4 cycles
  assert_true(b.withheld(1, kTarget, 0));
  assert_false(b.withheld(1, kBlocked, 1));
  b.cycles(2);  // 6
  assert_false(b.withheld(1, kBlocked, 1));
  b.cycles(1);  // 7
  assert_true(b.withheld(1, kBlocked, 1));
  // Where the expert fires, and holding back, never.
  assert_false(b.withheld(1, kTarget, 1));
  assert_false(b.withheld(1, kBlocked, 0));
  for (std::uint32_t c = 0; c < 2; ++c)
    for (std::uint32_t y = 0; y < 2; ++y) assert_false(b.withheld(0, c, y));
  // relevance_alpha = 1, the paper's behaviour: nothing is withheld.
  Blocked paper(1.0);
  paper.cycles(50);
  assert_null(paper.rel.withheld().cells);
}

// The same demonstration, but in every fourth cycle the expert fires while
// blocked (R5 becomes (1,1,1)): a quarter of a second a cycle at blocked
// = 1, an eighth of its 2 s, more than 1 / kWithheldOccupancy of the share
// elsewhere (1 / 5), so however long the demonstration it is not withheld.
// A target is still needed: the only firing at target = 0 is the offset's
// tick after the blocked shot (0.1 s every fourth cycle, under a 20th).
void test_withheld_needs_the_action_absent(void**) {
  Blocked b(0.3);
  std::vector<std::vector<Label>> sometimes = b.cycle;
  sometimes[5] = {1, 1, 1};
  for (std::size_t k = 0; k < 200; ++k) {
    const auto& c = k % 4 == 3 ? sometimes : b.cycle;
    for (std::size_t r = 0; r < 7; ++r, ++b.at)
      b.rel.observe(c[r].data(), 1.0, c[(r + 1) % 7].data(), 0.1);
  }
  b.rel.update();
  assert_false(b.withheld(1, kBlocked, 1));
  assert_true(b.withheld(1, kTarget, 0));
}
}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_normal_quantile),
      cmocka_unit_test(test_chi_square_z),
      cmocka_unit_test(test_relevance_stream),
      cmocka_unit_test(test_relevance_given_anchor),
      cmocka_unit_test(test_relevance_alpha_bounds),
      cmocka_unit_test(test_relevance_cap),
      cmocka_unit_test(test_relevance_zero_seconds),
      cmocka_unit_test(test_withheld_actions),
      cmocka_unit_test(test_withheld_needs_the_action_absent),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
