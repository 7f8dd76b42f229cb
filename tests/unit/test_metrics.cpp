// The metrics of DESIGN.md "Metrics" and the paper's worked examples:
// §V-D eq. 1-3 (the action distance) and §V-F eq. 5-6 (the mean of a mixed
// rotation subevent and its nearest pure action), plus the nominal
// total-variation distance, channel weights and nearest-label ties.
//
// Ordinal coordinates are label positions on [0, 1], (label - lowest) /
// (highest - lowest), so an ordinal distance is the paper's (in label
// units) divided by the channel's range: 2 for the -1/0/1 channels, 101
// for bearing -1/0/1/100.  Each check below keeps the paper's figure in a
// comment next to the normalised value.
#include "stage_fixtures.hpp"

using namespace coil;
using namespace fx;

namespace {

// Task 1 A-space: side index 0 rotation, 1 motion.
constexpr unsigned kR = 0, kM = 1;

// ------------------------------------------------------------ eq. 2 / 3

// Eq. 2: x and y both uniform clockwise turns, C = {R}, |C| = 1:
// d_a = |1 - 1| / 1 = 0.
void test_eq2_two_clockwise_turns(void**) {
  Channels ch(task1_specs());
  Value x(ch.a()), y(ch.a());
  x.pure(kR, kPos);
  y.pure(kR, kPos);
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 0.0);
}

// Eq. 3: y an anticlockwise turn instead: the paper's d_a = |1 - (-1)| / 1
// = 2, divided by rotation's range 2: positions |1 - 0| = 1.
void test_eq3_clockwise_vs_anticlockwise(void**) {
  Channels ch(task1_specs());
  Value x(ch.a()), y(ch.a());
  x.pure(kR, kPos);
  y.pure(kR, kNeg);
  assert_true(x.data()[ch.a().slots[kR].offset] == 1.0);  // label 1: the top
  assert_true(y.data()[ch.a().slots[kR].offset] == 0.0);  // label -1: the bottom
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0 / 2.0);
  assert_true(ch.a().distance(bit(kR), y.data(), x.data()) == 2.0 / 2.0);  // symmetric
  // Against the pause (label 0, position 0.5): the paper's 1, over 2.
  Value pause(ch.a());
  pause.pure(kR, kRest);
  assert_true(ch.a().distance(bit(kR), x.data(), pause.data()) == 0.5);
}

// Eq. 2 and 3 again, with the two turns built by the segmentation code from
// segments of different durations: a channel held at one label is that
// label exactly, so the distance is exactly 0 (t_a = 0 matches them).
void test_eq2_eq3_through_segmentation(void**) {
  Channels ch(task1_specs());
  const auto rest = ch.rest_labels();
  auto cw = rest, acw = rest;
  cw[0] = kPos;
  acw[0] = kNeg;
  const coil::SubeventLimits lim{3, 4, true};
  Subevents x(16, ch.a().dims), y(16, ch.a().dims), z(16, ch.a().dims);
  enumerate(ch, COIL_KIND_ACTION, {segment(0.0, 0.7, cw)}, lim, x);
  enumerate(ch, COIL_KIND_ACTION, {segment(3.0, 5.3, cw)}, lim, y);
  enumerate(ch, COIL_KIND_ACTION, {segment(9.0, 9.1, acw)}, lim, z);
  assert_int_equal(x.set().value_count(), 1);
  assert_int_equal(x.set().span(0), bit(kR));
  assert_true(ch.a().distance(bit(kR), x.set().coords(0), y.set().coords(0)) == 0.0);
  // Eq. 3: the paper's 2, over rotation's range 2.
  assert_true(ch.a().distance(bit(kR), x.set().coords(0), z.set().coords(0)) == 2.0 / 2.0);
}

// ------------------------------------------------------------ eq. 1

