// The literal mutual-information filter of DESIGN.md step 5, as the oracle
// for the fast one in src/mutual_information/filter.cpp.
//
// It does exactly what the contract says and nothing clever: for every
// non-absorbed seed, for every pair of radii taken from the sorted distinct
// finite distances around the seed, it counts the 2x2 table over all N
// candidates by recomputing every distance; the best (c, r_a, r_p) becomes
// an item when it clears the threshold, its spheres are absorbed, and the
// whole search runs again.  O(N^4) per item.  It shares only mi_score and
// SideSpace with the code under test.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "model/space.hpp"
#include "mutual_information/filter.hpp"
#include "mutual_information/mtm.hpp"

namespace coil {
namespace oracle {

// The filter's parameters the MI tests vary.
inline MiParams params_of(double kappa, int smoothing, int measure, double threshold = 0.0) {
  MiParams p;
  p.kappa = kappa;
  p.smoothing = smoothing;
  p.measure = measure;
  p.threshold = threshold;
  return p;
}

inline double distance_a(const SideSpace& a, const CandidateRef& x, const CandidateRef& y) {
  if (x.a_span != y.a_span || x.perception_first != y.perception_first)
    return std::numeric_limits<double>::infinity();
  return a.distance(x.a_span, x.a, y.a);
}

inline double distance_p(const SideSpace& p, const CandidateRef& x, const CandidateRef& y) {
  if (x.p_span != y.p_span || x.perception_first != y.perception_first)
    return std::numeric_limits<double>::infinity();
  return p.distance(x.p_span, x.p, y.p);
}

// The sorted distinct finite distances from candidate c to all candidates.
template <class Distance>
std::vector<double> radii(const Mtm& mtm, std::uint32_t c, Distance distance) {
  std::vector<double> r;
  for (std::uint32_t j = 0; j < mtm.size(); ++j) {
    double d = distance(mtm.at(c), mtm.at(j));
    if (std::isfinite(d)) r.push_back(d);
  }
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

inline std::uint32_t mi_filter_run(Mtm& mtm, const SideSpace& a, const SideSpace& p,
                                   const MiParams& params, NewItem* out,
                                   std::uint32_t out_capacity) {
  const std::uint32_t n = mtm.size();
  auto da = [&a](const CandidateRef& x, const CandidateRef& y) { return distance_a(a, x, y); };
  auto dp = [&p](const CandidateRef& x, const CandidateRef& y) { return distance_p(p, x, y); };
  std::uint32_t made = 0;
  while (made < out_capacity) {
    bool found = false;
    NewItem best{};
    best.score = -std::numeric_limits<double>::infinity();
    for (std::uint32_t c = 0; c < n; ++c) {
      const CandidateRef seed = mtm.at(c);
      if (seed.absorbed) continue;
      const std::vector<double> radii_a = radii(mtm, c, da);
      const std::vector<double> radii_p = radii(mtm, c, dp);
      const double universal = params.skip_universal_categories
                                   ? p.farthest_pure_distance(seed.p_span, seed.p)
                                   : std::numeric_limits<double>::infinity();
      for (double r_p : radii_p) {
        if (r_p >= universal) continue;  // the category would hold every state
        for (double r_a : radii_a) {
          std::uint32_t n11 = 0, n1x = 0, nx1 = 0;
          for (std::uint32_t j = 0; j < n; ++j) {
            const CandidateRef y = mtm.at(j);
            const bool in_a = da(seed, y) <= r_a;
            const bool in_p = dp(seed, y) <= r_p;
            n1x += in_a;
            nx1 += in_p;
            n11 += in_a && in_p;
          }
          const double score = mi_score(n11, n1x, nx1, n, params);
          if (score > best.score) {
            found = true;
            best = NewItem{c, r_a, r_p, score, n11, seed.perception_first};
          }
        }
      }
    }
    if (!found || !(best.score >= params.threshold)) break;
    out[made++] = best;
    const CandidateRef chosen = mtm.at(best.seed);
    std::vector<std::uint32_t> inside;
    for (std::uint32_t j = 0; j < n; ++j) {
      const CandidateRef y = mtm.at(j);
      if (!y.absorbed && da(chosen, y) <= best.radius_a && dp(chosen, y) <= best.radius_p)
        inside.push_back(j);
    }
    mtm.mark_absorbed(best.seed);
    for (std::uint32_t j : inside) mtm.mark_absorbed(j);
    out[made - 1].support = static_cast<std::uint32_t>(inside.size());  // seed included
  }
  return made;
}

}  // namespace oracle
}  // namespace coil
