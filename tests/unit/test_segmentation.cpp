// Event segmentation (DESIGN.md step 2, "Vocabulary"): the timeline ring,
// A-events and P-events from the Segmenter, segments read back from the
// timeline, and the subevents enumerated from them.
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// Task 1 channels: global 0 rotation, 1 motion, 2 bearing.
constexpr std::uint32_t kRot = 0, kMot = 1, kBear = 2;
// A-side indices.
constexpr unsigned kR = 0, kM = 1;

// ------------------------------------------------------------ timeline

void test_timeline_ring(void**) {
  Memory m(4096);
  Timeline tl;
  assert_true(tl.init(m.arena(), 4, 2));
  assert_true(tl.empty());
  assert_false(tl.full());
  for (int k = 0; k < 4; ++k) {
    const Label l[2] = {static_cast<Label>(k), static_cast<Label>(k + 10)};
    assert_false(tl.append(double(k), l, k % 2 == 0));
  }
  assert_true(tl.full());
  assert_int_equal(tl.first_seq(), 0);
  assert_int_equal(tl.last_seq(), 3);
  for (std::uint64_t s = 0; s < 4; ++s) assert_true(tl.holds(s));
  assert_false(tl.holds(4));
  assert_true(tl.start(2) == 2.0);
  assert_int_equal(tl.labels(2)[0], 2);
  assert_int_equal(tl.labels(2)[1], 12);
  assert_true(tl.p_event_start(2));
  assert_false(tl.p_event_start(1));

  // A fifth record evicts the oldest; sequence numbers go on.
  const Label l4[2] = {4, 14};
  assert_true(tl.append(4.0, l4, false));
  assert_int_equal(tl.first_seq(), 1);
  assert_int_equal(tl.last_seq(), 4);
  assert_false(tl.holds(0));
  assert_true(tl.holds(1) && tl.holds(4));
  assert_true(tl.start(4) == 4.0);
  assert_int_equal(tl.labels(4)[0], 4);
  assert_false(tl.p_event_start(4));
  assert_true(tl.start(1) == 1.0);  // untouched by the wrap-around
  assert_int_equal(tl.labels(1)[1], 11);

  // Cleared: nothing held, and a stale number never comes back.
  tl.clear();
  assert_true(tl.empty());
  assert_false(tl.holds(4));
  const Label l5[2] = {5, 15};
  assert_false(tl.append(5.0, l5, true));
  assert_int_equal(tl.first_seq(), 5);
  assert_int_equal(tl.last_seq(), 5);
  assert_false(tl.holds(4));
}

// ------------------------------------------------------------ A-events

// An A-event opens when an action channel leaves rest and closes on the
// tick on which every action channel is back at rest; changing between
// active labels, or handing over from one channel to another, keeps it
// open.  Ticks without a change add no record.
void test_a_event_open_close(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 64, 0.0);
  d.tick(0.0);  // seq 0: all at rest
  assert_false(d.segmenter().a_open());
  d.tick(1.0);  // unchanged: no record
  assert_int_equal(d.timeline().last_seq(), 0);
  d.set(kRot, kPos);
  d.tick(2.0);  // seq 1
  assert_true(d.segmenter().a_open());
  assert_true(d.segmenter().a_start() == 2.0);
  d.tick(3.0);
  d.set(kRot, kNeg);
  assert_false(d.tick(4.0));  // seq 2: still active
  d.set(kRot, kRest);
  d.set(kMot, kPos);
  assert_false(d.tick(5.0));  // seq 3: motion carries it on
  d.set(kMot, kRest);
  assert_true(d.tick(6.0));  // seq 4: every action at rest
  assert_false(d.segmenter().a_open());
  assert_int_equal(d.closed.size(), 1);
  const ClosedAEvent& a = d.closed[0];
  assert_int_equal(a.first_seq, 1);
  assert_int_equal(a.last_seq, 3);
  assert_true(a.start == 2.0 && a.end == 6.0);
  assert_false(a.cut);
  d.tick(7.0);
  assert_int_equal(d.closed.size(), 1);
  // The next one starts fresh.
  d.set(kRot, kPos);
  d.tick(8.0);  // seq 5
  assert_true(d.segmenter().a_open() && d.segmenter().a_start() == 8.0);
  d.set(kRot, kRest);
  d.tick(8.5);
  assert_int_equal(d.closed.size(), 2);
  assert_int_equal(d.closed[1].first_seq, 5);
  assert_int_equal(d.closed[1].last_seq, 5);
  assert_true(d.closed[1].start == 8.0 && d.closed[1].end == 8.5);
  // Perception changes alone neither open nor close A-events.
  d.set_value(kBear, 1);
  d.tick(9.0);
  assert_false(d.segmenter().a_open());
  assert_int_equal(d.closed.size(), 2);
}

// max_a_event_seconds = 5: the A-event is cut on the first tick at least
// 5 s after it started, and the action goes on in a new A-event from that
// tick (a record is written there even though nothing changed).
void test_a_event_cut_at_max_length(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 64, 5.0);
  d.set(kRot, kPos);
  d.tick(0.0);  // seq 0
  d.tick(2.5);
  assert_false(d.tick(4.999));
  assert_true(d.tick(5.0));  // cut; seq 1 opens the next
  assert_int_equal(d.closed.size(), 1);
  assert_int_equal(d.closed[0].first_seq, 0);
  assert_int_equal(d.closed[0].last_seq, 0);
  assert_true(d.closed[0].start == 0.0 && d.closed[0].end == 5.0);
  assert_true(d.closed[0].cut);
  assert_true(d.segmenter().a_open());
  assert_true(d.segmenter().a_start() == 5.0);
  assert_int_equal(d.timeline().last_seq(), 1);
  assert_true(d.timeline().start(1) == 5.0);
  d.set(kRot, kRest);
  assert_true(d.tick(7.0));  // ends normally
  assert_int_equal(d.closed.size(), 2);
  assert_int_equal(d.closed[1].first_seq, 1);
  assert_int_equal(d.closed[1].last_seq, 1);
  assert_true(d.closed[1].start == 5.0 && d.closed[1].end == 7.0);
  assert_false(d.closed[1].cut);
}

