// A seed's row on one side (rows.hpp).
#include "mutual_information/rows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mutual_information/row_pool.hpp"

namespace coil {
namespace mi {

template <class I>
void compute_row(const Classes<I>& s, Row<I>& row, RowPool<I>* pool, const SideSpace& space,
                 std::uint32_t c, Near* nearest, bool universal) {
  if (row.row == c) return;
  row.row = c;
  if (pool != nullptr && pool->restore(s, c, row)) return;
  // A P-category this wide holds every perceptual state of its span.
  row.universal = universal ? space.farthest_pure_distance(s.span[c], s.coords[c])
                            : std::numeric_limits<double>::infinity();
  const std::uint32_t b = s.bucket[c];
  const Span span = s.span[c];
  const double* x = s.coords[c];
  std::uint32_t m = 0;
  for (std::uint32_t i = s.first[b]; i < s.first[b + 1]; ++i) {
    const std::uint32_t other = s.members[i];
    const double d = space.distance(span, x, s.coords[other]);
    if (!std::isfinite(d)) {
      row.level[other] = narrow<I>(kNoneOf<I>);
      continue;
    }
    nearest[m++] = Near{d, other};
  }
  std::sort(nearest, nearest + m,
            [](const Near& u, const Near& v) { return u.distance < v.distance; });
  std::uint32_t levels = 0, within = 0;
  for (std::uint32_t i = 0; i < m; ++i) {
    if (levels == 0 || nearest[i].distance != row.radius[levels - 1])
      row.radius[levels++] = nearest[i].distance;
    within += s.weight[nearest[i].cls];
    row.within[levels - 1] = narrow<I>(within);
    row.level[nearest[i].cls] = narrow<I>(levels - 1);
  }
  row.levels = levels;
  if (pool != nullptr) pool->keep(s, c, row);
}

template void compute_row(const Classes<std::uint16_t>&, Row<std::uint16_t>&,
                          RowPool<std::uint16_t>*, const SideSpace&, std::uint32_t, Near*, bool);
template void compute_row(const Classes<std::uint32_t>&, Row<std::uint32_t>&,
                          RowPool<std::uint32_t>*, const SideSpace&, std::uint32_t, Near*, bool);

}  // namespace mi
}  // namespace coil
