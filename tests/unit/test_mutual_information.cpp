// Mutual-information filtering (DESIGN.md step 5): the score of a 2x2
// table, the candidate distances, a hand-worked search, and the fast search
// against the literal oracle on many random MTMs.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "coil/coil.h"
#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*
#include "mi_oracle.hpp"
#include "model/space.hpp"
#include "mutual_information/filter.hpp"
#include "mutual_information/mtm.hpp"
#include "support/arena.hpp"
#include "support/rng.hpp"

// Last: CMocka defines macros (fail, ...) that clash with the C++ library.
// Its header declares C functions without extern "C".
extern "C" {
#include "cmocka_all.h"
}

using namespace coil;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using oracle::params_of;

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// ---------------------------------------------------------------- mi_score

// The table n = 10, n11 = 4, n1x = 5, nx1 = 4, i.e.
//
//            p=1  p=0
//     a=1     4    1  | 5
//     a=0     0    5  | 5
//             4    6    10
//
// Margins P(a=1) = 0.5, P(p=1) = 0.4; independence q = P(a)P(p):
// q11 = 0.2, q10 = 0.3, q01 = 0.2, q00 = 0.3.
//
// Global smoothing, kappa = 10: lambda = 10 / 20 = 0.5, joint
// j = 0.5 * (0.4, 0.1, 0, 0.5) + 0.5 * (0.2, 0.3, 0.2, 0.3) = (0.3, 0.2, 0.1, 0.4):
// I = 0.3 log2(1.5) + 0.2 log2(2/3) + 0.1 log2(0.5) + 0.4 log2(4/3)
//   = 0.17548875 - 0.11699250 - 0.1 + 0.16601500 = 0.12451125 bits.
void test_score_global(void**) {
  const double i = mi_score(4, 5, 4, 10, params_of(10.0, COIL_SMOOTHING_GLOBAL, COIL_MI_BITS));
  assert_true(std::fabs(i - 0.12451124978365331) < 1e-12);
}

// Support smoothing, kappa = 12: lambda = n11 / (n11 + 12) = 4 / 16 = 0.25,
// j = 0.25 * (0.4, 0.1, 0, 0.5) + 0.75 * (0.2, 0.3, 0.2, 0.3)
//   = (0.25, 0.25, 0.15, 0.35):
// I = 0.25 log2(1.25) + 0.25 log2(5/6) + 0.15 log2(0.75) + 0.35 log2(7/6)
//   = 0.08048202 - 0.06575860 - 0.06225562 + 0.07783735 = 0.03030514 bits.
void test_score_support(void**) {
  const double i = mi_score(4, 5, 4, 10, params_of(12.0, COIL_SMOOTHING_SUPPORT, COIL_MI_BITS));
  assert_true(std::fabs(i - 0.030305144839322375) < 1e-12);
  // kappa = 4 gives lambda = 4 / 8 = 0.5 again: the global value above.
  const double same = mi_score(4, 5, 4, 10, params_of(4.0, COIL_SMOOTHING_SUPPORT, COIL_MI_BITS));
  assert_true(std::fabs(same - 0.12451124978365331) < 1e-12);
}

// Unsmoothed (kappa = 0, lambda = 1): the empty cell n01 = 0 contributes
// 0 log 0 = 0:
// I = 0.4 log2(0.4/0.2) + 0.1 log2(0.1/0.3) + 0 + 0.5 log2(0.5/0.3)
//   = 0.4 - 0.15849625 + 0.36848280 = 0.60998655 bits.
void test_score_unsmoothed(void**) {
  for (int smoothing : {COIL_SMOOTHING_GLOBAL, COIL_SMOOTHING_SUPPORT}) {
    const double i = mi_score(4, 5, 4, 10, params_of(0.0, smoothing, COIL_MI_BITS));
    assert_true(std::fabs(i - 0.6099865470109875) < 1e-12);
  }
  // A perfect association of half the candidates is one bit.
  assert_true(std::fabs(mi_score(3, 3, 3, 6, params_of(0.0, 0, COIL_MI_BITS)) - 1.0) < 1e-12);
}

