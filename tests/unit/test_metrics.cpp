// The metrics of DESIGN.md "Metrics" and the paper's worked examples:
// §V-D eq. 1-3 (the action distance) and §V-F eq. 5-6 (the mean of a mixed
// rotation subevent and its nearest pure action), plus the nominal
// total-variation distance, channel weights and nearest-label ties.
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

// Eq. 3: y an anticlockwise turn instead: d_a = |1 - (-1)| / 1 = 2.
void test_eq3_clockwise_vs_anticlockwise(void**) {
  Channels ch(task1_specs());
  Value x(ch.a()), y(ch.a());
  x.pure(kR, kPos);
  y.pure(kR, kNeg);
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0);
  assert_true(ch.a().distance(bit(kR), y.data(), x.data()) == 2.0);  // symmetric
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
  assert_true(ch.a().distance(bit(kR), x.set().coords(0), z.set().coords(0)) == 2.0);
}

// ------------------------------------------------------------ eq. 1

// Eq. 1 over two channels: d = (1/|C|) sum_c |x_c - y_c|.
// x = (R 1, M 1), y = (R -1, M 0.5): (2 + 0.5) / 2 = 1.25.
void test_eq1_mean_over_channels(void**) {
  Channels ch(task1_specs());
  Value x(ch.a()), y(ch.a());
  x.mean(kR, 1.0).mean(kM, 1.0);
  y.mean(kR, -1.0).mean(kM, 0.5);
  const Span both = bit(kR) | bit(kM);
  assert_true(ch.a().distance(both, x.data(), y.data()) == 1.25);
  // One channel alone: no averaging with the other.
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0);
  assert_true(ch.a().distance(bit(kM), x.data(), y.data()) == 0.5);
  // Coordinates outside the span play no part.
  y.mean(kM, 123.0);
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0);
}

