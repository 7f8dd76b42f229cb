// Co-occurrence filtering (DESIGN.md step 3, §V-C): the P-events that
// overlap a closed A-event, and the coinciding (A-subevent, P-subevent)
// pairs of an AP-event with their perception-first flag.
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// A hand-made timeline: records at `times`, P-event starts where `p` says.
struct HandTimeline {
  HandTimeline(std::uint32_t capacity, const std::vector<double>& times, const std::vector<bool>& p)
      : mem(std::size_t(capacity) * 32 + 1024) {
    if (!tl.init(mem.arena(), capacity, 3)) std::abort();
    const Label l[3] = {0, 0, 0};
    for (std::size_t i = 0; i < times.size(); ++i) tl.append(times[i], l, p[i]);
  }
  std::vector<PEventRange> overlapping(const ClosedAEvent& a, std::uint32_t capacity = 16) const {
    std::vector<PEventRange> out(capacity);
    out.resize(overlapping_p_events(tl, a, out.data(), capacity));
    return out;
  }
  Memory mem;
  Timeline tl;
};

bool is(const PEventRange& r, std::uint64_t first, std::uint64_t last, double start, double end,
        bool truncated) {
  return r.first_seq == first && r.last_seq == last && r.start == start && r.end == end &&
         r.truncated == truncated;
}

// ------------------------------------------------------------ P-events

// Records: seq 0 t=0 (P), 1 t=2, 2 t=4 (P), 3 t=6, 4 t=8 (P).
//   P-events: [0, 4) seq 0-1, [4, 8) seq 2-3, [8, ...) seq 4.
void test_overlapping_p_events(void**) {
  HandTimeline h(16, {0, 2, 4, 6, 8}, {true, false, true, false, true});
  // A-event [2, 7) over seq 1..3: the P-event that began before it, whole
  // from its own start (0), and the one current when it closed, up to the
  // A-event's end.
  auto r = h.overlapping(ClosedAEvent{1, 3, 2.0, 7.0, false});
  assert_int_equal(r.size(), 2);
  assert_true(is(r[0], 0, 1, 0.0, 4.0, false));
  assert_true(is(r[1], 2, 3, 4.0, 7.0, false));
  // Inside one P-event: just that one, ending with the A-event.
  r = h.overlapping(ClosedAEvent{3, 3, 6.0, 7.0, false});
  assert_int_equal(r.size(), 1);
  assert_true(is(r[0], 2, 3, 4.0, 7.0, false));
  // Starting on a P-event's first record: the earlier P-event [0, 4) only
  // touches [4, 7) and does not overlap it.
  r = h.overlapping(ClosedAEvent{2, 3, 4.0, 7.0, false});
  assert_int_equal(r.size(), 1);
  assert_true(is(r[0], 2, 3, 4.0, 7.0, false));
  // Across three P-events.
  r = h.overlapping(ClosedAEvent{1, 4, 2.0, 9.0, false});
  assert_int_equal(r.size(), 3);
  assert_true(is(r[0], 0, 1, 0.0, 4.0, false));
  assert_true(is(r[1], 2, 3, 4.0, 8.0, false));
  assert_true(is(r[2], 4, 4, 8.0, 9.0, false));
  // Room for two: the first two.
  r = h.overlapping(ClosedAEvent{1, 4, 2.0, 9.0, false}, 2);
  assert_int_equal(r.size(), 2);
  assert_true(is(r[1], 2, 3, 4.0, 8.0, false));
}

// The P-event's first record has been dropped from the timeline: the range
// starts at the oldest record held and says it is truncated.
//   Capacity 4; records t=0 (P), 1, 2, 3 (P), 4: seq 0 is gone.
//   A-event [2, 5) over seq 2..4: [1, 3) truncated, then [3, 5).
void test_overlapping_p_events_truncated(void**) {
  HandTimeline h(4, {0, 1, 2, 3, 4}, {true, false, false, true, false});
  assert_int_equal(h.tl.first_seq(), 1);
  auto r = h.overlapping(ClosedAEvent{2, 4, 2.0, 5.0, false});
  assert_int_equal(r.size(), 2);
  assert_true(is(r[0], 1, 2, 1.0, 3.0, true));
  assert_true(is(r[1], 3, 4, 3.0, 5.0, false));
}