// I normalised by the smaller entropy, global-smoothing table: H(A) = h(0.5) = 1,
// H(P) = h(0.4) = 0.4 log2(2.5) + 0.6 log2(5/3) = 0.97095059, so
// U = 0.12451125 / 0.97095059 = 0.12823644.  With support smoothing
// (kappa = 12): 0.03030514 / 0.97095059 = 0.03121183.
void test_score_normalised_min(void**) {
  const double u =
      mi_score(4, 5, 4, 10, params_of(10.0, COIL_SMOOTHING_GLOBAL, COIL_MI_NORMALISED_MIN));
  assert_true(std::fabs(u - 0.128236442198776) < 1e-12);
  const double v =
      mi_score(4, 5, 4, 10, params_of(12.0, COIL_SMOOTHING_SUPPORT, COIL_MI_NORMALISED_MIN));
  assert_true(std::fabs(v - 0.03121182994521278) < 1e-12);
  // A perfect association has U = 1 whatever the margins.
  const double w = mi_score(2, 2, 2, 6, params_of(0.0, 0, COIL_MI_NORMALISED_MIN));
  assert_true(std::fabs(w - 1.0) < 1e-12);
}

// Independence (n11 n = n1x nx1) and avoidance score -infinity, as do empty
// and full margins, an empty MTM and impossible tables.
void test_score_not_positive(void**) {
  for (int measure : {COIL_MI_BITS, COIL_MI_NORMALISED_MIN}) {
    for (int smoothing : {COIL_SMOOTHING_GLOBAL, COIL_SMOOTHING_SUPPORT}) {
      const MiParams p = params_of(10.0, smoothing, measure);
      assert_true(mi_score(2, 5, 4, 10, p) == -kInf);   // 20 = 20: independent
      assert_true(mi_score(1, 5, 4, 10, p) == -kInf);   // 10 < 20: avoidance
      assert_true(mi_score(0, 5, 4, 10, p) == -kInf);   // n11 = 0
      assert_true(mi_score(0, 0, 4, 10, p) == -kInf);   // empty A-margin
      assert_true(mi_score(0, 5, 0, 10, p) == -kInf);   // empty P-margin
      assert_true(mi_score(4, 10, 4, 10, p) == -kInf);  // full A-margin: H(A) = 0
      assert_true(mi_score(5, 5, 10, 10, p) == -kInf);  // full P-margin
      assert_true(mi_score(1, 1, 1, 1, p) == -kInf);    // one candidate
      assert_true(mi_score(0, 0, 0, 0, p) == -kInf);    // empty MTM
      assert_true(mi_score(5, 4, 6, 10, p) == -kInf);   // n11 > n1x
      assert_true(mi_score(4, 11, 4, 10, p) == -kInf);  // n1x > n
      assert_true(mi_score(1, 6, 6, 10, p) == -kInf);   // cells sum past n
      assert_true(mi_score(4, 5, 4, 10, p) > 0.0);
    }
  }
}

// ---------------------------------------------------------------- spaces

const double kTurn[] = {-1.0, 0.0, 1.0};
const double kBearing[] = {-1.0, 0.0, 1.0, 100.0};
const double kKind[] = {0.0, 1.0, 2.0};

// A-space: turn (ordinal), strafe (ordinal, weight 2), weapon (nominal, 3
// labels): 5 coordinates.  P-space: bearing (ordinal), affiliation
// (nominal, 3 labels, weight 0.5): 4 coordinates.
struct Spaces {
  ChannelSlot a_slots[3];
  ChannelSlot p_slots[2];
  SideSpace a, p;

  Spaces() {
    // Positions in label units (lowest 0, half range 0.5: label_at is the identity).
    a_slots[0] = ChannelSlot{0, 1, Scale::ordinal, 1.0, 3, kTurn, 1, kTurn, 0.0, 0.5};
    a_slots[1] = ChannelSlot{1, 1, Scale::ordinal, 2.0, 3, kTurn, 1, kTurn, 0.0, 0.5};
    a_slots[2] = ChannelSlot{2, 3, Scale::nominal, 1.0, 3, kKind, 0, kKind, 0.0, 0.5};
    p_slots[0] = ChannelSlot{0, 1, Scale::ordinal, 1.0, 4, kBearing, 3, kBearing, 0.0, 0.5};
    p_slots[1] = ChannelSlot{1, 3, Scale::nominal, 0.5, 3, kKind, 0, kKind, 0.0, 0.5};
    a = SideSpace{3, 5, a_slots};
    p = SideSpace{2, 4, p_slots};
  }
  Spaces(const Spaces&) = delete;
  Spaces& operator=(const Spaces&) = delete;
};

