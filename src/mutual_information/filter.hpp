// Mutual-information filtering (DESIGN.md step 5): finds the candidate and
// the pair of radii whose A-unit and P-category have the highest mutual
// information, makes it an item, absorbs what it covers, and repeats while
// the best clears the threshold.  Exactly the literal procedure's answer,
// far faster: docs/MI_FILTER.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/space.hpp"
#include "mutual_information/mi_score.hpp"
#include "mutual_information/mtm.hpp"
#include "support/arena.hpp"

namespace coil {

// One item the filter chose.
struct NewItem {
  std::uint32_t seed;  // MTM index (0 = oldest) of the seed candidate
  double radius_a;
  double radius_p;
  double score;           // mi_score of the chosen configuration
  std::uint32_t support;  // candidates it absorbed (seed included), so that
                          // supports add up over merges without double counting
  bool perception_first;  // the seed's flag: Motivation when true
};

// Distance from candidate x to candidate y on each side: +infinity unless
// spans and perception-first flags agree (DESIGN.md step 4).
double candidate_distance_a(const SideSpace& a, const CandidateRef& x, const CandidateRef& y);
double candidate_distance_p(const SideSpace& p, const CandidateRef& x, const CandidateRef& y);

// Upper bound of the scratch bytes run() takes for an MTM of this capacity.
std::size_t mi_filter_scratch_bytes(std::uint32_t mtm_capacity);

// Runs the filter over the whole MTM.  Marks absorbed candidates in `mtm`,
// writes at most out_capacity items to `out` in the order they were chosen
// and returns how many.  Uses `scratch` and releases it before returning.
std::uint32_t mi_filter_run(Mtm& mtm, const SideSpace& a, const SideSpace& p,
                            const MiParams& params, Arena& scratch, NewItem* out,
                            std::uint32_t out_capacity);

}  // namespace coil
