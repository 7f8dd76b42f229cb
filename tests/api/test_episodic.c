/* The episodic memory (COIL_EXPERIMENTAL_RECURRENCE = COIL_RECURRENCE_EPISODIC,
 * the paper's SVII-B; docs/DESIGN.md "Episodic memory") through the public
 * API:
 *
 * - with an STM that holds every AP-event of a demonstration (and keeps
 *   every pair of each), the paper's STM and the episode find the same
 *   recurrences, so they learn exactly the same items and policy;
 * - with an STM of one AP-event, the episode finds recurrences STM forgets
 *   (more candidates, from the same demonstration);
 * - it survives a save and a load: the resumed learner ends where the
 *   unbroken one does, byte for byte;
 * - configurations it cannot honour are refused, naming the field.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define COIL_EXPERIMENTAL_API
#include "api_support.h"
#include "coil/coil_experimental.h"

static coil_config config_with(uint32_t stm_capacity, uint32_t max_pairs, int32_t recurrence) {
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  c.stm_capacity = stm_capacity;
  c.max_pairs_per_ap_event = max_pairs;
  assert_ok(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_RECURRENCE, recurrence));
  return c;
}

/* The demonstration both learners hear: the scripted Task-1 expert for
 * `seconds`, then act mode (which files the open event). */
static coil_t* learned(const coil_config* c, uint64_t seed, double seconds) {
  coil_t* h = create_task1(c, COIL_SCALE_NOMINAL);
  demo_clock clock = demo_start();
  demo_run(h, &clock, seed, seconds);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  return h;
}

static void test_same_as_an_stm_that_forgets_nothing(void** state) {
  (void)state;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    /* 60 s makes a few dozen AP-events; 200 entries of 128 pairs (the
     * most one AP-event can have by default) keep every one whole. */
    const coil_config stm = config_with(200, 128, COIL_RECURRENCE_STM);
    const coil_config episodic = config_with(200, 128, COIL_RECURRENCE_EPISODIC);
    coil_t* a = learned(&stm, seed, 60.0);
    coil_t* b = learned(&episodic, seed, 60.0);
    snapshot sa, sb;
    snapshot_take(a, &sa);
    snapshot_take(b, &sb);
    assert_true(sa.stats.ap_events > 10 && sa.stats.ap_events < 200);
    assert_true(sa.stats.candidates > 0 && sa.items > 0);
    assert_int_equal(sa.stats.stm_evicted, 0);
    assert_int_equal(sa.stats.pairs_dropped, 0);
    assert_int_equal(sb.stats.stm_evicted, 0); /* no pair forgotten */
    assert_int_equal(sa.stats.candidates, sb.stats.candidates);
    assert_same_learning(&sa, &sb);
    snapshot_free(&sa);
    snapshot_free(&sb);
    assert_ok(a, coil_destroy(a));
    assert_ok(b, coil_destroy(b));
  }
}

static void test_remembers_what_stm_forgets(void** state) {
  (void)state;
  /* STM of one AP-event: a pair recurs only in consecutive AP-events.  The
   * episode of the same room (1 x 32 pairs) keeps the pairs of many. */
  const coil_config stm = config_with(1, 32, COIL_RECURRENCE_STM);
  const coil_config episodic = config_with(1, 32, COIL_RECURRENCE_EPISODIC);
  coil_t* a = learned(&stm, 1, 60.0);
  coil_t* b = learned(&episodic, 1, 60.0);
  const coil_stats sa = stats_of(a), sb = stats_of(b);
  assert_int_equal(sa.ap_events, sb.ap_events);
  assert_true(sb.candidates > sa.candidates);
  assert_ok(a, coil_destroy(a));
  assert_ok(b, coil_destroy(b));
}

