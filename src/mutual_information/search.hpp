// The search of one seed: its best (r_a, r_p), found by a sweep.
//
// With both rows current (rows.hpp), the sweep grows the P-category one
// level at a time; each group of the seed's AP-bucket enters the count of
// its A-level when its P-level is reached, and a prefix over the A-levels
// then gives n11 for every r_a at once.  Per seed: O(|A-bucket| +
// |P-bucket| + |AP-bucket| + L_p L_a), against the literal O(N) count per
// (r_a, r_p); the bound of table_bound.hpp skips the logarithms of tables
// that cannot matter.
//
// Bought (switched off / on, instructions in mi_filter_run on bench_mi's
// MTMs): 1.20-4.72x, the most on the continuous ones (many radii); the
// arena's small MTMs 1.00x.  docs/MI_FILTER.md has every figure.
//
// Scores come from mi_score on the same integer counts, and the radii are
// the same doubles the literal procedure compares with the same <=, so the
// result is bit-identical to it (tests/unit/mi_oracle.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/space.hpp"
#include "mutual_information/mi_score.hpp"
#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

// The sweep's arrays.
template <class I>
struct Sweep {
  I* p_start = nullptr;  // per P-level: first of its groups in the sweep
  I* level = nullptr;    // AP-groups by P-level: A-level
  I* weight = nullptr;   // and weight
  I* count = nullptr;    // per A-level: of those, inside the P-category

  void carve(Carver& carve, std::uint32_t n) {
    p_start = carve.take<I>(std::size_t(n) + 1);
    level = carve.take<I>(n);
    weight = carve.take<I>(n);
    count = carve.take<I>(n);
  }
};

// A configuration: its score and the levels of its radii.
struct Best {
  double score;
  std::uint32_t level_a, level_p;
};

template <class I>
struct Work;

// The best (r_a, r_p) of the seed of group g, by (r_p asc, r_a asc) with
// strict >, exactly as the literal loops would find it (score -infinity
// when none is positively associated).  Leaves the rows of g's classes
// current.
template <class I>
Best best_of_seed(Work<I>& w, const SideSpace& a, const SideSpace& p, const MiParams& params,
                  std::uint32_t g);

}  // namespace mi
}  // namespace coil
