/* The feature-extraction helpers (DESIGN.md step 1) through the public API:
 * wrap-around, turning across the +-pi seam, dead bands, motion relative to
 * heading, bearing in a view cone, and every error path with its sentence. */
#include "api_support.h"

#define PI 3.14159265358979323846

/* |a - b| <= eps, with the values in the failure message. */
#define assert_near(a, b, eps) assert_near_at((a), (b), (eps), __FILE__, __LINE__)
static void assert_near_at(double a, double b, double eps, const char* file, int line) {
  if (!(fabs(a - b) <= eps)) {
    print_error("%s:%d: %.17g is not within %g of %.17g\n", file, line, a, eps, b);
    fail();
  }
}

static coil_view_cone cone_of(double half_angle, double ahead_half_angle, double range) {
  coil_view_cone cone;
  memset(&cone, 0, sizeof cone);
  cone.struct_size = (uint32_t)sizeof cone;
  cone.half_angle = half_angle;
  cone.ahead_half_angle = ahead_half_angle;
  cone.range = range;
  return cone;
}

/* ---------------------------------------------------------------- wrap */

static double wrapped(double angle) {
  double out = -99.0;
  assert_int_equal(coil_feature_wrap_angle(angle, &out), COIL_OK);
  assert_true(out > -PI && out <= PI);
  return out;
}

static void test_wrap_angle(void** state) {
  (void)state;
  assert_true(wrapped(0.0) == 0.0);
  assert_near(wrapped(1.0), 1.0, 1e-15);
  assert_near(wrapped(-1.0), -1.0, 1e-15);
  /* The interval is (-pi, pi]: pi stays, -pi becomes pi. */
  assert_true(wrapped(PI) == PI);
  assert_true(wrapped(-PI) == PI);
  /* Odd multiples of pi land on the seam, on one side or the other
   * depending on how the product rounds. */
  assert_near(fabs(wrapped(3.0 * PI)), PI, 1e-12);
  assert_near(fabs(wrapped(-3.0 * PI)), PI, 1e-12);
  /* Just past the seam comes back on the other side. */
  assert_near(wrapped(PI + 0.1), -PI + 0.1, 1e-12);
  assert_near(wrapped(-PI - 0.1), PI - 0.1, 1e-12);
  assert_near(wrapped(2.0 * PI), 0.0, 1e-12);
  assert_near(wrapped(7.0 * PI / 2.0), -PI / 2.0, 1e-12);
  assert_near(wrapped(-7.0 * PI / 2.0), PI / 2.0, 1e-12);
  assert_near(wrapped(100.0 * 2.0 * PI + 0.5), 0.5, 1e-9);
  /* Huge finite angles still land in range. */
  (void)wrapped(1e300);
  (void)wrapped(-1e300);
}

