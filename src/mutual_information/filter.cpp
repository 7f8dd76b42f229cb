// The mutual-information search (DESIGN.md step 5), fast.
//
// The literal procedure scores, for every seed c and every pair of radii
// (r_a, r_p) drawn from the distinct distances around c, the 2x2 table over
// all N candidates: O(N^4).  This gets exactly the same answer with:
//
// - Classes and buckets.  A candidate's A-distance to another is finite
//   only when both have the same flag and A-span, and then depends only on
//   the two A-values; likewise on the P-side.  So each side's distinct
//   values (flag, span, coordinates) become classes, weighted by how many
//   candidates hold them, and the classes of one (flag, span) form a
//   bucket: a seed's A-unit can only ever hold classes of its A-bucket, its
//   P-category classes of its P-bucket, and a candidate counts in n11 only
//   when it belongs to both (its AP-bucket).  Everything else counts in n
//   alone and is never looked at.
// - Groups.  Candidates with identical prototypes (flag, spans and the
//   bits of every coordinate) have identical distances to everything, so
//   the search runs over the distinct prototypes, each weighted by its
//   multiplicity.  A group seeds once, through its oldest non-absorbed
//   member; its later members would give the same result with a later
//   seed index, so they lose every tie and are absorbed together with the
//   first one.
// - Rows.  The radii on one side are the distinct finite distances from
//   the seed's class to the classes of its bucket, sorted; each class falls
//   into one level, and a prefix over the levels gives n1x (or nx1) of
//   every radius.  A row depends on the seed's class only, and seeds run
//   ordered by the class of one side (the one whose rows cost more), so
//   that side's rows are computed once per class; the other side's rows
//   are kept in a pool of N entries as they are met, so (while it lasts)
//   they too are computed once.
// - The sweep.  Sweeping the P-levels upward, each group of the AP-bucket
//   enters the count of its A-level once; a prefix over the A-levels then
//   gives n11 for every r_a.  Per seed: O(|A-bucket| + |P-bucket| +
//   |AP-bucket| + L_p L_a), and the inner loop stops as soon as no larger
//   r_a can be positively associated.
// - mi_score is pure, so a small direct-mapped memo of it by
//   (n11, n1x, nx1) saves the logarithms of tables met again, and a cheap
//   chi-square bound (table_may_reach) skips the tables that cannot reach
//   the threshold or the seed's best so far.
// - Indices and counts are 16-bit while N < 65535 (the default MTM holds
//   a few hundred), which halves most of the scratch.
// - Absorbed candidates keep counting in every table, so each seed's best
//   configuration never changes while items are made: it is computed once,
//   and the repetition becomes a greedy pass by (score desc, seed asc) that
//   skips seeds absorbed meanwhile.  Only seeds whose best clears the
//   threshold can ever be chosen, so only those are ranked; a seed whose
//   exact upper bound (below) cannot reach the threshold is not searched.
//
// Scores come from mi_score on the same integer counts and radii are the
// same doubles the literal procedure compares with the same <=, so the
// results are bit-identical to it (tests/unit/mi_oracle.hpp).
//
// The seed bound.  Write a = n1x/N, b = nx1/N, c = n11/N and Q for the
// product of the observed margins.  The smoothed joint is
// J = lambda P + (1 - lambda) Q, where P is the observed joint; J has the
// same margins as P, so the score in bits is KL(J || Q), and KL is convex
// in its first argument: KL(J || Q) <= lambda KL(P || Q) + (1 - lambda)
// KL(Q || Q) = lambda I_raw, for lambda in [0, 1] (kappa >= 0).  Next,
// I_raw <= h(c), h the binary entropy, for every positively associated
// table (c > ab, the only ones that score): with b and c fixed,
// dI/da = log2[(a - c)(1 - a) / (a (1 - a - b + c))] =
// log2[P(p=0 | a=1) / P(p=0 | a=0)] < 0 under positive association, and
// lowering a keeps c > ab, so I(a, b, c) <= I(c, b, c); by symmetry that is
// at most I(c, c, c) = h(c).  A seed's n11 is at most the weight W of its
// AP-bucket and h increases on [0, 1/2], so every table of the seed scores
// at most lambda_max h(min(W/N, 1/2)) in bits, where lambda_max is lambda
// at n11 = W for support smoothing (n11 / (n11 + kappa) grows with n11).
// The uncertainty coefficient divides by min(h(a), h(b)) >= I_raw, so it
// is at most lambda_max.  A seed is skipped only when that bound is below
// the threshold by a margin far above the rounding of mi_score; its best
// would then fail the threshold, and such seeds are never ranked anyway,
// so the answer cannot change.
#include "mutual_information/filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*

