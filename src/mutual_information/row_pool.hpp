// Rows kept for reuse: seeds run ordered by one side's class
// (seed_order.hpp), so that side's row is computed once per class; the
// other side's classes recur from seed to seed in no order, and a pool of
// N entries keeps their rows as they are met, so (while it lasts) those
// too are computed once.
//
// Bought (switched off / on, instructions in mi_filter_run): 1.00-1.04x on
// bench_mi's MTMs, 1.02x on the arena's; no CPU time difference above the
// noise (0.79-1.03).  Kept for MTMs whose inner rows are dear (many
// nominal channels); docs/MI_FILTER.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mutual_information/grouping.hpp"
#include "mutual_information/rows.hpp"
#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

template <class I>
struct RowPool {
  std::uint32_t used = 0, size = 0;
  // Per class: where its row starts in the pool (none: not kept), its
  // levels and universal radius.
  I* at = nullptr;
  I* levels = nullptr;
  double* universal = nullptr;
  // From a row's start: every bucket member's level (in members order)
  // and, in parallel, each level's radius and count (levels <= members).
  I* level = nullptr;
  double* radius = nullptr;
  I* within = nullptr;

  void carve(Carver& carve, std::uint32_t n) {
    at = carve.take<I>(n);
    levels = carve.take<I>(n);
    universal = carve.take<double>(n);
    level = carve.take<I>(n);
    radius = carve.take<double>(n);
    within = carve.take<I>(n);
  }

  // Empty, for a side of `classes` classes and `capacity` entries.
  void reset(std::uint32_t classes, std::uint32_t capacity) {
    used = 0;
    size = capacity;
    for (std::uint32_t c = 0; c < classes; ++c) at[c] = narrow<I>(kNoneOf<I>);
  }

  // Class c's row into `row` when it is kept; false when not.
  bool restore(const Classes<I>& s, std::uint32_t c, Row<I>& row) const {
    if (at[c] == kNoneOf<I>) return false;
    const std::uint32_t b = s.bucket[c];
    const std::uint32_t begin = s.first[b], members = s.first[b + 1] - begin;
    const std::uint32_t from = at[c];
    for (std::uint32_t i = 0; i < members; ++i) row.level[s.members[begin + i]] = level[from + i];
    row.levels = levels[c];
    for (std::uint32_t k = 0; k < row.levels; ++k) {
      row.radius[k] = radius[from + k];
      row.within[k] = within[from + k];
    }
    row.universal = universal[c];
    return true;
  }

  // Keeps class c's row when there is room for it.
  void keep(const Classes<I>& s, std::uint32_t c, const Row<I>& row) {
    const std::uint32_t b = s.bucket[c];
    const std::uint32_t begin = s.first[b], members = s.first[b + 1] - begin;
    if (members > size - used) return;
    const std::uint32_t from = used;
    used += members;
    for (std::uint32_t i = 0; i < members; ++i) level[from + i] = row.level[s.members[begin + i]];
    for (std::uint32_t k = 0; k < row.levels; ++k) {
      radius[from + k] = row.radius[k];
      within[from + k] = row.within[k];
    }
    at[c] = narrow<I>(from);
    levels[c] = narrow<I>(row.levels);
    universal[c] = row.universal;
  }
};

}  // namespace mi
}  // namespace coil
