/* Mid-term memory's M-E candidates through the experimental interface
 * (coil_experimental_candidate_count / _get; docs/API.md "Candidates"):
 *
 * - a demonstration worked by hand: turns clockwise only while a vial is
 *   clockwise, moves only while it is ahead, each act a separate A-event
 *   inside one P-event of its own, so every candidate is one of two
 *   (action, perception) pairs, and both are made;
 * - against the items: with the seed prototype and nominal channels, every
 *   item's prototype is the symbolic form of the candidate that seeded it,
 *   so each item has a candidate with its kind, spans and labels;
 * - the count is what was made less what MTM dropped;
 * - every error path, naming the argument, with nothing written;
 * - coil_experimental_usable_channels: the channels decisions use.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define COIL_EXPERIMENTAL_API
#include "api_support.h"
#include "coil/coil_experimental.h"

static coil_experimental_candidate candidate_into(double* labels, uint32_t capacity) {
  coil_experimental_candidate c;
  memset(&c, 0, sizeof c);
  c.struct_size = (uint32_t)sizeof c;
  c.labels = labels;
  c.label_capacity = capacity;
  return c;
}

static uint32_t candidate_count(const coil_t* h) {
  uint32_t n = 0;
  assert_ok(h, coil_experimental_candidate_count(h, &n));
  return n;
}

/* The hand-worked demonstration (api_support.h demo_turn_then_move). */
static coil_t* hand_worked(uint32_t episodes) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_turn_then_move(h, episodes);
  return h;
}

static void test_hand_worked_demonstration(void** state) {
  (void)state;
  coil_t* h = hand_worked(12);
  const coil_stats s = stats_of(h);
  const uint32_t n = candidate_count(h);
  assert_true(n > 0);
  assert_int_equal(n, s.candidates - s.candidates_evicted);
  uint32_t turns = 0, moves = 0, batches = 0;
  uint64_t last_a_span = 0;
  for (uint32_t i = 0; i < n; ++i) {
    double labels[T1_CHANNELS];
    coil_experimental_candidate c = candidate_into(labels, T1_CHANNELS);
    c.batch_start = 7;
    assert_ok(h, coil_experimental_candidate_get(h, i, &c));
    assert_int_equal(c.label_count, T1_CHANNELS);
    /* Each A-event here is a turn or a move: the candidates one brought
     * share its A-span, and the first candidate starts one. */
    assert_true(c.batch_start == 0 || c.batch_start == 1);
    if (i == 0) assert_int_equal(c.batch_start, 1);
    if (c.batch_start == 0) assert_int_equal(c.a_span, last_a_span);
    batches += (uint32_t)c.batch_start;
    last_a_span = c.a_span;
    assert_int_equal(c.p_span, 1u << T1_BEARING);
    assert_true(c.kind == COIL_ITEM_MOTIVATION || c.kind == COIL_ITEM_EXPECTATION);
    if (c.a_span == (1u << T1_ROTATION)) {
      /* turning clockwise, only ever seen with the vial clockwise */
      assert_true(labels[T1_ROTATION] == 1.0);
      assert_true(isnan(labels[T1_MOTION]));
      assert_true(labels[T1_BEARING] == 1.0);
      ++turns;
    } else {
      assert_int_equal(c.a_span, 1u << T1_MOTION);
      assert_true(isnan(labels[T1_ROTATION]));
      assert_true(labels[T1_MOTION] == 1.0);
      assert_true(labels[T1_BEARING] == 0.0);
      ++moves;
    }
  }
  assert_true(turns > 0 && moves > 0);
  /* (Here each A-event brings one candidate at most; test_model_errors.c
   * has A-events that bring several.) */
  assert_true(batches >= 2 && batches <= s.a_events);
  { /* The first layout's struct_size: batch_start is not written. */
    double labels[T1_CHANNELS];
    coil_experimental_candidate c = candidate_into(labels, T1_CHANNELS);
    c.struct_size = (uint32_t)offsetof(coil_experimental_candidate, batch_start);
    c.batch_start = 7;
    assert_ok(h, coil_experimental_candidate_get(h, 0, &c));
    assert_int_equal(c.batch_start, 7);
  }
  assert_ok(h, coil_destroy(h));
}

/* The candidate that seeded item `it` is in MTM (nothing was evicted):
 * same kind, spans and labels on every channel. */
static int has_seed_candidate(const coil_t* h, const coil_item_info* it, const double* proto) {
  const uint32_t n = candidate_count(h);
  for (uint32_t i = 0; i < n; ++i) {
    double labels[T1_CHANNELS];
    coil_experimental_candidate c = candidate_into(labels, T1_CHANNELS);
    assert_ok(h, coil_experimental_candidate_get(h, i, &c));
    if (c.kind != it->kind || c.a_span != it->a_span || c.p_span != it->p_span) continue;
    int same = 1;
    for (uint32_t g = 0; g < T1_CHANNELS; ++g)
      same &= isnan(labels[g]) ? isnan(proto[g]) : labels[g] == proto[g];
    if (same) return 1;
  }
  return 0;
}