namespace coil {

namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFFu;  // no row is current
constexpr double kInf = std::numeric_limits<double>::infinity();

// The index type's "none": a level or seed that does not exist.  N stays
// below it, so every count and index fits.
template <class I>
constexpr std::uint32_t kNoneOf = std::numeric_limits<I>::max();
constexpr std::uint32_t kSmall = 0xFFFEu;  // the largest N with 16-bit indices

template <class I>
I narrow(std::uint32_t v) {
  return static_cast<I>(v);
}

// Far above the rounding error of mi_score (a few ulps of terms <= 1,
// divided at worst by a margin entropy >= h(1/N)), far below any
// threshold worth setting.
constexpr double kBoundMargin = 1e-7;
constexpr double kLn2 = 0.69314718055994530942;

// The score memo: direct-mapped, keyed by (n11, n1x, nx1) packed in 63
// bits (so only while N < 2^21; larger MTMs score without it).  Key 0
// marks an empty slot, since only tables with n11 > 0 go in.
struct ScoreSlot {
  std::uint64_t key;
  double score;
};
constexpr std::size_t kScoreCacheMax = 512;
constexpr std::uint32_t kPackLimit = 1u << 21;

// A candidate's distance to another on one side, sorted by distance.
struct Near {
  double distance;
  std::uint32_t cls;
};

// One side (A or P) of the candidates.
template <class I>
struct Side {
  std::uint32_t dims = 0;
  std::uint32_t classes = 0, buckets = 0;
  // Classes: the distinct (flag, span, coordinate bits) of this side.
  const double** coords = nullptr;  // per class: a member's coordinates
  Span* span = nullptr;
  std::uint8_t* flag = nullptr;
  I* weight = nullptr;   // per class: candidates holding it
  I* bucket = nullptr;   // per class: its bucket (flag, span)
  I* members = nullptr;  // classes by bucket
  I* first = nullptr;    // per bucket: its first in members (buckets + 1)
  // While grouping: hash slots (entry + 1, 0 = empty) of classes and buckets.
  std::uint32_t* class_table = nullptr;
  std::uint32_t* bucket_table = nullptr;
  // The current row: distances from class `row` to the classes of its bucket.
  std::uint32_t row = kNone;
  std::uint32_t levels = 0;
  I* level = nullptr;        // per class of the row's bucket: its level, none if infinite
  double* radius = nullptr;  // per level
  I* within = nullptr;       // per level: candidates within the radius
  double universal = kInf;   // P-side rows: radius holding every pure state
  // Rows kept for reuse (the side seeds do not run by): per class, where
  // its row starts in the pool (none: not kept), its levels and universal
  // radius; the pool holds, from there, every bucket member's level (in
  // members order) and, in parallel, each level's radius and count.
  bool keeps = false;
  std::uint32_t pool_used = 0, pool_size = 0;
  I* kept_at = nullptr;
  I* kept_levels = nullptr;
  double* kept_universal = nullptr;
  I* pool_level = nullptr;
  double* pool_radius = nullptr;
  I* pool_within = nullptr;
};

// Everything run() carves.
template <class I>
struct Work {
  std::uint32_t n = 0;
  Side<I> a, p;
  std::uint32_t groups = 0, ap_buckets = 0;
  I* group_a = nullptr;              // per group: its A-class
  I* group_p = nullptr;              // per group: its P-class
  I* weight = nullptr;               // per group: its member count
  I* seed = nullptr;                 // per group: first non-absorbed member, or none
  I* ap = nullptr;                   // per group: its AP-bucket
  I* ap_members = nullptr;           // groups by AP-bucket
  I* ap_first = nullptr;             // per AP-bucket: its first in ap_members (+ 1)
  I* order = nullptr;                // seeding groups, in search order, then ranked
  double* score = nullptr;           // per group: its seed's best score
  I* group_of_candidate = nullptr;   // per candidate
  std::uint8_t* absorbed = nullptr;  // per candidate: absorbed now
  // While grouping: hash slots (entry + 1, 0 = empty).
  std::size_t group_table_size = 0, table_size = 0;
  std::uint32_t* group_table = nullptr;  // groups, by prototype
  std::uint32_t* ap_table = nullptr;     // AP-buckets, by their buckets
  // The search.
  Near* nearest = nullptr;    // one row's distances
  I* p_start = nullptr;       // per P-level: first of its groups in the sweep
  I* sweep_level = nullptr;   // AP-groups by P-level: A-level
  I* sweep_weight = nullptr;  // and weight
  I* count = nullptr;         // per A-level: of those, inside the P-category
  std::size_t cache_size = 0;
  ScoreSlot* cache = nullptr;
  // The table bound (see table_may_reach): on when kappa is in its range.
  bool prune = false;
  bool uncertainty = false;
  double lambda2 = 0.0;      // lambda^2 of global smoothing
  float* entropy = nullptr;  // per count k: h(k / N) rounded down, < 0 until computed
  // The kept rows' storage, lent to one side (Side::keeps).
  I* kept_at = nullptr;
  I* kept_levels = nullptr;
  double* kept_universal = nullptr;
  I* pool_level = nullptr;
  double* pool_radius = nullptr;
  I* pool_within = nullptr;
  std::size_t arrays = 0;  // carved, for the bound's padding
  bool ok = true;
};

std::size_t table_size_for(std::uint32_t n) {
  std::size_t size = 1;
  while (size < 2 * std::size_t(n)) size <<= 1;
  return size;
}

template <class T, class W>
T* take(Arena& arena, W& w, std::size_t count, bool zero = false) {
  ++w.arrays;
  T* p = zero ? arena.alloc_array<T>(count) : arena.alloc_array_uninit<T>(count);
  if (p == nullptr) w.ok = false;
  return p;
}

// What lives through the whole run.
template <class I>
void carve_run(Arena& arena, std::uint32_t n, Work<I>& w) {
  for (Side<I>* s : {&w.a, &w.p}) {
    s->coords = take<const double*>(arena, w, n);
    s->span = take<Span>(arena, w, n);
    s->flag = take<std::uint8_t>(arena, w, n);
    s->weight = take<I>(arena, w, n);
    s->bucket = take<I>(arena, w, n);
    s->members = take<I>(arena, w, n);
    s->first = take<I>(arena, w, std::size_t(n) + 1);
  }
  w.group_a = take<I>(arena, w, n);
  w.group_p = take<I>(arena, w, n);
  w.weight = take<I>(arena, w, n);
  w.seed = take<I>(arena, w, n);
  w.ap = take<I>(arena, w, n);
  w.ap_members = take<I>(arena, w, n);
  w.ap_first = take<I>(arena, w, std::size_t(n) + 1);
  w.order = take<I>(arena, w, n);
  w.score = take<double>(arena, w, n);
  w.group_of_candidate = take<I>(arena, w, n);
  w.absorbed = take<std::uint8_t>(arena, w, n);
}

// The hash table of the first grouping pass, candidates into groups.
template <class I>
void carve_groups(Arena& arena, std::uint32_t n, Work<I>& w) {
  w.group_table_size = table_size_for(n);
  w.group_table = take<std::uint32_t>(arena, w, w.group_table_size, true);
}

// The hash tables of the second, groups into classes and buckets: sized by
// the groups the first pass found.
template <class I>
void carve_classes(Arena& arena, std::uint32_t groups, Work<I>& w) {
  w.table_size = table_size_for(groups);
  w.a.class_table = take<std::uint32_t>(arena, w, w.table_size, true);
  w.a.bucket_table = take<std::uint32_t>(arena, w, w.table_size, true);
  w.p.class_table = take<std::uint32_t>(arena, w, w.table_size, true);
  w.p.bucket_table = take<std::uint32_t>(arena, w, w.table_size, true);
  w.ap_table = take<std::uint32_t>(arena, w, w.table_size, true);
}

// The search's working rows.
template <class I>
void carve_search(Arena& arena, std::uint32_t n, Work<I>& w) {
  for (Side<I>* s : {&w.a, &w.p}) {
    s->level = take<I>(arena, w, n);
    s->radius = take<double>(arena, w, n);
    s->within = take<I>(arena, w, n);
  }
  w.nearest = take<Near>(arena, w, n);
  w.p_start = take<I>(arena, w, std::size_t(n) + 1);
  w.sweep_level = take<I>(arena, w, n);
  w.sweep_weight = take<I>(arena, w, n);
  w.count = take<I>(arena, w, n);
  w.cache = take<ScoreSlot>(arena, w, kScoreCacheMax);
  w.entropy = take<float>(arena, w, std::size_t(n) + 1);
  // One side's rows are kept (the other's are computed once per class).
  w.kept_at = take<I>(arena, w, n);
  w.kept_levels = take<I>(arena, w, n);
  w.kept_universal = take<double>(arena, w, n);
  w.pool_level = take<I>(arena, w, n);
  w.pool_radius = take<double>(arena, w, n);
  w.pool_within = take<I>(arena, w, n);
}

template <class I>
std::size_t scratch_bytes_for(std::uint32_t capacity) {
  Arena measure = Arena::measuring();
  Work<I> w;
  carve_run(measure, capacity, w);
  const Arena::Mark mark = measure.mark();
  carve_groups(measure, capacity, w);
  measure.release(mark);
  carve_classes(measure, capacity, w);
  measure.release(mark);
  carve_search(measure, capacity, w);
  // The real arena may start anywhere: each array may need a full padding.
  return measure.high_water() + w.arrays * alignof(std::max_align_t);
}

// ---------------------------------------------------------------- grouping

std::uint64_t finish(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  return h ^ (h >> 33);
}

std::uint64_t hash_key(bool flag, Span span) {
  return span * 0x9E3779B97F4A7C15ull + (flag ? 0x632BE59BD9B4E019ull : 0);
}

// Hashes the raw bits of the coordinates (rotated, so that the sign and
// exponent take part in the multiplications).
std::uint64_t hash_bits(std::uint64_t h, const double* x, std::uint32_t dims) {
  for (std::uint32_t i = 0; i < dims; ++i) {
    std::uint64_t b;
    std::memcpy(&b, x + i, sizeof b);
    h = (h ^ ((b >> 20) | (b << 44))) * 0xBF58476D1CE4E5B9ull;
  }
  return h;
}

bool same_bits(const double* x, const double* y, std::uint32_t dims) {
  return std::memcmp(x, y, sizeof(double) * dims) == 0;
}

// The group of candidate x, made when new: candidates whose flag, spans
// and coordinate bits are identical.  Distances are computed from those
// bits alone, so the members of a group have identical distances to
// everything (and to each other 0, or NaN when no finite radius exists).
// Values that compare equal with different bits (+0 and -0) only split a
// group in two, which the search treats like any two groups at distance 0:
// both seed with the same result, the older one wins, and absorbs the
// other.  While grouping, the group's prototype is kept in the class
// arrays, at the group's index.
template <class I>
std::uint32_t group_of(Work<I>& w, const CandidateRef& x) {
  const std::uint32_t ad = w.a.dims, pd = w.p.dims;
  const std::size_t mask = w.group_table_size - 1;
  std::uint64_t h = hash_key(x.perception_first, x.a_span) ^ (x.p_span * 0xD6E8FEB86659FD93ull);
  h = hash_bits(hash_bits(h, x.a, ad), x.p, pd);
  std::size_t slot = std::size_t(finish(h)) & mask;
  for (;;) {
    const std::uint32_t e = w.group_table[slot];
    if (e == 0) break;
    const std::uint32_t g = e - 1;
    if (w.a.span[g] == x.a_span && w.p.span[g] == x.p_span &&
        (w.a.flag[g] != 0) == x.perception_first && same_bits(w.a.coords[g], x.a, ad) &&
        same_bits(w.p.coords[g], x.p, pd))
      return g;
    slot = (slot + 1) & mask;
  }
  const std::uint32_t g = w.groups++;
  w.group_table[slot] = g + 1;
  for (Side<I>* s : {&w.a, &w.p}) s->flag[g] = x.perception_first ? 1 : 0;
  w.a.coords[g] = x.a;
  w.a.span[g] = x.a_span;
  w.p.coords[g] = x.p;
  w.p.span[g] = x.p_span;
  w.weight[g] = 0;
  w.seed[g] = narrow<I>(kNoneOf<I>);
  return g;
}

// The bucket of (flag, span) on side s, made when new; `rep` is a class
// of that bucket (bucket representatives live in s.first while grouping).
template <class I>
std::uint32_t bucket_of(Side<I>& s, std::size_t mask, std::uint32_t rep) {
  const bool flag = s.flag[rep] != 0;
  const Span span = s.span[rep];
  std::size_t slot = std::size_t(finish(hash_key(flag, span))) & mask;
  for (;;) {
    const std::uint32_t e = s.bucket_table[slot];
    if (e == 0) {
      s.bucket_table[slot] = ++s.buckets;
      s.first[s.buckets - 1] = narrow<I>(rep);
      return s.buckets - 1;
    }
    const std::uint32_t other = s.first[e - 1];
    if (s.span[other] == span && (s.flag[other] != 0) == flag) return e - 1;
    slot = (slot + 1) & mask;
  }
}

// The class of group g's value on side s, made when new.  Groups are
// visited in order and a class is never numbered above the group that
// makes it, so the class arrays are compacted in place: entry g still
// holds group g's value when it is read here.
template <class I>
std::uint32_t class_of(Side<I>& s, std::size_t mask, std::uint32_t g) {
  const bool flag = s.flag[g] != 0;
  const Span span = s.span[g];
  const double* x = s.coords[g];
  std::size_t slot = std::size_t(finish(hash_bits(hash_key(flag, span), x, s.dims))) & mask;
  for (;;) {
    const std::uint32_t e = s.class_table[slot];
    if (e == 0) {
      const std::uint32_t c = s.classes++;
      s.class_table[slot] = c + 1;
      s.coords[c] = x;
      s.span[c] = span;
      s.flag[c] = flag ? 1 : 0;
      s.weight[c] = 0;
      s.bucket[c] = narrow<I>(bucket_of(s, mask, c));
      return c;
    }
    const std::uint32_t c = e - 1;
    if (s.span[c] == span && (s.flag[c] != 0) == flag && same_bits(s.coords[c], x, s.dims))
      return c;
    slot = (slot + 1) & mask;
  }
}

// The AP-bucket of group g (by the buckets of its classes), made when new;
// representatives live in w.ap_first while grouping.
template <class I>
std::uint32_t ap_bucket_of(Work<I>& w, std::size_t mask, std::uint32_t g) {
  const std::uint32_t ba = w.a.bucket[w.group_a[g]], bp = w.p.bucket[w.group_p[g]];
  std::size_t slot = std::size_t(finish((std::uint64_t(ba) << 32) | bp)) & mask;
  for (;;) {
    const std::uint32_t e = w.ap_table[slot];
    if (e == 0) {
      w.ap_table[slot] = ++w.ap_buckets;
      w.ap_first[w.ap_buckets - 1] = narrow<I>(g);
      return w.ap_buckets - 1;
    }
    const std::uint32_t other = w.ap_first[e - 1];
    if (w.a.bucket[w.group_a[other]] == ba && w.p.bucket[w.group_p[other]] == bp) return e - 1;
    slot = (slot + 1) & mask;
  }
}

// Lists items 0..count-1 by their key key[i] < keys (stable): out gets the
// items, start[k] the first of key k (keys + 1 entries).
template <class I>
void counting_sort(const I* key, std::uint32_t count, std::uint32_t keys, I* start, I* out) {
  for (std::uint32_t k = 0; k <= keys; ++k) start[k] = 0;
  for (std::uint32_t i = 0; i < count; ++i) start[key[i] + 1] = narrow<I>(start[key[i] + 1] + 1u);
  for (std::uint32_t k = 0; k < keys; ++k) start[k + 1] = narrow<I>(start[k + 1] + start[k]);
  for (std::uint32_t i = 0; i < count; ++i) {
    out[start[key[i]]] = narrow<I>(i);
    start[key[i]] = narrow<I>(start[key[i]] + 1u);
  }
  // start[k] now holds the end of key k: shift back.
  for (std::uint32_t k = keys; k-- > 1;) start[k] = start[k - 1];
  if (keys > 0) start[0] = 0;
}

// First pass: the candidates into groups.
template <class I>
void group_candidates(const Mtm& mtm, Work<I>& w) {
  for (std::uint32_t j = 0; j < w.n; ++j) {
    const CandidateRef x = mtm.at(j);
    const std::uint32_t g = group_of(w, x);
    w.weight[g] = narrow<I>(w.weight[g] + 1u);
    if (w.seed[g] == kNoneOf<I> && !x.absorbed) w.seed[g] = narrow<I>(j);
    w.group_of_candidate[j] = narrow<I>(g);
    w.absorbed[j] = x.absorbed ? 1 : 0;
  }
}

// Second pass: the groups into classes, buckets and AP-buckets, and the
// members of each listed.
template <class I>
void classify_groups(Work<I>& w) {
  const std::size_t mask = w.table_size - 1;
  for (std::uint32_t g = 0; g < w.groups; ++g) {
    const std::uint32_t ca = class_of(w.a, mask, g), cp = class_of(w.p, mask, g);
    w.group_a[g] = narrow<I>(ca);
    w.group_p[g] = narrow<I>(cp);
    w.a.weight[ca] = narrow<I>(w.a.weight[ca] + w.weight[g]);
    w.p.weight[cp] = narrow<I>(w.p.weight[cp] + w.weight[g]);
    w.ap[g] = narrow<I>(ap_bucket_of(w, mask, g));
  }
  // The representatives are no longer needed.
  counting_sort(w.a.bucket, w.a.classes, w.a.buckets, w.a.first, w.a.members);
  counting_sort(w.p.bucket, w.p.classes, w.p.buckets, w.p.first, w.p.members);
  counting_sort(w.ap, w.groups, w.ap_buckets, w.ap_first, w.ap_members);
}

// ---------------------------------------------------------------- search

// mi_score(n11, n1x, nx1, n), through the cache.
template <class I>
double cached_score(Work<I>& w, std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1,
                    const MiParams& params) {
  const std::uint32_t n = w.n;
  // Not positively associated: mi_score's answer, without a call.
  if (std::uint64_t(n11) * n <= std::uint64_t(n1x) * nx1) return -kInf;
  if (w.cache_size == 0) return mi_score(n11, n1x, nx1, n, params);
  const std::uint64_t key =
      std::uint64_t(n11) | std::uint64_t(n1x) << 21 | std::uint64_t(nx1) << 42;
  ScoreSlot& slot = w.cache[std::size_t(finish(key)) & (w.cache_size - 1)];
  if (slot.key == key) return slot.score;
  slot = ScoreSlot{key, mi_score(n11, n1x, nx1, n, params)};
  return slot.score;
}

// Makes class c's row current on side s: its levels (the distinct finite
// distances to the classes of its bucket, ascending), every class's level,
// and the candidates within each radius.
template <class I>
void compute_row(Side<I>& s, const SideSpace& space, std::uint32_t c, Near* nearest,
                 bool universal = false) {
  if (s.row == c) return;
  s.row = c;
  const std::uint32_t b = s.bucket[c];
  const std::uint32_t begin = s.first[b], size = s.first[b + 1] - begin;
  if (s.keeps && s.kept_at[c] != kNoneOf<I>) {
    const std::uint32_t at = s.kept_at[c];
    for (std::uint32_t i = 0; i < size; ++i) s.level[s.members[begin + i]] = s.pool_level[at + i];
    s.levels = s.kept_levels[c];
    for (std::uint32_t k = 0; k < s.levels; ++k) {
      s.radius[k] = s.pool_radius[at + k];
      s.within[k] = s.pool_within[at + k];
    }
    s.universal = s.kept_universal[c];
    return;
  }
  // A P-category this wide holds every perceptual state of its span.
  s.universal = universal ? space.farthest_pure_distance(s.span[c], s.coords[c]) : kInf;
  const Span span = s.span[c];
  const double* x = s.coords[c];
  std::uint32_t m = 0;
  for (std::uint32_t i = s.first[b]; i < s.first[b + 1]; ++i) {
    const std::uint32_t other = s.members[i];
    const double d = space.distance(span, x, s.coords[other]);
    if (!std::isfinite(d)) {
      s.level[other] = narrow<I>(kNoneOf<I>);
      continue;
    }
    nearest[m++] = Near{d, other};
  }
  std::sort(nearest, nearest + m,
            [](const Near& u, const Near& v) { return u.distance < v.distance; });
  std::uint32_t levels = 0, within = 0;
  for (std::uint32_t i = 0; i < m; ++i) {
    if (levels == 0 || nearest[i].distance != s.radius[levels - 1])
      s.radius[levels++] = nearest[i].distance;
    within += s.weight[nearest[i].cls];
    s.within[levels - 1] = narrow<I>(within);
    s.level[nearest[i].cls] = narrow<I>(levels - 1);
  }
  s.levels = levels;
  if (s.keeps && size <= s.pool_size - s.pool_used) {
    // Keep it: levels <= size, so the radii fit beside the members' levels.
    const std::uint32_t at = s.pool_used;
    s.pool_used += size;
    for (std::uint32_t i = 0; i < size; ++i) s.pool_level[at + i] = s.level[s.members[begin + i]];
    for (std::uint32_t k = 0; k < levels; ++k) {
      s.pool_radius[at + k] = s.radius[k];
      s.pool_within[at + k] = s.within[k];
    }
    s.kept_at[c] = narrow<I>(at);
    s.kept_levels[c] = narrow<I>(levels);
    s.kept_universal[c] = s.universal;
  }
}

// The bound of the header comment: no table of a seed whose AP-bucket
// holds `most` candidates scores above it.  +infinity when kappa is
// outside the proof's range.
double seed_bound(std::uint32_t most, std::uint32_t n, const MiParams& params) {
  if (!(params.kappa >= 0.0) || !std::isfinite(params.kappa)) return kInf;
  const double lambda = params.smoothing == COIL_SMOOTHING_SUPPORT
                            ? double(most) / (double(most) + params.kappa)
                            : double(n) / (double(n) + params.kappa);
  if (!(lambda >= 0.0 && lambda <= 1.0)) return kInf;
  if (params.measure == COIL_MI_NORMALISED_MIN) return lambda;
  double c = double(most) / double(n);
  if (c > 0.5) c = 0.5;
  const double h = c > 0.0 ? -c * std::log2(c) - (1.0 - c) * std::log2(1.0 - c) : 0.0;
  return lambda * h;
}

// False when seed_bound cannot fall below the threshold, without its
// logarithms: h(c) >= 2c on [0, 1/2] (h is concave, h(0) = 0, h(1/2) = 1),
// so in bits the bound is at least lambda 2 min(W/N, 1/2); the
// uncertainty coefficient's bound is lambda itself.
bool may_prune_seed(std::uint32_t most, std::uint32_t n, const MiParams& params) {
  if (params.measure == COIL_MI_NORMALISED_MIN) return true;
  const double lambda = params.smoothing == COIL_SMOOTHING_SUPPORT
                            ? double(most) / (double(most) + params.kappa)
                            : double(n) / (double(n) + params.kappa);
  double c = double(most) / double(n);
  if (c > 0.5) c = 0.5;
  return !(lambda * 2.0 * c * (1.0 - 1e-9) > params.threshold + kBoundMargin);
}

// h(k / N) as mi_score computes a margin's entropy, kept as a float
// rounded down (a smaller entropy only weakens the bound it divides).
template <class I>
double margin_entropy(Work<I>& w, std::uint32_t k) {
  float& kept = w.entropy[k];
  if (kept < 0.0f) {
    const double total = double(w.n);
    const double p1 = double(k) / total, p0 = double(w.n - k) / total;
    double h = 0.0;
    if (p1 > 0.0) h -= p1 * std::log2(p1);
    if (p0 > 0.0) h -= p0 * std::log2(p0);
    float f = static_cast<float>(h);
    if (double(f) > h) f = std::nextafter(f, 0.0f);
    kept = f;
  }
  return double(kept);
}

// False only when the positively associated table (n11, n1x, nx1) cannot
// score `limit` / ln 2 or more, limit = (floor - margin) ln 2: a cheap test
// before the logarithms.  The bound: KL(P || Q) <= ln(1 + chi^2(P || Q))
// (Jensen: E_P[ln(P/Q)] <= ln E_P[P/Q] = ln sum P^2/Q), and the smoothed
// joint J = lambda P + (1 - lambda) Q has chi^2(J || Q) = lambda^2
// chi^2(P || Q), since J - Q = lambda (P - Q).  In a 2x2 table every cell
// of P - Q is +-(c - ab), so chi^2 = phi^2 = (c - ab)^2 / (a(1-a)b(1-b)),
// i.e. d^2 / (n1x (N - n1x) nx1 (N - nx1)) with d = n11 N - n1x nx1.  So
// the score in bits is at most log2(1 + lambda^2 phi^2) <= lambda^2 phi^2
// / ln 2, and the uncertainty coefficient at most that divided by
// min(h(a), h(b)).
template <class I>
bool table_may_reach(Work<I>& w, std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1,
                     double limit, const MiParams& params) {
  const std::uint32_t n = w.n;
  const double d = double(std::uint64_t(n11) * n - std::uint64_t(n1x) * nx1);
  double lambda2 = w.lambda2;
  if (params.smoothing == COIL_SMOOTHING_SUPPORT) {
    const double lambda = double(n11) / (double(n11) + params.kappa);
    lambda2 = lambda * lambda;
  }
  const double lhs = lambda2 * d * d;
  double rhs = limit * (double(n1x) * double(n - n1x)) * (double(nx1) * double(n - nx1));
  if (lhs >= rhs) return true;
  if (!w.uncertainty) return false;
  const double ha = margin_entropy(w, n1x), hp = margin_entropy(w, nx1);
  return lhs >= rhs * (ha < hp ? ha : hp);
}

struct Best {
  double score;
  std::uint32_t level_a, level_p;
};

// The best (r_a, r_p) of the seed of group g, by (r_p asc, r_a asc) with
// strict >, exactly as the literal loops would find it.  Leaves the rows
// of g's classes current.
template <class I>
Best best_of_seed(Work<I>& w, const SideSpace& a, const SideSpace& p, const MiParams& params,
                  std::uint32_t g) {
  constexpr std::uint32_t none = kNoneOf<I>;
  compute_row(w.a, a, w.group_a[g], w.nearest);
  compute_row(w.p, p, w.group_p[g], w.nearest, params.skip_universal_categories);
  const Side<I>& sa = w.a;
  const Side<I>& sp = w.p;
  const std::uint32_t levels_a = sa.levels, levels_p = sp.levels;
  Best best{-kInf, 0, 0};
  if (levels_a == 0 || levels_p == 0) return best;

  // The groups inside both sides' buckets, by P-level.
  I* start = w.p_start;
  for (std::uint32_t k = 0; k <= levels_p; ++k) start[k] = 0;
  const std::uint32_t bucket = w.ap[g];
  const std::uint32_t begin = w.ap_first[bucket], end = w.ap_first[bucket + 1];
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t h = w.ap_members[i];
    const std::uint32_t la = sa.level[w.group_a[h]], lp = sp.level[w.group_p[h]];
    if (la != none && lp != none) start[lp + 1] = narrow<I>(start[lp + 1] + 1u);
  }
  for (std::uint32_t k = 0; k < levels_p; ++k) start[k + 1] = narrow<I>(start[k + 1] + start[k]);
  for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t h = w.ap_members[i];
    const std::uint32_t la = sa.level[w.group_a[h]], lp = sp.level[w.group_p[h]];
    if (la == none || lp == none) continue;
    const std::uint32_t at = start[lp];
    start[lp] = narrow<I>(at + 1);
    w.sweep_level[at] = narrow<I>(la);
    w.sweep_weight[at] = w.weight[h];
  }
  for (std::uint32_t k = levels_p; k-- > 1;) start[k] = start[k - 1];
  start[0] = 0;

  for (std::uint32_t k = 0; k < levels_a; ++k) w.count[k] = 0;
  std::uint32_t lowest = levels_a;  // counts below this A-level are zero
  std::uint32_t inside = 0;         // candidates of the AP-bucket inside the P-category
  const std::uint32_t n = w.n;
  const double universal = sp.universal;
  // The floor: what a table must reach to matter (the threshold, then the
  // best so far), less the bound's margin, times ln 2.
  double floor = params.threshold;
  double limit = (floor - kBoundMargin) * kLn2;
  for (std::uint32_t kp = 0; kp < levels_p && sp.radius[kp] < universal; ++kp) {
    // Grow the P-category to the next radius.
    for (std::uint32_t i = start[kp]; i < start[kp + 1]; ++i) {
      const std::uint32_t level = w.sweep_level[i];
      w.count[level] = narrow<I>(w.count[level] + w.sweep_weight[i]);
      inside += w.sweep_weight[i];
      if (level < lowest) lowest = level;
    }
    const std::uint32_t nx1 = sp.within[kp];
    std::uint32_t n11 = 0;
    for (std::uint32_t k = lowest; k < levels_a; ++k) {
      n11 += w.count[k];
      const std::uint32_t n1x = sa.within[k];
      // n11 <= inside from here on while n1x only grows: no larger r_a is
      // positively associated (and mi_score would say -infinity).
      if (std::uint64_t(inside) * n <= std::uint64_t(n1x) * nx1) break;
      if (std::uint64_t(n11) * n <= std::uint64_t(n1x) * nx1) continue;  // -infinity
      // A table that cannot reach the floor cannot be the best (strict >),
      // nor matter when the best stays below the threshold.
      if (w.prune && !table_may_reach(w, n11, n1x, nx1, limit, params)) continue;
      const double score = cached_score(w, n11, n1x, nx1, params);
      if (score > best.score) {
        best = Best{score, k, kp};
        if (w.prune && score > floor) {
          floor = score;
          limit = (floor - kBoundMargin) * kLn2;
        }
      }
    }
  }
  return best;
}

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

