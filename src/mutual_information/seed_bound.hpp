// A bound on every score one seed can reach, from the weight W of its
// AP-bucket alone: a seed whose bound is below the threshold is not
// searched (its best would fail the threshold, and such seeds are never
// ranked, so the answer cannot change).
//
// The bound (docs/MI_FILTER.md, "The seed bound"): lambda_max h(min(W/N,
// 1/2)) in bits, lambda_max for COIL_MI_NORMALISED_MIN; it holds for
// kappa >= 0.
//
// Bought: nothing measured (switched off / on, instructions in
// mi_filter_run: 0.98-1.00x on bench_mi's MTMs, also at a 0.2-bit
// threshold, 0.99x on the arena's): it prunes only with COIL_MI_BITS and
// AP-buckets of a few candidates, and never with the default measure
// (whose bound is lambda, about 1).  Kept for those; docs/MI_FILTER.md.
#pragma once

#include <cstdint>

#include "mutual_information/mi_score.hpp"

namespace coil {
namespace mi {

// False only when no table of a seed whose AP-bucket holds `most` of the n
// candidates can score params.threshold.
bool seed_may_reach(std::uint32_t most, std::uint32_t n, const MiParams& params);

}  // namespace mi
}  // namespace coil