// Eq. 1 over two channels: d = (1/|C|) sum_c |x_c - y_c|.
// x = (R 1, M 1), y = (R -1, M 0.5) in labels: the paper's
// (2 + 0.5) / 2 = 1.25; both channels have range 2, so in positions
// x = (1, 1), y = (0, 0.75) and d = (1 + 0.25) / 2 = 0.625 = 1.25 / 2.
void test_eq1_mean_over_channels(void**) {
  Channels ch(task1_specs());
  Value x(ch.a()), y(ch.a());
  x.label_mean(kR, 1.0).label_mean(kM, 1.0);
  y.label_mean(kR, -1.0).label_mean(kM, 0.5);
  assert_true(y.data()[ch.a().slots[kM].offset] == 0.75);
  const Span both = bit(kR) | bit(kM);
  assert_true(ch.a().distance(both, x.data(), y.data()) == 1.25 / 2.0);
  // One channel alone: no averaging with the other (paper: 2 and 0.5).
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0 / 2.0);
  assert_true(ch.a().distance(bit(kM), x.data(), y.data()) == 0.5 / 2.0);
  // Coordinates outside the span play no part.
  y.label_mean(kM, 123.0);
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0 / 2.0);
}

// Channel weights: d = (1/|C|) sum_c w_c delta_c.  Motion weighted 3: the
// paper's (1 * 2 + 3 * 0.5) / 2 = 1.75 and, motion alone, 3 * 0.5 / 1 =
// 1.5; both channels have range 2: 0.875 and 0.75.
void test_eq1_channel_weights(void**) {
  Channels ch({action("rotation", {-1, 0, 1}, 0), action("motion", {-1, 0, 1}, 0, 3.0),
               perception("bearing", {-1, 0, 1, 100}, 100)});
  Value x(ch.a()), y(ch.a());
  x.label_mean(kR, 1.0).label_mean(kM, 1.0);
  y.label_mean(kR, -1.0).label_mean(kM, 0.5);
  assert_true(ch.a().distance(bit(kR) | bit(kM), x.data(), y.data()) == 1.75 / 2.0);
  assert_true(ch.a().distance(bit(kM), x.data(), y.data()) == 1.5 / 2.0);
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0 / 2.0);
}

// Different spans never match: distance_or_inf is +inf unless they agree.
void test_different_spans_infinite(void**) {
  Channels ch(task1_specs());
  Value x(ch.a()), y(ch.a());
  x.pure(kR, kPos);
  y.pure(kR, kPos);
  assert_true(ch.a().distance_or_inf(bit(kR), x.data(), bit(kR) | bit(kM), y.data()) == kInf);
  assert_true(ch.a().distance_or_inf(bit(kR), x.data(), bit(kM), y.data()) == kInf);
  assert_true(ch.a().distance_or_inf(bit(kR), x.data(), bit(kR), y.data()) == 0.0);
}

// Eq. 4: the P-space metric is the same formula on bearing alone: item
// clockwise (1) vs nothing visible (100) is the paper's 99, divided by
// bearing's range 101 (positions 2/101 and 1).  Ahead (0) vs nothing:
// 100 / 101; the two ends -1 and 100: 1.
void test_eq4_bearing(void**) {
  Channels ch(task1_specs());
  const SideSpace& ps = ch.p();
  Value x(ps), y(ps), ahead(ps), acw(ps);
  x.pure(0, kBCw);
  y.pure(0, kBNone);
  ahead.pure(0, kBAhead);
  acw.pure(0, kBAcw);
  assert_true(near(ps.distance(bit(0), x.data(), y.data()), 99.0 / 101.0));
  assert_true(near(ps.distance(bit(0), ahead.data(), y.data()), 100.0 / 101.0));
  assert_true(ps.distance(bit(0), acw.data(), y.data()) == 1.0);
  // Neighbouring small labels are now close: cw vs ahead, 1 / 101.
  assert_true(near(ps.distance(bit(0), x.data(), ahead.data()), 1.0 / 101.0));
}

