// The order seeds are searched in (seed_order.hpp).
#include "mutual_information/seed_order.hpp"

#include "mutual_information/counting_sort.hpp"
#include "mutual_information/work.hpp"

namespace coil {
namespace mi {

namespace {

// What one distance over `span` costs, roughly: an ordinal channel is one
// subtraction, a nominal one a loop over its labels.
std::uint64_t distance_cost(const SideSpace& space, Span span) {
  std::uint64_t cost = 1;
  for (Span s = span; s != 0; s &= s - 1) {
    const ChannelSlot& c = space.slots[__builtin_ctzll(s)];
    cost += c.scale == Scale::ordinal ? 2 : 6 + c.dims;
  }
  return cost;
}

// What class c's row costs on side s.
template <class I>
std::uint64_t row_cost(const Classes<I>& s, const SideSpace& space, std::uint32_t c) {
  const std::uint32_t b = s.bucket[c];
  return std::uint64_t(s.first[b + 1] - s.first[b]) * distance_cost(space, s.span[c]);
}

}  // namespace

template <class I>
std::uint32_t order_seeds(Work<I>& w, const SideSpace& a, const SideSpace& p) {
  Groups<I>& groups = w.groups;
  std::uint32_t seeds = 0;
  for (std::uint32_t g = 0; g < groups.count; ++g)
    if (groups.seed[g] != kNoneOf<I>) groups.order[seeds++] = narrow<I>(g);
  if (seeds < 2) return seeds;
  // Cost of the rows when seeds run by A-class (A-rows once per class,
  // P-rows once per seed) and the other way round.
  std::uint64_t a_once = 0, p_once = 0, a_each = 0, p_each = 0;
  I* seen_a = w.a.level;  // free until the search starts
  I* seen_p = w.p.level;
  for (std::uint32_t c = 0; c < w.a.classes; ++c) seen_a[c] = 0;
  for (std::uint32_t c = 0; c < w.p.classes; ++c) seen_p[c] = 0;
  for (std::uint32_t i = 0; i < seeds; ++i) {
    const std::uint32_t g = groups.order[i];
    const std::uint32_t ca = groups.class_a[g], cp = groups.class_p[g];
    const std::uint64_t row_a = row_cost(w.a, a, ca), row_p = row_cost(w.p, p, cp);
    a_each += row_a;
    p_each += row_p;
    if (!seen_a[ca]) a_once += row_a, seen_a[ca] = 1;
    if (!seen_p[cp]) p_once += row_p, seen_p[cp] = 1;
  }
  const bool by_a = a_once + p_each <= p_once + a_each;
  // The other side's rows recur from seed to seed: keep them.
  Side<I>& inner = by_a ? w.p : w.a;
  inner.pool = &w.pool;
  w.pool.reset(inner.classes, w.n);
  const Side<I>& outer = by_a ? w.a : w.p;
  const I* outer_of = by_a ? groups.class_a : groups.class_p;
  // Stable counting sort of the seeds by outer class, through the (still
  // free) sweep arrays.
  I* key = w.sweep.level;
  I* sorted = w.sweep.weight;
  for (std::uint32_t i = 0; i < seeds; ++i) key[i] = outer_of[groups.order[i]];
  counting_sort(key, seeds, outer.classes, w.sweep.p_start, sorted);
  for (std::uint32_t i = 0; i < seeds; ++i) key[i] = groups.order[sorted[i]];
  for (std::uint32_t i = 0; i < seeds; ++i) groups.order[i] = key[i];
  return seeds;
}

template std::uint32_t order_seeds(Work<std::uint16_t>&, const SideSpace&, const SideSpace&);
template std::uint32_t order_seeds(Work<std::uint32_t>&, const SideSpace&, const SideSpace&);

}  // namespace mi
}  // namespace coil
