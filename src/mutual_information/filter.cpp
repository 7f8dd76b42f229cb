// The mutual-information search (DESIGN.md step 5), fast.
//
// The literal procedure scores, for every seed c and every pair of radii
// (r_a, r_p) drawn from the distinct distances around c, the 2x2 table over
// all N candidates: O(N^4).  This gets exactly the same answer with:
//
// - Grouping.  Candidates with identical prototypes (spans, flag and every
//   coordinate equal) have identical distances to everything, so the search
//   runs over the M distinct prototypes, each weighted by its multiplicity.
//   A group seeds once, through its oldest non-absorbed member; its later
//   members would give the same result with a later seed index, so they lose
//   every tie and are absorbed together with the first one.
// - One distance row per seed, sorted once per side.  The radii are the
//   distinct finite distances; every group falls into one A-level and one
//   P-level.  Sweeping the P-levels upward, each group enters the count of
//   its A-level once; a prefix over the A-levels then gives n11 for every
//   r_a.  Per seed: O(M dims + M log M + L_p L_a).
// - Absorbed candidates keep counting in every table, so each seed's best
//   configuration never changes while items are made: it is computed once,
//   and the repetition becomes a greedy pass by (score desc, seed asc) that
//   skips seeds absorbed meanwhile.
//
// Scores come from mi_score on the same integer counts and radii are the
// same doubles the literal procedure compares with the same <=, so the
// results are bit-identical to it (tests/unit/mi_oracle.hpp).
#include "mutual_information/filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