// ------------------------------------------------------------ eq. 5 / 6

// Eq. 5, built through the segmentation code: the expert turns clockwise
// for 90 % of a rotation subevent, pauses for 5 % and turns anticlockwise
// for 5 %.  The pause must lie inside the A-event, so the expert moves
// forward throughout (a pause in both channels would end the A-event).
//
//   t:        0      18     19     20
//   rotation  1      0      -1     0
//   motion    1      1      1      0      -> the A-event is [0, 20)
//
// The rotation-only subevent over the three segments has, in labels,
//   x = (18/20)(1) + (1/20)(0) + (1/20)(-1) = 0.9 - 0.05 = 0.85     (eq. 5)
// and in positions (-1, 0, 1 at 0, 0.5, 1)
//   x = (18/20)(1) + (1/20)(0.5) + (1/20)(0) = 0.925 = (0.85 + 1) / 2,
// reported back in labels as 0.85.  The {rotation, motion} one has the
// same rotation mean and motion exactly 1 (held at one label).
//
// Eq. 6: the nearest pure action is "turn clockwise", at the paper's
// |1 - 0.85| = 0.15 (pause: 0.85, anticlockwise: 1.85), each divided by
// rotation's range 2 here: 0.075, 0.425, 0.925.
void test_eq5_eq6_mixed_rotation(void**) {
  Channels ch(task1_specs());
  SegDriver d(ch, 64, 0.0);
  Subevents xa(256, ch.a().dims);
  int closed = 0;
  d.on_close = [&](const ClosedAEvent& a) {
    ++closed;
    auto segs = read(d.timeline(), ch, COIL_KIND_ACTION, a.first_seq, a.last_seq, a.start, a.end);
    assert_int_equal(segs.size(), 3);
    assert_int_equal(enumerate(ch, COIL_KIND_ACTION, segs, {3, 4, true}, xa), 0);
  };
  d.set(0, kPos);
  d.set(1, kPos);
  d.tick(0.0);
  d.set(0, kRest);
  d.tick(18.0);
  d.set(0, kNeg);
  d.tick(19.0);
  d.set(0, kRest);
  d.set(1, kRest);
  assert_true(d.tick(20.0));
  assert_int_equal(closed, 1);
  assert_true(d.closed[0].start == 0.0 && d.closed[0].end == 20.0 && !d.closed[0].cut);

  const SideSpace& as = ch.a();
  int i = xa.find(bit(kR), 0.0, 20.0);
  assert_true(i >= 0);
  const double* x = xa.set().coords(xa.set().occurrence(static_cast<std::uint32_t>(i)).value);
  const double eq5 = 0.05 * -1 + 0.05 * 0 + 0.9 * 1;  // labels
  assert_true(near(x[as.slots[kR].offset], (eq5 + 1.0) / 2.0));
  assert_true(near(x[as.slots[kR].offset], 0.925));
  assert_true(x[as.slots[kM].offset] == 0.0);  // outside the span: zero

  int j = xa.find(bit(kR) | bit(kM), 0.0, 20.0);
  assert_true(j >= 0);
  const double* xy = xa.set().coords(xa.set().occurrence(static_cast<std::uint32_t>(j)).value);
  assert_true(near(xy[as.slots[kR].offset], 0.925));
  assert_true(xy[as.slots[kM].offset] == 1.0);  // label 1: position 1

  // Eq. 6.
  assert_int_equal(as.nearest_label(kR, x), kPos);
  Value cw(as), pause(as), acw(as);
  cw.pure(kR, kPos);
  pause.pure(kR, kRest);
  acw.pure(kR, kNeg);
  assert_true(near(as.distance(bit(kR), x, cw.data()), 0.15 / 2.0));
  assert_true(near(as.distance(bit(kR), x, pause.data()), 0.85 / 2.0));
  assert_true(near(as.distance(bit(kR), x, acw.data()), 1.85 / 2.0));
  // The reported summary of an ordinal channel is the mean in label units:
  // eq. 5's 0.85.
  assert_true(near(as.summary(kR, x), 0.85));
  assert_true(near(as.summary(kR, x), eq5));
  assert_true(as.summary(kM, xy) == 1.0);
  // And of the two-channel prototype: turn clockwise and move forward.
  assert_int_equal(as.nearest_label(kR, xy), kPos);
  assert_int_equal(as.nearest_label(kM, xy), kPos);
}