// Timeline of 3 records.  The A-event is cut when appending would drop its
// own first record, and handed over while the timeline still holds it;
// dropping older records (before the A-event) does not cut it.
//   t=0 rest (seq 0); t=1 R=1 (seq 1, the A-event's first); t=2 R=-1
//   (seq 2, full); t=3 R=1: the drop takes seq 0 only, no cut (seq 3);
//   t=4 R=-1: the drop would take seq 1 -> cut [1, 4) over seq 1..3,
//   then the A-event goes on from seq 4.
void test_a_event_cut_when_timeline_full(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 3, 0.0);
  bool held_when_closed = false;
  d.on_close = [&](const ClosedAEvent& a) {
    held_when_closed = d.timeline().holds(a.first_seq) && d.timeline().holds(a.last_seq);
  };
  d.tick(0.0);
  d.set(kRot, kPos);
  d.tick(1.0);
  d.set(kRot, kNeg);
  d.tick(2.0);
  assert_true(d.timeline().full());
  d.set(kRot, kPos);
  assert_false(d.tick(3.0));
  assert_int_equal(d.records_dropped, 1);
  assert_int_equal(d.timeline().first_seq(), 1);
  d.set(kRot, kNeg);
  assert_true(d.tick(4.0));
  assert_true(held_when_closed);
  assert_int_equal(d.closed.size(), 1);
  const ClosedAEvent& a = d.closed[0];
  assert_int_equal(a.first_seq, 1);
  assert_int_equal(a.last_seq, 3);
  assert_true(a.start == 1.0 && a.end == 4.0);
  assert_true(a.cut);
  assert_int_equal(d.records_dropped, 2);
  assert_true(d.segmenter().a_open() && d.segmenter().a_start() == 4.0);
  d.tick(5.0);
  d.set(kRot, kRest);
  assert_true(d.tick(6.0));
  assert_int_equal(d.closed.size(), 2);
  assert_int_equal(d.closed[1].first_seq, 4);
  assert_int_equal(d.closed[1].last_seq, 4);
  assert_true(d.closed[1].start == 4.0 && d.closed[1].end == 6.0);
  assert_false(d.closed[1].cut);
}

// ------------------------------------------------------------ P-events

// Task 2 channels: 2 bearing has the *segment* role, 3 affiliation the
// *event* role.  Only affiliation changes (and the first record) start
// P-events; bearing and action changes only add records (segments).
void test_p_event_roles(void**) {
  Channels ch(task2_specs());
  SegDriver d(ch, 64, 0.0);
  d.tick(0.0);  // first record: a P-event
  d.set_value(2, 1);
  d.tick(1.0);  // bearing: segment only
  assert_int_equal(d.timeline().last_seq(), 1);
  assert_false(d.timeline().p_event_start(1));
  d.set_value(3, 2);
  d.tick(2.0);  // affiliation enemy: P-event
  d.set_value(0, 1);
  d.tick(3.0);  // rotation: no P-event
  d.set_value(2, 0);
  d.set_value(1, 1);
  d.tick(4.0);  // bearing and firing: no P-event
  d.set_value(3, 1);
  d.set_value(2, -1);
  d.tick(5.0);  // affiliation friend (with bearing): P-event
  d.tick(6.0);  // nothing: no record
  assert_int_equal(d.p_events, 3);
  assert_int_equal(d.p_event_times.size(), 3);
  assert_true(d.p_event_times[0] == 0.0 && d.p_event_times[1] == 2.0 && d.p_event_times[2] == 5.0);
  assert_int_equal(d.timeline().last_seq(), 5);
  const bool expected[6] = {true, false, true, false, false, true};
  for (std::uint64_t s = 0; s < 6; ++s)
    assert_int_equal(d.timeline().p_event_start(s), expected[s]);
}

// Task 1: bearing has the event role, so every bearing change starts one.
void test_p_event_task1(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 64, 0.0);
  d.tick(0.0);
  d.set_value(kBear, 1);
  d.tick(1.0);
  d.set(kRot, kPos);
  d.tick(2.0);
  d.set_value(kBear, 0);
  d.tick(3.0);
  d.set_value(kBear, 0);  // the same value again: no change
  d.tick(4.0);
  assert_int_equal(d.p_events, 3);
}

// ------------------------------------------------------------ read_segments

// Records in which only the other side changed merge into one segment.
//   t:      0    1    2    3    4    5    | 6
//   R       0    0    1    1    1    1    | 0   -> A-event [2, 6), seq 2..5
//   M       0    0    0    0    1    1    | 0
//   B       100  1    1    0    0    100  |
// A-side segments: [2, 4) (R=1, M=0), [4, 6) (R=1, M=1).
// P-side, records 1..5 over [1, 6): [1, 3) B=1, [3, 5) B=0, [5, 6) B=100.
void test_read_segments_merging(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 64, 0.0);
  std::vector<Segment> a_segs, p_segs, a_clip, a_short;
  std::vector<std::vector<Label>> a_labels, p_labels;
  d.on_close = [&](const ClosedAEvent& a) {
    assert_int_equal(a.first_seq, 2);
    assert_int_equal(a.last_seq, 5);
    a_segs = read(d.timeline(), ch, COIL_KIND_ACTION, a.first_seq, a.last_seq, a.start, a.end);
    for (const Segment& s : a_segs) a_labels.emplace_back(s.labels, s.labels + ch.count());
    p_segs = read(d.timeline(), ch, COIL_KIND_PERCEPTION, 1, a.last_seq, 1.0, a.end);
    for (const Segment& s : p_segs) p_labels.emplace_back(s.labels, s.labels + ch.count());
    a_clip = read(d.timeline(), ch, COIL_KIND_ACTION, a.first_seq, a.last_seq, 2.5, 5.5);
    a_short = read(d.timeline(), ch, COIL_KIND_ACTION, a.first_seq, a.last_seq, a.start, a.end, 1);
  };
  d.tick(0.0);
  d.set_value(kBear, 1);
  d.tick(1.0);
  d.set(kRot, kPos);
  d.tick(2.0);
  d.set_value(kBear, 0);
  d.tick(3.0);
  d.set(kMot, kPos);
  d.tick(4.0);
  d.set_value(kBear, 100);
  d.tick(5.0);
  d.set(kRot, kRest);
  d.set(kMot, kRest);
  assert_true(d.tick(6.0));

  assert_int_equal(a_segs.size(), 2);
  assert_true(a_segs[0].start == 2.0 && a_segs[0].end == 4.0);
  assert_true(a_segs[1].start == 4.0 && a_segs[1].end == 6.0);
  assert_int_equal(a_labels[0][kRot], kPos);
  assert_int_equal(a_labels[0][kMot], kRest);
  assert_int_equal(a_labels[1][kRot], kPos);
  assert_int_equal(a_labels[1][kMot], kPos);

  assert_int_equal(p_segs.size(), 3);
  assert_true(p_segs[0].start == 1.0 && p_segs[0].end == 3.0);
  assert_true(p_segs[1].start == 3.0 && p_segs[1].end == 5.0);
  assert_true(p_segs[2].start == 5.0 && p_segs[2].end == 6.0);
  assert_int_equal(p_labels[0][kBear], kBCw);
  assert_int_equal(p_labels[1][kBear], kBAhead);
  assert_int_equal(p_labels[2][kBear], kBNone);

  // Clipped to [2.5, 5.5).
  assert_int_equal(a_clip.size(), 2);
  assert_true(a_clip[0].start == 2.5 && a_clip[0].end == 4.0);
  assert_true(a_clip[1].start == 4.0 && a_clip[1].end == 5.5);
  // Room for one segment: the first, whole (merging still runs).
  assert_int_equal(a_short.size(), 1);
  assert_true(a_short[0].start == 2.0 && a_short[0].end == 4.0);
}