static void test_wrap_angle_errors(void** state) {
  double out = 42.0;
  (void)state;
  assert_int_equal(coil_feature_wrap_angle(1.0, NULL), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(NULL, "out");
  assert_error_names(NULL, "coil_feature_wrap_angle");
  assert_int_equal(coil_feature_wrap_angle(NAN, &out), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "angle");
  assert_int_equal(coil_feature_wrap_angle(INFINITY, &out), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "angle");
  assert_int_equal(coil_feature_wrap_angle(-INFINITY, &out), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "angle");
  assert_true(out == 42.0); /* a failed call writes nothing */
}

/* ---------------------------------------------------------------- turn */

static double turn(double before, double after, double dt, double dead_band) {
  double label = -99.0;
  assert_int_equal(coil_feature_classify_turn(before, after, dt, dead_band, &label), COIL_OK);
  return label;
}

static void test_turn_direction(void** state) {
  (void)state;
  /* Anticlockwise is positive, so a growing heading is label -1. */
  assert_true(turn(0.0, 0.2, 0.1, 0.0) == -1.0);
  assert_true(turn(0.2, 0.0, 0.1, 0.0) == 1.0);
  assert_true(turn(1.0, 1.0, 0.1, 0.0) == 0.0);
  assert_true(turn(-2.0, -2.5, 0.1, 0.0) == 1.0);
}

static void test_turn_across_seam(void** state) {
  (void)state;
  /* From just below +pi to just above -pi is a small anticlockwise turn,
   * not a full clockwise one. */
  assert_true(turn(PI - 0.05, -PI + 0.05, 0.1, 0.5) == -1.0);
  assert_true(turn(-PI + 0.05, PI - 0.05, 0.1, 0.5) == 1.0);
  /* The same 0.1 rad turn is 1 rad/s: inside a 1.5 rad/s dead band. */
  assert_true(turn(PI - 0.05, -PI + 0.05, 0.1, 1.5) == 0.0);
  /* Headings given unwrapped mean the same. */
  assert_true(turn(3.0 * PI - 0.05, 3.0 * PI + 0.05, 0.1, 0.5) == -1.0);
  assert_true(turn(-10.0 * PI + 0.05, 10.0 * PI - 0.05, 0.1, 0.5) == 1.0);
  assert_true(turn(0.3, 0.3 + 4.0 * PI, 0.1, 1e-9) == 0.0);
}

static void test_turn_dead_band(void** state) {
  (void)state;
  /* 0.1 rad in 0.5 s is 0.2 rad/s. */
  assert_true(turn(0.0, 0.1, 0.5, 0.25) == 0.0);
  assert_true(turn(0.0, -0.1, 0.5, 0.25) == 0.0);
  assert_true(turn(0.0, 0.1, 0.5, 0.15) == -1.0);
  assert_true(turn(0.0, -0.1, 0.5, 0.15) == 1.0);
  /* A rate exactly at the dead band is "not turning". */
  assert_true(turn(0.0, 0.5, 1.0, 0.5) == 0.0);
  assert_true(turn(0.0, -0.5, 1.0, 0.5) == 0.0);
  /* dt matters: the same turn in less time is faster. */
  assert_true(turn(0.0, 0.1, 2.0, 0.1) == 0.0);
  assert_true(turn(0.0, 0.1, 0.5, 0.1) == -1.0);
}

static void test_turn_errors(void** state) {
  double label = 42.0;
  (void)state;
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, 0.1, 0.0, NULL), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(NULL, "out_label");
  assert_int_equal(coil_feature_classify_turn(NAN, 0.1, 0.1, 0.0, &label), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "heading_before");
  assert_int_equal(coil_feature_classify_turn(0.0, INFINITY, 0.1, 0.0, &label), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "heading_after");
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, 0.0, 0.0, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "dt");
  assert_error_names(NULL, "coil_feature_classify_turn");
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, -0.1, 0.0, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "dt");
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, NAN, 0.0, &label), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dt");
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, INFINITY, 0.0, &label), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dt");
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, 0.1, -0.01, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "dead_band");
  assert_int_equal(coil_feature_classify_turn(0.0, 0.1, 0.1, NAN, &label), COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dead_band");
  assert_true(label == 42.0);
}

/* -------------------------------------------------------------- motion */

static double motion(double dx, double dy, double dt, double heading, double dead_band,
                     double forward_half_angle) {
  double label = -99.0;
  assert_int_equal(
      coil_feature_classify_motion(dx, dy, dt, heading, dead_band, forward_half_angle, &label),
      COIL_OK);
  return label;
}

static void test_motion(void** state) {
  (void)state;
  /* Facing +x: forward, backward, sideways. */
  assert_true(motion(1.0, 0.0, 1.0, 0.0, 0.1, PI / 4.0) == 1.0);
  assert_true(motion(-1.0, 0.0, 1.0, 0.0, 0.1, PI / 4.0) == -1.0);
  assert_true(motion(0.0, 1.0, 1.0, 0.0, 0.1, PI / 4.0) == -1.0);
  assert_true(motion(0.0, -1.0, 1.0, 0.0, 0.1, PI / 4.0) == -1.0);
  /* Facing +y, moving +y is forward, +x is sideways. */
  assert_true(motion(0.0, 2.0, 1.0, PI / 2.0, 0.1, PI / 4.0) == 1.0);
  assert_true(motion(2.0, 0.0, 1.0, PI / 2.0, 0.1, PI / 4.0) == -1.0);
  /* Forward cone edge: exactly 45 degrees off is forward, a bit more is not. */
  assert_true(motion(1.0, 1.0, 1.0, 0.0, 0.1, PI / 4.0) == 1.0);
  assert_true(motion(1.0, 1.01, 1.0, 0.0, 0.1, PI / 4.0) == -1.0);
  /* Forward across the seam: facing pi, moving to -x slightly down. */
  assert_true(motion(-1.0, -0.01, 1.0, PI, 0.1, 0.1) == 1.0);
  assert_true(motion(-1.0, 0.01, 1.0, -PI, 0.1, 0.1) == 1.0);
  /* An unwrapped heading means the same. */
  assert_true(motion(1.0, 0.0, 1.0, 4.0 * PI, 0.1, 0.1) == 1.0);
  /* A forward half angle of pi makes every movement forward. */
  assert_true(motion(-1.0, 0.0, 1.0, 0.0, 0.1, PI) == 1.0);
}

