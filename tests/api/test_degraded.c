/* The caps that degrade learning instead of failing a step: when one is
 * reached, every step still succeeds, coil_stats counts what was left out,
 * and the log says so once per instance, naming the cap to raise. */
#include "api_support.h"

/* The warnings an instance logged. */
typedef struct warnings {
  unsigned count;
  char last[512];
} warnings;

static void on_log(void* user, int32_t level, const char* message) {
  warnings* w = (warnings*)user;
  if (level != COIL_LOG_WARNING) return;
  w->count++;
  snprintf(w->last, sizeof w->last, "%s", message);
}

static coil_config logging_config(warnings* w) {
  coil_config config;
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  memset(w, 0, sizeof *w);
  config.log = on_log;
  config.log_user = w;
  config.log_level = COIL_LOG_WARNING;
  return config;
}

/* One episode: an item comes into view ahead; the expert turns and walks
 * at once for 1 s (one A-event on rotation and motion together, whose
 * subevents have three values: {rotation}, {motion}, {rotation, motion});
 * the item is gone. */
static void turn_and_walk(coil_t* h, demo_clock* c) {
  demo_hold(h, c, 0, 0, 100, 10);
  demo_hold(h, c, 0, 0, 0, 3);
  demo_hold(h, c, 1, 1, 0, 10);
  demo_hold(h, c, 0, 0, 100, 5);
}

/* max_subevents_per_event = 1: each such A-event keeps one of its three
 * A-subevent values, so at least two are dropped every time; the default
 * cap (128) drops none of the same demonstration. */
static void test_subevents_capped(void** state) {
  warnings w, none;
  coil_config config = logging_config(&w), control_config = logging_config(&none);
  coil_t *h, *control;
  demo_clock c = demo_start(), cc = demo_start();
  uint64_t first;
  (void)state;
  config.max_subevents_per_event = 1;
  h = create_task1(&config, COIL_SCALE_ORDINAL);
  control = create_task1(&control_config, COIL_SCALE_ORDINAL);
  turn_and_walk(h, &c);
  turn_and_walk(control, &cc);
  first = stats_of(h).subevents_dropped;
  assert_int_equal(stats_of(h).a_events, 1);
  assert_true(first >= 2);
  assert_int_equal(w.count, 1);
  assert_non_null(strstr(w.last, "max_subevents_per_event"));
  assert_non_null(strstr(w.last, "coil_stats.subevents_dropped"));
  /* Again and again: counted every time (the same count for the same
   * episode), said once. */
  for (int k = 0; k < 6; ++k) {
    turn_and_walk(h, &c);
    turn_and_walk(control, &cc);
  }
  assert_int_equal(stats_of(h).a_events, 7);
  assert_int_equal(stats_of(h).subevents_dropped, 7 * first);
  assert_int_equal(w.count, 1);
  assert_int_equal(stats_of(control).a_events, 7);
  assert_int_equal(stats_of(control).subevents_dropped, 0);
  assert_int_equal(none.count, 0);
  assert_ok(h, coil_destroy(h));
  assert_ok(control, coil_destroy(control));
}

/* max_relevant_channels = 1 with two perception channels and
 * relevance_alpha = 1 (every channel passes the test): one is collected,
 * the stronger (bearing, which the expert follows, over a channel that
 * never changes), the other is counted as capped, and the expert's policy
 * is still learned from bearing. */
static void test_relevant_capped(void** state) {
  static const double kLevels[] = {0.0, 1.0};
  warnings w;
  coil_config config = logging_config(&w);
  coil_channel_def ch[T1_CHANNELS + 1];
  coil_t* h = NULL;
  demo_clock c = demo_start();
  coil_stats s;
  double a[2];
  (void)state;
  config.max_relevant_channels = 1;
  config.relevance_alpha = 1.0;
  task1_channels(ch, COIL_SCALE_ORDINAL);
  ch[T1_CHANNELS] = channel_def(COIL_KIND_PERCEPTION, "light", kLevels, 2, 0.0);
  assert_ok(NULL, coil_create(&config, ch, T1_CHANNELS + 1, &h));
  demo_run(h, &c, 7, 120.0);
  s = stats_of(h);
  assert_int_equal(s.relevant_channels, 1);
  assert_int_equal(s.relevant_capped, 1);
  assert_int_equal(w.count, 1);
  assert_non_null(strstr(w.last, "max_relevant_channels"));
  assert_non_null(strstr(w.last, "coil_stats.relevant_capped"));
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  {
    const double states[3][2] = {{-1.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}};
    const double expected[3][2] = {{-1.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}};
    for (int k = 0; k < 3; ++k) {
      coil_decision d = decision_into(a, 2);
      assert_ok(h, coil_query(h, states[k], 2, &d));
      assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
      assert_true(a[0] == expected[k][0] && a[1] == expected[k][1]);
    }
  }
  assert_ok(h, coil_destroy(h));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_subevents_capped),
      cmocka_unit_test(test_relevant_capped),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
