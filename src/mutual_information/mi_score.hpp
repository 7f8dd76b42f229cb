// The score of one 2x2 table (DESIGN.md step 5): the filter's parameters
// and the one function that turns counts into a mutual information.  The
// fast filter and the literal oracle (tests/unit/mi_oracle.hpp) both score
// through it, which is what makes their answers bit-identical.
#pragma once

#include <cstdint>

namespace coil {

struct MiParams {
  double kappa = 10.0;
  double threshold = 0.0;
  int smoothing = 0;  // COIL_SMOOTHING_*
  int measure = 0;    // COIL_MI_*
  // Never take a P-radius at which the seed's P-category holds every
  // perceptual state of its span (SideSpace::farthest_pure_distance).
  bool skip_universal_categories = false;
};

// The score of one 2x2 table: n11 candidates inside both spheres, n1x inside
// the A-unit, nx1 inside the P-category, n in all.  Returns -infinity when
// the configuration is not positively associated (n11 * n <= n1x * nx1).
double mi_score(std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1, std::uint32_t n,
                const MiParams& params);

// Far above the rounding error of mi_score (a few ulps of terms <= 1,
// divided at worst by a margin entropy >= h(1/N)), far below any threshold
// worth setting: the bounds that skip work (seed_bound.hpp, table_bound.hpp)
// skip only what falls short by more than this.
constexpr double kScoreMargin = 1e-7;

}  // namespace coil