// The hand-worked search: one ordinal channel on each side.
struct TinySpaces {
  ChannelSlot a_slot{0, 1, Scale::ordinal, 1.0, 3, kTurn, 1};
  ChannelSlot p_slot{0, 1, Scale::ordinal, 1.0, 4, kBearing, 3};
  SideSpace a{1, 1, &a_slot};
  SideSpace p{1, 1, &p_slot};
  TinySpaces() = default;
  TinySpaces(const TinySpaces&) = delete;
  TinySpaces& operator=(const TinySpaces&) = delete;
};

struct Record {
  Span a_span;
  Span p_span;
  std::vector<double> a;
  std::vector<double> p;
  bool perception_first;
  bool absorbed;
};

// An MTM in its own heap block.
struct MtmBox {
  std::vector<double> storage;
  Mtm mtm;

  MtmBox(std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims) {
    Arena measure = Arena::measuring();
    Mtm probe;
    probe.init(measure, capacity, a_dims, p_dims);
    storage.resize(measure.used() / sizeof(double) + 8);
    Arena arena(storage.data(), storage.size() * sizeof(double));
    assert_true(mtm.init(arena, capacity, a_dims, p_dims));
  }
  MtmBox(const MtmBox&) = delete;
  MtmBox& operator=(const MtmBox&) = delete;

  // Pushes `junk` throw-away candidates first so the ring wraps, then the
  // records; marks the absorbed ones.
  void fill(const std::vector<Record>& records, std::uint32_t junk) {
    const std::vector<double> za(mtm.a_dims(), 0.0), zp(mtm.p_dims(), 0.0);
    for (std::uint32_t i = 0; i < junk; ++i) mtm.push(1, za.data(), 1, zp.data(), true, true);
    for (const Record& r : records)
      mtm.push(r.a_span, r.a.data(), r.p_span, r.p.data(), r.perception_first, true);
    const std::uint32_t first = mtm.size() - std::uint32_t(records.size());
    for (std::uint32_t i = 0; i < records.size(); ++i)
      if (records[i].absorbed) mtm.mark_absorbed(first + i);
  }
};

// Runs the fast filter with a scratch arena of exactly the promised size,
// starting at an odd offset, and checks that it is released.
std::uint32_t run_fast(Mtm& mtm, const SideSpace& a, const SideSpace& p, const MiParams& params,
                       NewItem* out, std::uint32_t out_capacity) {
  const std::size_t offset = 3;
  const std::size_t bound = mi_filter_scratch_bytes(mtm.capacity());
  std::vector<double> block((offset + bound) / sizeof(double) + 1);
  Arena scratch(block.data(), offset + bound);
  scratch.alloc_bytes(offset, 1);
  const Arena::Mark mark = scratch.mark();
  const std::uint32_t made = mi_filter_run(mtm, a, p, params, scratch, out, out_capacity);
  assert_false(scratch.exhausted());
  assert_true(scratch.used() == mark);
  assert_true(scratch.high_water() <= offset + bound);
  return made;
}

// ---------------------------------------------------------------- distances

void test_candidate_distances(void**) {
  Spaces s;
  // turn 1, strafe 0.5, weapon (1, 0, 0) vs turn -1, strafe 0, weapon (0.5, 0.5, 0).
  const double xa[5] = {1.0, 0.5, 1.0, 0.0, 0.0};
  const double ya[5] = {-1.0, 0.0, 0.5, 0.5, 0.0};
  const double xp[4] = {100.0, 0.0, 0.0, 1.0};
  const double yp[4] = {1.0, 0.0, 1.0, 0.0};
  CandidateRef x{7, 3, xa, xp, true, false};
  CandidateRef y{7, 3, ya, yp, true, true};
  // A: (|1 - -1| + 2 |0.5 - 0| + TV((1,0,0), (0.5,0.5,0)) = 2 + 1 + 0.5) / 3.
  assert_true(std::fabs(candidate_distance_a(s.a, x, y) - 3.5 / 3.0) < 1e-15);
  // P: (|100 - 1| + 0.5 TV((0,0,1), (0,1,0)) = 99 + 0.5) / 2.
  assert_true(std::fabs(candidate_distance_p(s.p, x, y) - 99.5 / 2.0) < 1e-15);
  assert_true(candidate_distance_a(s.a, x, x) == 0.0);
  // Spans differ on one side: that side only is infinite.
  CandidateRef z = y;
  z.a_span = 5;
  assert_true(candidate_distance_a(s.a, x, z) == kInf);
  assert_true(std::fabs(candidate_distance_p(s.p, x, z) - 99.5 / 2.0) < 1e-15);
  z = y;
  z.p_span = 1;
  assert_true(std::fabs(candidate_distance_a(s.a, x, z) - 3.5 / 3.0) < 1e-15);
  assert_true(candidate_distance_p(s.p, x, z) == kInf);
  // Flags differ: both sides are infinite.
  z = y;
  z.perception_first = false;
  assert_true(candidate_distance_a(s.a, x, z) == kInf);
  assert_true(candidate_distance_p(s.p, x, z) == kInf);
}

