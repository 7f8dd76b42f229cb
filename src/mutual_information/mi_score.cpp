// The score of one 2x2 table (DESIGN.md step 5): mutual information in bits
// of the smoothed joint against the observed margins, optionally divided by
// the smaller margin entropy (COIL_MI_NORMALISED_MIN).
#include "mutual_information/mi_score.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*

namespace coil {

namespace {

// p * log2(p / q), with 0 log 0 = 0.
double mi_term(double p, double q) { return p > 0.0 ? p * std::log2(p / q) : 0.0; }

// Binary entropy in bits of a margin given as its two probabilities.
double entropy2(double p1, double p0) {
  double h = 0.0;
  if (p1 > 0.0) h -= p1 * std::log2(p1);
  if (p0 > 0.0) h -= p0 * std::log2(p0);
  return h;
}

}  // namespace

double mi_score(std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1, std::uint32_t n,
                const MiParams& params) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  // A table that cannot exist scores like one that does not count.
  if (n11 > n1x || n11 > nx1 || n1x > n || nx1 > n ||
      std::uint64_t(n1x) + nx1 - n11 > std::uint64_t(n))
    return kNone;
  // Only positively associated configurations count (this also rules out
  // n = 0 and every table with an empty or full margin).
  if (std::uint64_t(n11) * n <= std::uint64_t(n1x) * nx1) return kNone;

  const std::uint32_t n10 = n1x - n11;
  const std::uint32_t n01 = nx1 - n11;
  const std::uint32_t n00 = n - n1x - n01;
  const double total = double(n);

  // Observed margins.
  const double pa1 = double(n1x) / total;
  const double pa0 = double(n - n1x) / total;
  const double pp1 = double(nx1) / total;
  const double pp0 = double(n - nx1) / total;

  // The joint, smoothed toward independence.
  const double lambda = params.smoothing == COIL_SMOOTHING_SUPPORT
                            ? double(n11) / (double(n11) + params.kappa)
                            : total / (total + params.kappa);
  const double mu = 1.0 - lambda;
  const double q11 = pa1 * pp1, q10 = pa1 * pp0, q01 = pa0 * pp1, q00 = pa0 * pp0;
  const double j11 = lambda * (double(n11) / total) + mu * q11;
  const double j10 = lambda * (double(n10) / total) + mu * q10;
  const double j01 = lambda * (double(n01) / total) + mu * q01;
  const double j00 = lambda * (double(n00) / total) + mu * q00;

  const double info = mi_term(j11, q11) + mi_term(j10, q10) + mi_term(j01, q01) + mi_term(j00, q00);
  if (params.measure != COIL_MI_NORMALISED_MIN) return info;

  const double ha = entropy2(pa1, pa0);
  const double hp = entropy2(pp1, pp0);
  const double h = ha < hp ? ha : hp;
  if (!(h > 0.0)) return kNone;
  return info / h;
}

}  // namespace coil