// ------------------------------------------------------------ nominal

// Task 2 P-space: side index 0 bearing (ordinal), 1 affiliation (nominal
// none / friend / enemy, three fraction coordinates).
constexpr unsigned kB = 0, kAff = 1;
constexpr Label kNone = 0, kFriend = 1, kEnemy = 2;

// Pure values: delta = [x != y], whatever the labels' numbers (ordinal
// would put none (0) and enemy (2) twice as far apart as friend (1)).
void test_nominal_pure(void**) {
  Channels ch(task2_specs());
  const SideSpace& ps = ch.p();
  assert_int_equal(ps.slots[kAff].dims, 3);
  Value none(ps), friend_(ps), enemy(ps), enemy2(ps);
  none.pure(kAff, kNone);
  friend_.pure(kAff, kFriend);
  enemy.pure(kAff, kEnemy);
  enemy2.pure(kAff, kEnemy);
  assert_true(ps.distance(bit(kAff), none.data(), enemy.data()) == 1.0);
  assert_true(ps.distance(bit(kAff), none.data(), friend_.data()) == 1.0);
  assert_true(ps.distance(bit(kAff), friend_.data(), enemy.data()) == 1.0);
  assert_true(ps.distance(bit(kAff), enemy.data(), enemy2.data()) == 0.0);
}

// Mixtures: delta = 1/2 sum |f - g|.
//   f = (0.5, 0.5, 0), g = (0, 0.25, 0.75): (0.5 + 0.25 + 0.75) / 2 = 0.75
//   f vs pure friend (0, 1, 0):             (0.5 + 0.5 + 0) / 2     = 0.5
//   g vs pure enemy (0, 0, 1):              (0 + 0.25 + 0.25) / 2   = 0.25
// Two channels, x = (bearing 100, friend), y = (bearing -1, f): bearing's
// two ends are 1 apart in positions (the paper's 101, over its range
// 101):  (1 + 0.5) / 2 = 0.75.
void test_nominal_mixtures(void**) {
  Channels ch(task2_specs());
  const SideSpace& ps = ch.p();
  Value f(ps), g(ps), friend_(ps), enemy(ps);
  f.fractions(kAff, {0.5, 0.5, 0.0});
  g.fractions(kAff, {0.0, 0.25, 0.75});
  friend_.pure(kAff, kFriend);
  enemy.pure(kAff, kEnemy);
  assert_true(ps.distance(bit(kAff), f.data(), g.data()) == 0.75);
  assert_true(ps.distance(bit(kAff), f.data(), friend_.data()) == 0.5);
  assert_true(ps.distance(bit(kAff), g.data(), enemy.data()) == 0.25);
  Value x(ps), y(ps);
  x.pure(kB, kBNone).pure(kAff, kFriend);
  y.pure(kB, kBAcw).fractions(kAff, {0.5, 0.5, 0.0});
  assert_true(ps.distance(bit(kB) | bit(kAff), x.data(), y.data()) == 0.75);
  // Bearing 1 vs 0 instead (the paper's 1, over 101): (1/101 + 0.5) / 2.
  Value x1(ps), y1(ps);
  x1.pure(kB, kBCw).pure(kAff, kFriend);
  y1.pure(kB, kBAhead).fractions(kAff, {0.5, 0.5, 0.0});
  assert_true(
      near(ps.distance(bit(kB) | bit(kAff), x1.data(), y1.data()), (1.0 / 101.0 + 0.5) / 2.0));
}