// ---------------------------------------------------------------- hand-worked search

Record tiny(double a, double p, bool perception_first) {
  return Record{1, 1, {a}, {p}, perception_first, false};
}

// Six Motivation candidates (turn, bearing), kappa = 0, bits:
//   c0 c1 c2: (1, -1)   turn clockwise, item to the left
//   c3 c4:    (-1, 1)   turn anticlockwise, item to the right
//   c5:       (1, 100)  turn clockwise, nothing visible
//
// Seed c0: d_a = 0 to c0 c1 c2 c5, 2 to c3 c4: radii_a {0, 2}.
//          d_p = 0 to c0 c1 c2, 2 to c3 c4, 101 to c5: radii_p {0, 2, 101}.
//   r_p = 0, r_a = 0: A = {0,1,2,5}, P = {0,1,2}: n11 = 3, n1x = 4, nx1 = 3,
//     18 > 12; I = 1/2 log2(3/2) + 1/6 log2(1/2) + 0 + 1/3 log2 2 = 0.45914792.
//   every other pair has a full margin or n11 n <= n1x nx1 (r_p = 2, r_a = 0:
//     3 * 6 = 18 <= 4 * 5): -inf.  Best: 0.45914792 at (0, 0); c1, c2 alike.
// Seed c3: d_a = 0 to c3 c4, 2 to the rest; d_p = 0 to c3 c4, 2 to c0 c1 c2,
//          99 to c5.
//   r_p = 0, r_a = 0: A = P = {3,4}: perfect, I = H(1/3) = 0.91829583.
//   r_p = 2, r_a = 0: n11 = 2, n1x = 2, nx1 = 5: 0.10917034.  Best 0.91829583.
// Seed c5: d_p = 0 to c5, 99 to c3 c4, 101 to c0 c1 c2.
//   r_p = 0, r_a = 0: n11 = 1, n1x = 4, nx1 = 1: 6 > 4, I = 0.10917034.
//
// Threshold 0.3: item 1 is c3 (0.918, radii 0/0, support 2), absorbing c3 c4;
// item 2 is c0 (0.459, support 3; it wins the tie with c1 and c2), absorbing
// c0 c1 c2 but not c5 (d_p = 101); c5 (0.109) stays below the threshold.
void test_hand_worked(void**) {
  TinySpaces s;
  const std::vector<Record> records = {tiny(1, -1, true), tiny(1, -1, true), tiny(1, -1, true),
                                       tiny(-1, 1, true), tiny(-1, 1, true), tiny(1, 100, true)};
  const MiParams params = params_of(0.0, COIL_SMOOTHING_GLOBAL, COIL_MI_BITS, 0.3);
  NewItem items[8];

  MtmBox box(6, 1, 1);
  box.fill(records, 2);  // the ring wraps
  std::uint32_t made = run_fast(box.mtm, s.a, s.p, params, items, 8);
  assert_int_equal(made, 2);
  assert_int_equal(items[0].seed, 3);
  assert_true(items[0].radius_a == 0.0 && items[0].radius_p == 0.0);
  assert_true(std::fabs(items[0].score - 0.9182958340544891) < 1e-12);
  assert_int_equal(items[0].support, 2);
  assert_true(items[0].perception_first);
  assert_int_equal(items[1].seed, 0);
  assert_true(items[1].radius_a == 0.0 && items[1].radius_p == 0.0);
  assert_true(std::fabs(items[1].score - 0.45914791702724467) < 1e-12);
  assert_int_equal(items[1].support, 3);
  for (std::uint32_t j = 0; j < 5; ++j) assert_true(box.mtm.at(j).absorbed);
  assert_false(box.mtm.at(5).absorbed);

  // Threshold 0.1: c5 becomes a third item (support 1, only itself).
  MtmBox low(6, 1, 1);
  low.fill(records, 0);
  made = run_fast(low.mtm, s.a, s.p, params_of(0.0, 0, COIL_MI_BITS, 0.1), items, 8);
  assert_int_equal(made, 3);
  assert_int_equal(items[2].seed, 5);
  assert_true(std::fabs(items[2].score - 0.10917033867559879) < 1e-12);
  assert_int_equal(items[2].support, 1);
  for (std::uint32_t j = 0; j < 6; ++j) assert_true(low.mtm.at(j).absorbed);

  // A threshold equal to c5's score still admits it (score >= threshold).
  const MiParams exact =
      params_of(0.0, 0, COIL_MI_BITS, mi_score(1, 4, 1, 6, params_of(0.0, 0, COIL_MI_BITS)));
  MtmBox edge(6, 1, 1);
  edge.fill(records, 0);
  made = run_fast(edge.mtm, s.a, s.p, exact, items, 8);
  assert_int_equal(made, 3);
  assert_int_equal(items[2].seed, 5);
  assert_true(items[2].score == exact.threshold);
  MtmBox edge_oracle(6, 1, 1);
  edge_oracle.fill(records, 0);
  assert_int_equal(oracle::mi_filter_run(edge_oracle.mtm, s.a, s.p, exact, items, 8), 3);

  // out_capacity 1: only c3's item, only c3 c4 absorbed.
  MtmBox one(6, 1, 1);
  one.fill(records, 0);
  made = run_fast(one.mtm, s.a, s.p, params, items, 1);
  assert_int_equal(made, 1);
  assert_int_equal(items[0].seed, 3);
  for (std::uint32_t j = 0; j < 6; ++j) assert_true(one.mtm.at(j).absorbed == (j == 3 || j == 4));

  // out_capacity 0: nothing made, nothing absorbed.
  MtmBox none(6, 1, 1);
  none.fill(records, 0);
  made = run_fast(none.mtm, s.a, s.p, params, items, 0);
  assert_int_equal(made, 0);
  for (std::uint32_t j = 0; j < 6; ++j) assert_false(none.mtm.at(j).absorbed);

  // The oracle agrees.
  MtmBox check(6, 1, 1);
  check.fill(records, 0);
  made = oracle::mi_filter_run(check.mtm, s.a, s.p, params, items, 8);
  assert_int_equal(made, 2);
  assert_int_equal(items[0].seed, 3);
  assert_int_equal(items[1].seed, 0);
}