// Task 2: a segment-role change (bearing) splits the P-segments of the
// current P-event without starting a new one.
//   t=0 rest | t=1 enemy (P-event) | t=2 bearing 1 | t=3 R=1 (A-event)
//   | t=4 bearing 0 | t=5 R=0: A-event [3,5), one P-event [1,5) with
//   P-segments [1,2) (100, enemy), [2,4) (1, enemy; the rotation record at
//   3 merges in), [4,5) (0, enemy).
void test_segment_role_splits_p_segments(void**) {
  Channels ch(task2_specs());
  SegDriver d(ch, 64, 0.0);
  std::vector<PEventRange> pe(8);
  std::vector<Segment> segs;
  std::vector<std::vector<Label>> labels;
  d.on_close = [&](const ClosedAEvent& a) {
    pe.resize(overlapping_p_events(d.timeline(), a, pe.data(), 8));
    if (pe.size() != 1) return;
    segs = read(d.timeline(), ch, COIL_KIND_PERCEPTION, pe[0].first_seq, pe[0].last_seq,
                pe[0].start, pe[0].end);
    for (const Segment& s : segs) labels.emplace_back(s.labels, s.labels + ch.count());
  };
  d.tick(0);
  d.set_value(3, 2);
  d.tick(1);
  d.set_value(2, 1);
  d.tick(2);
  d.set_value(0, 1);
  d.tick(3);
  d.set_value(2, 0);
  d.tick(4);
  d.set_value(0, 0);
  assert_true(d.tick(5));
  assert_int_equal(d.p_events, 2);
  assert_int_equal(pe.size(), 1);
  assert_true(pe[0].start == 1.0 && pe[0].end == 5.0);
  assert_int_equal(segs.size(), 3);
  assert_true(segs[0].start == 1.0 && segs[0].end == 2.0);
  assert_true(segs[1].start == 2.0 && segs[1].end == 4.0);
  assert_true(segs[2].start == 4.0 && segs[2].end == 5.0);
  assert_int_equal(labels[0][2], kBNone);
  assert_int_equal(labels[1][2], kBCw);
  assert_int_equal(labels[2][2], kBAhead);
  for (int i = 0; i < 3; ++i) assert_int_equal(labels[static_cast<std::size_t>(i)][3], 2);
}

// P-events and segments over a mask of perception channels: a change of a
// channel outside the mask splits nothing.  Two event-role channels,
// target and noise (0/1, starting at 0), one action:
//   t:       0   1   2   3   4
//   R        0   0   1   1   0    -> A-event [2, 4), seq 2..3
//   target   0   1   1   1   1
//   noise    0   0   0   1   1
// Unmasked (the timeline's flags): P-events [1, 3) and [3, 4).
// Mask {target}: one P-event [1, 4) (noise at 3 starts none).
// Mask {noise}: [0, 3) (the first record always starts one) and [3, 4).
// Mask {}: one P-event [0, 4).
// read_segments over records 1..3, [1, 4): unmasked [1, 3), [3, 4);
// mask {target}: one segment [1, 4).
void test_p_events_and_segments_masked(void**) {
  Channels ch({action("rotation", {-1, 0, 1}, 0), perception("target", {0, 1}, 0),
               perception("noise", {0, 1}, 0)});
  SegDriver d(ch, 64, 0.0);
  std::vector<PEventRange> all(8), target(8), noise(8), none(8);
  std::vector<Segment> segs, segs_target;
  d.on_close = [&](const ClosedAEvent& a) {
    assert_int_equal(a.first_seq, 2);
    assert_int_equal(a.last_seq, 3);
    all.resize(overlapping_p_events(d.timeline(), a, all.data(), 8));
    target.resize(overlapping_p_events(d.timeline(), a, target.data(), 8, &ch.set(), bit(0)));
    noise.resize(overlapping_p_events(d.timeline(), a, noise.data(), 8, &ch.set(), bit(1)));
    none.resize(overlapping_p_events(d.timeline(), a, none.data(), 8, &ch.set(), 0));
    segs.resize(8);
    segs.resize(read_segments(d.timeline(), ch.set(), COIL_KIND_PERCEPTION, 1, a.last_seq, 1.0,
                              a.end, segs.data(), 8));
    segs_target.resize(8);
    segs_target.resize(read_segments(d.timeline(), ch.set(), COIL_KIND_PERCEPTION, 1, a.last_seq,
                                     1.0, a.end, segs_target.data(), 8, bit(0)));
  };
  d.tick(0);
  d.set(1, 1);
  d.tick(1);
  d.set(0, kPos);
  d.tick(2);
  d.set(2, 1);
  d.tick(3);
  d.set(0, kRest);
  assert_true(d.tick(4));
  assert_int_equal(d.closed.size(), 1);

  assert_int_equal(all.size(), 2);
  assert_true(all[0].start == 1.0 && all[0].end == 3.0);
  assert_true(all[1].start == 3.0 && all[1].end == 4.0);
  assert_int_equal(target.size(), 1);
  assert_true(target[0].start == 1.0 && target[0].end == 4.0);
  assert_int_equal(target[0].first_seq, 1);
  assert_int_equal(target[0].last_seq, 3);
  assert_int_equal(noise.size(), 2);
  assert_true(noise[0].start == 0.0 && noise[0].end == 3.0);
  assert_true(noise[1].start == 3.0 && noise[1].end == 4.0);
  assert_int_equal(none.size(), 1);
  assert_true(none[0].start == 0.0 && none[0].end == 4.0);

  assert_int_equal(segs.size(), 2);
  assert_true(segs[0].start == 1.0 && segs[0].end == 3.0);
  assert_true(segs[1].start == 3.0 && segs[1].end == 4.0);
  assert_int_equal(segs_target.size(), 1);
  assert_true(segs_target[0].start == 1.0 && segs_target[0].end == 4.0);
}

