// A cheap upper bound on one table's score, tested before its logarithms:
// a table that cannot reach the threshold, or the seed's best so far,
// cannot matter, and is not scored.
//
// The bound (docs/MI_FILTER.md, "The table bound"): the score in bits is at
// most lambda^2 phi^2 / ln 2, with phi^2 = d^2 / (n1x (N - n1x) nx1
// (N - nx1)) and d = n11 N - n1x nx1; COIL_MI_NORMALISED_MIN's at most that
// divided by min(h(n1x / N), h(nx1 / N)).  It holds for kappa >= 0.
//
// Bought (switched off / on, instructions in mi_filter_run): 1.34-2.53x on
// bench_mi's MTMs (CPU time 1.46-3.02x), 0.98x on the arena's small ones;
// docs/MI_FILTER.md.
#pragma once

#include <cmath>
#include <cstdint>

#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*
#include "mutual_information/mi_score.hpp"
#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

class TableBound {
 public:
  void carve(Carver& carve, std::uint32_t n) { entropy_ = carve.take<float>(std::size_t(n) + 1); }

  // For a run over n candidates.
  void reset(std::uint32_t n, const MiParams& params) {
    n_ = n;
    // The bound holds for smoothing weights lambda in [0, 1], i.e. kappa >= 0.
    on_ = params.kappa >= 0.0 && std::isfinite(params.kappa) && !std::isnan(params.threshold);
    normalised_ = params.measure == COIL_MI_NORMALISED_MIN;
    const double lambda = double(n) / (double(n) + params.kappa);
    lambda2_ = lambda * lambda;
    if (on_ && normalised_)
      for (std::uint32_t k = 0; k <= n; ++k) entropy_[k] = -1.0f;
  }

  // Whether the bound is in force (else every table is scored).
  bool on() const { return on_; }

  // What may_reach() compares with, for tables that must exceed `floor`.
  static double limit_of(double floor) { return (floor - kScoreMargin) * kLn2; }

  // False only when the positively associated table (n11, n1x, nx1) cannot
  // score limit / ln 2 or more (limit = limit_of(floor)).
  bool may_reach(std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1, double limit,
                 const MiParams& params) {
    const std::uint32_t n = n_;
    const double d = double(std::uint64_t(n11) * n - std::uint64_t(n1x) * nx1);
    double lambda2 = lambda2_;
    if (params.smoothing == COIL_SMOOTHING_SUPPORT) {
      const double lambda = double(n11) / (double(n11) + params.kappa);
      lambda2 = lambda * lambda;
    }
    const double lhs = lambda2 * d * d;
    double rhs = limit * (double(n1x) * double(n - n1x)) * (double(nx1) * double(n - nx1));
    if (lhs >= rhs) return true;
    if (!normalised_) return false;
    const double ha = margin_entropy(n1x), hp = margin_entropy(nx1);
    return lhs >= rhs * (ha < hp ? ha : hp);
  }

 private:
  static constexpr double kLn2 = 0.69314718055994530942;

  // h(k / N) as mi_score computes a margin's entropy, kept as a float
  // rounded down (a smaller entropy only weakens the bound it divides).
  double margin_entropy(std::uint32_t k) {
    float& kept = entropy_[k];
    if (kept < 0.0f) {
      const double total = double(n_);
      const double p1 = double(k) / total, p0 = double(n_ - k) / total;
      double h = 0.0;
      if (p1 > 0.0) h -= p1 * std::log2(p1);
      if (p0 > 0.0) h -= p0 * std::log2(p0);
      float f = static_cast<float>(h);
      if (double(f) > h) f = std::nextafter(f, 0.0f);
      kept = f;
    }
    return double(kept);
  }

  std::uint32_t n_ = 0;
  bool on_ = false, normalised_ = false;
  double lambda2_ = 0.0;      // lambda^2 of global smoothing
  float* entropy_ = nullptr;  // per count k: h(k / N) rounded down, < 0 until computed
};

}  // namespace mi
}  // namespace coil