// Orders the seeding groups so that the side whose rows cost more is
// computed once per class: by that side's class (stable, so by group
// within a class).  Returns the number of seeding groups.
template <class I>
std::uint32_t order_seeds(Work<I>& w, const SideSpace& a, const SideSpace& p) {
  std::uint32_t seeds = 0;
  for (std::uint32_t g = 0; g < w.groups; ++g)
    if (w.seed[g] != kNoneOf<I>) w.order[seeds++] = narrow<I>(g);
  if (seeds < 2) return seeds;
  // Cost of the rows when seeds run by A-class (A-rows once per class,
  // P-rows once per seed) and the other way round.
  std::uint64_t a_once = 0, p_once = 0, a_each = 0, p_each = 0;
  I* seen_a = w.a.level;  // free until the search starts
  I* seen_p = w.p.level;
  for (std::uint32_t c = 0; c < w.a.classes; ++c) seen_a[c] = 0;
  for (std::uint32_t c = 0; c < w.p.classes; ++c) seen_p[c] = 0;
  for (std::uint32_t i = 0; i < seeds; ++i) {
    const std::uint32_t g = w.order[i];
    const std::uint32_t ca = w.group_a[g], cp = w.group_p[g];
    const std::uint32_t ba = w.a.bucket[ca], bp = w.p.bucket[cp];
    const std::uint64_t row_a =
        std::uint64_t(w.a.first[ba + 1] - w.a.first[ba]) * distance_cost(a, w.a.span[ca]);
    const std::uint64_t row_p =
        std::uint64_t(w.p.first[bp + 1] - w.p.first[bp]) * distance_cost(p, w.p.span[cp]);
    a_each += row_a;
    p_each += row_p;
    if (!seen_a[ca]) a_once += row_a, seen_a[ca] = 1;
    if (!seen_p[cp]) p_once += row_p, seen_p[cp] = 1;
  }
  const bool by_a = a_once + p_each <= p_once + a_each;
  // The other side's rows recur from seed to seed: keep them.
  Side<I>& inner = by_a ? w.p : w.a;
  inner.keeps = true;
  inner.pool_used = 0;
  inner.pool_size = w.n;
  inner.kept_at = w.kept_at;
  inner.kept_levels = w.kept_levels;
  inner.kept_universal = w.kept_universal;
  inner.pool_level = w.pool_level;
  inner.pool_radius = w.pool_radius;
  inner.pool_within = w.pool_within;
  for (std::uint32_t c = 0; c < inner.classes; ++c) inner.kept_at[c] = narrow<I>(kNoneOf<I>);
  const Side<I>& outer = by_a ? w.a : w.p;
  const I* outer_of = by_a ? w.group_a : w.group_p;
  // Stable counting sort of the seeds by outer class, through the (still
  // free) sweep arrays.
  I* key = w.sweep_level;
  I* sorted = w.sweep_weight;
  for (std::uint32_t i = 0; i < seeds; ++i) key[i] = outer_of[w.order[i]];
  counting_sort(key, seeds, outer.classes, w.p_start, sorted);
  for (std::uint32_t i = 0; i < seeds; ++i) key[i] = w.order[sorted[i]];
  for (std::uint32_t i = 0; i < seeds; ++i) w.order[i] = key[i];
  return seeds;
}

