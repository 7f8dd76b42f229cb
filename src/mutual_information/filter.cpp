// The mutual-information search (DESIGN.md step 5), fast: a run over MTM.
//
// The literal procedure scores, for every seed c and every pair of radii
// (r_a, r_p) drawn from the distinct distances around c, the 2x2 table over
// all N candidates, and does it all again after each item: O(N^4) per
// item (tests/unit/mi_oracle.hpp keeps it as the oracle).  This run gets
// exactly the same answer, bit for bit, in phases:
//
// 1. grouping.hpp: candidates into groups, values into classes, classes
//    into buckets (hashing by exact bits, prototype_hash.hpp);
// 2. seed_order.hpp: the seeds in an order that computes rows once;
// 3. per seed, its best configuration: search.hpp (rows.hpp, row_pool.hpp,
//    the memo of score_memo.hpp, the bounds of seed_bound.hpp and
//    table_bound.hpp);
// 4. the greedy pass below.
//
// Absorbed candidates keep counting in every table, so each seed's best
// configuration never changes while items are made: it is computed once,
// and the repetition becomes a greedy pass by (score desc, seed asc) that
// skips seeds absorbed meanwhile.  Only seeds whose best clears the
// threshold can ever be chosen, so only those are ranked.  Bought (every
// seed searched again after each item against this, instructions in
// mi_filter_run): 2.83-7.52x on bench_mi's MTMs, 1.62x on the arena's.
//
// docs/MI_FILTER.md has the argument for each step and what each
// optimisation bought.
#include "mutual_information/filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "mutual_information/scratch.hpp"
#include "mutual_information/search.hpp"
#include "mutual_information/seed_bound.hpp"
#include "mutual_information/seed_order.hpp"
#include "mutual_information/work.hpp"

