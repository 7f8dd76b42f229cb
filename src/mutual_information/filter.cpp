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
// - One distance row per seed, over the groups of the seed's own flag only
//   (every other group is at infinite distance on both sides and counts in
//   n alone).  The radii are the distinct finite distances, found with a
//   small hash and sorted (few of them); every group falls into one A-level
//   and one P-level.  Sweeping the P-levels upward, each group enters the
//   count of its A-level once; a prefix over the A-levels then gives n11
//   for every r_a.  Per seed: O(M dims + L log L + L_p L_a).
// - mi_score is pure, so a small direct-mapped memo of it by
//   (n11, n1x, nx1) saves the logarithms of tables met again.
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

// A memo of mi_score by its integer arguments (n is fixed in one run): a
// direct-mapped cache, so a miss only costs the score.  n11 = 0 marks an
// empty slot, since only positively associated tables (n11 > 0) go in.
struct ScoreSlot {
  std::uint32_t n11, n1x, nx1;
  double score;
};
constexpr std::size_t kScoreCacheMax = 4096;

// Everything run() carves, all sized by the candidate count n.
struct Scratch {
  std::size_t table_size = 0;
  std::uint32_t* table = nullptr;       // hash slots: entry + 1, 0 = empty
  std::uint64_t* group_hash = nullptr;  // per group
  CandidateRef* rep = nullptr;          // per group: its first member
  std::uint32_t* weight = nullptr;      // per group: its member count
  std::uint32_t* seed = nullptr;        // per group: first non-absorbed member, or kNone
  double* dist_a = nullptr;             // per group: distance from the seed
  double* dist_p = nullptr;
  std::uint32_t* level_a = nullptr;  // per group: its A-level, or kNone when infinite
  std::uint32_t* level_p = nullptr;
  double* values = nullptr;          // distinct distances, as first met
  std::uint32_t* sorted = nullptr;   // their indices, ascending by value
  std::uint32_t* rank = nullptr;     // per distinct distance: its level
  double* radius_a = nullptr;        // per A-level: the radius
  double* radius_p = nullptr;        // per P-level: the radius
  std::uint32_t* cum_a = nullptr;    // per A-level: candidates inside the A-unit
  std::uint32_t* count = nullptr;    // per A-level: of those, inside the P-category
  std::uint32_t* p_start = nullptr;  // per P-level: first of its groups in order_p
  std::uint32_t* order_p = nullptr;  // groups by P-level
  SeedResult* result = nullptr;      // per group
  std::uint32_t* ranked = nullptr;   // seeding groups, best first
  std::size_t cache_size = 0;
  ScoreSlot* cache = nullptr;
};
constexpr std::size_t kScratchArrays = 22;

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
  s.rep = arena.alloc_array<CandidateRef>(n);
  s.weight = arena.alloc_array<std::uint32_t>(n);
  s.seed = arena.alloc_array<std::uint32_t>(n);
  s.dist_a = arena.alloc_array<double>(n);
  s.dist_p = arena.alloc_array<double>(n);
  s.level_a = arena.alloc_array<std::uint32_t>(n);
  s.level_p = arena.alloc_array<std::uint32_t>(n);
  s.values = arena.alloc_array<double>(n);
  s.sorted = arena.alloc_array<std::uint32_t>(n);
  s.rank = arena.alloc_array<std::uint32_t>(n);
  s.radius_a = arena.alloc_array<double>(n);
  s.radius_p = arena.alloc_array<double>(n);
  s.cum_a = arena.alloc_array<std::uint32_t>(n);
  s.count = arena.alloc_array<std::uint32_t>(n);
  s.p_start = arena.alloc_array<std::uint32_t>(std::size_t(n) + 1);
  s.order_p = arena.alloc_array<std::uint32_t>(n);
  s.result = arena.alloc_array<SeedResult>(n);
  s.ranked = arena.alloc_array<std::uint32_t>(n);
  s.cache_size = std::min(2 * table_size_for(n), kScoreCacheMax);
  s.cache = arena.alloc_array<ScoreSlot>(s.cache_size);
  return s.table && s.group_hash && s.rep && s.weight && s.seed && s.dist_a && s.dist_p &&
         s.level_a && s.level_p && s.values && s.sorted && s.rank && s.radius_a && s.radius_p &&
         s.cum_a && s.count && s.p_start && s.order_p && s.result && s.ranked && s.cache;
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