// A nominal channel's weight scales its total variation: affiliation
// weight 4, bearing at its two ends (1 apart in positions):
// (1 + 4 * 0.5) / 2 = 1.5; alone, 4 * 1 = 4 for pure friend vs enemy.
void test_nominal_weight(void**) {
  Channels ch({action("rotation", {-1, 0, 1}, 0),
               perception("bearing", {-1, 0, 1, 100}, 100, COIL_ROLE_SEGMENT),
               perception("affiliation", {0, 1, 2}, 0, COIL_ROLE_EVENT, COIL_SCALE_NOMINAL, 4.0)});
  const SideSpace& ps = ch.p();
  Value x(ps), y(ps), e(ps);
  x.pure(kB, kBNone).pure(kAff, kFriend);
  y.pure(kB, kBAcw).fractions(kAff, {0.5, 0.5, 0.0});
  e.pure(kB, kBNone).pure(kAff, kEnemy);
  assert_true(ps.distance(bit(kB) | bit(kAff), x.data(), y.data()) == 1.5);
  assert_true(ps.distance(bit(kAff), x.data(), e.data()) == 4.0);
}

// Nominal fractions from the segmentation code: affiliation friend for 1 s
// then enemy for 3 s inside one P-event gives (0, 0.25, 0.75); its nearest
// label is the largest fraction (enemy), which is also its summary.
void test_nominal_through_segmentation(void**) {
  Channels ch(task2_specs());
  const SideSpace& ps = ch.p();
  auto l1 = ch.rest_labels(), l2 = ch.rest_labels();
  l1[3] = kFriend;
  l2[3] = kEnemy;
  Subevents xp(64, ps.dims);
  enumerate(ch, COIL_KIND_PERCEPTION, {segment(2.0, 3.0, l1), segment(3.0, 6.0, l2)}, {3, 4, false},
            xp);
  int i = xp.find(bit(kAff), 2.0, 6.0);
  assert_true(i >= 0);
  const double* x = xp.set().coords(xp.set().occurrence(static_cast<std::uint32_t>(i)).value);
  const std::uint32_t o = ps.slots[kAff].offset;
  assert_true(x[o + 0] == 0.0 && x[o + 1] == 0.25 && x[o + 2] == 0.75);
  assert_int_equal(ps.nearest_label(kAff, x), kEnemy);
  assert_true(ps.summary(kAff, x) == 2.0);
  Value g(ps);
  g.fractions(kAff, {0.5, 0.5, 0.0});
  // (0.5 + 0.25 + 0.75) / 2
  assert_true(ps.distance(bit(kAff), x, g.data()) == 0.75);
}

// ------------------------------------------------------------ nearest label

// Ordinal ties go to the rest label: 0.5 is as near 0 (rest) as 1, -0.5 as
// near 0 as -1 (in positions: 0.75 between 0.5 and 1, 0.25 between 0 and
// 0.5).  Without a tie the nearest wins.
void test_nearest_label_ordinal_ties(void**) {
  Channels ch(task1_specs());
  const SideSpace& as = ch.a();
  Value x(as);
  x.label_mean(kR, 0.5);
  assert_true(x.data()[as.slots[kR].offset] == 0.75);
  assert_int_equal(as.nearest_label(kR, x.data()), kRest);
  x.label_mean(kR, -0.5);
  assert_true(x.data()[as.slots[kR].offset] == 0.25);
  assert_int_equal(as.nearest_label(kR, x.data()), kRest);
  x.label_mean(kR, 0.5000001);
  assert_int_equal(as.nearest_label(kR, x.data()), kPos);
  x.label_mean(kR, -0.75);
  assert_int_equal(as.nearest_label(kR, x.data()), kNeg);
  x.label_mean(kR, 7.0);
  assert_int_equal(as.nearest_label(kR, x.data()), kPos);
}

