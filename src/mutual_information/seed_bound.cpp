// The seed bound (seed_bound.hpp).
#include "mutual_information/seed_bound.hpp"

#include <cmath>
#include <limits>

#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*

namespace coil {
namespace mi {

namespace {

// lambda at n11 = most (support smoothing grows with n11), else global.
double lambda_max(std::uint32_t most, std::uint32_t n, const MiParams& params) {
  return params.smoothing == COIL_SMOOTHING_SUPPORT ? double(most) / (double(most) + params.kappa)
                                                    : double(n) / (double(n) + params.kappa);
}

// No table of the seed scores above it; +infinity when kappa is outside
// the proof's range.
double seed_bound(std::uint32_t most, std::uint32_t n, const MiParams& params) {
  if (!(params.kappa >= 0.0) || !std::isfinite(params.kappa))
    return std::numeric_limits<double>::infinity();
  const double lambda = lambda_max(most, n, params);
  if (!(lambda >= 0.0 && lambda <= 1.0)) return std::numeric_limits<double>::infinity();
  if (params.measure == COIL_MI_NORMALISED_MIN) return lambda;
  double c = double(most) / double(n);
  if (c > 0.5) c = 0.5;
  const double h = c > 0.0 ? -c * std::log2(c) - (1.0 - c) * std::log2(1.0 - c) : 0.0;
  return lambda * h;
}

// False when seed_bound cannot fall below the threshold, without its
// logarithms: h(c) >= 2c on [0, 1/2] (h is concave, h(0) = 0, h(1/2) = 1),
// so in bits the bound is at least lambda 2 min(W/N, 1/2); the normalised
// measure's bound is lambda itself.
bool may_prune_seed(std::uint32_t most, std::uint32_t n, const MiParams& params) {
  if (params.measure == COIL_MI_NORMALISED_MIN) return true;
  const double lambda = lambda_max(most, n, params);
  double c = double(most) / double(n);
  if (c > 0.5) c = 0.5;
  return !(lambda * 2.0 * c * (1.0 - 1e-9) > params.threshold + kScoreMargin);
}

}  // namespace

bool seed_may_reach(std::uint32_t most, std::uint32_t n, const MiParams& params) {
  return !(may_prune_seed(most, n, params) &&
           seed_bound(most, n, params) + kScoreMargin < params.threshold);
}

}  // namespace mi
}  // namespace coil