// Channel weights: d = (1/|C|) sum_c w_c delta_c.  Motion weighted 3:
// (1 * 2 + 3 * 0.5) / 2 = 1.75; motion alone: 3 * 0.5 / 1 = 1.5.
void test_eq1_channel_weights(void**) {
  Channels ch({action("rotation", {-1, 0, 1}, 0), action("motion", {-1, 0, 1}, 0, 3.0),
               perception("bearing", {-1, 0, 1, 100}, 100)});
  Value x(ch.a()), y(ch.a());
  x.mean(kR, 1.0).mean(kM, 1.0);
  y.mean(kR, -1.0).mean(kM, 0.5);
  assert_true(ch.a().distance(bit(kR) | bit(kM), x.data(), y.data()) == 1.75);
  assert_true(ch.a().distance(bit(kM), x.data(), y.data()) == 1.5);
  assert_true(ch.a().distance(bit(kR), x.data(), y.data()) == 2.0);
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

// Eq. 4: the P-space metric is the same formula on bearing alone:
// item clockwise (1) vs nothing visible (100) is 99.
void test_eq4_bearing(void**) {
  Channels ch(task1_specs());
  Value x(ch.p()), y(ch.p());
  x.pure(0, kBCw);
  y.pure(0, kBNone);
  assert_true(ch.p().distance(bit(0), x.data(), y.data()) == 99.0);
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
// The rotation-only subevent over the three segments has
//   x = (18/20)(1) + (1/20)(0) + (1/20)(-1) = 0.9 - 0.05 = 0.85     (eq. 5)
// and the {rotation, motion} one the same rotation mean and motion exactly
// 1 (held at one label).
//
// Eq. 6: the nearest pure action is "turn clockwise", at |1 - 0.85| = 0.15
// (pause: 0.85, anticlockwise: 1.85).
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
  const double eq5 = 0.05 * -1 + 0.05 * 0 + 0.9 * 1;
  assert_true(near(x[as.slots[kR].offset], 0.85));
  assert_true(near(x[as.slots[kR].offset], eq5));
  assert_true(x[as.slots[kM].offset] == 0.0);  // outside the span: zero

  int j = xa.find(bit(kR) | bit(kM), 0.0, 20.0);
  assert_true(j >= 0);
  const double* xy = xa.set().coords(xa.set().occurrence(static_cast<std::uint32_t>(j)).value);
  assert_true(near(xy[as.slots[kR].offset], 0.85));
  assert_true(xy[as.slots[kM].offset] == 1.0);

  // Eq. 6.
  assert_int_equal(as.nearest_label(kR, x), kPos);
  Value cw(as), pause(as), acw(as);
  cw.pure(kR, kPos);
  pause.pure(kR, kRest);
  acw.pure(kR, kNeg);
  assert_true(near(as.distance(bit(kR), x, cw.data()), 0.15));
  assert_true(near(as.distance(bit(kR), x, pause.data()), 0.85));
  assert_true(near(as.distance(bit(kR), x, acw.data()), 1.85));
  // The reported summary of an ordinal channel is the mean itself.
  assert_true(near(as.summary(kR, x), 0.85));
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
// Two channels, x = (bearing 1, friend), y = (bearing 0, f):
//   (|1 - 0| + 0.5) / 2 = 0.75.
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
  x.pure(kB, kBCw).pure(kAff, kFriend);
  y.pure(kB, kBAhead).fractions(kAff, {0.5, 0.5, 0.0});
  assert_true(ps.distance(bit(kB) | bit(kAff), x.data(), y.data()) == 0.75);
}

// A nominal channel's weight scales its total variation: affiliation
// weight 4: (|1 - 0| + 4 * 0.5) / 2 = 1.5; alone, 4 * 1 = 4 for pure
// friend vs enemy.
void test_nominal_weight(void**) {
  Channels ch({action("rotation", {-1, 0, 1}, 0),
               perception("bearing", {-1, 0, 1, 100}, 100, COIL_ROLE_SEGMENT),
               perception("affiliation", {0, 1, 2}, 0, COIL_ROLE_EVENT, COIL_SCALE_NOMINAL, 4.0)});
  const SideSpace& ps = ch.p();
  Value x(ps), y(ps), e(ps);
  x.pure(kB, kBCw).pure(kAff, kFriend);
  y.pure(kB, kBAhead).fractions(kAff, {0.5, 0.5, 0.0});
  e.pure(kB, kBCw).pure(kAff, kEnemy);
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
  enumerate(ch, COIL_KIND_PERCEPTION, {segment(2.0, 3.0, l1), segment(3.0, 6.0, l2)},
            {3, 4, false}, xp);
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
// near 0 as -1.  Without a tie the nearest wins.
void test_nearest_label_ordinal_ties(void**) {
  Channels ch(task1_specs());
  const SideSpace& as = ch.a();
  Value x(as);
  x.mean(kR, 0.5);
  assert_int_equal(as.nearest_label(kR, x.data()), kRest);
  x.mean(kR, -0.5);
  assert_int_equal(as.nearest_label(kR, x.data()), kRest);
  x.mean(kR, 0.5000001);
  assert_int_equal(as.nearest_label(kR, x.data()), kPos);
  x.mean(kR, -0.75);
  assert_int_equal(as.nearest_label(kR, x.data()), kNeg);
  x.mean(kR, 7.0);
  assert_int_equal(as.nearest_label(kR, x.data()), kPos);
}

// A tie that does not involve the rest label goes to the first declared of
// the tied labels (the engine's documented rule beyond DESIGN.md's).
// Labels {0, 1, 2}, rest 0: 1.5 ties 1 and 2 -> 1; 0.5 ties 0 and 1 -> 0.
// Rest declared last: labels {1, 2, 0}, rest 0: 0.5 ties 1 and 0 -> 0.
void test_nearest_label_ties_without_rest(void**) {
  Channels ch({action("speed", {0, 1, 2}, 0), action("lean", {1, 2, 0}, 0),
               perception("p", {0, 1}, 0)});
  const SideSpace& as = ch.a();
  Value x(as);
  x.mean(0, 1.5).mean(1, 0.5);
  assert_int_equal(as.nearest_label(0, x.data()), 1);  // label 1
  assert_int_equal(as.nearest_label(1, x.data()), 2);  // label 0 = rest (index 2)
  x.mean(0, 0.5).mean(1, 1.5);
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

// set_pure writes exactly the label (ordinal) or a one-hot vector (nominal).
void test_set_pure(void**) {
  Channels ch(task2_specs());
  const SideSpace& ps = ch.p();
  std::vector<double> x(ps.dims, 7.0);
  ps.set_pure(kB, kBNone, x.data());
  ps.set_pure(kAff, kFriend, x.data());
  const std::uint32_t o = ps.slots[kAff].offset;
  assert_true(x[ps.slots[kB].offset] == 100.0);
  assert_true(x[o] == 0.0 && x[o + 1] == 1.0 && x[o + 2] == 0.0);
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
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
