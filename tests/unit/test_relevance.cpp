// Channel relevance (src/relevance/relevance.hpp): the standard normal
// quantile, the Wilson-Hilferty z-score of a chi-square statistic, and the
// per-channel G test on a hand-made stream.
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
//   indep = toggles every 0.5 s, independently of act
// Global indices 0 act, 1 copy, 2 const, 3 indep.  One cycle is four
// records of 0.5 s, (act, copy, const, indep):
//   (0, 0, 0, 0), (0, 0, 0, 1), (1, 1, 0, 0), (1, 1, 0, 1)
// each observed with the next record (after the last, the first again).
//
// The statistic: G = 2 (runs + 1) I, I the plug-in mutual information
// (nats) of the time-weighted joint of (act, channel), runs the number of
// observed changes of either; z = chi_square_z(G, df), df = (labels seen
// on act - 1)(labels seen on the channel - 1); relevant when z clears
// normal_quantile(1 - alpha / (1 action x 3 perceptions)).  alpha 0.3:
// normal_quantile(0.9) = 1.281552.
//
// After the first three observations (half a cycle and a bit):
//   copy: joint time (0,0) 1 s, (1,1) 0.5 s: I = H(1/3) = ln 3 - (2/3) ln 2
//   = 0.636514; one change of act: runs 1, G = 4 I = 2.546057, z = 1.246731
//   < 1.281552: not relevant yet.
// After n whole cycles:
//   copy: (0,0) n s, (1,1) n s: I = ln 2; act changes twice a cycle:
//   runs 2n, G = 2 (2n + 1) ln 2; n = 1: z = 1.761478 > 1.281552 --
//   relevant, and more so as n grows.
//   indep: each of the four cells n/2 s: I = 0 exactly, G = 0, z =
//   chi_square_z(0, 1) = -1.649916 for every n: never relevant, however
//   long the demonstration.
//   const: one label seen, df would be 0: no score (-inf), never relevant.
struct Stream {
  Channels ch{{action("act", {0, 1}, 0), perception("copy", {0, 1}, 0),
               perception("const", {0, 1}, 0), perception("indep", {0, 1}, 0)}};
  Memory mem{1 << 16};
  Relevance rel;
  std::vector<std::vector<Label>> cycle{{0, 0, 0, 0}, {0, 0, 0, 1}, {1, 1, 0, 0}, {1, 1, 0, 1}};
  std::size_t at = 0;  // observations so far

  Stream(double alpha, std::uint32_t max_relevant) {
    if (!rel.init(mem.arena(), ch.set(), ch.defs(), ch.count(), alpha, max_relevant)) std::abort();
  }
  void observe(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k, ++at)
      rel.observe(cycle[at % 4].data(), 0.5, cycle[(at + 1) % 4].data());
  }
};

constexpr std::uint32_t kCopy = 0, kConst = 1, kIndep = 2;  // perception indices

void test_relevance_stream(void**) {
  Stream s(0.3, 6);
  s.rel.update();
  assert_int_equal(s.rel.relevant(), 0);  // no evidence yet
  for (std::uint32_t c = 0; c < 3; ++c) assert_true(s.rel.score(c) == -kInf);

  s.observe(3);
  s.rel.update();
  const double h13 = std::log(3.0) - 2.0 / 3.0 * std::log(2.0);
  assert_true(near(s.rel.score(kCopy), chi_square_z(4.0 * h13, 1), 1e-9));
  assert_true(near(s.rel.score(kCopy), 1.246731, 1e-6));
  assert_true(s.rel.score(kCopy) < normal_quantile(0.9));
  assert_int_equal(s.rel.relevant(), 0);
  // Collected (the strongest, up to max_relevant), though not relevant.
  assert_true((s.rel.collected() & bit(kCopy)) != 0);

  s.observe(1);  // one whole cycle
  s.rel.update();
  assert_true(near(s.rel.score(kCopy), chi_square_z(6.0 * std::log(2.0), 1), 1e-9));
  assert_true(near(s.rel.score(kCopy), 1.761478, 1e-6));
  assert_int_equal(s.rel.relevant(), bit(kCopy));
  assert_true(near(s.rel.score(kIndep), chi_square_z(0.0, 1), 1e-9));
  assert_true(s.rel.score(kConst) == -kInf);
  assert_int_equal(s.rel.capped(), 0);

  for (int n = 2; n <= 50; ++n) {
    s.observe(4);
    s.rel.update();
    assert_true(near(s.rel.score(kCopy), chi_square_z(2.0 * (2 * n + 1) * std::log(2.0), 1), 1e-9));
    assert_true(near(s.rel.score(kIndep), -1.649915822768611, 1e-9));
    assert_true(s.rel.score(kConst) == -kInf);
    assert_int_equal(s.rel.relevant(), bit(kCopy));
  }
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
  assert_true(none.rel.score(kCopy) > 4.0);  // 10 cycles: z = 4.876, still out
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
    rel.observe(off, 1.0, on);
    rel.observe(on, 1.0, off);
  }
  rel.update();
  assert_true(rel.score(0) == rel.score(1));
  assert_true(rel.score(0) > normal_quantile(1.0 - 0.3 / 2.0));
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
    s.rel.observe(s.cycle[std::size_t(k) % 4].data(), 0.0, s.cycle[std::size_t(k + 1) % 4].data());
  s.rel.update();
  assert_int_equal(s.rel.relevant(), 0);
  assert_true(s.rel.score(kCopy) == -kInf);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_normal_quantile),  cmocka_unit_test(test_chi_square_z),
      cmocka_unit_test(test_relevance_stream), cmocka_unit_test(test_relevance_alpha_bounds),
      cmocka_unit_test(test_relevance_cap),    cmocka_unit_test(test_relevance_zero_seconds),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