// The same six with c5 an Expectation (action first).  Its distances to the
// others are now infinite on both sides, so it leaves every other seed's
// spheres:
// Seed c0: r_p = 0, r_a = 0: A = P = {0,1,2}: perfect, I = 1 bit.
//   (r_a = 2, r_p = 0) and (0, 2): n11 = 3 of 5 and 3: 0.19087450;
//   (2, 2): A = P = {0..4}: H(1/6) = 0.65002242.  Best: 1 bit at (0, 0).
// Seed c3: A = P = {3,4} at (0, 0): 0.91829583.
// Seed c5: radii {0} only; A = P = {5}: H(1/6) = 0.65002242.
// Threshold 0.3: c0 (1 bit, support 3), c3 (0.918, support 2), c5 (0.650,
// support 1, an Expectation); everything absorbed.
void test_hand_worked_flags(void**) {
  TinySpaces s;
  const std::vector<Record> records = {tiny(1, -1, true), tiny(1, -1, true), tiny(1, -1, true),
                                       tiny(-1, 1, true), tiny(-1, 1, true), tiny(1, 100, false)};
  MtmBox box(6, 1, 1);
  box.fill(records, 0);
  NewItem items[8];
  const std::uint32_t made =
      run_fast(box.mtm, s.a, s.p, params_of(0.0, 0, COIL_MI_BITS, 0.3), items, 8);
  assert_int_equal(made, 3);
  assert_int_equal(items[0].seed, 0);
  assert_true(std::fabs(items[0].score - 1.0) < 1e-12);
  assert_int_equal(items[0].support, 3);
  assert_int_equal(items[1].seed, 3);
  assert_true(std::fabs(items[1].score - 0.9182958340544891) < 1e-12);
  assert_int_equal(items[2].seed, 5);
  assert_true(std::fabs(items[2].score - 0.6500224216483541) < 1e-12);
  assert_int_equal(items[2].support, 1);
  assert_false(items[2].perception_first);
  assert_true(items[2].radius_a == 0.0 && items[2].radius_p == 0.0);
  for (std::uint32_t j = 0; j < 6; ++j) assert_true(box.mtm.at(j).absorbed);
}