// A tie that does not involve the rest label goes to the first declared of
// the tied labels (the engine's documented rule beyond DESIGN.md's).
// Labels {0, 1, 2}, rest 0: 1.5 ties 1 and 2 -> 1; 0.5 ties 0 and 1 -> 0.
// Rest declared last: labels {1, 2, 0}, rest 0: 0.5 ties 1 and 0 -> 0.
// (Both channels have range 2: positions 0, 0.5, 1 for labels 0, 1, 2.)
void test_nearest_label_ties_without_rest(void**) {
  Channels ch(
      {action("speed", {0, 1, 2}, 0), action("lean", {1, 2, 0}, 0), perception("p", {0, 1}, 0)});
  const SideSpace& as = ch.a();
  assert_true(as.slots[1].positions[0] == 0.5 && as.slots[1].positions[1] == 1.0 &&
              as.slots[1].positions[2] == 0.0);
  Value x(as);
  x.label_mean(0, 1.5).label_mean(1, 0.5);
  assert_int_equal(as.nearest_label(0, x.data()), 1);  // label 1
  assert_int_equal(as.nearest_label(1, x.data()), 2);  // label 0 = rest (index 2)
  x.label_mean(0, 0.5).label_mean(1, 1.5);
  assert_int_equal(as.nearest_label(0, x.data()), 0);  // label 0 = rest
  assert_int_equal(as.nearest_label(1, x.data()), 0);  // labels 1, 2 tie: first declared
}

// Nominal: the largest fraction wins; a tie with the rest label's fraction
// goes to rest; otherwise to the first declared of the tied labels.
void test_nearest_label_nominal_ties(void**) {
  Channels ch({action("rotation", {-1, 0, 1}, 0),
               action("weapon", {0, 1, 2}, 0, 1.0, COIL_SCALE_NOMINAL),
               perception("p", {0, 1}, 0)});
  const SideSpace& as = ch.a();
  Value x(as);
  x.fractions(1, {0.2, 0.3, 0.5});
  assert_int_equal(as.nearest_label(1, x.data()), 2);
  x.fractions(1, {0.5, 0.0, 0.5});
  assert_int_equal(as.nearest_label(1, x.data()), 0);  // rest
  x.fractions(1, {0.0, 0.5, 0.5});
  assert_int_equal(as.nearest_label(1, x.data()), 1);
  x.fractions(1, {0.25, 0.5, 0.25});
  assert_int_equal(as.nearest_label(1, x.data()), 1);
}

// set_pure writes exactly the label's position (ordinal) or a one-hot
// vector (nominal); summary() reads an ordinal position back in labels.
void test_set_pure(void**) {
  Channels ch(task2_specs());
  const SideSpace& ps = ch.p();
  std::vector<double> x(ps.dims, 7.0);
  ps.set_pure(kB, kBNone, x.data());
  ps.set_pure(kAff, kFriend, x.data());
  const std::uint32_t o = ps.slots[kAff].offset;
  assert_true(x[ps.slots[kB].offset] == 1.0);  // 100, the highest label
  assert_true(ps.summary(kB, x.data()) == 100.0);
  assert_true(x[o] == 0.0 && x[o + 1] == 1.0 && x[o + 2] == 0.0);
  ps.set_pure(kB, kBAcw, x.data());
  assert_true(x[ps.slots[kB].offset] == 0.0);  // -1, the lowest
  assert_true(ps.summary(kB, x.data()) == -1.0);
  ps.set_pure(kB, kBAhead, x.data());
  assert_true(x[ps.slots[kB].offset] == 1.0 / 101.0);  // (0 - -1) / 101
  assert_true(near(ps.summary(kB, x.data()), 0.0));
}