// Marks the seed of group g and every candidate inside both spheres of
// `best` absorbed; returns how many were newly absorbed (the item's
// support).  g's rows must be current.  A candidate is inside both spheres
// exactly when it shares g's AP-bucket (otherwise one distance is
// infinite) and its classes lie at levels <= the chosen ones: its
// coordinates are its group's bits, so its distances are those of the row,
// and d <= radius[k] holds exactly for the distances ranked <= k.
template <class I>
std::uint32_t absorb(Mtm& mtm, Work<I>& w, std::uint32_t g, const Best& best) {
  const std::uint32_t seed = w.seed[g];
  const std::uint32_t bucket = w.ap[g];
  std::uint32_t absorbed = 0;
  for (std::uint32_t j = 0; j < w.n; ++j) {
    if (w.absorbed[j]) continue;
    const std::uint32_t h = w.group_of_candidate[j];
    if (j == seed || (w.ap[h] == bucket && w.a.level[w.group_a[h]] <= best.level_a &&
                      w.p.level[w.group_p[h]] <= best.level_p)) {
      w.absorbed[j] = 1;
      mtm.mark_absorbed(j);
      ++absorbed;
    }
  }
  return absorbed;
}

template <class I>
std::uint32_t run(Mtm& mtm, const SideSpace& a, const SideSpace& p, const MiParams& params,
                  Arena& scratch, NewItem* out, std::uint32_t out_capacity) {
  const std::uint32_t n = mtm.size();
  const Arena::Mark mark = scratch.mark();
  Work<I> w;
  w.n = n;
  w.a.dims = mtm.a_dims();
  w.p.dims = mtm.p_dims();
  carve_run(scratch, n, w);
  const Arena::Mark grouping = scratch.mark();
  carve_groups(scratch, n, w);
  if (!w.ok) {
    scratch.release(mark);
    return 0;
  }
  group_candidates(mtm, w);
  scratch.release(grouping);
  carve_classes(scratch, w.groups, w);
  if (!w.ok) {
    scratch.release(mark);
    return 0;
  }
  classify_groups(w);
  scratch.release(grouping);
  carve_search(scratch, n, w);
  if (!w.ok) {
    scratch.release(mark);
    return 0;
  }
  if (n < kPackLimit) {
    // Room for the tables a run is likely to meet, cleared.
    w.cache_size = 16;
    while (w.cache_size < kScoreCacheMax && w.cache_size < 4 * std::size_t(w.groups))
      w.cache_size <<= 1;
    std::memset(w.cache, 0, w.cache_size * sizeof(ScoreSlot));
  }

  // The bounds hold for smoothing weights lambda in [0, 1], i.e. kappa >= 0.
  w.prune = params.kappa >= 0.0 && std::isfinite(params.kappa) && !std::isnan(params.threshold);
  w.uncertainty = params.measure == COIL_MI_NORMALISED_MIN;
  const double lambda = double(n) / (double(n) + params.kappa);
  w.lambda2 = lambda * lambda;
  if (w.prune && w.uncertainty)
    for (std::uint32_t k = 0; k <= n; ++k) w.entropy[k] = -1.0f;

  // Every seed's best; only those that clear the threshold are ranked.
  const std::uint32_t seeds = order_seeds(w, a, p);
  std::uint32_t ranked = 0;
  for (std::uint32_t i = 0; i < seeds; ++i) {
    const std::uint32_t g = w.order[i];
    std::uint32_t most = 0;  // candidates in g's AP-bucket
    for (std::uint32_t k = w.ap_first[w.ap[g]]; k < w.ap_first[w.ap[g] + 1]; ++k)
      most += w.weight[w.ap_members[k]];
    if (may_prune_seed(most, n, params) &&
        seed_bound(most, n, params) + kBoundMargin < params.threshold)
      continue;
    const double score = best_of_seed(w, a, p, params, g).score;
    // found (> -infinity) and clearing the threshold
    if (score > -kInf && score >= params.threshold) {
      w.score[g] = score;
      w.order[ranked++] = narrow<I>(g);  // ranked <= i: overwrites only what was searched
    }
  }
  const double* score = w.score;
  const I* seed_of = w.seed;
  std::sort(w.order, w.order + ranked, [score, seed_of](I x, I y) {
    if (score[x] != score[y]) return score[x] > score[y];
    return seed_of[x] < seed_of[y];
  });

  std::uint32_t made = 0;
  for (std::uint32_t r = 0; r < ranked && made < out_capacity; ++r) {
    const std::uint32_t g = w.order[r];
    const std::uint32_t seed = w.seed[g];
    if (w.absorbed[seed]) continue;
    // Its radii: the same search again (rows and counts do not depend on
    // what is absorbed), so the same configuration.
    const Best best = best_of_seed(w, a, p, params, g);
    NewItem& item = out[made++];
    item = NewItem{seed, w.a.radius[best.level_a],   w.p.radius[best.level_p], best.score,
                   0,    w.a.flag[w.group_a[g]] != 0};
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