static void test_every_item_has_its_seed_candidate(void** state) {
  (void)state;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    coil_config c;
    assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
    c.mtm_capacity = 2048; /* keeps every candidate of 60 s */
    coil_channel_def ch[T1_CHANNELS];
    task1_channels(ch, COIL_SCALE_NOMINAL);
    ch[T1_ROTATION].scale = ch[T1_MOTION].scale = COIL_SCALE_NOMINAL;
    coil_t* h = NULL;
    assert_ok(NULL, coil_create(&c, ch, T1_CHANNELS, &h));
    demo_clock clock = demo_start();
    demo_run(h, &clock, seed, 60.0);
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    const coil_stats s = stats_of(h);
    assert_int_equal(s.candidates_evicted, 0);
    assert_int_equal(candidate_count(h), s.candidates);
    uint32_t items = 0;
    assert_ok(h, coil_item_count(h, &items));
    assert_true(items > 0);
    for (uint32_t i = 0; i < items; ++i) {
      double proto[T1_CHANNELS];
      coil_item_info it = item_info_into(proto, T1_CHANNELS);
      assert_ok(h, coil_item_get(h, i, &it));
      if (!has_seed_candidate(h, &it, proto)) {
        print_error("seed %u: item %u has no candidate with its spans and labels\n", (unsigned)seed,
                    (unsigned)it.id);
        fail();
      }
    }
    assert_ok(h, coil_destroy(h));
  }
}

static void test_errors(void** state) {
  (void)state;
  coil_t* h = hand_worked(4);
  const uint32_t n = candidate_count(h);
  assert_true(n > 0);
  uint32_t count = 7;
  assert_int_equal(coil_experimental_candidate_count(NULL, &count), COIL_ERR_NULL_ARGUMENT);
  assert_int_equal(count, 7);
  assert_int_equal(coil_experimental_candidate_count(h, NULL), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(h, "out_count");

  double labels[T1_CHANNELS] = {5, 5, 5};
  coil_experimental_candidate c = candidate_into(labels, T1_CHANNELS);
  assert_int_equal(coil_experimental_candidate_get(NULL, 0, &c), COIL_ERR_NULL_ARGUMENT);
  assert_int_equal(coil_experimental_candidate_get(h, 0, NULL), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(h, "out");

  c.struct_size = 4;
  assert_int_equal(coil_experimental_candidate_get(h, 0, &c), COIL_ERR_STRUCT_SIZE);
  assert_error_names(h, "struct_size");

  c = candidate_into(NULL, 0);
  assert_int_equal(coil_experimental_candidate_get(h, 0, &c), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(h, "out->labels");
  c = candidate_into(NULL, 3);
  assert_int_equal(coil_experimental_candidate_get(h, 0, &c), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(h, "out->labels");

  c = candidate_into(labels, T1_CHANNELS - 1);
  assert_int_equal(coil_experimental_candidate_get(h, 0, &c), COIL_ERR_BUFFER_TOO_SMALL);
  assert_error_names(h, "out->labels_capacity");

  c = candidate_into(labels, T1_CHANNELS);
  assert_int_equal(coil_experimental_candidate_get(h, n, &c), COIL_ERR_OUT_OF_RANGE);
  assert_error_names(h, "index");
  /* nothing written on any refusal */
  for (uint32_t g = 0; g < T1_CHANNELS; ++g) assert_true(labels[g] == 5.0);
  assert_int_equal(c.label_count, 0);

  uint64_t mask = 7;
  assert_int_equal(coil_experimental_usable_channels(NULL, &mask), COIL_ERR_NULL_ARGUMENT);
  assert_int_equal(coil_experimental_usable_channels(h, NULL), COIL_ERR_NULL_ARGUMENT);
  assert_error_names(h, "out_mask");
  assert_true(mask == 7);
  /* Task 1's one perception channel, bearing, is what decisions use. */
  assert_ok(h, coil_experimental_usable_channels(h, &mask));
  assert_true(mask == (1u << T1_BEARING));

  /* the instance is unharmed */
  assert_ok(h, coil_experimental_candidate_get(h, n - 1, &c));
  assert_int_equal(c.label_count, T1_CHANNELS);
  assert_ok(h, coil_destroy(h));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hand_worked_demonstration),
      cmocka_unit_test(test_every_item_has_its_seed_candidate),
      cmocka_unit_test(test_errors),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