// Groups the candidates by prototype, Expectation groups (perception
// first = false) before Motivation groups; returns the number of groups and
// sets `split` to the first Motivation group.  A seed only ever sees groups
// of its own flag: all others are at infinite distance on both sides.
std::uint32_t group_candidates(const Mtm& mtm, Scratch& s, std::uint32_t& split) {
  const std::uint32_t n = mtm.size();
  const std::size_t mask = s.table_size - 1;
  std::uint32_t groups = 0;
  split = 0;
  for (std::uint32_t k = 0; k < 2 * n; ++k) {
    if (k == n) split = groups;
    const std::uint32_t j = k < n ? k : k - n;
    const CandidateRef x = mtm.at(j);
    if (x.perception_first != (k >= n)) continue;
    const std::uint64_t h = hash_prototype(x, mtm.a_dims(), mtm.p_dims());
    std::size_t slot = std::size_t(h) & mask;
    std::uint32_t g = kNone;
    while (s.table[slot] != 0) {
      std::uint32_t other = s.table[slot] - 1;
      if (s.group_hash[other] == h && same_prototype(x, s.rep[other], mtm.a_dims(), mtm.p_dims())) {
        g = other;
        break;
      }
      slot = (slot + 1) & mask;
    }
    if (g == kNone) {
      g = groups++;
      s.table[slot] = g + 1;
      s.group_hash[g] = h;
      s.rep[g] = x;
      s.weight[g] = 0;
      s.seed[g] = kNone;
    }
    ++s.weight[g];
    if (s.seed[g] == kNone && !x.absorbed) s.seed[g] = j;
  }
  return groups;
}

// mi_score(n11, n1x, nx1, n), through the cache.
double cached_score(Scratch& s, std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1,
                    std::uint32_t n, const MiParams& params) {
  // Not positively associated: mi_score's answer, without a call.
  if (std::uint64_t(n11) * n <= std::uint64_t(n1x) * nx1) return -kInf;
  const std::uint64_t key = mix(mix(n11, n1x), nx1);
  ScoreSlot& slot = s.cache[std::size_t(key) & (s.cache_size - 1)];
  if (slot.n11 == n11 && slot.n1x == n1x && slot.nx1 == nx1) return slot.score;
  slot = ScoreSlot{n11, n1x, nx1, mi_score(n11, n1x, nx1, n, params)};
  return slot.score;
}

// The radii on one side: the distinct finite distances, ascending.  Sets
// level[h] for every group (kNone when infinite) and radius[level]; returns
// the number of levels.  Groups [begin, end) only; O(end - begin) with a
// hash of the few distinct values.
std::uint32_t assign_levels(const double* dist, std::uint32_t begin, std::uint32_t end, Scratch& s,
                            std::uint32_t* level, double* radius) {
  const std::size_t mask = table_size_for(end - begin) - 1;
  std::memset(s.table, 0, (mask + 1) * sizeof(std::uint32_t));
  std::uint32_t levels = 0;
  for (std::uint32_t h = begin; h < end; ++h) {
    const double d = dist[h];
    if (!std::isfinite(d)) {
      level[h] = kNone;
      continue;
    }
    const double key = d == 0.0 ? 0.0 : d;
    std::uint64_t bits;
    std::memcpy(&bits, &key, sizeof bits);
    std::size_t slot = std::size_t(mix(0, bits)) & mask;
    for (;;) {
      const std::uint32_t e = s.table[slot];
      if (e == 0) {
        s.values[levels] = d;
        s.table[slot] = ++levels;
        level[h] = levels - 1;
        break;
      }
      if (s.values[e - 1] == d) {
        level[h] = e - 1;
        break;
      }
      slot = (slot + 1) & mask;
    }
  }
  const double* values = s.values;
  for (std::uint32_t i = 0; i < levels; ++i) s.sorted[i] = i;
  std::sort(s.sorted, s.sorted + levels,
            [values](std::uint32_t x, std::uint32_t y) { return values[x] < values[y]; });
  for (std::uint32_t i = 0; i < levels; ++i) {
    s.rank[s.sorted[i]] = i;
    radius[i] = values[s.sorted[i]];
  }
  for (std::uint32_t h = begin; h < end; ++h)
    if (level[h] != kNone) level[h] = s.rank[level[h]];
  return levels;
}