namespace coil {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The best configuration of one seed.
struct SeedResult {
  double score;
  double radius_a;
  double radius_p;
  std::uint32_t support;
  bool found;
};

// Everything run() carves, all sized by the candidate count n.
struct Scratch {
  std::size_t table_size = 0;
  std::uint32_t* table = nullptr;       // hash slots: group + 1, 0 = empty
  std::uint64_t* group_hash = nullptr;  // per group
  std::uint32_t* rep = nullptr;         // per group: its first member
  std::uint32_t* weight = nullptr;      // per group: its member count
  std::uint32_t* seed = nullptr;        // per group: first non-absorbed member, or kNone
  double* dist_a = nullptr;             // per group: distance from the seed
  double* dist_p = nullptr;
  std::uint32_t* order_a = nullptr;  // groups at a finite distance, nearest first
  std::uint32_t* order_p = nullptr;
  std::uint32_t* level_a = nullptr;  // per group: its A-level, or kNone
  double* radius_a = nullptr;        // per A-level: the radius
  std::uint32_t* cum_a = nullptr;    // per A-level: candidates inside the A-unit
  std::uint32_t* count = nullptr;    // per A-level: of those, inside the P-category
  SeedResult* result = nullptr;      // per group
  std::uint32_t* ranked = nullptr;   // seeding groups, best first
};
constexpr std::size_t kScratchArrays = 16;

std::size_t table_size_for(std::uint32_t n) {
  std::size_t size = 1;
  while (size < 2 * std::size_t(n)) size <<= 1;
  return size;
}

// Carves the scratch for n candidates; false when a real arena ran out.
bool carve(Arena& arena, std::uint32_t n, Scratch& s) {
  s.table_size = table_size_for(n);
  s.table = arena.alloc_array<std::uint32_t>(s.table_size);
  s.group_hash = arena.alloc_array<std::uint64_t>(n);
  s.rep = arena.alloc_array<std::uint32_t>(n);
  s.weight = arena.alloc_array<std::uint32_t>(n);
  s.seed = arena.alloc_array<std::uint32_t>(n);
  s.dist_a = arena.alloc_array<double>(n);
  s.dist_p = arena.alloc_array<double>(n);
  s.order_a = arena.alloc_array<std::uint32_t>(n);
  s.order_p = arena.alloc_array<std::uint32_t>(n);
  s.level_a = arena.alloc_array<std::uint32_t>(n);
  s.radius_a = arena.alloc_array<double>(n);
  s.cum_a = arena.alloc_array<std::uint32_t>(n);
  s.count = arena.alloc_array<std::uint32_t>(n);
  s.result = arena.alloc_array<SeedResult>(n);
  s.ranked = arena.alloc_array<std::uint32_t>(n);
  return s.table && s.group_hash && s.rep && s.weight && s.seed && s.dist_a && s.dist_p &&
         s.order_a && s.order_p && s.level_a && s.radius_a && s.cum_a && s.count && s.result &&
         s.ranked;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  h *= 0xBF58476D1CE4E5B9ull;
  return h ^ (h >> 31);
}

std::uint64_t hash_coords(std::uint64_t h, const double* x, std::uint32_t dims) {
  for (std::uint32_t i = 0; i < dims; ++i) {
    double v = x[i] == 0.0 ? 0.0 : x[i];  // -0 and +0 compare equal
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = mix(h, bits);
  }
  return h;
}

std::uint64_t hash_prototype(const CandidateRef& x, std::uint32_t a_dims, std::uint32_t p_dims) {
  std::uint64_t h = mix(mix(x.a_span, x.p_span), x.perception_first ? 1 : 0);
  return hash_coords(hash_coords(h, x.a, a_dims), x.p, p_dims);
}

bool same_coords(const double* x, const double* y, std::uint32_t dims) {
  for (std::uint32_t i = 0; i < dims; ++i)
    if (!(x[i] == y[i])) return false;
  return true;
}

// Identical prototypes have identical distances to every candidate.
bool same_prototype(const CandidateRef& x, const CandidateRef& y, std::uint32_t a_dims,
                    std::uint32_t p_dims) {
  return x.a_span == y.a_span && x.p_span == y.p_span && x.perception_first == y.perception_first &&
         same_coords(x.a, y.a, a_dims) && same_coords(x.p, y.p, p_dims);
}

// Groups the candidates by prototype; returns the number of groups.
std::uint32_t group_candidates(const Mtm& mtm, Scratch& s) {
  const std::uint32_t n = mtm.size();
  const std::size_t mask = s.table_size - 1;
  std::uint32_t groups = 0;
  for (std::uint32_t j = 0; j < n; ++j) {
    const CandidateRef x = mtm.at(j);
    const std::uint64_t h = hash_prototype(x, mtm.a_dims(), mtm.p_dims());
    std::size_t slot = std::size_t(h) & mask;
    std::uint32_t g = kNone;
    while (s.table[slot] != 0) {
      std::uint32_t other = s.table[slot] - 1;
      if (s.group_hash[other] == h &&
          same_prototype(x, mtm.at(s.rep[other]), mtm.a_dims(), mtm.p_dims())) {
        g = other;
        break;
      }
      slot = (slot + 1) & mask;
    }
    if (g == kNone) {
      g = groups++;
      s.table[slot] = g + 1;
      s.group_hash[g] = h;
      s.rep[g] = j;
      s.weight[g] = 0;
      s.seed[g] = kNone;
    }
    ++s.weight[g];
    if (s.seed[g] == kNone && !x.absorbed) s.seed[g] = j;
  }
  return groups;
}

// The best (r_a, r_p) of the seed of group g, by (r_p asc, r_a asc) with
// strict >, exactly as the literal loops would find it.
SeedResult best_of_seed(const Mtm& mtm, const SideSpace& a, const SideSpace& p,
                        const MiParams& params, Scratch& s, std::uint32_t groups, std::uint32_t g) {
  const std::uint32_t n = mtm.size();
  const CandidateRef c = mtm.at(s.seed[g]);
  std::uint32_t na = 0, np = 0;
  for (std::uint32_t h = 0; h < groups; ++h) {
    const CandidateRef y = mtm.at(s.rep[h]);
    const double da = candidate_distance_a(a, c, y);
    const double dp = candidate_distance_p(p, c, y);
    s.dist_a[h] = da;
    s.dist_p[h] = dp;
    s.level_a[h] = kNone;
    if (std::isfinite(da)) s.order_a[na++] = h;
    if (std::isfinite(dp)) s.order_p[np++] = h;
  }
  const double* dist_a = s.dist_a;
  const double* dist_p = s.dist_p;
  std::sort(s.order_a, s.order_a + na,
            [dist_a](std::uint32_t x, std::uint32_t y) { return dist_a[x] < dist_a[y]; });
  std::sort(s.order_p, s.order_p + np,
            [dist_p](std::uint32_t x, std::uint32_t y) { return dist_p[x] < dist_p[y]; });

  // A-levels: the distinct finite A-distances, ascending.
  std::uint32_t levels = 0;
  for (std::uint32_t i = 0; i < na; ++i) {
    const std::uint32_t h = s.order_a[i];
    if (levels == 0 || dist_a[h] != s.radius_a[levels - 1]) {
      s.radius_a[levels] = dist_a[h];
      s.cum_a[levels] = levels == 0 ? 0 : s.cum_a[levels - 1];
      s.count[levels] = 0;
      ++levels;
    }
    s.cum_a[levels - 1] += s.weight[h];
    s.level_a[h] = levels - 1;
  }

  SeedResult best{-kInf, 0.0, 0.0, 0, false};
  std::uint32_t nx1 = 0;
  std::uint32_t i = 0;
  while (i < np) {
    // Grow the P-category to the next radius.
    const double radius_p = dist_p[s.order_p[i]];
    do {
      const std::uint32_t h = s.order_p[i];
      nx1 += s.weight[h];
      const std::uint32_t level = s.level_a[h];
      if (level != kNone) s.count[level] += s.weight[h];
      ++i;
    } while (i < np && dist_p[s.order_p[i]] == radius_p);
    std::uint32_t n11 = 0;
    for (std::uint32_t k = 0; k < levels; ++k) {
      n11 += s.count[k];
      if (n11 == 0) continue;  // not positively associated
      const double score = mi_score(n11, s.cum_a[k], nx1, n, params);
      if (score > best.score) best = SeedResult{score, s.radius_a[k], radius_p, n11, true};
    }
  }
  return best;
}

void absorb(Mtm& mtm, const SideSpace& a, const SideSpace& p, std::uint32_t seed,
            const NewItem& item) {
  const CandidateRef c = mtm.at(seed);
  mtm.mark_absorbed(seed);
  for (std::uint32_t j = 0; j < mtm.size(); ++j) {
    const CandidateRef y = mtm.at(j);
    if (y.absorbed) continue;
    if (candidate_distance_a(a, c, y) <= item.radius_a &&
        candidate_distance_p(p, c, y) <= item.radius_p)
      mtm.mark_absorbed(j);
  }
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
  Arena measure = Arena::measuring();
  Scratch s;
  carve(measure, mtm_capacity, s);
  // The real arena may start anywhere: each array may need a full padding.
  return measure.used() + kScratchArrays * alignof(std::max_align_t);
}

std::uint32_t mi_filter_run(Mtm& mtm, const SideSpace& a, const SideSpace& p,
                            const MiParams& params, Arena& scratch, NewItem* out,
                            std::uint32_t out_capacity) {
  const std::uint32_t n = mtm.size();
  if (n == 0 || out_capacity == 0 || out == nullptr) return 0;
  const Arena::Mark mark = scratch.mark();
  Scratch s;
  if (!carve(scratch, n, s)) {
    scratch.release(mark);
    return 0;
  }

  const std::uint32_t groups = group_candidates(mtm, s);
  std::uint32_t seeds = 0;
  for (std::uint32_t g = 0; g < groups; ++g) {
    if (s.seed[g] == kNone) continue;
    s.result[g] = best_of_seed(mtm, a, p, params, s, groups, g);
    if (s.result[g].found) s.ranked[seeds++] = g;
  }
  const SeedResult* result = s.result;
  const std::uint32_t* seed_of = s.seed;
  std::sort(s.ranked, s.ranked + seeds, [result, seed_of](std::uint32_t x, std::uint32_t y) {
    if (result[x].score != result[y].score) return result[x].score > result[y].score;
    return seed_of[x] < seed_of[y];
  });

  std::uint32_t made = 0;
  for (std::uint32_t r = 0; r < seeds && made < out_capacity; ++r) {
    const std::uint32_t g = s.ranked[r];
    const SeedResult& best = s.result[g];
    if (!(best.score >= params.threshold)) break;  // nor will any later one
    const std::uint32_t seed = s.seed[g];
    const CandidateRef c = mtm.at(seed);
    if (c.absorbed) continue;
    NewItem& item = out[made++];
    item =
        NewItem{seed, best.radius_a, best.radius_p, best.score, best.support, c.perception_first};
    absorb(mtm, a, p, seed, item);
  }
  scratch.release(mark);
  return made;
}

}  // namespace coil