// ------------------------------------------------------------ subevents

// min_a_subevent_seconds: runs shorter than the minimum make no subevent.
// Rotation 1 over [0, 1), -1 over [1, 1.2), 1 over [1.2, 3.2).  Runs of up
// to 2 segments: [0] 1 s, [1] 0.2 s, [2] 2 s, [0-1] 1.2 s, [1-2] 2.2 s.
// A minimum of 0.5 s drops [1] only; of 1.5 s, [0], [1] and [0-1].
void test_runs_shorter_than_minimum(void**) {
  Channels ch(task1_specs());
  auto cw = ch.rest_labels(), acw = ch.rest_labels();
  cw[kRot] = kPos;
  acw[kRot] = kNeg;
  const std::vector<Segment> segs = {segment(0, 1, cw), segment(1, 1.2, acw),
                                     segment(1.2, 3.2, cw)};
  coil::SubeventLimits lim{2, 4, true};
  Subevents all(64, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, segs, lim, all);
  assert_int_equal(all.set().occurrence_count(), 5);
  lim.min_seconds = 0.5;
  Subevents half(64, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, segs, lim, half);
  assert_int_equal(half.set().occurrence_count(), 4);
  assert_int_equal(half.find(bit(kR), 1, 1.2), -1);
  assert_true(half.find(bit(kR), 1, 3.2) >= 0);
  lim.min_seconds = 1.5;
  Subevents longer(64, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, segs, lim, longer);
  assert_int_equal(longer.set().occurrence_count(), 2);
  assert_true(longer.find(bit(kR), 1.2, 3.2) >= 0);
  assert_true(longer.find(bit(kR), 1, 3.2) >= 0);
}

// Rotation 1 over [0, 1), -1 over [1, 2), 1 over [2, 4); motion at rest.
// Runs of at most 2 segments: [0], [1], [2], [0-1], [1-2]: 5 occurrences,
// all spanning rotation only (motion never leaves rest).  Values in labels
// (coordinates are positions, label -1 -> 0, 0 -> 0.5, 1 -> 1):
//   [0] and [2]: 1 (one value; position 1), [1]: -1 (position 0),
//   [0-1]: (1 - 1) / 2 = 0 (position (1 + 0) / 2 = 0.5),
//   [1-2]: (1 (-1) + 2 (1)) / 3 = 1/3 (position (0 + 2) / 3 = 2/3).
// Up to 3 segments adds [0-2]: (1 - 1 + 2) / 4 = 0.5 (position 3/4).
// Up to 1: 3 runs.
void test_runs_up_to_max_segments(void**) {
  Channels ch(task1_specs());
  const SideSpace& as = ch.a();
  auto cw = ch.rest_labels(), acw = ch.rest_labels();
  cw[kRot] = kPos;
  acw[kRot] = kNeg;
  const std::vector<Segment> segs = {segment(0, 1, cw), segment(1, 2, acw), segment(2, 4, cw)};
  const std::uint32_t o = as.slots[kR].offset;

  Subevents two(64, as.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_ACTION, segs, {2, 4, true}, two), 0);
  assert_int_equal(two.set().occurrence_count(), 5);
  assert_int_equal(two.count_span(bit(kR)), 5);
  assert_int_equal(two.set().value_count(), 4);
  auto value_at = [&](Subevents& s, double a, double b) {
    int i = s.find(bit(kR), a, b);
    assert_true(i >= 0);
    return s.set().occurrence(static_cast<std::uint32_t>(i)).value;
  };
  assert_int_equal(value_at(two, 0, 1), value_at(two, 2, 4));
  assert_true(two.set().coords(value_at(two, 0, 1))[o] == 1.0);
  assert_true(two.set().coords(value_at(two, 1, 2))[o] == 0.0);
  assert_true(two.set().coords(value_at(two, 0, 2))[o] == 0.5);
  assert_true(near(two.set().coords(value_at(two, 1, 4))[o], 2.0 / 3.0));
  // The same means read back in labels.
  assert_true(as.summary(kR, two.set().coords(value_at(two, 1, 2))) == -1.0);
  assert_true(as.summary(kR, two.set().coords(value_at(two, 0, 2))) == 0.0);
  assert_true(near(as.summary(kR, two.set().coords(value_at(two, 1, 4))), 1.0 / 3.0));
  assert_int_equal(two.find(bit(kR), 0, 4), -1);

  Subevents three(64, as.dims);
  enumerate(ch, COIL_KIND_ACTION, segs, {3, 4, true}, three);
  assert_int_equal(three.set().occurrence_count(), 6);
  assert_true(three.set().coords(value_at(three, 0, 4))[o] == 0.75);
  assert_true(as.summary(kR, three.set().coords(value_at(three, 0, 4))) == 0.5);

  Subevents one(64, as.dims);
  enumerate(ch, COIL_KIND_ACTION, segs, {1, 4, true}, one);
  assert_int_equal(one.set().occurrence_count(), 3);
  assert_int_equal(one.set().value_count(), 2);
}

// Spans up to max_span channels: one segment turning and moving gives
// {R}, {M} and {R, M} with max_span 2, only the singletons with 1.  The
// same on the P side (Task 2: bearing and affiliation).
void test_spans_up_to_max_span(void**) {
  Channels ch(task1_specs());
  auto both = ch.rest_labels();
  both[kRot] = kPos;
  both[kMot] = kPos;
  Subevents s2(16, ch.a().dims), s1(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, {segment(0, 1, both)}, {3, 2, true}, s2);
  enumerate(ch, COIL_KIND_ACTION, {segment(0, 1, both)}, {3, 1, true}, s1);
  assert_int_equal(s2.set().occurrence_count(), 3);
  assert_true(s2.find(bit(kR) | bit(kM), 0, 1) >= 0);
  assert_int_equal(s1.set().occurrence_count(), 2);
  assert_true(s1.find(bit(kR), 0, 1) >= 0 && s1.find(bit(kM), 0, 1) >= 0);
  assert_int_equal(s1.find(bit(kR) | bit(kM), 0, 1), -1);

  Channels ch2(task2_specs());
  auto p = ch2.rest_labels();
  p[2] = ch2.index(2, 1);
  p[3] = ch2.index(3, 2);
  Subevents p2(16, ch2.p().dims), p1(16, ch2.p().dims);
  enumerate(ch2, COIL_KIND_PERCEPTION, {segment(0, 1, p)}, {3, 4, false}, p2);
  enumerate(ch2, COIL_KIND_PERCEPTION, {segment(0, 1, p)}, {3, 1, false}, p1);
  assert_int_equal(p2.set().occurrence_count(), 3);
  assert_int_equal(p1.set().occurrence_count(), 2);
}

