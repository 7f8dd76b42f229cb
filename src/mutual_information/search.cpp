// The search of one seed (search.hpp).
#include "mutual_information/search.hpp"

#include <limits>

#include "mutual_information/work.hpp"

namespace coil {
namespace mi {

namespace {

// The groups of g's AP-bucket inside both rows, listed by P-level in
// w.sweep (a counting sort by P-level that drops the groups at an infinite
// distance on either side).
template <class I>
void list_by_p_level(Work<I>& w, std::uint32_t g) {
  constexpr std::uint32_t none = kNoneOf<I>;
  const Groups<I>& groups = w.groups;
  const std::uint32_t levels_p = w.p.levels;
  I* start = w.sweep.p_start;
  for (std::uint32_t k = 0; k <= levels_p; ++k) start[k] = 0;
  const std::uint32_t bucket = groups.ap[g];
  const std::uint32_t begin = groups.ap_first[bucket], end = groups.ap_first[bucket + 1];
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t h = groups.ap_members[i];
    const std::uint32_t la = w.a.level[groups.class_a[h]], lp = w.p.level[groups.class_p[h]];
    if (la != none && lp != none) start[lp + 1] = narrow<I>(start[lp + 1] + 1u);
  }
  for (std::uint32_t k = 0; k < levels_p; ++k) start[k + 1] = narrow<I>(start[k + 1] + start[k]);
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t h = groups.ap_members[i];
    const std::uint32_t la = w.a.level[groups.class_a[h]], lp = w.p.level[groups.class_p[h]];
    if (la == none || lp == none) continue;
    const std::uint32_t at = start[lp];
    start[lp] = narrow<I>(at + 1);
    w.sweep.level[at] = narrow<I>(la);
    w.sweep.weight[at] = groups.weight[h];
  }
  for (std::uint32_t k = levels_p; k-- > 1;) start[k] = start[k - 1];
  start[0] = 0;
}

}  // namespace

template <class I>
Best best_of_seed(Work<I>& w, const SideSpace& a, const SideSpace& p, const MiParams& params,
                  std::uint32_t g) {
  compute_row<I>(w.a, w.a, w.a.pool, a, w.groups.class_a[g], w.nearest, false);
  compute_row<I>(w.p, w.p, w.p.pool, p, w.groups.class_p[g], w.nearest,
                 params.skip_universal_categories);
  const Side<I>& sa = w.a;
  const Side<I>& sp = w.p;
  const std::uint32_t levels_a = sa.levels, levels_p = sp.levels;
  Best best{-std::numeric_limits<double>::infinity(), 0, 0};
  if (levels_a == 0 || levels_p == 0) return best;
  list_by_p_level(w, g);
  const I* start = w.sweep.p_start;
  I* count = w.sweep.count;

  for (std::uint32_t k = 0; k < levels_a; ++k) count[k] = 0;
  std::uint32_t lowest = levels_a;  // counts below this A-level are zero
  const std::uint32_t n = w.n;
  const double universal = sp.universal;
  const bool bounded = w.bound.on();
  // The floor: what a table must reach to matter (the threshold, then the
  // best so far).
  double floor = params.threshold;
  double limit = TableBound::limit_of(floor);
  for (std::uint32_t kp = 0; kp < levels_p && sp.radius[kp] < universal; ++kp) {
    // Grow the P-category to the next radius.
    for (std::uint32_t i = start[kp]; i < start[kp + 1]; ++i) {
      const std::uint32_t level = w.sweep.level[i];
      count[level] = narrow<I>(count[level] + w.sweep.weight[i]);
      if (level < lowest) lowest = level;
    }
    const std::uint32_t nx1 = sp.within[kp];
    std::uint32_t n11 = 0;
    for (std::uint32_t k = lowest; k < levels_a; ++k) {
      n11 += count[k];
      const std::uint32_t n1x = sa.within[k];
      // (No early exit once no larger r_a can be positively associated: it
      // cost more than it saved, docs/MI_FILTER.md.)
      if (std::uint64_t(n11) * n <= std::uint64_t(n1x) * nx1) continue;  // -infinity
      // A table that cannot reach the floor cannot be the best (strict >),
      // nor matter when the best stays below the threshold.
      if (bounded && !w.bound.may_reach(n11, n1x, nx1, limit, params)) continue;
      const double score = w.memo.score(n11, n1x, nx1, n, params);
      if (score > best.score) {
        best = Best{score, k, kp};
        if (bounded && score > floor) {
          floor = score;
          limit = TableBound::limit_of(floor);
        }
      }
    }
  }
  return best;
}

template Best best_of_seed(Work<std::uint16_t>&, const SideSpace&, const SideSpace&,
                           const MiParams&, std::uint32_t);
template Best best_of_seed(Work<std::uint32_t>&, const SideSpace&, const SideSpace&,
                           const MiParams&, std::uint32_t);

}  // namespace mi
}  // namespace coil
