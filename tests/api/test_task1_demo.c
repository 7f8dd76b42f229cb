/* A scripted Task-1-like demonstration (the "Tests": after it,
 * coil_query answers "turn clockwise" for "item clockwise" and "move
 * forward" for "item ahead").
 *
 * Channels: rotation {-1,0,1} rest 0 and motion {-1,0,1} rest 0 (actions);
 * bearing {-1,0,1,100} (perception, event role, initial value 100 = nothing
 * visible).  Bearing is nominal, as DESIGN.md "Metrics" recommends for
 * "nothing visible"; the ordinal variant is run too and only reported.
 *
 * The expert, at 10 Hz, for about 60 s (api_support.h, demo_episode):
 *   nothing visible (100)      -> turns clockwise (rotation 1), 0.8-1.5 s
 *   vial clockwise (1)         -> keeps turning clockwise, 0.3-0.6 s
 *   or vial anticlockwise (-1) -> after 0.1-0.2 s turns anticlockwise
 *                                 (rotation -1), 0.3-0.6 s  (one episode in 3)
 *   one episode in four instead pauses in the search (all at rest), the
 *   vial appears during the pause, and after 0.2-0.3 s the expert turns
 *   toward it (so "vial to the side" also comes before the turn)
 *   vial ahead (0)             -> stops turning, moves forward (motion 1), 0.8-1.2 s
 *   picked up (100)            -> one episode in three: a pause, all at rest
 *
 * Configuration: the defaults (coil_create(NULL, ...)); the scenario needs
 * nothing else. */
#include "api_support.h"

static const char* const kOutcome[] = {"none", "matched", "repeated", "no match", "random", "held"};

static void print_policy(const coil_t* h, const char* title) {
  const double bearings[] = {-1, 0, 1, 100};
  printf("%s: policy\n", title);
  for (int i = 0; i < 4; ++i) {
    double a[2] = {-9, -9};
    coil_decision d = query1(h, bearings[i], a);
    printf("  bearing=%-3g -> rotation=%-2g motion=%-2g (%s, item %d, I=%.4f)\n", bearings[i], a[0],
           a[1], kOutcome[d.outcome], d.item_id, d.mutual_information);
  }
}

static coil_t* learn(int32_t bearing_scale, const char* title) {
  coil_t* h = create_task1(NULL, bearing_scale);
  demo_clock clock = demo_start();
  coil_stats st;
  demo_run(h, &clock, 1, 60.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  memset(&st, 0, sizeof st);
  st.struct_size = (uint32_t)sizeof st;
  assert_ok(h, coil_stats_get(h, &st));
  printf(
      "%s: %.1f s, %llu ticks, %llu A-events (%llu cut), %llu P-events, %llu AP-events, "
      "%llu candidates, %llu MI runs, %llu items (%llu merged)\n",
      title, demo_now(&clock), (unsigned long long)st.ticks, (unsigned long long)st.a_events,
      (unsigned long long)st.a_events_cut, (unsigned long long)st.p_events,
      (unsigned long long)st.ap_events, (unsigned long long)st.candidates,
      (unsigned long long)st.mi_runs, (unsigned long long)st.items,
      (unsigned long long)st.items_merged);
  print_items(h, title);
  print_policy(h, title);
  fflush(stdout);
  return h;
}

static void expect(const coil_t* h, double bearing, double rotation, double motion,
                   const char* what) {
  double a[2] = {-9, -9};
  coil_decision d = query1(h, bearing, a);
  if (a[0] != rotation || a[1] != motion) {
    print_error(
        "bearing %g: expected \"%s\" (rotation %g, motion %g), got rotation %g motion %g "
        "(%s, item %d)\n",
        bearing, what, rotation, motion, a[0], a[1], kOutcome[d.outcome], d.item_id);
    fail();
  }
  assert_true(d.outcome == COIL_OUTCOME_MATCHED);
  assert_true(d.item_id != COIL_NO_ITEM);
}

static void test_task1_nominal(void** state) {
  coil_t* h = learn(COIL_SCALE_NOMINAL, "nominal bearing");
  (void)state;
  expect(h, 1, 1, 0, "turn clockwise");
  expect(h, 0, 0, 1, "move forward");
  expect(h, -1, -1, 0, "turn anticlockwise");
  assert_ok(h, coil_destroy(h));
}

/* The ordinal metric for bearing: reported, not required (DESIGN.md
 * recommends nominal for "nothing visible"). */
static void test_task1_ordinal_report(void** state) {
  (void)state;
  coil_t* h = learn(COIL_SCALE_ORDINAL, "ordinal bearing");
  assert_ok(h, coil_destroy(h));
}

/* The three key states of one demonstration: how many are right (printing
 * the wrong ones). */
static int score(const coil_t* h) {
  const double bearing[3] = {1, 0, -1}, rotation[3] = {1, 0, -1}, motion[3] = {0, 1, 0};
  int right = 0;
  for (int i = 0; i < 3; ++i) {
    double a[2];
    coil_decision d = query1(h, bearing[i], a);
    int ok = d.outcome == COIL_OUTCOME_MATCHED && a[0] == rotation[i] && a[1] == motion[i];
    right += ok;
    if (!ok)
      printf("[bearing %g -> rotation %g motion %g, %s]", bearing[i], a[0], a[1],
             kOutcome[d.outcome]);
  }
  return right;
}

/* Ten demonstrations (seeds 1..10) of each scale.  Nominal: every one must
 * be fully right.  Ordinal: reported only. */
static void test_task1_ten_demonstrations(void** state) {
  const int32_t scales[2] = {COIL_SCALE_NOMINAL, COIL_SCALE_ORDINAL};
  const char* names[2] = {"nominal", "ordinal"};
  int perfect[2] = {0, 0};
  (void)state;
  for (int s = 0; s < 2; ++s) {
    int total = 0;
    printf("%s bearing, seeds 1..10, key states right (of 3):", names[s]);
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      coil_t* h = create_task1(NULL, scales[s]);
      demo_clock clock = demo_start();
      int right;
      demo_run(h, &clock, seed, 60.0);
      assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
      printf(" #%d:", (int)seed);
      right = score(h);
      printf("%d", right);
      total += right;
      perfect[s] += right == 3;
      assert_ok(h, coil_destroy(h));
    }
    printf("  (%d/30, %d/10 fully right)\n", total, perfect[s]);
  }
  assert_int_equal(perfect[0], 10);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_task1_nominal),
      cmocka_unit_test(test_task1_ordinal_report),
      cmocka_unit_test(test_task1_ten_demonstrations),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