static void test_motion_dead_band(void** state) {
  (void)state;
  /* Displacement 5 over 2 s is 2.5 units/s. */
  assert_true(motion(3.0, 4.0, 2.0, 0.0, 3.0, PI / 2.0) == 0.0);
  assert_true(motion(3.0, 4.0, 2.0, 0.0, 2.5, PI / 2.0) == 0.0); /* at the band: still */
  assert_true(motion(3.0, 4.0, 2.0, 0.0, 2.4, PI / 2.0) == 1.0);
  assert_true(motion(-3.0, -4.0, 2.0, 0.0, 2.4, PI / 2.0) == -1.0);
  /* Standing still with a zero dead band is 0 too. */
  assert_true(motion(0.0, 0.0, 1.0, 0.0, 0.0, PI / 4.0) == 0.0);
}

static void test_motion_errors(void** state) {
  double label = 42.0;
  (void)state;
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, 0.0, 0.1, 0.5, NULL),
                   COIL_ERR_NULL_ARGUMENT);
  assert_error_names(NULL, "out_label");
  assert_error_names(NULL, "coil_feature_classify_motion");
  assert_int_equal(coil_feature_classify_motion(NAN, 0.0, 1.0, 0.0, 0.1, 0.5, &label),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dx");
  assert_int_equal(coil_feature_classify_motion(0.0, -INFINITY, 1.0, 0.0, 0.1, 0.5, &label),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dy");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 0.0, 0.0, 0.1, 0.5, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "dt");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, -1.0, 0.0, 0.1, 0.5, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "dt");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, NAN, 0.0, 0.1, 0.5, &label),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dt");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, NAN, 0.1, 0.5, &label),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, ": heading is nan");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, 0.0, -0.1, 0.5, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "dead_band");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, 0.0, INFINITY, 0.5, &label),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "dead_band");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, 0.0, 0.1, -0.5, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "forward_half_angle");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, 0.0, 0.1, 4.0, &label),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "forward_half_angle");
  assert_int_equal(coil_feature_classify_motion(1.0, 0.0, 1.0, 0.0, 0.1, NAN, &label),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "forward_half_angle");
  assert_true(label == 42.0);
}

/* ------------------------------------------------------------- bearing */

static double bearing(double x, double y, double heading, const coil_view_cone* cone,
                      const double* targets, uint32_t count, int32_t* index) {
  double label = -99.0;
  assert_int_equal(
      coil_feature_classify_bearing(x, y, heading, cone, targets, count, &label, index), COIL_OK);
  return label;
}

static void test_bearing_single_target(void** state) {
  coil_view_cone cone = cone_of(PI / 2.0, 0.1, 0.0);
  double ahead[2] = {5.0, 0.0};
  double left[2] = {5.0, 3.0};
  double right[2] = {5.0, -3.0};
  double behind[2] = {-5.0, 0.0};
  int32_t index = 7;
  (void)state;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, ahead, 1, &index) == COIL_BEARING_AHEAD);
  assert_int_equal(index, 0);
  /* To the left of the heading is anticlockwise (-1), to the right
   * clockwise (1). */
  assert_true(bearing(0.0, 0.0, 0.0, &cone, left, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
  assert_int_equal(index, 0);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, right, 1, &index) == COIL_BEARING_CLOCKWISE);
  assert_int_equal(index, 0);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, behind, 1, &index) == COIL_BEARING_NONE);
  assert_int_equal(index, -1);
  /* The observer's heading is the reference: facing +y, a target at +x is
   * on the right. */
  assert_true(bearing(0.0, 0.0, PI / 2.0, &cone, ahead, 1, &index) == COIL_BEARING_CLOCKWISE);
  assert_true(bearing(0.0, 0.0, -PI / 2.0, &cone, ahead, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
  /* ... and its position: the same target seen from beyond it is behind. */
  assert_true(bearing(10.0, 0.0, 0.0, &cone, ahead, 1, &index) == COIL_BEARING_NONE);
  assert_true(bearing(10.0, 0.0, PI, &cone, ahead, 1, &index) == COIL_BEARING_AHEAD);
  /* out_target_index may be NULL. */
  assert_true(bearing(0.0, 0.0, 0.0, &cone, left, 1, NULL) == COIL_BEARING_ANTICLOCKWISE);
  /* No targets at all (NULL is fine with count 0). */
  index = 7;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, NULL, 0, &index) == COIL_BEARING_NONE);
  assert_int_equal(index, -1);
  /* A target on the observer counts as ahead. */
  assert_true(bearing(5.0, 0.0, 2.0, &cone, ahead, 1, &index) == COIL_BEARING_AHEAD);
  assert_int_equal(index, 0);
}