// The best (r_a, r_p) of the seed of group g, by (r_p asc, r_a asc) with
// strict >, exactly as the literal loops would find it.  Groups [begin,
// end) are those of the seed's flag; the others count in n only.
SeedResult best_of_seed(const Mtm& mtm, const SideSpace& a, const SideSpace& p,
                        const MiParams& params, Scratch& s, std::uint32_t begin, std::uint32_t end,
                        std::uint32_t g) {
  const std::uint32_t n = mtm.size();
  const CandidateRef c = mtm.at(s.seed[g]);
  for (std::uint32_t h = begin; h < end; ++h) {
    s.dist_a[h] = candidate_distance_a(a, c, s.rep[h]);
    s.dist_p[h] = candidate_distance_p(p, c, s.rep[h]);
  }
  const std::uint32_t levels_a = assign_levels(s.dist_a, begin, end, s, s.level_a, s.radius_a);
  const std::uint32_t levels_p = assign_levels(s.dist_p, begin, end, s, s.level_p, s.radius_p);

  // n1x of every r_a, and the groups bucketed by P-level.
  std::memset(s.cum_a, 0, levels_a * sizeof(std::uint32_t));
  std::memset(s.count, 0, levels_a * sizeof(std::uint32_t));
  std::memset(s.p_start, 0, (levels_p + 1) * sizeof(std::uint32_t));
  for (std::uint32_t h = begin; h < end; ++h) {
    if (s.level_a[h] != kNone) s.cum_a[s.level_a[h]] += s.weight[h];
    if (s.level_p[h] != kNone) ++s.p_start[s.level_p[h] + 1];
  }
  for (std::uint32_t k = 1; k < levels_a; ++k) s.cum_a[k] += s.cum_a[k - 1];
  for (std::uint32_t k = 0; k < levels_p; ++k) {
    s.p_start[k + 1] += s.p_start[k];
    s.rank[k] = s.p_start[k];  // fill cursor
  }
  for (std::uint32_t h = begin; h < end; ++h)
    if (s.level_p[h] != kNone) s.order_p[s.rank[s.level_p[h]]++] = h;

  SeedResult best{-kInf, 0.0, 0.0, 0, false};
  std::uint32_t nx1 = 0;
  std::uint32_t lowest = levels_a;  // counts below this A-level are zero
  // A P-category this wide holds every perceptual state of its span.
  const double universal =
      params.skip_universal_categories ? p.farthest_pure_distance(c.p_span, c.p) : kInf;
  for (std::uint32_t kp = 0; kp < levels_p && s.radius_p[kp] < universal; ++kp) {
    // Grow the P-category to the next radius.
    for (std::uint32_t i = s.p_start[kp]; i < s.p_start[kp + 1]; ++i) {
      const std::uint32_t h = s.order_p[i];
      nx1 += s.weight[h];
      const std::uint32_t level = s.level_a[h];
      if (level == kNone) continue;
      s.count[level] += s.weight[h];
      if (level < lowest) lowest = level;
    }
    std::uint32_t n11 = 0;
    for (std::uint32_t k = lowest; k < levels_a; ++k) {
      n11 += s.count[k];
      const double score = cached_score(s, n11, s.cum_a[k], nx1, n, params);
      if (score > best.score) best = SeedResult{score, s.radius_a[k], s.radius_p[kp], n11, true};
    }
  }
  return best;
}

// Marks the seed and every candidate inside both spheres absorbed; returns
// how many were newly absorbed (the item's support).
std::uint32_t absorb(Mtm& mtm, const SideSpace& a, const SideSpace& p, std::uint32_t seed,
                     const NewItem& item) {
  const CandidateRef c = mtm.at(seed);
  std::uint32_t absorbed = 0;
  for (std::uint32_t j = 0; j < mtm.size(); ++j) {
    const CandidateRef y = mtm.at(j);
    if (y.absorbed) continue;
    if (j == seed || (candidate_distance_a(a, c, y) <= item.radius_a &&
                      candidate_distance_p(p, c, y) <= item.radius_p)) {
      mtm.mark_absorbed(j);
      ++absorbed;
    }
  }
  return absorbed;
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

  std::uint32_t split = 0;
  const std::uint32_t groups = group_candidates(mtm, s, split);
  std::uint32_t seeds = 0;
  for (std::uint32_t g = 0; g < groups; ++g) {
    if (s.seed[g] == kNone) continue;
    const bool motivation = g >= split;
    s.result[g] =
        best_of_seed(mtm, a, p, params, s, motivation ? split : 0, motivation ? groups : split, g);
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
    item = NewItem{seed, best.radius_a, best.radius_p, best.score, 0, c.perception_first};
    item.support = absorb(mtm, a, p, seed, item);
  }
  scratch.release(mark);
  return made;
}

}  // namespace coil