// Label positions, (label - lowest) / (highest - lowest), for labels of
// any scale: finite, on [0, 1], and label_at() maps them back.
//   {0, 10, 20}: 0, 0.5, 1 -- the same distances as {-1, 0, 1}.
//   {-1e308, 0, 1e308}: the range 2e308 overflows a double, so the
//   positions come from halves: 0, 0.5, 1, every distance finite.
//   A single label: position 0.
void test_label_positions(void**) {
  Channels ch({action("speed", {0, 10, 20}, 0), action("huge", {-1e308, 0, 1e308}, 0),
               action("rotation", {-1, 0, 1}, 0), perception("only", {5}, 5)});
  const SideSpace& as = ch.a();
  const ChannelSlot& speed = as.slots[0];
  const ChannelSlot& huge = as.slots[1];
  assert_true(speed.positions[0] == 0.0 && speed.positions[1] == 0.5 && speed.positions[2] == 1.0);
  assert_true(speed.lowest == 0.0 && speed.half_range == 10.0);
  assert_true(speed.label_at(0.5) == 10.0 && speed.label_at(0.25) == 5.0);
  for (std::uint32_t l = 0; l < 3; ++l) {
    assert_true(std::isfinite(huge.positions[l]));
    assert_true(huge.positions[l] >= 0.0 && huge.positions[l] <= 1.0);
  }
  assert_true(huge.positions[0] == 0.0 && huge.positions[1] == 0.5 && huge.positions[2] == 1.0);
  assert_true(std::isfinite(huge.half_range) && huge.half_range == 1e308);
  assert_true(huge.label_at(1.0) == 1e308 && huge.label_at(0.0) == -1e308);
  assert_true(huge.label_at(0.5) == 0.0);
  // Distances: speed 0 vs 20 is 1 and 10 vs 20 is 0.5, exactly as rotation
  // -1 vs 1 and 0 vs 1 (units play no part); the huge channel's ends are 1
  // apart, not infinitely far.
  Value lo(as), mid(as), hi(as);
  lo.pure(0, 0).pure(1, 0).pure(2, kNeg);
  mid.pure(0, 1).pure(1, 1).pure(2, kRest);
  hi.pure(0, 2).pure(1, 2).pure(2, kPos);
  for (unsigned k = 0; k < 3; ++k) {
    assert_true(as.distance(bit(k), lo.data(), hi.data()) == 1.0);
    assert_true(as.distance(bit(k), mid.data(), hi.data()) == 0.5);
  }
  assert_true(std::isfinite(as.distance(bit(0) | bit(1) | bit(2), lo.data(), hi.data())));
  // Nearest labels and summaries of the huge channel stay finite too.
  Value q(as);
  q.mean(1, 0.8);
  assert_int_equal(as.nearest_label(1, q.data()), 2);
  assert_true(std::isfinite(as.summary(1, q.data())));
  assert_true(near(as.summary(1, q.data()) / 1e308, 0.6, 1e-12));
  // One label only: position 0.
  assert_true(ch.p().slots[0].positions[0] == 0.0);
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_eq2_two_clockwise_turns),
      cmocka_unit_test(test_eq3_clockwise_vs_anticlockwise),
      cmocka_unit_test(test_eq2_eq3_through_segmentation),
      cmocka_unit_test(test_eq1_mean_over_channels),
      cmocka_unit_test(test_eq1_channel_weights),
      cmocka_unit_test(test_different_spans_infinite),
      cmocka_unit_test(test_eq4_bearing),
      cmocka_unit_test(test_eq5_eq6_mixed_rotation),
      cmocka_unit_test(test_nominal_pure),
      cmocka_unit_test(test_nominal_mixtures),
      cmocka_unit_test(test_nominal_weight),
      cmocka_unit_test(test_nominal_through_segmentation),
      cmocka_unit_test(test_nearest_label_ordinal_ties),
      cmocka_unit_test(test_nearest_label_ties_without_rest),
      cmocka_unit_test(test_nearest_label_nominal_ties),
      cmocka_unit_test(test_set_pure),
      cmocka_unit_test(test_label_positions),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