static void test_bearing_across_seam(void** state) {
  coil_view_cone cone = cone_of(PI / 4.0, 0.05, 0.0);
  /* Facing -x (heading pi); targets just above and just below the -x axis. */
  double above[2] = {-10.0, 1.0};
  double below[2] = {-10.0, -1.0};
  int32_t index = 7;
  (void)state;
  /* Facing -x, "above" (+y) is on the observer's right. */
  assert_true(bearing(0.0, 0.0, PI, &cone, above, 1, &index) == COIL_BEARING_CLOCKWISE);
  assert_true(bearing(0.0, 0.0, PI, &cone, below, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
  assert_true(bearing(0.0, 0.0, -PI, &cone, above, 1, &index) == COIL_BEARING_CLOCKWISE);
  assert_true(bearing(0.0, 0.0, 3.0 * PI, &cone, below, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
}

static void test_bearing_several_targets(void** state) {
  coil_view_cone cone = cone_of(PI / 2.0, 0.1, 0.0);
  /* 0: behind, 1: 30 deg left, 2: 20 deg right (nearest the centre),
   * 3: 60 deg right. */
  double targets[8];
  int32_t index = 7;
  (void)state;
  targets[0] = -4.0;
  targets[1] = 0.0;
  targets[2] = 10.0 * cos(PI / 6.0);
  targets[3] = 10.0 * sin(PI / 6.0);
  targets[4] = 3.0 * cos(-PI / 9.0);
  targets[5] = 3.0 * sin(-PI / 9.0);
  targets[6] = 1.0 * cos(-PI / 3.0);
  targets[7] = 1.0 * sin(-PI / 3.0);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, targets, 4, &index) == COIL_BEARING_CLOCKWISE);
  assert_int_equal(index, 2);
  /* Nearest the centre wins, not nearest in distance: target 3 is closest
   * but off to the side.  Turn the observer 25 deg right: target 2 is then
   * 5 deg left, inside the ahead cone. */
  assert_true(bearing(0.0, 0.0, -25.0 * PI / 180.0, &cone, targets, 4, &index) ==
              COIL_BEARING_AHEAD);
  assert_int_equal(index, 2);
  /* Turn 40 deg left: target 1 is 10 deg right, target 2 is 60 deg right. */
  assert_true(bearing(0.0, 0.0, 40.0 * PI / 180.0, &cone, targets, 4, &index) ==
              COIL_BEARING_CLOCKWISE);
  assert_int_equal(index, 1);
  /* Facing backwards: only target 0 is in view. */
  assert_true(bearing(0.0, 0.0, PI, &cone, targets, 4, &index) == COIL_BEARING_AHEAD);
  assert_int_equal(index, 0);
}

static void test_bearing_ties(void** state) {
  coil_view_cone cone = cone_of(PI / 2.0, 0.1, 0.0);
  /* Mirror images left and right at the same |angle|: the lower index wins. */
  double targets[6] = {-1.0, 0.0, 3.0, -3.0, 3.0, 3.0};
  int32_t index = 7;
  (void)state;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, targets, 3, &index) == COIL_BEARING_CLOCKWISE);
  assert_int_equal(index, 1);
  targets[2] = 3.0;
  targets[3] = 3.0;
  targets[4] = 3.0;
  targets[5] = -3.0;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, targets, 3, &index) == COIL_BEARING_ANTICLOCKWISE);
  assert_int_equal(index, 1);
  /* The same target twice: the first. */
  targets[0] = 5.0;
  targets[1] = 0.0;
  targets[2] = 5.0;
  targets[3] = 0.0;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, targets, 2, &index) == COIL_BEARING_AHEAD);
  assert_int_equal(index, 0);
}

