// Everything one run of the filter carves from the step's scratch, and
// the order it is carved in: the phases of filter.cpp (grouping, then the
// search) release what they no longer need, so the scratch bound
// (mi_filter_scratch_bytes) measures the same phases.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mutual_information/grouping.hpp"
#include "mutual_information/row_pool.hpp"
#include "mutual_information/rows.hpp"
#include "mutual_information/score_memo.hpp"
#include "mutual_information/scratch.hpp"
#include "mutual_information/search.hpp"
#include "mutual_information/table_bound.hpp"
#include "support/arena.hpp"

namespace coil {
namespace mi {

// One side (A or P): its classes and buckets, and its current row.
template <class I>
struct Side : Classes<I>, Row<I> {
  RowPool<I>* pool = nullptr;  // where this side's rows are kept, if they are
};

template <class I>
struct Work {
  std::uint32_t n = 0;  // candidates in MTM
  Side<I> a, p;
  Groups<I> groups;
  Near* nearest = nullptr;  // one row's distances, while it is sorted
  Sweep<I> sweep;
  ScoreMemo memo;
  TableBound bound;
  RowPool<I> pool;  // lent to one side (seed_order.hpp)
};

// The search's arrays, once grouping is done.
template <class I>
void carve_search(Carver& carve, std::uint32_t n, Work<I>& w) {
  w.a.Row<I>::carve(carve, n);
  w.p.Row<I>::carve(carve, n);
  w.nearest = carve.take<Near>(n);
  w.sweep.carve(carve, n);
  w.memo.carve(carve);
  w.bound.carve(carve, n);
  w.pool.carve(carve, n);
}

// The most scratch a run over `capacity` candidates takes, with I indices.
template <class I>
std::size_t scratch_bytes_for(std::uint32_t capacity) {
  Arena measure = Arena::measuring();
  Carver carve(measure);
  Work<I> w;
  carve_grouped(carve, capacity, w.a, w.p, w.groups);
  const Arena::Mark mark = measure.mark();
  carve_group_table(carve, capacity, w.groups);
  measure.release(mark);
  carve_class_tables(carve, capacity, w.a, w.p, w.groups);
  measure.release(mark);
  carve_search(carve, capacity, w);
  // The real arena may start anywhere: each array may need a full padding.
  return measure.high_water() + carve.arrays * alignof(std::max_align_t);
}

}  // namespace mi
}  // namespace coil
