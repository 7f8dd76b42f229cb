// Scripted demonstrations through the public API (coil_create ...
// coil_step ... coil_item_get), each worked out by hand from DESIGN.md
// steps 2-5 in the comments, then checked against coil_stats and the items
// in LTM.
#include "coil/coil_experimental.h"  // kappa, smoothing of the scripted demo
#include "stage_fixtures.hpp"

using namespace fx;

namespace {

// ------------------------------------------------------------ harness

struct Demo {
  coil_t* h = nullptr;
  ~Demo() { coil_destroy(h); }

  void create(const coil_config& cfg, const std::vector<ChannelSpec>& specs) {
    std::vector<coil_channel_def> defs(specs.size());
    for (std::size_t i = 0; i < specs.size(); ++i) {
      coil_channel_def& d = defs[i];
      assert_int_equal(coil_channel_def_init(&d, sizeof d), COIL_OK);
      d.kind = specs[i].kind;
      d.name = specs[i].name.c_str();
      d.labels = specs[i].labels.data();
      d.label_count = static_cast<std::uint32_t>(specs[i].labels.size());
      d.role = specs[i].role;
      d.rest = specs[i].rest;
      d.scale = specs[i].scale;
      d.weight = specs[i].weight;
    }
    coil_status s = coil_create(&cfg, defs.data(), static_cast<std::uint32_t>(defs.size()), &h);
    if (s != COIL_OK) std::fprintf(stderr, "coil_create: %s\n", coil_error_get(nullptr));
    assert_int_equal(s, COIL_OK);
  }
  void push(std::uint32_t channel, double value) {
    assert_int_equal(coil_channel_push(h, channel, value), COIL_OK);
  }
  void step(double t) { assert_int_equal(coil_step(h, t, nullptr), COIL_OK); }
  coil_stats stats() const {
    coil_stats s;
    std::memset(&s, 0, sizeof s);
    s.struct_size = sizeof s;
    assert_int_equal(coil_stats_get(h, &s), COIL_OK);
    return s;
  }
  std::uint32_t items() const {
    std::uint32_t n = 0;
    assert_int_equal(coil_item_count(h, &n), COIL_OK);
    return n;
  }
  coil_item_info item(std::uint32_t i, double* means, std::uint32_t capacity) const {
    coil_item_info it;
    std::memset(&it, 0, sizeof it);
    it.struct_size = sizeof it;
    it.prototype = means;
    it.prototype_capacity = capacity;
    assert_int_equal(coil_item_get(h, i, &it), COIL_OK);
    return it;
  }
  coil_decision query(std::vector<double> perception, double* actions, std::uint32_t capacity) {
    coil_decision d;
    std::memset(&d, 0, sizeof d);
    d.struct_size = sizeof d;
    d.actions = actions;
    d.actions_capacity = capacity;
    assert_int_equal(
        coil_query(h, perception.data(), static_cast<std::uint32_t>(perception.size()), &d),
        COIL_OK);
    return d;
  }
};

// The demos are worked by hand on COIL's items alone, so a state no item
// matches gets no decision (the §VII-A tree, the default, is tested in
// test_candidate_tree.cpp and tests/api/test_tree.c).
coil_config base_config() {
  coil_config c;
  assert_int_equal(coil_config_init(&c, sizeof c), COIL_OK);
  c.no_match_policy = COIL_NO_MATCH_NONE;
  return c;
}

// ------------------------------------------------------------ demo 1

// Channels: 0 rotation, 1 motion (action, -1/0/1, rest 0), 2 bearing
// (perception, event role, -1/0/1/100, starts at 100 = nothing visible).
// STM capacity 3, t_a = t_p = 0, mtm_min 4, mi_threshold 0.5, kappa 0 (so
// lambda = N / (N + 0) = 1: plain mutual information, checkable by hand).
//
// The script (one tick per second, t = 0..28; only changes listed):
//
//   E1 "item clockwise -> turn clockwise":
//     t=1 B=1 | t=2 R=1 | t=3 R=0 | t=4 B=100
//   E2 the same:
//     t=5 B=1 | t=6 R=1 | t=7 R=0 | t=8 B=100
//   E3 "item ahead -> move forward" (1 s):
//     t=9 B=0 | t=10 M=1 | t=11 M=0 | t=12 B=100
//   E4 the same for 2 s:
//     t=13 B=0 | t=14 M=1 | t=16 M=0 | t=17 B=100
//   E5 "search turn": turning while nothing is visible, an item comes
//   into view ahead, the turn stops:
//     t=18 R=1 | t=19 B=0 | t=20 R=0 | t=21 B=100
//   E6 the same:  t=22 R=1 | t=23 B=0 | t=24 R=0 | t=25 B=100
//   E7 the same:  t=26 R=1 | t=27 B=0 | t=28 R=0
//
// Step 2, events.  P-events start at t = 0 (first tick), 1, 4, 5, 8, 9,
// 12, 13, 17, 19, 21, 23, 25, 27: 14.  A-events (one segment each, one
// active channel each, so one A-subevent each): A1 [2,3) R=1, A2 [6,7)
// R=1, A3 [10,11) M=1, A4 [14,16) M=1 (pure: the same value as A3's
// whatever the length), A5 [18,20) R=1 (the bearing change at 19 splits
// P-segments, not A-segments), A6 [22,24), A7 [26,28): 7 A-events.
//
// Step 3, AP-events.  A1..A4 each overlap one P-event, which began before
// them: the P-subevent is the bearing value, perception first (PF).
//   AP1 (R=1 | B=1, PF), AP2 (R=1 | B=1, PF), AP3 (M=1 | B=0, PF),
//   AP4 (M=1 | B=0, PF).
// A5 overlaps the P-event of B=100 begun at 17 and the one of B=0 begun at
// 19 (current, up to 20): two AP-events,
//   AP5a (R=1 | B=100, PF: 17 <= 18), AP5b (R=1 | B=0, action first (AF):
//   19 > 18).
// Likewise AP6a/AP6b, AP7a/AP7b.  AP-events: 4 + 3 * 2 = 10.
//
// Step 4, recurrence (each X against STM before it is queued; capacity 3):
//   AP1: STM empty.                         STM [1]
//   AP2: recurs with AP1 -> c1 (R=1 | B=1, PF).     [1 2]
//   AP3: nothing (motion vs rotation spans).        [1 2 3]
//   AP4: recurs with AP3 -> c2 (M=1 | B=0, PF).     [2 3 4], AP1 evicted
//   AP5a: AP2 has R=1 but with B=1: nothing.        [3 4 5a], AP2 evicted
//   AP5b: AP3 has B=0 but with M=1; AP5a has R=1 but with B=100: nothing.
//                                                   [4 5a 5b], AP3 evicted
//   AP6a: recurs with AP5a -> c3 (R=1 | B=100, PF). [5a 5b 6a]
//   AP6b: recurs with AP5b -> c4 (R=1 | B=0, AF).   [5b 6a 6b]
//   AP7a: recurs with AP6a -> c5 (R=1 | B=100, PF). [6a 6b 7a]
//   AP7b: recurs with AP6b -> c6 (R=1 | B=0, AF).   [6b 7a 7b]
// Candidates: 6; STM evictions: 7.
//
// Step 5, mutual information.  Distances are +inf across spans or flags.
// First run at t=24 (MTM reaches mtm_min = 4), N = 4: c1..c4.
// (Bearing radii are given in labels; the engine's are these over
// bearing's range 101: 1 -> 1/101, 99 -> 99/101, 100 -> 100/101.)
//   Seed c1: A-unit r_a 0 = {c1, c3}; P-radii 0 {c1}, 1 {c1,c2},
//     99 {c1,c2,c3}:  (0,0) n11=1 n1.=2 n.1=1 -> 0.3113 bits; (0,1) not
//     positively associated (1*4 = 2*2); (0,99) n11=2, n.1=3 -> 0.3113.
//   Seed c2: A-unit {c2}; (0,0) n11=1 n1.=1 n.1=1:
//     I = 1/4 log2 4 + 3/4 log2(4/3) = 0.8113 (the best of c2).
//   Seed c3: A-unit {c3, c1}; P-radii 0 {c3}, 99 {c3, c1}, 100 {+c2}:
//     (0,99) n11=2 n1.=2 n.1=2 -> 2x2 table (2,0 / 0,2): I = 1 bit.
//   Seed c4 (AF, alone in its flag): (0,0) n11=1 n1.=1 n.1=1 -> 0.8113.
//   Items, best first (ties: the older seed): c3 (I 1, r_a 0, r_p 99,
//   support 2: it absorbs itself and c1, d_a 0, d_p 99); c2 (0.8113,
//   r 0/0, support 1, Motivation); c4 (0.8113, r 0/0, support 1,
//   Expectation).  3 items.
// Second run at t=28 (c5, c6 arrived), N = 6; only c5 and c6 seed.
//   Seed c5: A-unit {c1, c3, c5}; P-radius 99 holds {c3, c5, c1}: table
//     (3,0 / 0,3) -> I = 1 bit; it absorbs only c5 (c1, c3 already are):
//     support 1.
//   Seed c6: A-unit = P-category = {c4, c6}: table (2,0 / 0,4) ->
//     I = 1/3 log2 3 + 2/3 log2 1.5 = H(1/3) = 0.9183; absorbs c6: support 1.
//   c5's item lies inside item c3 (same kind, spans, distance 0): merged,
//   support 2 + 1 = 3 (c1, c3, c5), I max(1, 1) = 1.  c6's inside item c4:
//   merged, support 1 + 1 = 2 (c4, c6), I max(0.8113, 0.9183) = 0.9183.
//   (None of the chosen P-radii holds every bearing label: from 100 the
//   farthest is -1 at 101 > 99, so skip_universal_categories does not
//   change this demo: in positions, 1 > 99/101.)
//
// Final LTM (oldest first):
//   0 Motivation  rotation 1 | bearing 100, r_a 0, r_p 99, I 1,      support 3
//   1 Motivation  motion 1   | bearing 0,   r_a 0, r_p 0,  I 0.8113, support 1
//   2 Expectation rotation 1 | bearing 0,   r_a 0, r_p 0,  I 0.9183, support 2
// and the policy: bearing 1 or 100 -> turn clockwise (item 0, whose
// P-category [1, 199] holds both), bearing 0 -> move forward (item 1),
// bearing -1 -> no decision.
//
// Relevance: the demo runs at relevance_alpha 1 (every channel, the
// paper's rule, no gate).  At 0.3 the gate holds bearing back at t = 24:
// the script has made only a handful of onsets by then, too few for the
// onset test (relevance.hpp) to clear its Bonferroni bar.  Until a
// channel clears it, the collected channels stand in (the paper's rule over
// them), so the demo learns the same; test_demo_gate_stands_in checks that.
constexpr double kI4 = 0.8112781244591328;   // 1/4 log2 4 + 3/4 log2(4/3)
constexpr double kH13 = 0.9182958340544896;  // H(1/3)
// Radii are on label positions (DESIGN.md "Metrics"): the hand-worked
// bearing radius 99 (label units) is 99 / 101 over bearing's range 101
// (-1 .. 100); the other radii are 0 either way.  Means are reported in
// label units.
constexpr double kR99 = 99.0 / 101.0;

void check_item(const coil_item_info& it, int kind, std::uint64_t a_span, std::uint64_t p_span,
                const double* means, double m_rot, double m_mot, double m_bear, double r_a,
                double r_p, double mi, std::uint32_t support) {
  assert_int_equal(it.kind, kind);
  assert_int_equal(it.a_span, a_span);
  assert_int_equal(it.p_span, p_span);
  assert_int_equal(it.prototype_count, 3);
  const double want[3] = {m_rot, m_mot, m_bear};
  for (int c = 0; c < 3; ++c) {
    if (std::isnan(want[c]))
      assert_true(std::isnan(means[c]));
    else
      assert_true(near(means[c], want[c]));
  }
  assert_true(near(it.radius_a, r_a));
  assert_true(near(it.radius_p, r_p));
  assert_true(near(it.mutual_information, mi));
  assert_int_equal(it.support, support);
}

// Item prototypes (COIL_EXPERIMENTAL_ITEM_PROTOTYPE): every item above has
// r_a = 0, and distances across spans or flags are +inf, so the candidates
// inside both of an item's spheres all carry its seed's action (c1, c3, c5:
// rotation 1; c2: motion 1; c4, c6: rotation 1).  Their centroid, and the
// label most of them are nearest to, is the seed's value: the LTM, merges
// included, is the same with COIL_PROTOTYPE_CENTROID and _MAJORITY.
void demo_task1(double relevance_alpha, int prototype = COIL_PROTOTYPE_SEED) {
  coil_config cfg = base_config();
  cfg.relevance_alpha = relevance_alpha;
  assert_int_equal(
      coil_config_set_experimental(&cfg, COIL_EXPERIMENTAL_ITEM_PROTOTYPE, double(prototype)),
      COIL_OK);
  cfg.stm_capacity = 3;
  cfg.t_a = 0.0;
  cfg.t_p = 0.0;
  cfg.mtm_capacity = 16;
  cfg.mtm_min = 4;
  cfg.mi_threshold = 0.5;
  assert_int_equal(coil_config_set_experimental(&cfg, COIL_EXPERIMENTAL_KAPPA, 0.0), COIL_OK);
  assert_int_equal(
      coil_config_set_experimental(&cfg, COIL_EXPERIMENTAL_MI_SMOOTHING, COIL_SMOOTHING_GLOBAL),
      COIL_OK);
  cfg.mi_measure = COIL_MI_BITS;
  cfg.max_segments_per_subevent = 3;
  cfg.max_a_event_seconds = 10.0;
  cfg.ltm_capacity = 8;
  Demo d;
  d.create(cfg, task1_specs());
  enum { R = 0, M = 1, B = 2 };

  struct Change {
    int t;
    std::uint32_t channel;
    double value;
  };
  const Change script[] = {
      {1, B, 1},   {2, R, 1},    {3, R, 0},    {4, B, 100}, {5, B, 1},    {6, R, 1},    {7, R, 0},
      {8, B, 100}, {9, B, 0},    {10, M, 1},   {11, M, 0},  {12, B, 100}, {13, B, 0},   {14, M, 1},
      {16, M, 0},  {17, B, 100}, {18, R, 1},   {19, B, 0},  {20, R, 0},   {21, B, 100}, {22, R, 1},
      {23, B, 0},  {24, R, 0},   {25, B, 100}, {26, R, 1},  {27, B, 0},   {28, R, 0},
  };
  std::size_t next = 0;
  const std::size_t n_changes = sizeof script / sizeof script[0];
  double means[3];
  for (int t = 0; t <= 28; ++t) {
    while (next < n_changes && script[next].t == t) {
      d.push(script[next].channel, script[next].value);
      ++next;
    }
    d.step(double(t));
    const coil_stats s = d.stats();
    // With the gate, bearing clears the bar from t = 20 to 23 and falls back
    // under it at t = 24, the first MI run: the collected channel stands in,
    // and the demo makes the same candidates, MI runs and items as without
    // the gate, tick by tick.
    if (relevance_alpha < 1.0 && t == 24) assert_int_equal(s.relevant_channels, 0);
    switch (t) {
      case 3:  // AP1: nothing to recur with
        assert_int_equal(s.a_events, 1);
        assert_int_equal(s.ap_events, 1);
        assert_int_equal(s.candidates, 0);
        break;
      case 7:  // c1
        assert_int_equal(s.candidates, 1);
        assert_int_equal(s.mi_runs, 0);  // MTM below mtm_min
        break;
      case 16:  // c2; AP1 evicted
        assert_int_equal(s.a_events, 4);
        assert_int_equal(s.candidates, 2);
        assert_int_equal(s.stm_evicted, 1);
        break;
      case 20:  // A5: two AP-events, no candidate
        assert_int_equal(s.a_events, 5);
        assert_int_equal(s.ap_events, 6);
        assert_int_equal(s.candidates, 2);
        assert_int_equal(s.stm_evicted, 3);
        assert_int_equal(s.mi_runs, 0);
        break;
      case 24: {  // c3, c4; the first MI run makes three items
        assert_int_equal(s.candidates, 4);
        assert_int_equal(s.mi_runs, 1);
        assert_int_equal(s.items, 3);
        assert_int_equal(s.items_merged, 0);
        assert_int_equal(d.items(), 3);
        check_item(d.item(0, means, 3), COIL_ITEM_MOTIVATION, 1u << R, 1u << B, means, 1.0, NAN,
                   100.0, 0.0, kR99, 1.0, 2);
        check_item(d.item(1, means, 3), COIL_ITEM_MOTIVATION, 1u << M, 1u << B, means, NAN, 1.0,
                   0.0, 0.0, 0.0, kI4, 1);
        check_item(d.item(2, means, 3), COIL_ITEM_EXPECTATION, 1u << R, 1u << B, means, 1.0, NAN,
                   0.0, 0.0, 0.0, kI4, 1);
        break;
      }
      default:
        break;
    }
  }

  const coil_stats s = d.stats();
  assert_int_equal(s.ticks, 29);
  assert_int_equal(s.a_events, 7);
  assert_int_equal(s.a_events_cut, 0);
  assert_int_equal(s.p_events, 14);
  assert_int_equal(s.ap_events, 10);
  assert_int_equal(s.stm_evicted, 7);
  assert_int_equal(s.candidates, 6);
  assert_int_equal(s.candidates_evicted, 0);
  assert_int_equal(s.mi_runs, 2);
  assert_int_equal(s.items, 3);
  assert_int_equal(s.items_merged, 2);
  assert_int_equal(s.items_evicted, 0);
  assert_int_equal(s.subevents_dropped, 0);
  assert_int_equal(s.pairs_dropped, 0);

  assert_int_equal(d.items(), 3);
  coil_item_info i0 = d.item(0, means, 3);
  check_item(i0, COIL_ITEM_MOTIVATION, 1u << R, 1u << B, means, 1.0, NAN, 100.0, 0.0, kR99, 1.0, 3);
  assert_true(i0.created_at == 24.0);
  coil_item_info i1 = d.item(1, means, 3);
  check_item(i1, COIL_ITEM_MOTIVATION, 1u << M, 1u << B, means, NAN, 1.0, 0.0, 0.0, 0.0, kI4, 1);
  coil_item_info i2 = d.item(2, means, 3);
  check_item(i2, COIL_ITEM_EXPECTATION, 1u << R, 1u << B, means, 1.0, NAN, 0.0, 0.0, 0.0, kH13, 2);

  // The policy this gives (coil_query has no side effects).
  double act[2];
  coil_decision q = d.query({1.0}, act, 2);
  assert_int_equal(q.outcome, COIL_OUTCOME_MATCHED);
  assert_int_equal(q.item_id, i0.id);
  assert_int_equal(q.item_kind, COIL_ITEM_MOTIVATION);
  assert_true(act[0] == 1.0 && act[1] == 0.0);
  q = d.query({100.0}, act, 2);
  assert_int_equal(q.item_id, i0.id);
  assert_true(act[0] == 1.0 && act[1] == 0.0);
  q = d.query({0.0}, act, 2);
  assert_int_equal(q.item_id, i1.id);
  assert_true(act[0] == 0.0 && act[1] == 1.0);
  q = d.query({-1.0}, act, 2);
  assert_int_equal(q.outcome, COIL_OUTCOME_NO_MATCH);
  assert_int_equal(q.item_id, COIL_NO_ITEM);
  assert_true(act[0] == 0.0 && act[1] == 0.0);
  assert_int_equal(d.stats().decisions, 0);
  // The gated run ends with bearing under the bar again: its stand-in decided.
  assert_int_equal(d.stats().relevant_channels, relevance_alpha < 1.0 ? 0 : 1);
  assert_int_equal(d.stats().relevant_capped, 0);
  assert_int_equal(d.stats().span_sizes_dropped, 0);
}

void test_demo_task1(void**) { demo_task1(1.0); }
void test_demo_gate_stands_in(void**) { demo_task1(0.3); }
void test_demo_task1_centroid(void**) { demo_task1(1.0, COIL_PROTOTYPE_CENTROID); }
void test_demo_task1_majority(void**) { demo_task1(1.0, COIL_PROTOTYPE_MAJORITY); }

// ------------------------------------------------------------ demo 2

// One candidate per distinct (span, value, flag) of an AP-event, active
// spans only, pure values exact.  Same channels; STM 25, mtm_min 100 (no
// MI filtering), max_segments_per_subevent 3.
//
//   t=1 B=1 | t=2 R=1 | t=3 M=1 | t=4 R=0 M=0 | t=5 B=100      (A1 [2,4))
//   t=6 B=1 | t=7 R=1 | t=8 M=1 | t=9 R=0 M=0 | t=10 B=100     (A2 [7,9))
//   t=11 B=1 | t=12 R=1 | t=13 M=1 | t=16 R=0 M=0              (A3 [12,16))
//
// A1 has two segments: s0 [2,3) R=1 M=0 and s1 [3,4) R=1 M=1.  Runs and
// their A-subevents (a span only over channels active in the run):
//   [s0]     {R}=1                       (motion never leaves rest here)
//   [s1]     {R}=1, {M}=1, {R,M}=(1,1)
//   [s0,s1]  {R}=1, {M}=0.5, {R,M}=(1,0.5)
// Distinct values: {R}=1, {M}=1, {R,M}=(1,1), {M}=0.5, {R,M}=(1,0.5): 5.
// One P-event [1,4), one P-subevent {B}=1, which began first: 5 pairs.
//   AP1: nothing in STM.  AP2 (the same shape): all 5 recur -> 5
//   candidates (not 7: {R}=1 occurs three times; and not 7 more with
//   "not moving" spans {M}=0, {R,M}=(1,0) of [s0]).
// A3: s0 [12,13), s1 [13,16): [s0,s1] has M = (1*0 + 3*1)/4 = 0.75, so
// {M}=0.75 and {R,M}=(1,0.75) do not recur; {R}=1, {M}=1, {R,M}=(1,1) do
// (pure, whatever the durations), with AP1 and AP2 both: 3 candidates.
// Total: 3 A-events, P-events at 0, 1, 5, 6, 10, 11 = 6, 3 AP-events,
// 8 candidates, no MI run, no item.
void test_demo_candidates_per_arrival(void**) {
  coil_config cfg = base_config();
  cfg.stm_capacity = 25;
  cfg.mtm_capacity = 64;
  cfg.mtm_min = 100;
  cfg.max_segments_per_subevent = 3;
  Demo d;
  d.create(cfg, task1_specs());
  enum { R = 0, M = 1, B = 2 };
  auto tick = [&](int t) { d.step(double(t)); };
  tick(0);
  d.push(B, 1);
  tick(1);
  d.push(R, 1);
  tick(2);
  d.push(M, 1);
  tick(3);
  d.push(R, 0);
  d.push(M, 0);
  tick(4);
  assert_int_equal(d.stats().candidates, 0);
  d.push(B, 100);
  tick(5);
  d.push(B, 1);
  tick(6);
  d.push(R, 1);
  tick(7);
  d.push(M, 1);
  tick(8);
  d.push(R, 0);
  d.push(M, 0);
  tick(9);
  assert_int_equal(d.stats().candidates, 5);
  d.push(B, 100);
  tick(10);
  d.push(B, 1);
  tick(11);
  d.push(R, 1);
  tick(12);
  d.push(M, 1);
  tick(13);
  tick(14);
  tick(15);
  d.push(R, 0);
  d.push(M, 0);
  tick(16);
  const coil_stats s = d.stats();
  assert_int_equal(s.a_events, 3);
  assert_int_equal(s.p_events, 6);
  assert_int_equal(s.ap_events, 3);
  assert_int_equal(s.candidates, 8);
  assert_int_equal(s.mi_runs, 0);
  assert_int_equal(s.items, 0);
  assert_int_equal(d.items(), 0);
}

// ------------------------------------------------------------ demo 3

// DESIGN.md step 3 makes one AP-event per P-event overlapping the closed
// A-event and step 4 compares each new AP-event with everything already in
// STM -- including an AP-event of the *same* A-event queued a moment
// before.  With two perception channels, a subevent on a channel without
// the event role can take the same value in both P-events, and the pair
// then "recurs" within a single demonstration.  This test pins that
// literal reading (see the report of the tests' author: it is a question
// for DESIGN.md, not settled here).
//
// Task 2 channels: 0 rotation, 1 firing (actions), 2 bearing (segment
// role), 3 affiliation (event role, nominal).  max_segments 1.
//   t=1 bearing 1, affiliation enemy (P-event) | t=2 R=1 (A-event)
//   t=3 affiliation friend, bearing still 1 (P-event) | t=4 R=0
// A-event [2,4): {R}=1.  P-events [1,3) and [3,4), each with subevents
// {bearing}=1, {affiliation}, {bearing, affiliation}.
//   AP_a (with [1,3)): STM empty, queued.
//   AP_b (with [3,4)): {R}=1 matches AP_a's, {bearing}=1 matches AP_a's
//   and both pairs coincide -> 1 candidate (R=1 | bearing 1, action first:
//   the P-subevent [3,4) began after the A-subevent [2,4)).
void test_demo_same_a_event_recurs(void**) {
  coil_config cfg = base_config();
  cfg.stm_capacity = 25;
  cfg.mtm_min = 100;
  cfg.max_segments_per_subevent = 1;
  Demo d;
  d.create(cfg, task2_specs());
  d.step(0);
  d.push(2, 1);
  d.push(3, 2);
  d.step(1);
  d.push(0, 1);
  d.step(2);
  d.push(3, 1);
  d.step(3);
  d.push(0, 0);
  d.step(4);
  const coil_stats s = d.stats();
  assert_int_equal(s.a_events, 1);
  assert_int_equal(s.p_events, 3);
  assert_int_equal(s.ap_events, 2);
  assert_int_equal(s.candidates, 1);
}

// ------------------------------------------------------------ demo 4

// A-events cut at max_a_event_seconds, and the open A-event closed by
// leaving observe mode (coil_mode_set: it ends one tick-length after the
// last tick).  Task 1 channels, max_a_event_seconds 2, mtm_min 100.
//   t=1 B=1 | t=2 R=1 | t=4: 4 - 2 >= 2, A1 [2,4) is cut and the turn goes
//   on in A2 from 4 | t=5 R=0: A2 [4,5) closes | t=6 R=1 | t=7 (nothing),
//   then set_mode(ACT): A3 [6,8) closes.
// All three are {R}=1 inside the P-event of B=1 begun at 1 (perception
// first): AP1 queued; AP2 recurs with AP1 (the two halves of one cut
// turn) -> candidate; AP3 recurs with AP1 and AP2 -> one candidate.
void test_demo_cut_and_mode_switch(void**) {
  coil_config cfg = base_config();
  cfg.stm_capacity = 25;
  cfg.mtm_min = 100;
  cfg.max_a_event_seconds = 2.0;
  Demo d;
  d.create(cfg, task1_specs());
  d.step(0);
  d.push(2, 1);
  d.step(1);
  d.push(0, 1);
  d.step(2);
  d.step(3);
  d.step(4);
  coil_stats s = d.stats();
  assert_int_equal(s.a_events, 1);
  assert_int_equal(s.a_events_cut, 1);
  d.push(0, 0);
  d.step(5);
  s = d.stats();
  assert_int_equal(s.a_events, 2);
  assert_int_equal(s.a_events_cut, 1);
  assert_int_equal(s.candidates, 1);
  d.push(0, 1);
  d.step(6);
  d.step(7);
  assert_int_equal(d.stats().a_events, 2);
  assert_int_equal(coil_mode_set(d.h, COIL_MODE_ACT), COIL_OK);
  s = d.stats();
  assert_int_equal(s.a_events, 3);
  assert_int_equal(s.a_events_cut, 1);
  assert_int_equal(s.ap_events, 3);
  assert_int_equal(s.candidates, 2);
  assert_int_equal(s.p_events, 2);
  assert_int_equal(s.mi_runs, 0);
}

// ------------------------------------------------------------ demo 5

// The perception-first flag is taken per occurrence, so a perception that
// stays constant across a P-segment boundary inside the A-event yields
// both flags.  Task 2 channels (0 rotation, 1 firing, 2 bearing with the
// segment role, 3 affiliation with the event role); max_segments 2,
// max_span 1.  Two identical episodes:
//   t=1 enemy, bearing 1 (P-event) | t=2 R=1 | t=3 bearing 0 (P-segment)
//   | t=4 R=0 | t=5 none, bearing 100 (P-event); again from t=6.
// A-event [2,4): one A-segment (bearing is not an action), {R}=1 only.
// P-event [1,4): p0 [1,3) (bearing 1, enemy), p1 [3,4) (bearing 0, enemy).
// P-subevents and their flag against the A-subevent starting at 2:
//   {bearing}: [p0] 1 PF; [p1] 0 AF (3 > 2); [p0 p1] (2*1 + 1*0)/3 PF
//   {affiliation}: [p0] enemy PF; [p1] enemy AF; [p0 p1] enemy PF
// Distinct (value, flag): 5 pairs, and the second episode makes 5
// candidates -- among them (R=1 | enemy) twice, Motivation and
// Expectation, although the enemy was in view before the turn began.  The
// literal DESIGN.md reading (the flag of each subevent occurrence); see the
// report of the tests' author.
void test_demo_flag_per_occurrence(void**) {
  coil_config cfg = base_config();
  cfg.stm_capacity = 25;
  cfg.mtm_min = 100;
  cfg.max_segments_per_subevent = 2;
  cfg.max_span_channels = 1;
  Demo d;
  d.create(cfg, task2_specs());
  d.step(0);
  for (int s = 1; s <= 6; s += 5) {
    d.push(3, 2);
    d.push(2, 1);
    d.step(s);
    d.push(0, 1);
    d.step(s + 1);
    d.push(2, 0);
    d.step(s + 2);
    d.push(0, 0);
    d.step(s + 3);
    d.push(3, 0);
    d.push(2, 100);
    d.step(s + 4);
  }
  const coil_stats st = d.stats();
  assert_int_equal(st.a_events, 2);
  assert_int_equal(st.p_events, 5);
  assert_int_equal(st.ap_events, 2);
  assert_int_equal(st.candidates, 5);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_demo_task1),
      cmocka_unit_test(test_demo_gate_stands_in),
      cmocka_unit_test(test_demo_task1_centroid),
      cmocka_unit_test(test_demo_task1_majority),
      cmocka_unit_test(test_demo_candidates_per_arrival),
      cmocka_unit_test(test_demo_same_a_event_recurs),
      cmocka_unit_test(test_demo_cut_and_mode_switch),
      cmocka_unit_test(test_demo_flag_per_occurrence),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