static void test_bearing_cone_edges(void** state) {
  coil_view_cone cone = cone_of(PI / 4.0, PI / 4.0, 0.0);
  double edge_left[2] = {1.0, 1.0}; /* exactly 45 degrees */
  double edge_right[2] = {1.0, -1.0};
  double past_left[2] = {1.0, 1.001};
  double past_right[2] = {1.0, -1.001};
  int32_t index = 7;
  (void)state;
  /* The edges are inclusive, for the view cone and for the ahead cone. */
  assert_true(bearing(0.0, 0.0, 0.0, &cone, edge_left, 1, &index) == COIL_BEARING_AHEAD);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, edge_right, 1, &index) == COIL_BEARING_AHEAD);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, past_left, 1, &index) == COIL_BEARING_NONE);
  assert_int_equal(index, -1);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, past_right, 1, &index) == COIL_BEARING_NONE);
  /* Narrow the ahead cone: the edge targets are now left and right. */
  cone.ahead_half_angle = 0.1;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, edge_left, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, edge_right, 1, &index) == COIL_BEARING_CLOCKWISE);
  /* An ahead cone of 0: only dead ahead is ahead. */
  cone.ahead_half_angle = 0.0;
  {
    double dead_ahead[2] = {2.0, 0.0};
    double nearly[2] = {2.0, 1e-9};
    assert_true(bearing(0.0, 0.0, 0.0, &cone, dead_ahead, 1, &index) == COIL_BEARING_AHEAD);
    assert_true(bearing(0.0, 0.0, 0.0, &cone, nearly, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
  }
  /* A view cone of pi sees all round; dead behind counts as the left. */
  cone = cone_of(PI, 0.1, 0.0);
  {
    double behind[2] = {-3.0, 0.0};
    assert_true(bearing(0.0, 0.0, 0.0, &cone, behind, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
    assert_int_equal(index, 0);
  }
  /* A view cone of 0 sees only dead ahead. */
  cone = cone_of(0.0, 0.0, 0.0);
  {
    double targets[4] = {1.0, 0.01, 7.0, 0.0};
    assert_true(bearing(0.0, 0.0, 0.0, &cone, targets, 2, &index) == COIL_BEARING_AHEAD);
    assert_int_equal(index, 1);
  }
}

static void test_bearing_range(void** state) {
  coil_view_cone cone = cone_of(PI / 2.0, 0.1, 5.0);
  double at_range[2] = {3.0, 4.0}; /* distance exactly 5 */
  double beyond[2] = {3.0, 4.01};
  /* 0: near but 60 deg right, 1: far but dead ahead. */
  double two[4];
  int32_t index = 7;
  (void)state;
  two[0] = 2.0 * cos(-PI / 3.0);
  two[1] = 2.0 * sin(-PI / 3.0);
  two[2] = 20.0;
  two[3] = 0.0;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, at_range, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
  assert_int_equal(index, 0);
  assert_true(bearing(0.0, 0.0, 0.0, &cone, beyond, 1, &index) == COIL_BEARING_NONE);
  assert_int_equal(index, -1);
  /* Out of range targets are not seen, however central. */
  assert_true(bearing(0.0, 0.0, 0.0, &cone, two, 2, &index) == COIL_BEARING_CLOCKWISE);
  assert_int_equal(index, 0);
  /* Range is measured from the observer. */
  assert_true(bearing(16.0, 0.0, 0.0, &cone, two, 2, &index) == COIL_BEARING_AHEAD);
  assert_int_equal(index, 1);
  /* range <= 0 means no limit. */
  cone.range = 0.0;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, two, 2, &index) == COIL_BEARING_AHEAD);
  assert_int_equal(index, 1);
  cone.range = -1.0;
  assert_true(bearing(0.0, 0.0, 0.0, &cone, beyond, 1, &index) == COIL_BEARING_ANTICLOCKWISE);
}

static void test_bearing_larger_struct(void** state) {
  /* A caller compiled against a later header passes a larger struct. */
  struct {
    coil_view_cone cone;
    double appended_field;
  } bigger;
  double target[2] = {1.0, 0.0};
  (void)state;
  memset(&bigger, 0, sizeof bigger);
  bigger.cone = cone_of(1.0, 0.1, 0.0);
  bigger.cone.struct_size = (uint32_t)sizeof bigger;
  /* Its new field left zero: accepted. */
  assert_true(bearing(0.0, 0.0, 0.0, &bigger.cone, target, 1, NULL) == COIL_BEARING_AHEAD);
  /* Set: this library cannot honour it, and says where it is. */
  bigger.appended_field = 123.0;
  {
    double label = 0;
    assert_int_equal(
        coil_feature_classify_bearing(0.0, 0.0, 0.0, &bigger.cone, target, 1, &label, NULL),
        COIL_ERR_STRUCT_SIZE);
    assert_error_names(NULL, "cone->struct_size");
    assert_error_names(NULL, "not zero at offset");
  }
  /* Past COIL_MAX_STRUCT_SIZE: refused before the tail is read. */
  bigger.cone.struct_size = COIL_MAX_STRUCT_SIZE + 1;
  {
    double label = 0;
    assert_int_equal(
        coil_feature_classify_bearing(0.0, 0.0, 0.0, &bigger.cone, target, 1, &label, NULL),
        COIL_ERR_STRUCT_SIZE);
    assert_error_names(NULL, "COIL_MAX_STRUCT_SIZE");
  }
}

static void test_bearing_errors(void** state) {
  coil_view_cone cone = cone_of(PI / 2.0, 0.1, 0.0);
  coil_view_cone bad;
  double target[2] = {1.0, 0.0};
  double targets[4] = {1.0, 0.0, 2.0, NAN};
  double label = 42.0;
  int32_t index = 42;
  (void)state;

  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &cone, target, 1, NULL, &index),
                   COIL_ERR_NULL_ARGUMENT);
  assert_error_names(NULL, "out_label");
  assert_error_names(NULL, "coil_feature_classify_bearing");
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, NULL, target, 1, &label, &index),
                   COIL_ERR_NULL_ARGUMENT);
  assert_error_names(NULL, "cone");
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &cone, NULL, 1, &label, &index),
                   COIL_ERR_NULL_ARGUMENT);
  assert_error_names(NULL, "targets_xy");
  /* A target count past INT32_MAX (the target index is an int32_t) is
   * refused before any target is read: the one pair here is never
   * touched. */
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &cone, target, (uint32_t)INT32_MAX + 1u,
                                                 &label, &index),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "target_count is 2147483648");
  assert_error_names(NULL, "2147483647");

  bad = cone;
  bad.struct_size = 0;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_STRUCT_SIZE);
  assert_error_names(NULL, "struct_size");
  bad.struct_size = (uint32_t)sizeof(coil_view_cone) - 8;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_STRUCT_SIZE);
  assert_error_names(NULL, "struct_size");

  bad = cone;
  bad.reserved0 = 1;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "reserved0");

  assert_int_equal(coil_feature_classify_bearing(NAN, 0, 0, &cone, target, 1, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, ": x is nan");
  assert_int_equal(coil_feature_classify_bearing(0, INFINITY, 0, &cone, target, 1, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, ": y is inf");
  assert_int_equal(coil_feature_classify_bearing(0, 0, -INFINITY, &cone, target, 1, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "heading");

  bad = cone;
  bad.half_angle = -0.1;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "half_angle");
  bad.half_angle = 3.5;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "half_angle");
  bad.half_angle = NAN;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "half_angle");

  bad = cone;
  bad.ahead_half_angle = -0.1;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_INVALID_ARGUMENT);
  assert_error_names(NULL, "ahead_half_angle");
  bad.ahead_half_angle = INFINITY;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "ahead_half_angle");

  bad = cone;
  bad.range = NAN;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &bad, target, 1, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "range");

  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &cone, targets, 2, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "targets_xy[3]");
  targets[3] = 0.0;
  targets[0] = -INFINITY;
  assert_int_equal(coil_feature_classify_bearing(0, 0, 0, &cone, targets, 2, &label, &index),
                   COIL_ERR_BAD_VALUE);
  assert_error_names(NULL, "targets_xy[0]");

  /* Nothing was written by any failed call. */
  assert_true(label == 42.0);
  assert_int_equal(index, 42);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_wrap_angle),
      cmocka_unit_test(test_wrap_angle_errors),
      cmocka_unit_test(test_turn_direction),
      cmocka_unit_test(test_turn_across_seam),
      cmocka_unit_test(test_turn_dead_band),
      cmocka_unit_test(test_turn_errors),
      cmocka_unit_test(test_motion),
      cmocka_unit_test(test_motion_dead_band),
      cmocka_unit_test(test_motion_errors),
      cmocka_unit_test(test_bearing_single_target),
      cmocka_unit_test(test_bearing_across_seam),
      cmocka_unit_test(test_bearing_several_targets),
      cmocka_unit_test(test_bearing_ties),
      cmocka_unit_test(test_bearing_cone_edges),
      cmocka_unit_test(test_bearing_range),
      cmocka_unit_test(test_bearing_larger_struct),
      cmocka_unit_test(test_bearing_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