// DESIGN.md: an A-subevent spans only action channels that leave rest
// somewhere in its run.
//   s0 [0, 1): R=1, M=0;  s1 [1, 2): R=1, M=1;  s2 [2, 3): R=0, M=1.
// Runs and their allowed spans (active channels):
//   [0] {R}: 1 subset; [1] {R, M}: 3; [2] {M}: 1; [0-1], [1-2], [0-2]
//   {R, M}: 3 each -> 14 occurrences.  Without the rule every run has all
//   3 subsets -> 18.
void test_active_spans_only(void**) {
  Channels ch(task1_specs());
  const SideSpace& as = ch.a();
  auto l0 = ch.rest_labels(), l1 = ch.rest_labels(), l2 = ch.rest_labels();
  l0[kRot] = kPos;
  l1[kRot] = kPos;
  l1[kMot] = kPos;
  l2[kMot] = kPos;
  const std::vector<Segment> segs = {segment(0, 1, l0), segment(1, 2, l1), segment(2, 3, l2)};
  const Span R = bit(kR), M = bit(kM);

  Subevents act(64, as.dims);
  enumerate(ch, COIL_KIND_ACTION, segs, {3, 4, true}, act);
  assert_int_equal(act.set().occurrence_count(), 14);
  assert_int_equal(act.find(M, 0, 1), -1);      // motion at rest in s0
  assert_int_equal(act.find(R | M, 0, 1), -1);  // nor with rotation
  assert_int_equal(act.find(R, 2, 3), -1);      // rotation at rest in s2
  assert_true(act.find(R, 0, 1) >= 0);
  assert_true(act.find(M, 2, 3) >= 0);
  // Motion over [0, 2) is active (in s1): its mean 0.5 in labels, position
  // (0.5 + 1) / 2 = 0.75; rotation over [0, 3) is (1 + 1 + 0) / 3 = 2/3 in
  // labels, position (1 + 1 + 0.5) / 3 = 5/6.
  int i = act.find(M, 0, 2);
  assert_true(i >= 0);
  assert_true(act.set().coords(act.set().occurrence(std::uint32_t(i)).value)[as.slots[kM].offset] ==
              0.75);
  assert_true(as.summary(kM, act.set().coords(act.set().occurrence(std::uint32_t(i)).value)) ==
              0.5);
  i = act.find(R, 0, 3);
  assert_true(i >= 0);
  assert_true(near(act.set().coords(act.set().occurrence(std::uint32_t(i)).value)[0], 5.0 / 6.0));
  assert_true(near(as.summary(kR, act.set().coords(act.set().occurrence(std::uint32_t(i)).value)),
                   2.0 / 3.0));

  Subevents all(64, as.dims);
  enumerate(ch, COIL_KIND_ACTION, segs, {3, 4, false}, all);
  assert_int_equal(all.set().occurrence_count(), 18);
  i = all.find(M, 0, 1);
  assert_true(i >= 0);  // "not moving": label 0, position 0.5
  assert_true(all.set().coords(all.set().occurrence(std::uint32_t(i)).value)[as.slots[kM].offset] ==
              0.5);
}

// Values are weighted by time, not by segment count: rotation 1 for 1 s
// then -1 for 3 s has mean (1 - 3) / 4 = -0.5 in labels (by count it
// would be 0); in positions (1 * 1 + 3 * 0) / 4 = 0.25 (by count 0.5).
// Nominal: affiliation none 1 s, friend 1 s, enemy 2 s -> (1/4, 1/4, 1/2).
void test_time_weighted_values(void**) {
  Channels ch(task1_specs());
  auto cw = ch.rest_labels(), acw = ch.rest_labels();
  cw[kRot] = kPos;
  acw[kRot] = kNeg;
  Subevents s(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, {segment(10, 11, cw), segment(11, 14, acw)}, {3, 4, true}, s);
  int i = s.find(bit(kR), 10, 14);
  assert_true(i >= 0);
  assert_true(s.set().coords(s.set().occurrence(std::uint32_t(i)).value)[0] == 0.25);
  assert_true(ch.a().summary(kR, s.set().coords(s.set().occurrence(std::uint32_t(i)).value)) ==
              -0.5);

  Channels ch2(task2_specs());
  auto a = ch2.rest_labels(), b = ch2.rest_labels(), c = ch2.rest_labels();
  b[3] = ch2.index(3, 1);
  c[3] = ch2.index(3, 2);
  Subevents p(64, ch2.p().dims);
  enumerate(ch2, COIL_KIND_PERCEPTION, {segment(0, 1, a), segment(1, 2, b), segment(2, 4, c)},
            {3, 4, false}, p);
  i = p.find(bit(1), 0, 4);
  assert_true(i >= 0);
  const double* x = p.set().coords(p.set().occurrence(std::uint32_t(i)).value);
  const std::uint32_t o = ch2.p().slots[1].offset;
  assert_true(x[o] == 0.25 && x[o + 1] == 0.25 && x[o + 2] == 0.5);
}