// Through the Segmenter (Task 1): the expert turns while nothing is
// visible, an item comes into view ahead, then the turn stops.
//   t=0 all rest, bearing 100 (P-event); t=1 rotation 1 (A-event starts);
//   t=2 bearing 0 (P-event); t=3 rotation 0 (A-event [1, 3) closes).
// AP-events: with the P-event [0, 2) (bearing 100, began before the
// A-event) and with [2, 3) (bearing 0, current, up to now).
void test_overlapping_p_events_from_segmenter(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 64, 0.0);
  std::vector<PEventRange> r(8);
  d.on_close = [&](const ClosedAEvent& a) {
    r.resize(overlapping_p_events(d.timeline(), a, r.data(), 8));
  };
  d.tick(0.0);
  d.set(0, kPos);
  d.tick(1.0);
  d.set_value(2, 0);
  d.tick(2.0);
  d.set(0, kRest);
  assert_true(d.tick(3.0));
  assert_int_equal(r.size(), 2);
  assert_true(is(r[0], 0, 1, 0.0, 2.0, false));
  assert_true(is(r[1], 2, 2, 2.0, 3.0, false));
}

// ------------------------------------------------------------ pairs

struct Pairs {
  std::vector<Triple> triples;
  std::uint64_t dropped;
};

Pairs pairs_of(const Subevents& a, const Subevents& p, std::uint32_t capacity = 64,
               std::uint64_t dropped = 0, std::uint32_t p_first_occurrences = UINT32_MAX) {
  std::vector<std::uint64_t> bits(coinciding_bitset_words(64, 64));
  Pairs out{std::vector<Triple>(capacity), dropped};
  out.triples.resize(coinciding_pairs(a.set(), p.set(), bits.data(), out.triples.data(), capacity,
                                      &out.dropped, p_first_occurrences));
  return out;
}

// Rotation CW and ACW, bearing CW and ahead: the values the pair tests use.
struct Task1Values {
  Value cw, acw, bcw, bahead;
  explicit Task1Values(const Channels& ch) : cw(ch.a()), acw(ch.a()), bcw(ch.p()), bahead(ch.p()) {
    cw.pure(0, kPos);
    acw.pure(0, kNeg);
    bcw.pure(0, kBCw);
    bahead.pure(0, kBAhead);
  }
};

bool is(const Triple& t, std::uint32_t a, std::uint32_t p, bool pf) {
  return t.a_value == a && t.p_value == p && t.perception_first == pf;
}

// A: a0 over [0, 4), a1 over [4, 6).  P: p0 over [0, 5), p1 over [5, 8).
//   a0-p0 overlap, p starts at 0 <= 0: perception first.
//   a0-p1: [0, 4) and [5, 8) do not overlap.
//   a1-p0 overlap, 0 <= 4: perception first.
//   a1-p1 overlap, 5 > 4: action first.
void test_coinciding_pairs(void**) {
  Channels ch(task1_specs());
  Subevents a(8, ch.a().dims), p(8, ch.p().dims);
  const Task1Values v(ch);
  const Value &cw = v.cw, &acw = v.acw, &bcw = v.bcw, &bahead = v.bahead;
  std::uint32_t a0 = a.add(bit(0), cw, 0, 4), a1 = a.add(bit(0), acw, 4, 6);
  std::uint32_t p0 = p.add(bit(0), bcw, 0, 5), p1 = p.add(bit(0), bahead, 5, 8);
  Pairs r = pairs_of(a, p);
  assert_int_equal(r.triples.size(), 3);
  assert_true(is(r.triples[0], a0, p0, true));
  assert_true(is(r.triples[1], a1, p0, true));
  assert_true(is(r.triples[2], a1, p1, false));
  assert_int_equal(r.dropped, 0);
}

// Intervals are half-open: touching is not overlapping.  Equal starts count
// as perception first (p.start <= a.start).
void test_coinciding_overlap_and_flag(void**) {
  Channels ch(task1_specs());
  Value cw(ch.a()), bcw(ch.p());
  cw.pure(0, kPos);
  bcw.pure(0, kBCw);
  {
    Subevents a(8, ch.a().dims), p(8, ch.p().dims);
    a.add(bit(0), cw, 0, 4);
    p.add(bit(0), bcw, 4, 8);
    assert_int_equal(pairs_of(a, p).triples.size(), 0);
  }
  {
    Subevents a(8, ch.a().dims), p(8, ch.p().dims);
    a.add(bit(0), cw, 4, 6);
    p.add(bit(0), bcw, 0, 4);
    assert_int_equal(pairs_of(a, p).triples.size(), 0);
  }
  {
    Subevents a(8, ch.a().dims), p(8, ch.p().dims);
    a.add(bit(0), cw, 2, 6);
    p.add(bit(0), bcw, 2, 3);
    Pairs r = pairs_of(a, p);
    assert_int_equal(r.triples.size(), 1);
    assert_true(r.triples[0].perception_first);
  }
  {
    Subevents a(8, ch.a().dims), p(8, ch.p().dims);
    a.add(bit(0), cw, 2, 6);
    p.add(bit(0), bcw, 2.5, 3);
    Pairs r = pairs_of(a, p);
    assert_int_equal(r.triples.size(), 1);
    assert_false(r.triples[0].perception_first);
  }
}

