/* Confidence and handing back (docs/API.md "Confidence", "Handing back"),
 * through the public API on the scripted Task-1-like expert of
 * api_support.h:
 *  - every decision's confidence is in 0..1, 0 without an item, the same
 *    from coil_query, coil_step and coil_policy_get, and a caller's first
 *    layout of the structs is left alone past its end;
 *  - with config->handback_below, a new decision under it is handed back
 *    (and over it taken), a hand-back lasts while the state holds, and the
 *    ticks handed back are learned: handing back every decision learns
 *    exactly what observing the same ticks learns;
 *  - when a hand-back ends, the decision taken never names an item that
 *    filing the hand-back made LTM forget;
 *  - the hand-back survives a save and load; an actor of a shared model
 *    hands back too (and learns nothing);
 *  - handback_below outside 0..1 is refused with a sentence naming it;
 *  - Expectation items predict what an act-mode decision leads to, and a
 *    new state none of them predicted is a surprise, on the decision and in
 *    the stats. */
#include <stddef.h>

#include "api_support.h"

static coil_config config_with_handback(double below) {
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, sizeof c));
  c.handback_below = below;
  return c;
}

/* Pushes tick k of `r` (the expert's actions and the bearing) and steps at
 * `t`, into `d`. */
static void act_tick(coil_t* h, const demo_recording* r, size_t k, double t, coil_decision* d) {
  for (uint32_t ch = 0; ch < T1_CHANNELS; ++ch)
    assert_ok(h, coil_channel_push(h, ch, r->rows[k][ch]));
  assert_ok(h, coil_step(h, t, d));
}