/* A full episode forgets pairs (counted in stm_evicted) and goes on. */
static void test_full_episode_forgets(void** state) {
  (void)state;
  const coil_config tiny = config_with(1, 2, COIL_RECURRENCE_EPISODIC);
  coil_t* h = learned(&tiny, 2, 120.0);
  const coil_stats s = stats_of(h);
  assert_true(s.stm_evicted > 0);
  assert_true(s.ap_events > 0);
  assert_ok(h, coil_destroy(h));
}

static void* saved(const coil_t* h, uint64_t* size) {
  uint64_t need = 0;
  assert_int_equal(coil_save(h, NULL, 0, &need), COIL_ERR_BUFFER_TOO_SMALL);
  void* bytes = malloc((size_t)need);
  assert_non_null(bytes);
  assert_ok(h, coil_save(h, bytes, need, size));
  assert_int_equal(*size, need);
  return bytes;
}

static void test_save_and_load_resume(void** state) {
  (void)state;
  const coil_config c = config_with(4, 32, COIL_RECURRENCE_EPISODIC);
  demo_recording r = demo_record(5, 90.0);
  coil_t* unbroken = create_task1(&c, COIL_SCALE_NOMINAL);
  coil_t* first = create_task1(&c, COIL_SCALE_NOMINAL);
  const size_t half = r.count / 2;
  for (size_t k = 0; k < r.count; ++k) demo_play_tick(unbroken, &r, k);
  for (size_t k = 0; k < half; ++k) demo_play_tick(first, &r, k);
  uint64_t size = 0;
  void* mid = saved(first, &size);
  coil_t* resumed = NULL;
  assert_ok(NULL, coil_load(mid, size, NULL, &resumed));
  for (size_t k = half; k < r.count; ++k) demo_play_tick(resumed, &r, k);
  uint64_t sa = 0, sb = 0;
  void* a = saved(unbroken, &sa);
  void* b = saved(resumed, &sb);
  assert_int_equal(sa, sb);
  assert_memory_equal(a, b, (size_t)sa);
  assert_true(stats_of(resumed).candidates > 0);
  free(a);
  free(b);
  free(mid);
  free(r.rows);
  assert_ok(first, coil_destroy(first));
  assert_ok(unbroken, coil_destroy(unbroken));
  assert_ok(resumed, coil_destroy(resumed));
}

static void test_refusals(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  coil_t* h = NULL;
  uint64_t bytes = 0;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  coil_config c = config_with(25, 32, COIL_RECURRENCE_EPISODIC);
  c.t_a = 0.25;
  assert_fails(NULL, coil_create(&c, ch, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT, "t_a");
  assert_null(h);
  assert_fails(NULL, coil_memory_estimate(&c, ch, T1_CHANNELS, &bytes), COIL_ERR_INVALID_ARGUMENT,
               "COIL_RECURRENCE_EPISODIC");
  c.t_a = 0.0;
  c.t_p = 0.5;
  assert_fails(NULL, coil_create(&c, ch, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT, "t_p");
  /* 2^20 entries of 64 pairs: past the episode's 2^24 pairs. */
  c = config_with(1u << 20, 64, COIL_RECURRENCE_EPISODIC);
  assert_fails(NULL, coil_create(&c, ch, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT,
               "stm_capacity");
  assert_null(h);
  /* The paper's STM takes thresholds. */
  c = config_with(25, 32, COIL_RECURRENCE_STM);
  c.t_a = 0.25;
  assert_ok(NULL, coil_create(&c, ch, T1_CHANNELS, &h));
  assert_ok(h, coil_destroy(h));
  /* Out of the knob's range. */
  assert_fails(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_RECURRENCE, 2),
               COIL_ERR_INVALID_ARGUMENT, "COIL_EXPERIMENTAL_RECURRENCE");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_same_as_an_stm_that_forgets_nothing),
      cmocka_unit_test(test_remembers_what_stm_forgets),
      cmocka_unit_test(test_full_episode_forgets),
      cmocka_unit_test(test_save_and_load_resume),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
