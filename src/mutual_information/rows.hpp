// A seed's row on one side: the radii the literal search would try (the
// distinct finite distances from the seed's class to the classes of its
// bucket, ascending), which level each class falls into, and how many
// candidates each radius holds (a prefix over the levels: n1x or nx1 of
// every radius at once).
//
// A row depends on the seed's class only, so it is computed once per class
// and kept while seeds of that class follow one another (seed_order.hpp
// runs them so on one side); the other side's rows go to a pool
// (row_pool.hpp).
#pragma once

#include <cstdint>
#include <limits>

#include "model/space.hpp"
#include "mutual_information/grouping.hpp"
#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

constexpr std::uint32_t kNoRow = 0xFFFFFFFFu;

// A class's distance from the seed's, while a row is sorted.
struct Near {
  double distance;
  std::uint32_t cls;
};

template <class I>
struct Row {
  std::uint32_t row = kNoRow;  // the class whose row this is
  std::uint32_t levels = 0;
  I* level = nullptr;        // per class of the row's bucket: its level, none if infinite
  double* radius = nullptr;  // per level
  I* within = nullptr;       // per level: candidates within the radius
  // P-side rows: the radius holding every pure state of the span
  // (MiParams::skip_universal_categories), else +infinity.
  double universal = std::numeric_limits<double>::infinity();

  void carve(Carver& carve, std::uint32_t n) {
    level = carve.take<I>(n);
    radius = carve.take<double>(n);
    within = carve.take<I>(n);
  }
};

template <class I>
struct RowPool;

// Makes class c's row on side s current in `row` (nothing to do when it
// is), from `pool` when it kept it, else computed (and kept there when
// there is room).  `nearest` has room for a bucket; `universal`: compute
// the universal radius.
template <class I>
void compute_row(const Classes<I>& s, Row<I>& row, RowPool<I>* pool, const SideSpace& space,
                 std::uint32_t c, Near* nearest, bool universal);

}  // namespace mi
}  // namespace coil