namespace coil {

namespace {

using namespace mi;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Marks the seed of group g and every candidate inside both spheres of
// `best` absorbed; returns how many were newly absorbed (the item's
// support).  g's rows must be current.  A candidate is inside both spheres
// exactly when it shares g's AP-bucket (otherwise one distance is
// infinite) and its classes lie at levels <= the chosen ones: its
// coordinates are its group's bits, so its distances are those of the row,
// and d <= radius[k] holds exactly for the distances ranked <= k.
template <class I>
std::uint32_t absorb(Mtm& mtm, Work<I>& w, std::uint32_t g, const Best& best) {
  Groups<I>& groups = w.groups;
  const std::uint32_t seed = groups.seed[g];
  const std::uint32_t bucket = groups.ap[g];
  std::uint32_t absorbed = 0;
  for (std::uint32_t j = 0; j < w.n; ++j) {
    if (groups.absorbed[j]) continue;
    const std::uint32_t h = groups.of_candidate[j];
    if (j == seed || (groups.ap[h] == bucket && w.a.level[groups.class_a[h]] <= best.level_a &&
                      w.p.level[groups.class_p[h]] <= best.level_p)) {
      groups.absorbed[j] = 1;
      mtm.mark_absorbed(j);
      ++absorbed;
    }
  }
  return absorbed;
}

// The candidates in group g's AP-bucket.
template <class I>
std::uint32_t ap_weight(const Groups<I>& groups, std::uint32_t g) {
  std::uint32_t most = 0;
  for (std::uint32_t k = groups.ap_first[groups.ap[g]]; k < groups.ap_first[groups.ap[g] + 1]; ++k)
    most += groups.weight[groups.ap_members[k]];
  return most;
}

template <class I>
std::uint32_t run(Mtm& mtm, const SideSpace& a, const SideSpace& p, const MiParams& params,
                  Arena& scratch, NewItem* out, std::uint32_t out_capacity) {
  const std::uint32_t n = mtm.size();
  const Arena::Mark mark = scratch.mark();
  Carver carve(scratch);
  Work<I> w;
  w.n = n;
  w.a.dims = mtm.a_dims();
  w.p.dims = mtm.p_dims();
  Groups<I>& groups = w.groups;
  carve_grouped(carve, n, w.a, w.p, groups);
  const Arena::Mark grouping = scratch.mark();
  carve_group_table(carve, n, groups);
  if (!carve.ok) {
    scratch.release(mark);
    return 0;
  }
  group_candidates(mtm, n, w.a, w.p, groups);
  scratch.release(grouping);
  carve_class_tables(carve, groups.count, w.a, w.p, groups);
  if (!carve.ok) {
    scratch.release(mark);
    return 0;
  }
  classify_groups(w.a, w.p, groups);
  scratch.release(grouping);
  carve_search(carve, n, w);
  if (!carve.ok) {
    scratch.release(mark);
    return 0;
  }
  w.memo.reset(n, groups.count);
  w.bound.reset(n, params);

  // Every seed's best; only those that clear the threshold are ranked.
  const std::uint32_t seeds = order_seeds(w, a, p);
  std::uint32_t ranked = 0;
  for (std::uint32_t i = 0; i < seeds; ++i) {
    const std::uint32_t g = groups.order[i];
    if (!seed_may_reach(ap_weight(groups, g), n, params)) continue;
    const double score = best_of_seed(w, a, p, params, g).score;
    // found (> -infinity) and clearing the threshold
    if (score > -kInf && score >= params.threshold) {
      groups.score[g] = score;
      groups.order[ranked++] = narrow<I>(g);  // ranked <= i: overwrites only what was searched
    }
  }
  const double* score = groups.score;
  const I* seed_of = groups.seed;
  std::sort(groups.order, groups.order + ranked, [score, seed_of](I x, I y) {
    if (score[x] != score[y]) return score[x] > score[y];
    return seed_of[x] < seed_of[y];
  });

  std::uint32_t made = 0;
  for (std::uint32_t r = 0; r < ranked && made < out_capacity; ++r) {
    const std::uint32_t g = groups.order[r];
    const std::uint32_t seed = groups.seed[g];
    if (groups.absorbed[seed]) continue;
    // Its radii: the same search again (rows and counts do not depend on
    // what is absorbed), so the same configuration.
    const Best best = best_of_seed(w, a, p, params, g);
    NewItem& item = out[made++];
    item = NewItem{seed, w.a.radius[best.level_a],        w.p.radius[best.level_p], best.score,
                   0,    w.a.flag[groups.class_a[g]] != 0};
    item.support = absorb(mtm, w, g, best);
  }
  scratch.release(mark);
  return made;
}

}  // namespace

double candidate_distance_a(const SideSpace& a, const CandidateRef& x, const CandidateRef& y) {
  if (x.a_span != y.a_span || x.perception_first != y.perception_first) return kInf;
  return a.distance(x.a_span, x.a, y.a);
}

double candidate_distance_p(const SideSpace& p, const CandidateRef& x, const CandidateRef& y) {
  if (x.p_span != y.p_span || x.perception_first != y.perception_first) return kInf;
  return p.distance(x.p_span, x.p, y.p);
}

std::size_t mi_filter_scratch_bytes(std::uint32_t mtm_capacity) {
  // A run takes 16-bit indices while N <= kSmall, 32-bit ones above.
  if (mtm_capacity <= kSmall) return scratch_bytes_for<std::uint16_t>(mtm_capacity);
  return std::max(scratch_bytes_for<std::uint16_t>(kSmall),
                  scratch_bytes_for<std::uint32_t>(mtm_capacity));
}

std::uint32_t mi_filter_run(Mtm& mtm, const SideSpace& a, const SideSpace& p,
                            const MiParams& params, Arena& scratch, NewItem* out,
                            std::uint32_t out_capacity) {
  const std::uint32_t n = mtm.size();
  if (n == 0 || out_capacity == 0 || out == nullptr) return 0;
  if (n <= kSmall) return run<std::uint16_t>(mtm, a, p, params, scratch, out, out_capacity);
  return run<std::uint32_t>(mtm, a, p, params, scratch, out, out_capacity);
}

}  // namespace coil