static void test_confidence_everywhere(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock clock = demo_start();
  coil_policy_table t;
  double perception[8], choice[16], confidence[8];
  uint32_t matched = 0;
  (void)state;
  demo_run(h, &clock, 1, 60.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  t.row_capacity = 8;
  t.perception = perception;
  t.actions = choice;
  t.confidence = confidence;
  int32_t outcome[8];
  t.outcome = outcome;
  assert_ok(h, coil_policy_get(h, &t));
  assert_int_equal(t.row_count, 4);
  for (uint32_t row = 0; row < t.row_count; ++row) {
    double a[2];
    coil_decision d = query1(h, perception[row], a);
    assert_true(d.confidence == confidence[row]);
    assert_true(confidence[row] >= 0.0 && confidence[row] < 1.0);
    if (outcome[row] == COIL_OUTCOME_MATCHED) {
      assert_true(confidence[row] > 0.0);
      ++matched;
    } else {
      assert_true(confidence[row] == 0.0);
    }
  }
  assert_true(matched >= 3); /* the demonstration teaches three of the four */

  /* A step's decision carries it too: bearing ahead, as coil_query says. */
  {
    double a[2], b[2];
    coil_decision q = query1(h, 0, a);
    coil_decision d = decision_into(b, 2);
    assert_ok(h, coil_channel_push(h, 2, 0));
    assert_ok(h, coil_step(h, 0.0, &d));
    assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
    assert_true(d.confidence == q.confidence);
    d.confidence = -1;
    assert_ok(h, coil_step(h, 0.1, &d));
    assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
    assert_true(d.confidence == q.confidence); /* the repeated decision's */
  }

  /* A caller of the first layouts: nothing is written past their end. */
  {
    double a[2];
    const double bearing = 1;
    coil_decision d = decision_into(a, 2);
    d.struct_size = (uint32_t)offsetof(coil_decision, confidence);
    d.confidence = -7;
    assert_ok(h, coil_query(h, &bearing, 1, &d));
    assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
    assert_true(d.confidence == -7);
    assert_ok(h, coil_step(h, 0.2, &d));
    assert_true(d.confidence == -7);
    for (int i = 0; i < 8; ++i) confidence[i] = -7;
    t.struct_size = (uint32_t)offsetof(coil_policy_table, confidence);
    assert_ok(h, coil_policy_get(h, &t));
    for (int i = 0; i < 8; ++i) assert_true(confidence[i] == -7);
  }
  assert_ok(h, coil_destroy(h));
}

/* With a threshold, a new decision under it is handed back and one over it
 * is taken; what is handed back is learned, so the instance hands back
 * less as it goes. */
static void test_handback_learns_online(void** state) {
  const double below = 0.5;
  coil_config config = config_with_handback(below);
  coil_t* h = create_task1(&config, COIL_SCALE_NOMINAL);
  demo_clock clock = demo_start();
  demo_recording r = demo_record(7, 180.0);
  uint64_t handed[3] = {0, 0, 0}, taken[3] = {0, 0, 0}, ticks_back = 0, starts = 0;
  int32_t last = COIL_OUTCOME_NONE;
  (void)state;
  demo_run(h, &clock, 1, 8.0); /* a short demonstration: unsure of much */
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  const coil_stats before = stats_of(h);
  for (size_t k = 0; k < r.count; ++k) {
    double a[2];
    coil_decision d = decision_into(a, 2);
    const size_t third = k * 3 / r.count;
    act_tick(h, &r, k, (double)k / 10.0, &d);
    assert_true(d.confidence >= 0.0 && d.confidence < 1.0);
    if (d.outcome == COIL_OUTCOME_HANDED_BACK) {
      assert_true(d.confidence < below);
      ++handed[third];
      ++ticks_back;
      if (last != COIL_OUTCOME_HANDED_BACK) ++starts;
    } else {
      /* Taken: a new decision over the threshold (an item's or the tree's),
       * or its repetition. */
      assert_true(d.outcome == COIL_OUTCOME_MATCHED || d.outcome == COIL_OUTCOME_TREE ||
                  d.outcome == COIL_OUTCOME_REPEATED);
      assert_true(d.confidence >= below);
      ++taken[third];
    }
    last = d.outcome;
  }
  const coil_stats after = stats_of(h);
  printf("handed back per third: %llu %llu %llu of %zu ticks; items %llu -> %llu\n",
         (unsigned long long)handed[0], (unsigned long long)handed[1],
         (unsigned long long)handed[2], r.count, (unsigned long long)before.items,
         (unsigned long long)after.items);
  assert_int_equal(after.handback_ticks - before.handback_ticks, ticks_back);
  assert_int_equal(after.handbacks - before.handbacks, starts);
  assert_true(starts > 0 && taken[2] > 0);
  assert_true(after.items > before.items);       /* it learned while handed back */
  assert_true(after.a_events > before.a_events); /* from events it segmented then */
  assert_true(handed[2] < handed[0]);            /* and hands back less for it */
  free(r.rows);
  assert_ok(h, coil_destroy(h));
}

/* When a hand-back ends, what it showed is filed before the decision is
 * final: with a small LTM, filing makes it forget items for room, and a
 * decision that acts never names one it forgot (found by fuzz_calls:
 * docs/FUZZING.md).  Over several seeds and two LTM sizes, every taken
 * decision's item is in LTM. */
static void test_handback_end_names_a_living_item(void** state) {
  uint64_t ends = 0, forgotten = 0;
  (void)state;
  for (uint32_t capacity = 2; capacity <= 4; capacity += 2)
    for (uint64_t seed = 1; seed <= 8; ++seed) {
      coil_config config = config_with_handback(0.5);
      config.ltm_capacity = capacity;
      coil_t* h = create_task1(&config, COIL_SCALE_NOMINAL);
      demo_clock clock = demo_start();
      demo_recording r = demo_record(seed + 100, 120.0);
      demo_run(h, &clock, seed, 8.0);
      assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
      int32_t last = COIL_OUTCOME_NONE;
      for (size_t k = 0; k < r.count; ++k) {
        double a[2];
        coil_decision d = decision_into(a, 2);
        act_tick(h, &r, k, (double)k / 10.0, &d);
        if (last == COIL_OUTCOME_HANDED_BACK && d.outcome != COIL_OUTCOME_HANDED_BACK) ++ends;
        if (d.outcome == COIL_OUTCOME_MATCHED) {
          coil_item_info it;
          memset(&it, 0, sizeof it);
          it.struct_size = (uint32_t)sizeof it;
          assert_ok(h, coil_item_find(h, d.item_id, &it));
        }
        last = d.outcome;
      }
      forgotten += stats_of(h).items_evicted;
      free(r.rows);
      assert_ok(h, coil_destroy(h));
    }
  assert_true(ends > 0 && forgotten > 0); /* the case arose */
}

/* handback_below = 1 hands back every decision (a confidence is under 1),
 * so the whole act phase is observed: the instance learns exactly what one
 * that observed the same ticks learns. */
static void test_handback_everything_is_observing(void** state) {
  coil_config config = config_with_handback(1.0);
  coil_t* back = create_task1(&config, COIL_SCALE_NOMINAL);
  coil_t* watch = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_recording first = demo_record(3, 20.0), then = demo_record(11, 60.0);
  snapshot a, b;
  (void)state;
  for (size_t k = 0; k < first.count; ++k) {
    demo_play_tick(back, &first, k);
    demo_play_tick(watch, &first, k);
  }
  assert_ok(back, coil_mode_set(back, COIL_MODE_ACT));
  /* The watcher's clock restarts the same way (a mode switch there and
   * back): its events are closed and its segmenter starts afresh. */
  assert_ok(watch, coil_mode_set(watch, COIL_MODE_ACT));
  assert_ok(watch, coil_mode_set(watch, COIL_MODE_OBSERVE));
  for (size_t k = 0; k < then.count; ++k) {
    double x[2];
    coil_decision d = decision_into(x, 2);
    act_tick(back, &then, k, (double)k / 10.0, &d);
    assert_int_equal(d.outcome, COIL_OUTCOME_HANDED_BACK);
    demo_play_tick(watch, &then, k);
  }
  /* Both close what is open the same way. */
  assert_ok(back, coil_mode_set(back, COIL_MODE_OBSERVE));
  assert_ok(watch, coil_mode_set(watch, COIL_MODE_ACT));
  assert_ok(watch, coil_mode_set(watch, COIL_MODE_OBSERVE));
  const coil_stats sb = stats_of(back), sw = stats_of(watch);
  assert_int_equal(sb.handbacks, 1);
  assert_int_equal(sb.handback_ticks, then.count);
  assert_int_equal(sb.a_events, sw.a_events);
  assert_int_equal(sb.candidates, sw.candidates);
  assert_int_equal(sb.items, sw.items);
  assert_true(sb.items > 0);
  snapshot_take(back, &a);
  snapshot_take(watch, &b);
  assert_same_learning(&a, &b);
  snapshot_free(&a);
  snapshot_free(&b);
  free(first.rows);
  free(then.rows);
  assert_ok(back, coil_destroy(back));
  assert_ok(watch, coil_destroy(watch));
}

/* Saved while handed back, a model loads handed back: the same state is
 * still handed back, with the same confidence and counters. */
static void test_handback_saved(void** state) {
  coil_config config = config_with_handback(1.0);
  coil_t* h = create_task1(&config, COIL_SCALE_NOMINAL);
  coil_t* loaded = NULL;
  demo_clock clock = demo_start();
  double a[2];
  coil_decision d = decision_into(a, 2), e = decision_into(a, 2);
  uint64_t bytes = 0;
  (void)state;
  demo_run(h, &clock, 1, 30.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_ok(h, coil_channel_push(h, 2, 0));
  assert_ok(h, coil_step(h, 0.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_HANDED_BACK);
  assert_true(d.confidence > 0.0);
  assert_int_equal(coil_save(h, NULL, 0, &bytes), COIL_ERR_BUFFER_TOO_SMALL);
  void* data = malloc((size_t)bytes);
  assert_non_null(data);
  assert_ok(h, coil_save(h, data, bytes, &bytes));
  assert_ok(NULL, coil_load(data, bytes, NULL, &loaded));
  const coil_stats s0 = stats_of(h), s1 = stats_of(loaded);
  assert_int_equal(s1.handbacks, s0.handbacks);
  assert_int_equal(s1.handback_ticks, s0.handback_ticks);
  assert_ok(h, coil_step(h, 0.1, &d));
  assert_ok(loaded, coil_step(loaded, 0.1, &e));
  assert_int_equal(e.outcome, COIL_OUTCOME_HANDED_BACK);
  assert_int_equal(e.outcome, d.outcome);
  assert_true(e.confidence == d.confidence);
  free(data);
  assert_ok(h, coil_destroy(h));
  assert_ok(loaded, coil_destroy(loaded));
}

/* An actor of a shared model hands back under the model's threshold; it
 * does not learn, so the hand-back lasts while the state holds. */
static void test_actor_hands_back(void** state) {
  coil_config config = config_with_handback(1.0);
  coil_t* h = create_task1(&config, COIL_SCALE_NOMINAL);
  demo_clock clock = demo_start();
  coil_model* m = NULL;
  coil_actor* actor = NULL;
  double a[2];
  coil_decision d = decision_into(a, 2);
  (void)state;
  demo_run(h, &clock, 1, 30.0);
  assert_ok(h, coil_model_create(h, &m));
  assert_ok(NULL, coil_actor_create(m, NULL, &actor));
  assert_ok(NULL, coil_actor_channel_push(actor, 2, 0));
  assert_ok(NULL, coil_actor_step(actor, 0.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_HANDED_BACK);
  const double c = d.confidence;
  assert_true(c > 0.0 && c < 1.0);
  assert_ok(NULL, coil_actor_step(actor, 0.1, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_HANDED_BACK);
  assert_true(d.confidence == c);
  assert_ok(NULL, coil_actor_destroy(actor));
  assert_ok(NULL, coil_model_destroy(m));
  assert_ok(h, coil_destroy(h));
}

static void test_handback_below_checked(void** state) {
  const double bad[] = {-0.01, 1.01, NAN, INFINITY};
  coil_channel_def ch[T1_CHANNELS];
  coil_t* h = NULL;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  for (int i = 0; i < 4; ++i) {
    coil_config c = config_with_handback(bad[i]);
    assert_fails(NULL, coil_create(&c, ch, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT,
                 "config->handback_below");
    assert_null(h);
  }
  { /* A caller of the first layout gets the default, 0: it always acts. */
    coil_config c = config_with_handback(0.9);
    c.struct_size = (uint32_t)offsetof(coil_config, handback_below);
    assert_ok(NULL, coil_create(&c, ch, T1_CHANNELS, &h));
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    double a[2];
    coil_decision d = decision_into(a, 2);
    assert_ok(h, coil_step(h, 0.0, &d));
    assert_int_equal(d.outcome, COIL_OUTCOME_NO_MATCH); /* not handed back */
    assert_ok(h, coil_destroy(h));
  }
}

/* The demonstration's expert, turning clockwise in its search, saw a vial
 * appear clockwise (often) or anticlockwise (once in three episodes): two
 * Expectation items.  In act mode, turning clockwise with nothing in view
 * names the stronger; a vial appearing clockwise meets it; turning on with
 * the vial clockwise leaves only "anticlockwise" predicted (clockwise is
 * already seen), so the vial coming ahead is a surprise; moving forward
 * predicts nothing (the pick-up is not checked). */
static void test_expectations(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock clock = demo_start();
  double a[2];
  coil_decision d = decision_into(a, 2);
  coil_item_info info = item_info_into(NULL, 0);
  (void)state;
  demo_run(h, &clock, 1, 60.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  const double walk[] = {100, 1, 0, 100};
  const int32_t surprise[] = {0, 0, 1, 0};
  const double predicted[] = {1, -1, NAN, 1}; /* the bearing the named item expects */
  for (int k = 0; k < 4; ++k) {
    assert_ok(h, coil_channel_push(h, 2, walk[k]));
    assert_ok(h, coil_step(h, 0.1 * k, &d));
    assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
    assert_int_equal(d.surprise, surprise[k]);
    if (isnan(predicted[k])) {
      assert_true(a[1] == 1); /* forward: nothing predicted */
      assert_true(d.expected_item_id == COIL_NO_ITEM);
      continue;
    }
    double proto[3];
    info = item_info_into(proto, 3);
    assert_true(a[0] == 1); /* turning clockwise */
    assert_ok(h, coil_item_find(h, d.expected_item_id, &info));
    assert_int_equal(info.kind, COIL_ITEM_EXPECTATION);
    assert_true(info.p_span == 4 && proto[2] == predicted[k]); /* the bearing, channel 2 */
  }
  const coil_stats st = stats_of(h);
  assert_int_equal(st.predictions, 2); /* after the first and the second decision */
  assert_int_equal(st.surprises, 1);
  /* The same state again: a repetition checks nothing. */
  assert_ok(h, coil_step(h, 0.5, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
  assert_int_equal(stats_of(h).predictions, 2);
  /* A query names no expectation and no surprise. */
  d.surprise = 7;
  d.expected_item_id = 7;
  assert_ok(h, coil_query(h, &walk[0], 1, &d));
  assert_true(d.expected_item_id == COIL_NO_ITEM && d.surprise == 0);
  assert_ok(h, coil_destroy(h));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_confidence_everywhere),
      cmocka_unit_test(test_handback_learns_online),
      cmocka_unit_test(test_handback_end_names_a_living_item),
      cmocka_unit_test(test_handback_everything_is_observing),
      cmocka_unit_test(test_handback_saved),
      cmocka_unit_test(test_actor_hands_back),
      cmocka_unit_test(test_handback_below_checked),
      cmocka_unit_test(test_expectations),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