// A channel held at one label over the run gets the label exactly, so that
// pure values of any durations are equal (and share one value index):
// rotation 1 over [0, 0.1) and [0.1, 0.3) (motion changes in between) is
// 1 over [0, 0.3) exactly; 0.1/0.3 + 0.2/0.3 would not be.
void test_pure_values_exact(void**) {
  Channels ch(task1_specs());
  auto l0 = ch.rest_labels(), l1 = ch.rest_labels();
  l0[kRot] = kPos;
  l1[kRot] = kPos;
  l1[kMot] = kNeg;
  Subevents s(64, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, {segment(0.0, 0.1, l0), segment(0.1, 0.3, l1)}, {3, 4, true}, s);
  int i = s.find(bit(kR), 0.0, 0.3), j = s.find(bit(kR), 0.0, 0.1), k = s.find(bit(kR), 0.1, 0.3);
  assert_true(i >= 0 && j >= 0 && k >= 0);
  const std::uint32_t vi = s.set().occurrence(std::uint32_t(i)).value;
  assert_true(s.set().coords(vi)[0] == 1.0);  // label 1: position 1
  assert_int_equal(vi, s.set().occurrence(std::uint32_t(j)).value);
  assert_int_equal(vi, s.set().occurrence(std::uint32_t(k)).value);

  // Nominal one-hot, exactly.
  Channels ch2(task2_specs());
  auto p0 = ch2.rest_labels(), p1 = ch2.rest_labels();
  p0[3] = ch2.index(3, 2);
  p1[3] = ch2.index(3, 2);
  p1[2] = ch2.index(2, 1);
  Subevents p(64, ch2.p().dims);
  enumerate(ch2, COIL_KIND_PERCEPTION, {segment(0.0, 0.1, p0), segment(0.1, 0.3, p1)},
            {3, 4, false}, p);
  i = p.find(bit(1), 0.0, 0.3);
  assert_true(i >= 0);
  const double* x = p.set().coords(p.set().occurrence(std::uint32_t(i)).value);
  const std::uint32_t o = ch2.p().slots[1].offset;
  assert_true(x[o] == 0.0 && x[o + 1] == 0.0 && x[o + 2] == 1.0);
}

// A set without room for every occurrence drops whole span sizes, largest
// first: sizes 1, 2, ... are kept while all the occurrences of each fit in
// the room left, and every occurrence of the larger sizes is dropped and
// counted.  What is kept never depends on the order of enumeration.
//
// The segments of test_active_spans_only: s0 R; s1 R, M; s2 M (active).
// Runs (max 3 segments) and their active channels k, with C(k, 1) and
// C(k, 2) occurrences:
//   [0] {R} 1, 0;  [1] {R, M} 2, 1;  [2] {M} 1, 0;
//   [0-1], [1-2], [0-2] {R, M} 2, 1 each
// Size 1: 1 + 2 + 1 + 3 * 2 = 10 occurrences; size 2: 1 + 3 = 4; total 14.
//   capacity 14: all kept, nothing dropped; largest_span is max_span (4):
//     no size was dropped (sizes 3 and 4 make no occurrence here);
//   capacity 12: size 1 (10) fits, size 2 (4) does not fit the 2 left:
//     10 kept, 4 dropped, no {R, M} at all (dropping in enumeration order
//     would have kept the first two pairs and dropped 2);
//   capacity 9: not even size 1 fits: nothing kept, all 14 dropped;
//   capacity 13 with 3 occurrences already in it: room 10, size 1 fits
//     exactly, size 2 dropped: 13 occurrences, 4 dropped.
void test_subevent_capacity(void**) {
  Channels ch(task1_specs());
  const SideSpace& as = ch.a();
  auto l0 = ch.rest_labels(), l1 = ch.rest_labels(), l2 = ch.rest_labels();
  l0[kRot] = kPos;
  l1[kRot] = kPos;
  l1[kMot] = kPos;
  l2[kMot] = kPos;
  const std::vector<Segment> segs = {segment(0, 1, l0), segment(1, 2, l1), segment(2, 3, l2)};
  const Span R = bit(kR), M = bit(kM);
  const coil::SubeventLimits lim{3, 4, true};

  Subevents full(14, as.dims);
  coil::SubeventCount c = enumerate_count(ch, COIL_KIND_ACTION, segs, lim, full);
  assert_int_equal(c.dropped, 0);
  assert_int_equal(c.largest_span, 4);
  assert_int_equal(full.set().occurrence_count(), 14);
  assert_int_equal(full.count_span(R) + full.count_span(M), 10);
  assert_int_equal(full.count_span(R | M), 4);

  Subevents some(12, as.dims);
  c = enumerate_count(ch, COIL_KIND_ACTION, segs, lim, some);
  assert_int_equal(c.dropped, 4);
  assert_int_equal(c.largest_span, 1);
  assert_int_equal(some.set().occurrence_count(), 10);
  assert_int_equal(some.count_span(R), 5);  // [0], [1], [0-1], [1-2], [0-2]
  assert_int_equal(some.count_span(M), 5);  // [1], [2], [0-1], [1-2], [0-2]
  assert_int_equal(some.count_span(R | M), 0);

  Subevents none(9, as.dims);
  c = enumerate_count(ch, COIL_KIND_ACTION, segs, lim, none);
  assert_int_equal(c.dropped, 14);
  assert_int_equal(c.largest_span, 0);
  assert_int_equal(none.set().occurrence_count(), 0);

  Subevents used(13, as.dims);
  Value v(as);
  v.pure(kR, kNeg);
  for (int k = 0; k < 3; ++k) used.add(R, v, 10 + k, 11 + k);
  c = enumerate_count(ch, COIL_KIND_ACTION, segs, lim, used);
  assert_int_equal(c.dropped, 4);
  assert_int_equal(c.largest_span, 1);
  assert_int_equal(used.set().occurrence_count(), 13);
  assert_int_equal(used.count_span(R | M), 0);

  // The same rule against a per-call limit below the room (an A-event's
  // P-events share the set): 12 allowed of 64 is capacity 12 above.
  coil::SubeventLimits capped = lim;
  capped.max_occurrences = 12;
  Subevents big(64, as.dims);
  c = enumerate_count(ch, COIL_KIND_ACTION, segs, capped, big);
  assert_int_equal(c.dropped, 4);
  assert_int_equal(c.largest_span, 1);
  assert_int_equal(big.set().occurrence_count(), 10);

  // The old 5-occurrence case (rotation only, size 1 alone) in room for 3:
  // its one size does not fit, so all 5 are dropped.
  auto cw = ch.rest_labels(), acw = ch.rest_labels();
  cw[kRot] = kPos;
  acw[kRot] = kNeg;
  Subevents s(3, as.dims);
  assert_int_equal(
      enumerate(ch, COIL_KIND_ACTION, {segment(0, 1, cw), segment(1, 2, acw), segment(2, 4, cw)},
                {2, 4, true}, s),
      5);
  assert_int_equal(s.set().occurrence_count(), 0);
}