// Pre-absorbed candidates never seed but still count: with c3 and c4
// absorbed beforehand the first item is c0's, whose table still sees c3 c4
// outside both spheres (0.459 as above), and c3 c4 make no item.
void test_pre_absorbed(void**) {
  TinySpaces s;
  std::vector<Record> records = {tiny(1, -1, true), tiny(1, -1, true), tiny(1, -1, true),
                                 tiny(-1, 1, true), tiny(-1, 1, true), tiny(1, 100, true)};
  records[3].absorbed = records[4].absorbed = true;
  MtmBox box(6, 1, 1);
  box.fill(records, 0);
  NewItem items[8];
  const std::uint32_t made =
      run_fast(box.mtm, s.a, s.p, params_of(0.0, 0, COIL_MI_BITS, 0.3), items, 8);
  assert_int_equal(made, 1);
  assert_int_equal(items[0].seed, 0);
  assert_true(std::fabs(items[0].score - 0.45914791702724467) < 1e-12);
  assert_int_equal(items[0].support, 3);

  // Everything absorbed: nothing seeds.
  for (Record& r : records) r.absorbed = true;
  MtmBox all(6, 1, 1);
  all.fill(records, 0);
  assert_int_equal(run_fast(all.mtm, s.a, s.p, params_of(0.0, 0, COIL_MI_BITS, -kInf), items, 8),
                   0);
}

// Edge cases: an empty MTM, one candidate (every table has a full margin),
// a scratch arena too small (nothing made, nothing absorbed, released).
void test_edges(void**) {
  TinySpaces s;
  NewItem items[4];
  MtmBox empty(4, 1, 1);
  assert_int_equal(run_fast(empty.mtm, s.a, s.p, params_of(0.0, 0, 0, -kInf), items, 4), 0);

  MtmBox single(4, 1, 1);
  single.fill({tiny(1, 1, true)}, 0);
  assert_int_equal(run_fast(single.mtm, s.a, s.p, params_of(0.0, 0, 0, -kInf), items, 4), 0);
  assert_false(single.mtm.at(0).absorbed);

  MtmBox box(6, 1, 1);
  box.fill({tiny(1, -1, true), tiny(1, -1, true), tiny(-1, 1, true), tiny(-1, 1, true)}, 0);
  std::vector<double> block(4);
  Arena small(block.data(), sizeof(double) * block.size());
  assert_int_equal(mi_filter_run(box.mtm, s.a, s.p, params_of(0.0, 0, 0, 0.0), small, items, 4), 0);
  assert_true(small.used() == 0);
  for (std::uint32_t j = 0; j < 4; ++j) assert_false(box.mtm.at(j).absorbed);

  // The bound grows with the capacity.
  assert_true(mi_filter_scratch_bytes(0) < mi_filter_scratch_bytes(1));
  assert_true(mi_filter_scratch_bytes(100) < mi_filter_scratch_bytes(1000));
}

// ---------------------------------------------------------------- fast == oracle

double uniform(std::uint64_t& state) { return double(splitmix64(state) >> 11) * 0x1p-53; }

bool chance(std::uint64_t& state, double p) { return uniform(state) < p; }

struct Mix {
  bool few;          // few distinct values (pure labels, quantised mixtures)
  double pure;       // probability of a pure value in few mode
  int spans;         // 0: one span per side, 1: two, 2: any
  bool mixed_flags;  // both perception-first flags
  double absorbed;   // probability of being absorbed beforehand
};

void ordinal_value(std::uint64_t& st, const Mix& mix, const double* labels, std::uint32_t count,
                   double* x) {
  const double lo = labels[0], hi = labels[count - 1];
  if (!mix.few) {
    *x = lo + (hi - lo) * uniform(st);
    return;
  }
  const double u = labels[random_below(st, count)];
  if (chance(st, mix.pure)) {
    *x = u;
    return;
  }
  static const double kFractions[] = {0.25, 0.5, 0.75};
  const double v = labels[random_below(st, count)];
  const double f = kFractions[random_below(st, 3)];
  *x = f * u + (1.0 - f) * v;
}

void nominal_value(std::uint64_t& st, const Mix& mix, std::uint32_t count, double* x) {
  for (std::uint32_t i = 0; i < count; ++i) x[i] = 0.0;
  if (!mix.few) {
    double sum = 0.0;
    for (std::uint32_t i = 0; i < count; ++i) sum += (x[i] = uniform(st) + 1e-3);
    for (std::uint32_t i = 0; i < count; ++i) x[i] /= sum;
    return;
  }
  const std::uint32_t u = random_below(st, count);
  if (chance(st, mix.pure)) {
    x[u] = 1.0;
    return;
  }
  static const double kFractions[] = {0.25, 0.5, 0.75};
  const std::uint32_t v = random_below(st, count);
  const double f = kFractions[random_below(st, 3)];
  x[u] += f;
  x[v] += 1.0 - f;
}

