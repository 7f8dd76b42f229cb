// The order seeds are searched in: by the class of one side, so that side's
// row (rows.hpp) is computed once per class; the other side's rows are
// kept in the pool (row_pool.hpp).  The side chosen is the one whose rows
// cost more, by a rough count of the distance work.
//
// Bought (seeds in group order and no pool against this, instructions in
// mi_filter_run): 1.01-1.19x on bench_mi's MTMs, 1.01x on the arena's;
// docs/MI_FILTER.md.
#pragma once

#include <cstdint>

#include "model/space.hpp"

namespace coil {
namespace mi {

template <class I>
struct Work;

// Lists the seeding groups (those with a non-absorbed member) in
// w.groups.order, stable within a class, lends w.pool to the other side,
// and returns how many there are.
template <class I>
std::uint32_t order_seeds(Work<I>& w, const SideSpace& a, const SideSpace& p);

}  // namespace mi
}  // namespace coil