// binomial() and spans_up_to(): C(n, k) exactly, 0 for k > n, saturating
// at UINT64_MAX; spans_up_to(n, m) = C(n, 1) + ... + C(n, min(m, n)).
void test_binomial_and_spans(void**) {
  assert_int_equal(coil::binomial(0, 0), 1);
  assert_int_equal(coil::binomial(5, 0), 1);
  assert_int_equal(coil::binomial(5, 1), 5);
  assert_int_equal(coil::binomial(5, 2), 10);
  assert_int_equal(coil::binomial(5, 3), 10);
  assert_int_equal(coil::binomial(5, 5), 1);
  assert_int_equal(coil::binomial(3, 4), 0);
  assert_int_equal(coil::binomial(10, 4), 210);
  assert_true(coil::binomial(50, 25) == 126410606437752ull);
  assert_true(coil::binomial(60, 30) == 118264581564861424ull);
  assert_true(coil::binomial(60, 59) == 60);
  // Near 2^64 it may saturate a little early, but never under-counts:
  // C(64, 32) = 1832624140942590534 is exact or UINT64_MAX.
  const std::uint64_t c6432 = coil::binomial(64, 32);
  assert_true(c6432 == 1832624140942590534ull || c6432 == UINT64_MAX);
  assert_true(coil::binomial(200, 100) == UINT64_MAX);  // ~9e58: saturated
  // 2 channels up to span 4: {R}, {M}, {R, M}.
  assert_int_equal(coil::spans_up_to(2, 4), 3);
  assert_int_equal(coil::spans_up_to(4, 2), 4 + 6);
  assert_int_equal(coil::spans_up_to(5, 3), 5 + 10 + 10);
  assert_int_equal(coil::spans_up_to(5, 5), 31);  // 2^5 - 1
  assert_int_equal(coil::spans_up_to(6, 0), 0);
  assert_int_equal(coil::spans_up_to(0, 3), 0);
  assert_true(coil::spans_up_to(64, 64) == UINT64_MAX);  // 2^64 - 1, saturated
  // The per-run count matches what enumerate_subevents makes: one segment
  // with 4 active channels, max_span 2 -> 10 occurrences.
  Channels ch({action("a", {0, 1}, 0), action("b", {0, 1}, 0), action("c", {0, 1}, 0),
               action("d", {0, 1}, 0), perception("p", {0, 1}, 0)});
  auto on = ch.rest_labels();
  for (std::uint32_t k = 0; k < 4; ++k) on[k] = 1;
  Subevents s(64, ch.a().dims);
  assert_int_equal(enumerate(ch, COIL_KIND_ACTION, {segment(0, 1, on)}, {1, 2, true}, s), 0);
  assert_int_equal(s.set().occurrence_count(), coil::spans_up_to(4, 2));
  // Every span is a combination of the channels, each exactly once.
  for (unsigned a = 0; a < 4; ++a) {
    assert_int_equal(s.count_span(bit(a)), 1);
    for (unsigned b = a + 1; b < 4; ++b) assert_int_equal(s.count_span(bit(a) | bit(b)), 1);
  }
}

// Only runs overlapping [window_start, window_end) make subevents, and
// spans hold only channels of `allowed`.  P-side, Task 2 channels (bearing
// segment role, affiliation event role); three segments:
//   p0 [0, 2) bearing 1; p1 [2, 3) bearing 0; p2 [3, 5) bearing -1
// (affiliation none throughout).  Runs of 1 segment, max_span 2, so each
// run makes {B}, {Aff}, {B, Aff}: 9 occurrences in all.
//   window [2, 3): only p1 overlaps (p0 ends at 2 and p2 starts at 3:
//     half-open intervals do not overlap): 3 occurrences;
//   window [2.5, 4): p1 and p2: 6;
//   window [5, 6): none.
//   allowed = {B}: 3 runs x {B}: 3; allowed = {} : none.
void test_window_and_allowed(void**) {
  Channels ch(task2_specs());
  const SideSpace& ps = ch.p();
  auto a = ch.rest_labels(), b = ch.rest_labels(), c = ch.rest_labels();
  a[2] = ch.index(2, 1);
  b[2] = ch.index(2, 0);
  c[2] = ch.index(2, -1);
  const std::vector<Segment> segs = {segment(0, 2, a), segment(2, 3, b), segment(3, 5, c)};
  coil::SubeventLimits lim{1, 2, false};
  Subevents all(64, ps.dims);
  enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, all);
  assert_int_equal(all.set().occurrence_count(), 9);

  lim.window_start = 2;
  lim.window_end = 3;
  Subevents mid(64, ps.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, mid), 0);
  assert_int_equal(mid.set().occurrence_count(), 3);
  assert_true(mid.find(bit(0), 2, 3) >= 0);
  assert_int_equal(mid.find(bit(0), 0, 2), -1);
  assert_int_equal(mid.find(bit(0), 3, 5), -1);

  lim.window_start = 2.5;
  lim.window_end = 4;
  Subevents late(64, ps.dims);
  enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, late);
  assert_int_equal(late.set().occurrence_count(), 6);
  assert_int_equal(late.find(bit(0), 0, 2), -1);
  assert_true(late.find(bit(0), 3, 5) >= 0);

  lim.window_start = 5;
  lim.window_end = 6;
  Subevents after(64, ps.dims);
  enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, after);
  assert_int_equal(after.set().occurrence_count(), 0);

  // Exclusion by the window is not a drop: the room left is not counted.
  lim.window_start = 2;
  lim.window_end = 3;
  Subevents tight(3, ps.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, tight), 0);
  assert_int_equal(tight.set().occurrence_count(), 3);

  coil::SubeventLimits only_b{1, 2, false};
  only_b.allowed = bit(0);
  Subevents sb(64, ps.dims);
  enumerate(ch, COIL_KIND_PERCEPTION, segs, only_b, sb);
  assert_int_equal(sb.set().occurrence_count(), 3);
  assert_int_equal(sb.count_span(bit(0)), 3);
  only_b.allowed = 0;
  Subevents s0(64, ps.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_PERCEPTION, segs, only_b, s0), 0);
  assert_int_equal(s0.set().occurrence_count(), 0);
}