Span random_span(std::uint64_t& st, const Mix& mix, std::uint32_t channels) {
  const Span full = (Span(1) << channels) - 1;
  if (mix.spans == 0) return 1;
  if (mix.spans == 1) return chance(st, 0.7) ? 1 : full;
  return Span(1) + random_below(st, std::uint32_t(full));
}

void side_value(std::uint64_t& st, const Mix& mix, const SideSpace& side, Span span,
                std::vector<double>& x) {
  x.assign(side.dims, 0.0);
  for (std::uint32_t c = 0; c < side.channel_count; ++c) {
    if (!(span & (Span(1) << c))) continue;
    const ChannelSlot& slot = side.slots[c];
    if (slot.scale == Scale::ordinal)
      ordinal_value(st, mix, slot.labels, slot.label_count, &x[slot.offset]);
    else
      nominal_value(st, mix, slot.label_count, &x[slot.offset]);
  }
}

std::vector<Record> random_records(std::uint64_t& st, const Spaces& s, const Mix& mix,
                                   std::uint32_t n) {
  std::vector<Record> records(n);
  for (Record& r : records) {
    r.a_span = random_span(st, mix, s.a.channel_count);
    r.p_span = random_span(st, mix, s.p.channel_count);
    side_value(st, mix, s.a, r.a_span, r.a);
    side_value(st, mix, s.p, r.p_span, r.p);
    r.perception_first = mix.mixed_flags ? chance(st, 0.5) : true;
    r.absorbed = chance(st, mix.absorbed);
  }
  // Repeat some candidates exactly, as recurrence does.
  for (std::uint32_t i = 1; i < n; ++i) {
    if (!chance(st, 0.2)) continue;
    const bool absorbed = records[i].absorbed;
    records[i] = records[random_below(st, i)];
    records[i].absorbed = absorbed;
  }
  return records;
}

// Compares two runs field by field; prints the first difference.
bool same_answer(const NewItem* x, std::uint32_t nx, const Mtm& mx, const NewItem* y,
                 std::uint32_t ny, const Mtm& my, int trial) {
  if (nx != ny) {
    std::printf("trial %d: %u items (fast) vs %u (oracle)\n", trial, nx, ny);
    return false;
  }
  for (std::uint32_t i = 0; i < nx; ++i) {
    if (x[i].seed != y[i].seed || !same_bits(x[i].radius_a, y[i].radius_a) ||
        !same_bits(x[i].radius_p, y[i].radius_p) || !same_bits(x[i].score, y[i].score) ||
        x[i].support != y[i].support || x[i].perception_first != y[i].perception_first) {
      std::printf(
          "trial %d item %u: seed %u/%u r_a %.17g/%.17g r_p %.17g/%.17g score %.17g/%.17g "
          "support %u/%u\n",
          trial, i, x[i].seed, y[i].seed, x[i].radius_a, y[i].radius_a, x[i].radius_p,
          y[i].radius_p, x[i].score, y[i].score, x[i].support, y[i].support);
      return false;
    }
  }
  for (std::uint32_t j = 0; j < mx.size(); ++j) {
    if (mx.at(j).absorbed != my.at(j).absorbed) {
      std::printf("trial %d: candidate %u absorbed %d (fast) vs %d (oracle)\n", trial, j,
                  int(mx.at(j).absorbed), int(my.at(j).absorbed));
      return false;
    }
  }
  return true;
}