// One triple per distinct (A-value, P-value, flag), however many of their
// occurrences coincide: a0 occurs over [0, 1), [2, 3) and [0, 3), p0 over
// [0, 4): all perception first -> one triple.  p0 again over [1, 4)
// (another run with the same value): with a0 over [0, 1) it starts later,
// so (a0, p0, action first) is a second triple; with [2, 3) it is
// perception first again (already there).
void test_coinciding_dedupe(void**) {
  Channels ch(task1_specs());
  Subevents a(8, ch.a().dims), p(8, ch.p().dims);
  Value cw(ch.a()), bcw(ch.p());
  cw.pure(0, kPos);
  bcw.pure(0, kBCw);
  a.add(bit(0), cw, 0, 1);
  a.add(bit(0), cw, 2, 3);
  a.add(bit(0), cw, 0, 3);
  p.add(bit(0), bcw, 0, 4);
  Pairs r = pairs_of(a, p);
  assert_int_equal(r.triples.size(), 1);
  assert_true(is(r.triples[0], 0, 0, true));
  p.add(bit(0), bcw, 1, 4);
  assert_int_equal(p.set().value_count(), 1);
  r = pairs_of(a, p);
  assert_int_equal(r.triples.size(), 2);
  assert_true(is(r.triples[0], 0, 0, true));
  assert_true(is(r.triples[1], 0, 0, false));
}

// Capacity: the distinct triples that do not fit are counted once each
// (added to *dropped), repeated occurrences of a dropped one are not.
void test_coinciding_capacity(void**) {
  Channels ch(task1_specs());
  Subevents a(8, ch.a().dims), p(8, ch.p().dims);
  const Task1Values v(ch);
  const Value &cw = v.cw, &acw = v.acw, &bcw = v.bcw, &bahead = v.bahead;
  a.add(bit(0), cw, 0, 4);
  a.add(bit(0), acw, 4, 6);
  a.add(bit(0), acw, 4, 5);  // repeats (a1, p0, pf) and (a1, p1, af)
  p.add(bit(0), bcw, 0, 5);
  p.add(bit(0), bahead, 4.5, 8);
  Pairs full = pairs_of(a, p);
  assert_int_equal(full.triples.size(), 3);
  Pairs r = pairs_of(a, p, 1, 5);
  assert_int_equal(r.triples.size(), 1);
  assert_true(is(r.triples[0], 0, 0, true));
  assert_int_equal(r.dropped, 5 + 2);
}

// The P-occurrences before p_first_occurrences (the relevant channels'
// spans) come first, whatever the A-occurrence: a0 over [0, 4), a1 over
// [4, 6); p0 (first part) over [0, 8), p1 (second) over [0, 8).  In plain
// order the triples are (a0, p0), (a0, p1), (a1, p0), (a1, p1); with
// p_first_occurrences 1, (a0, p0), (a1, p0), (a0, p1), (a1, p1), so that a
// cap of 2 keeps both of p0's.
void test_coinciding_first_occurrences(void**) {
  Channels ch(task1_specs());
  Subevents a(8, ch.a().dims), p(8, ch.p().dims);
  const Task1Values v(ch);
  const Value &cw = v.cw, &acw = v.acw, &bcw = v.bcw, &bahead = v.bahead;
  a.add(bit(0), cw, 0, 4);
  a.add(bit(0), acw, 4, 6);
  p.add(bit(0), bcw, 0, 8);
  p.add(bit(0), bahead, 0, 8);
  Pairs plain = pairs_of(a, p);
  assert_int_equal(plain.triples.size(), 4);
  assert_true(is(plain.triples[1], 0, 1, true));
  Pairs first = pairs_of(a, p, 64, 0, 1);
  assert_int_equal(first.triples.size(), 4);
  assert_true(is(first.triples[0], 0, 0, true));
  assert_true(is(first.triples[1], 1, 0, true));
  assert_true(is(first.triples[2], 0, 1, true));
  assert_true(is(first.triples[3], 1, 1, true));
  Pairs capped = pairs_of(a, p, 2, 0, 1);
  assert_int_equal(capped.triples.size(), 2);
  assert_true(is(capped.triples[0], 0, 0, true) && is(capped.triples[1], 1, 0, true));
  assert_int_equal(capped.dropped, 2);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_overlapping_p_events),
      cmocka_unit_test(test_overlapping_p_events_truncated),
      cmocka_unit_test(test_overlapping_p_events_from_segmenter),
      cmocka_unit_test(test_coinciding_pairs),
      cmocka_unit_test(test_coinciding_first_occurrences),
      cmocka_unit_test(test_coinciding_overlap_and_flag),
      cmocka_unit_test(test_coinciding_dedupe),
      cmocka_unit_test(test_coinciding_capacity),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