// `required`: only spans holding one of its channels are made, and the cap
// counts only those.  P-side, four perception channels; one segment with
// every channel spanned, max_span 2: 4 singletons and 6 pairs.  With
// required = {c, d}: {c}, {d} and the pairs holding c or d (5), 7 in all
// ({a}, {b}, {a, b} are not made).  In room for 6 the pairs do not fit
// (2 + 5 > 6): the two singletons alone, and 5 dropped.
void test_required_channels(void**) {
  Channels ch({action("act", {0, 1}, 0), perception("a", {0, 1}, 0), perception("b", {0, 1}, 0),
               perception("c", {0, 1}, 0), perception("d", {0, 1}, 0)});
  const SideSpace& ps = ch.p();
  auto on = ch.rest_labels();
  const std::vector<Segment> segs = {segment(0, 1, on)};
  coil::SubeventLimits lim{1, 2, false};
  Subevents all(64, ps.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, all), 0);
  assert_int_equal(all.set().occurrence_count(), 10);

  lim.required = bit(2) | bit(3);
  Subevents some(64, ps.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, some), 0);
  assert_int_equal(some.set().occurrence_count(), 7);
  assert_int_equal(some.count_span(bit(0)), 0);
  assert_int_equal(some.count_span(bit(1)), 0);
  assert_int_equal(some.count_span(bit(0) | bit(1)), 0);
  assert_int_equal(some.count_span(bit(2)), 1);
  assert_int_equal(some.count_span(bit(3)), 1);
  assert_int_equal(some.count_span(bit(0) | bit(2)), 1);
  assert_int_equal(some.count_span(bit(1) | bit(3)), 1);
  assert_int_equal(some.count_span(bit(2) | bit(3)), 1);

  Subevents tight(6, ps.dims);
  coil::SubeventCount c = enumerate_count(ch, COIL_KIND_PERCEPTION, segs, lim, tight);
  assert_int_equal(c.dropped, 5);
  assert_int_equal(c.largest_span, 1);
  assert_int_equal(tight.set().occurrence_count(), 2);

  // A required channel outside `allowed` makes nothing.
  lim.allowed = bit(0) | bit(1);
  Subevents none(64, ps.dims);
  assert_int_equal(enumerate(ch, COIL_KIND_PERCEPTION, segs, lim, none), 0);
  assert_int_equal(none.set().occurrence_count(), 0);
}

// The minimum A-subevent length compares the run's length less half a
// tick, with a relative tolerance of 1e-9.  Rotation 1 over [0, 1), -1
// over [1, 1.5), 1 over [1.5, 3.5); runs of one segment (1, 0.5, 2 s).
//   tick 0, minimum 0.9: [0] and [2] kept (1 >= 0.9), [1] dropped.
//   tick 0.5, minimum 0.9: lengths less 0.25 are 0.75, 0.25, 1.75: only [2].
//   tick 0.5, minimum 0.75: [0] exactly at the minimum: kept with [2].
// Tolerance: [0.1, 0.3) measures 0.3 - 0.1 = 0.19999999999999998 < 0.2 in
// doubles; with minimum 0.2 and tick 0 it is kept (the old strict compare
// dropped it), while a run truly shorter (0.19) is not.
void test_min_seconds_half_tick(void**) {
  Channels ch(task1_specs());
  auto cw = ch.rest_labels(), acw = ch.rest_labels();
  cw[kRot] = kPos;
  acw[kRot] = kNeg;
  const std::vector<Segment> segs = {segment(0, 1, cw), segment(1, 1.5, acw),
                                     segment(1.5, 3.5, cw)};
  coil::SubeventLimits lim{1, 4, true};
  lim.min_seconds = 0.9;
  Subevents t0(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, segs, lim, t0);
  assert_int_equal(t0.set().occurrence_count(), 2);
  assert_int_equal(t0.find(bit(kR), 1, 1.5), -1);

  lim.tick_seconds = 0.5;
  Subevents t5(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, segs, lim, t5);
  assert_int_equal(t5.set().occurrence_count(), 1);
  assert_true(t5.find(bit(kR), 1.5, 3.5) >= 0);

  lim.min_seconds = 0.75;
  Subevents edge(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, segs, lim, edge);
  assert_int_equal(edge.set().occurrence_count(), 2);
  assert_true(edge.find(bit(kR), 0, 1) >= 0);

  assert_true(0.3 - 0.1 < 0.2);  // the premise
  coil::SubeventLimits tol{1, 4, true};
  tol.min_seconds = 0.2;
  Subevents fp(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, {segment(0.1, 0.3, cw)}, tol, fp);
  assert_int_equal(fp.set().occurrence_count(), 1);
  Subevents shorter(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, {segment(0.1, 0.29, cw)}, tol, shorter);
  assert_int_equal(shorter.set().occurrence_count(), 0);
}

// SubeventSet::add: equal (span, coordinates) share a value; the same
// coordinates over another span are another value.
void test_subevent_set_values(void**) {
  Channels ch(task1_specs());
  Subevents s(8, ch.a().dims);
  Value v(ch.a());
  v.pure(kR, kPos);
  std::uint32_t a = s.add(bit(kR), v, 0, 1);
  std::uint32_t b = s.add(bit(kR), v, 5, 6);
  std::uint32_t c = s.add(bit(kR) | bit(kM), v, 0, 1);
  assert_int_equal(a, b);
  assert_int_not_equal(a, c);
  assert_int_equal(s.set().value_count(), 2);
  assert_int_equal(s.set().occurrence_count(), 3);
  assert_true(s.set().occurrence(1).start == 5.0 && s.set().occurrence(1).end == 6.0);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_timeline_ring),
      cmocka_unit_test(test_a_event_open_close),
      cmocka_unit_test(test_a_event_cut_at_max_length),
      cmocka_unit_test(test_a_event_cut_when_timeline_full),
      cmocka_unit_test(test_p_event_roles),
      cmocka_unit_test(test_p_event_task1),
      cmocka_unit_test(test_read_segments_merging),
      cmocka_unit_test(test_segment_role_splits_p_segments),
      cmocka_unit_test(test_p_events_and_segments_masked),
      cmocka_unit_test(test_runs_up_to_max_segments),
      cmocka_unit_test(test_runs_shorter_than_minimum),
      cmocka_unit_test(test_spans_up_to_max_span),
      cmocka_unit_test(test_active_spans_only),
      cmocka_unit_test(test_time_weighted_values),
      cmocka_unit_test(test_pure_values_exact),
      cmocka_unit_test(test_subevent_capacity),
      cmocka_unit_test(test_binomial_and_spans),
      cmocka_unit_test(test_window_and_allowed),
      cmocka_unit_test(test_required_channels),
      cmocka_unit_test(test_min_seconds_half_tick),
      cmocka_unit_test(test_subevent_set_values),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