void test_fast_equals_oracle(void**) {
  Spaces s;
  std::uint64_t st = 0xC011u;
  static const double kKappa[] = {0.0, 1.0, 10.0, 37.5};
  static const double kBitsThreshold[] = {-kInf, 0.0, 0.01, 0.05, 0.2};
  static const double kNormalisedMinThreshold[] = {-kInf, 0.0, 0.1, 0.3, 0.6};
  static const double kAbsorbed[] = {0.0, 0.0, 0.2, 0.6};
  std::uint32_t total_items = 0, total_absorbed = 0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    Mix mix;
    mix.few = chance(st, 0.8);
    mix.pure = 0.4 + 0.6 * uniform(st);
    mix.spans = int(random_below(st, 3));
    mix.mixed_flags = chance(st, 0.6);
    mix.absorbed = kAbsorbed[random_below(st, 4)];
    const std::uint32_t n = 1 + random_below(st, mix.few ? 120 : 40);
    const std::vector<Record> records = random_records(st, s, mix, n);

    MiParams params;
    params.kappa = kKappa[random_below(st, 4)];
    params.smoothing = int(random_below(st, 2));
    params.measure = int(random_below(st, 2));
    params.skip_universal_categories = chance(st, 0.5);
    params.threshold = params.measure == COIL_MI_BITS
                           ? kBitsThreshold[random_below(st, 5)]
                           : kNormalisedMinThreshold[random_below(st, 5)];
    const std::uint32_t capacity_choice = random_below(st, 8);
    const std::uint32_t out_capacity = capacity_choice < 3 ? capacity_choice : 1000;
    const std::uint32_t junk = chance(st, 0.5) ? random_below(st, n + 1) : 0;
    const std::uint32_t mtm_capacity = n + (chance(st, 0.3) ? random_below(st, 20) : 0);

    MtmBox fast(mtm_capacity, s.a.dims, s.p.dims);
    MtmBox slow(mtm_capacity, s.a.dims, s.p.dims);
    fast.fill(records, junk);
    slow.fill(records, junk);
    std::vector<NewItem> fi(1000), oi(1000);
    const std::uint32_t nf = run_fast(fast.mtm, s.a, s.p, params, fi.data(), out_capacity);
    const std::uint32_t no =
        oracle::mi_filter_run(slow.mtm, s.a, s.p, params, oi.data(), out_capacity);
    assert_true(same_answer(fi.data(), nf, fast.mtm, oi.data(), no, slow.mtm, trial));
    total_items += nf;
    for (std::uint32_t j = 0; j < fast.mtm.size(); ++j) total_absorbed += fast.mtm.at(j).absorbed;
  }
  // The trials exercise the search, not only its empty answer.
  assert_true(total_items > std::uint32_t(trials));
  assert_true(total_absorbed > 4 * std::uint32_t(trials));
}

// Candidates whose coordinates agree but whose spans differ are different
// prototypes: a strafe of 0 inside the span is stored like a strafe outside
// it, and a bearing of 0 (the label) like no bearing.  The fast search must
// not merge them.
void test_span_collisions(void**) {
  Spaces s;
  std::uint64_t st = 0x5BA7u;
  const double turns[] = {1.0, -1.0};
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Record> records;
    const std::uint32_t n = 4 + random_below(st, 40);
    for (std::uint32_t i = 0; i < n; ++i) {
      Record r;
      r.a_span = random_below(st, 2) ? 1 : 3;  // turn, or turn + strafe (strafe 0)
      r.p_span = random_below(st, 2) ? 2 : 3;  // affiliation, or + bearing 0
      r.a.assign(s.a.dims, 0.0);
      r.p.assign(s.p.dims, 0.0);
      r.a[0] = turns[random_below(st, 2)];
      r.a[2] = 1.0;  // weapon slot: zero outside the span, but set here alike
      r.p[1 + random_below(st, 2)] = 1.0;
      r.perception_first = random_below(st, 4) != 0;
      r.absorbed = random_below(st, 8) == 0;
      records.push_back(r);
    }
    MiParams params = params_of(trial % 2 ? 10.0 : 0.0, trial % 3 == 0, trial % 4 == 1,
                                trial % 5 == 0 ? -kInf : 0.0);
    params.skip_universal_categories = trial % 7 < 3;
    MtmBox fast(n, s.a.dims, s.p.dims), slow(n, s.a.dims, s.p.dims);
    fast.fill(records, 0);
    slow.fill(records, 0);
    std::vector<NewItem> fi(n), oi(n);
    const std::uint32_t nf = run_fast(fast.mtm, s.a, s.p, params, fi.data(), n);
    const std::uint32_t no = oracle::mi_filter_run(slow.mtm, s.a, s.p, params, oi.data(), n);
    assert_true(same_answer(fi.data(), nf, fast.mtm, oi.data(), no, slow.mtm, trial));
  }
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_score_global),       cmocka_unit_test(test_score_support),
      cmocka_unit_test(test_score_unsmoothed),   cmocka_unit_test(test_score_normalised_min),
      cmocka_unit_test(test_score_not_positive), cmocka_unit_test(test_candidate_distances),
      cmocka_unit_test(test_hand_worked),        cmocka_unit_test(test_hand_worked_flags),
      cmocka_unit_test(test_pre_absorbed),       cmocka_unit_test(test_edges),
      cmocka_unit_test(test_fast_equals_oracle), cmocka_unit_test(test_span_collisions),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
