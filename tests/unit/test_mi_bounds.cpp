// Two helpers of the MI search that change how much work it does, never
// its answer: the score memo (mutual_information/score_memo.hpp), which
// must give mi_score's answer to the bit whether it is on or off, and the
// seed bound (mutual_information/seed_bound.hpp), checked against values
// worked out by hand, and never pruning where its proof does not hold.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "coil/coil.h"
#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*
#include "mi_oracle.hpp"             // params_of
#include "mutual_information/mi_score.hpp"
#include "mutual_information/score_memo.hpp"
#include "mutual_information/scratch.hpp"
#include "mutual_information/seed_bound.hpp"
#include "support/arena.hpp"

// CMocka's header declares C functions without extern "C"; it goes last.
extern "C" {
#include "cmocka_all.h"
}

using namespace coil;

namespace {

using oracle::params_of;

// a and b are the same double (both -infinity counts).
void assert_same_score(double a, double b) { assert_memory_equal(&a, &b, sizeof a); }

// Every table of an N-candidate run, scored through the memo twice (the
// second time from its slots), is mi_score's score.
void check_memo_against_score(mi::ScoreMemo& memo, std::uint32_t n, std::uint32_t step,
                              const MiParams& params) {
  for (int pass = 0; pass < 2; ++pass)
    for (std::uint32_t n1x = 1; n1x < n; n1x += step)
      for (std::uint32_t nx1 = 1; nx1 < n; nx1 += step)
        for (std::uint32_t n11 = 1; n11 <= n1x && n11 <= nx1; n11 += step) {
          if (std::uint64_t(n1x) + nx1 - n11 > n) continue;  // no such table
          assert_same_score(memo.score(n11, n1x, nx1, n, params),
                            mi_score(n11, n1x, nx1, n, params));
        }
}

void test_score_memo(void**) {
  std::vector<std::max_align_t> block(1 + 512 * 16 / sizeof(std::max_align_t));
  Arena arena(block.data(), block.size() * sizeof(std::max_align_t));
  mi::Carver carve(arena);
  mi::ScoreMemo memo;
  memo.carve(carve);
  assert_true(carve.ok);
  for (int measure : {COIL_MI_BITS, COIL_MI_NORMALISED_MIN}) {
    const MiParams params = params_of(10.0, COIL_SMOOTHING_GLOBAL, measure, 0.0);
    // On: a run of 40 candidates in 3 groups (16 slots, so tables share
    // slots and evict each other).
    memo.reset(40, 3);
    check_memo_against_score(memo, 40, 1, params);
    // Off: from 2^21 candidates on, (n11, n1x, nx1) no longer pack into
    // the key, and every table is scored directly.
    const std::uint32_t big = 1u << 21;
    memo.reset(big, 3);
    check_memo_against_score(memo, big, big / 7, params);
    // A perfect table of 2^21: 1 bit unsmoothed.
    const MiParams plain = params_of(0.0, COIL_SMOOTHING_GLOBAL, measure, 0.0);
    assert_true(std::fabs(memo.score(big / 2, big / 2, big / 2, big, plain) - 1.0) < 1e-12);
  }
}

// The bound is lambda h(min(W/N, 1/2)) in bits, lambda for the normalised
// measure, with lambda = N / (N + kappa) (global smoothing).  N = 100,
// kappa = 10: lambda = 10/11 = 0.90909.
void test_seed_bound_by_hand(void**) {
  const double lambda = 100.0 / 110.0;
  // W = 50: h(1/2) = 1, the bound is lambda in both measures.
  for (int measure : {COIL_MI_BITS, COIL_MI_NORMALISED_MIN}) {
    assert_true(mi::seed_may_reach(50, 100,
                                   params_of(10.0, COIL_SMOOTHING_GLOBAL, measure, lambda - 1e-3)));
    assert_false(mi::seed_may_reach(
        50, 100, params_of(10.0, COIL_SMOOTHING_GLOBAL, measure, lambda + 1e-3)));
  }
  // W = 1 in bits: lambda h(0.01) = 0.90909 * 0.080793 = 0.073448.
  const double h = -0.01 * std::log2(0.01) - 0.99 * std::log2(0.99);
  assert_true(
      mi::seed_may_reach(1, 100, params_of(10.0, COIL_SMOOTHING_GLOBAL, COIL_MI_BITS, 0.073)));
  assert_false(mi::seed_may_reach(
      1, 100, params_of(10.0, COIL_SMOOTHING_GLOBAL, COIL_MI_BITS, lambda * h + 1e-4)));
  // Support smoothing: lambda = W / (W + kappa) = 1/11 at W = 1.
  assert_false(
      mi::seed_may_reach(1, 100, params_of(10.0, COIL_SMOOTHING_SUPPORT, COIL_MI_BITS, 0.01)));
  // A bound short of the threshold by less than kScoreMargin still
  // searches: only what falls short by more is skipped.
  assert_true(mi::seed_may_reach(
      50, 100,
      params_of(10.0, COIL_SMOOTHING_GLOBAL, COIL_MI_NORMALISED_MIN, lambda + kScoreMargin / 2)));
}

// Outside kappa >= 0 (finite) the proof does not hold: the bound is
// +infinity and no seed is skipped, however high the threshold.  (The
// engine's configuration refuses such a kappa; the bound does not rely on
// that.)
void test_seed_bound_outside_proof(void**) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double kappa : {-1.0, -0.5, inf, std::nan("")})
    for (int smoothing : {COIL_SMOOTHING_GLOBAL, COIL_SMOOTHING_SUPPORT})
      for (int measure : {COIL_MI_BITS, COIL_MI_NORMALISED_MIN})
        assert_true(mi::seed_may_reach(1, 100, params_of(kappa, smoothing, measure, 1e6)));
  // The same seeds with kappa = 10 are skipped.
  assert_false(
      mi::seed_may_reach(1, 100, params_of(10.0, COIL_SMOOTHING_GLOBAL, COIL_MI_BITS, 1e6)));
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_score_memo),
      cmocka_unit_test(test_seed_bound_by_hand),
      cmocka_unit_test(test_seed_bound_outside_proof),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
