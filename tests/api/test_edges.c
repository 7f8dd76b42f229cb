/* The edges of the 1.0 API: struct sizes and strides, the experimental
 * knobs, the clock restart, the policy cap, label names, item ids and
 * look-up, and the order in which a setup is refused. */
#include <float.h>

#include "api_support.h"
#define COIL_EXPERIMENTAL_API
#include "coil/coil_experimental.h"

/* ------------------------------------------------------------------ */
/* struct_size and strides.                                            */
/* ------------------------------------------------------------------ */

/* The crash: channels[0].struct_size = 0x10000 on an array of
 * three made the library read far past the array.  Now it is refused
 * before anything past channels[0].struct_size is read. */
static void test_stride_too_large(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  coil_t* out = NULL;
  uint64_t bytes = 0;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[0].struct_size = 0x10000;
  assert_fails(NULL, coil_create(NULL, ch, T1_CHANNELS, &out), COIL_ERR_STRUCT_SIZE,
               "COIL_MAX_STRUCT_SIZE");
  assert_error_names(NULL, "channels[0].struct_size");
  assert_null(out);
  assert_fails(NULL, coil_memory_estimate(NULL, ch, T1_CHANNELS, &bytes), COIL_ERR_STRUCT_SIZE,
               "COIL_MAX_STRUCT_SIZE");
  ch[0].struct_size = COIL_MAX_STRUCT_SIZE + 1;
  assert_fails(NULL, coil_create(NULL, ch, T1_CHANNELS, &out), COIL_ERR_STRUCT_SIZE,
               "COIL_MAX_STRUCT_SIZE");
  /* One element of another size: refused, naming it. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].struct_size += 8;
  assert_fails(NULL, coil_create(NULL, ch, T1_CHANNELS, &out), COIL_ERR_STRUCT_SIZE,
               "channels[2].struct_size");
}

/* A newer caller's larger coil_channel_def: accepted when the fields this
 * library does not know are zero, refused (naming the element and the
 * offset) when one is set. */
static void test_newer_channel_defs(void** state) {
  typedef struct {
    coil_channel_def def;
    double newer_field;
  } newer_def;
  newer_def ch[T1_CHANNELS];
  coil_channel_def base[T1_CHANNELS];
  coil_t* h = NULL;
  (void)state;
  task1_channels(base, COIL_SCALE_NOMINAL);
  memset(ch, 0x55, sizeof ch);
  for (int i = 0; i < T1_CHANNELS; ++i) {
    assert_ok(NULL, coil_channel_def_init(&ch[i].def, (uint32_t)sizeof(newer_def)));
    assert_int_equal(ch[i].def.struct_size, sizeof(newer_def));
    assert_true(ch[i].newer_field == 0.0); /* init zeroed the caller's tail */
    ch[i].def = base[i];
    ch[i].def.struct_size = (uint32_t)sizeof(newer_def);
  }
  assert_ok(NULL, coil_create(NULL, &ch[0].def, T1_CHANNELS, &h));
  assert_ok(h, coil_destroy(h));
  ch[1].newer_field = 1.0;
  h = NULL;
  assert_fails(NULL, coil_create(NULL, &ch[0].def, T1_CHANNELS, &h), COIL_ERR_STRUCT_SIZE,
               "channels[1].struct_size");
  assert_error_names(NULL, "not zero at offset");
  assert_null(h);
}

/* The same for the config, and for every struct an instance call takes. */
static void test_newer_structs(void** state) {
  struct {
    coil_config c;
    uint64_t tail[4];
  } config;
  coil_t* h = NULL;
  coil_channel_def ch[T1_CHANNELS];
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  memset(&config, 0x77, sizeof config);
  assert_ok(NULL, coil_config_init(&config.c, (uint32_t)sizeof config));
  assert_int_equal(config.c.struct_size, sizeof config);
  assert_true(config.tail[0] == 0 && config.tail[3] == 0);
  assert_ok(NULL, coil_create(&config.c, ch, T1_CHANNELS, &h));
  assert_ok(h, coil_destroy(h));
  config.tail[2] = 5;
  h = NULL;
  assert_fails(NULL, coil_create(&config.c, ch, T1_CHANNELS, &h), COIL_ERR_STRUCT_SIZE,
               "config->struct_size");
  assert_error_names(NULL, "coil_config");
  config.c.struct_size = COIL_MAX_STRUCT_SIZE + 8;
  assert_fails(NULL, coil_create(&config.c, ch, T1_CHANNELS, &h), COIL_ERR_STRUCT_SIZE,
               "COIL_MAX_STRUCT_SIZE");
  /* The init functions refuse sizes past the maximum too. */
  assert_fails(NULL, coil_config_init(&config.c, COIL_MAX_STRUCT_SIZE + 1), COIL_ERR_STRUCT_SIZE,
               "COIL_MAX_STRUCT_SIZE");
  assert_fails(NULL, coil_channel_def_init(&ch[0], UINT32_MAX), COIL_ERR_STRUCT_SIZE,
               "COIL_MAX_STRUCT_SIZE");

  h = create_task1(NULL, COIL_SCALE_NOMINAL);
  {
    struct {
      coil_decision d;
      uint64_t tail;
    } d;
    double a[2], p = 100.0;
    memset(&d, 0, sizeof d);
    d.d.struct_size = (uint32_t)sizeof d;
    d.d.actions = a;
    d.d.actions_capacity = 2;
    assert_ok(h, coil_step(h, 0.0, &d.d));
    assert_ok(h, coil_query(h, &p, 1, &d.d));
    d.tail = 1;
    assert_fails(h, coil_step(h, 1.0, &d.d), COIL_ERR_STRUCT_SIZE, "decision->struct_size");
    assert_fails(h, coil_query(h, &p, 1, &d.d), COIL_ERR_STRUCT_SIZE, "decision->struct_size");
    d.d.struct_size = COIL_MAX_STRUCT_SIZE + 1;
    assert_fails(h, coil_query(h, &p, 1, &d.d), COIL_ERR_STRUCT_SIZE, "COIL_MAX_STRUCT_SIZE");
  }
  {
    struct {
      coil_policy_table t;
      uint64_t tail;
    } t;
    memset(&t, 0, sizeof t);
    t.t.struct_size = (uint32_t)sizeof t;
    assert_fails(h, coil_policy_get(h, &t.t), COIL_ERR_BUFFER_TOO_SMALL, "row_capacity");
    assert_int_equal(t.t.row_count, 4);
    t.tail = 3;
    assert_fails(h, coil_policy_get(h, &t.t), COIL_ERR_STRUCT_SIZE, "table->struct_size");
    t.tail = 0;
    t.t.reserved0 = 1;
    assert_fails(h, coil_policy_get(h, &t.t), COIL_ERR_INVALID_ARGUMENT, "reserved0");
  }
  {
    struct {
      coil_item_info i;
      uint64_t tail;
    } info;
    memset(&info, 0, sizeof info);
    info.i.struct_size = (uint32_t)sizeof info;
    info.tail = 9;
    assert_fails(h, coil_item_find(h, 1, &info.i), COIL_ERR_STRUCT_SIZE, "out->struct_size");
    assert_fails(h, coil_item_get(h, 0, &info.i), COIL_ERR_STRUCT_SIZE, "out->struct_size");
  }
  {
    struct {
      coil_stats s;
      uint64_t tail;
    } st;
    memset(&st, 0, sizeof st);
    st.s.struct_size = (uint32_t)sizeof st;
    assert_ok(h, coil_stats_get(h, &st.s));
    assert_int_equal(st.s.ticks, 1);
    assert_true(st.tail == 0); /* only what this library knows is written */
    st.tail = 2;
    assert_fails(h, coil_stats_get(h, &st.s), COIL_ERR_STRUCT_SIZE, "out->struct_size");
  }
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* The experimental knobs.                                             */
/* ------------------------------------------------------------------ */

static void test_experimental_knobs(void** state) {
  coil_config c, before;
  double v = -1;
  coil_t* h = NULL;
  coil_channel_def ch[T1_CHANNELS];
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  /* coil_config_init writes the defaults (docs/PARAMETERS.md). */
  assert_ok(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_KAPPA, &v));
  assert_true(v == 1.0);
  assert_ok(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_MI_SMOOTHING, &v));
  assert_true(v == COIL_SMOOTHING_GLOBAL);
  assert_ok(NULL,
            coil_config_get_experimental(&c, COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES, &v));
  assert_true(v == 1.0);
  assert_ok(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_ITEM_PROTOTYPE, &v));
  assert_true(v == COIL_PROTOTYPE_SEED);
  assert_ok(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_RECURRENCE, &v));
  assert_true(v == COIL_RECURRENCE_STM);

  assert_ok(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_KAPPA, 0.5));
  assert_ok(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_ITEM_PROTOTYPE,
                                               COIL_PROTOTYPE_MAJORITY));
  assert_ok(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_KAPPA, &v));
  assert_true(v == 0.5);
  assert_ok(NULL, coil_create(&c, ch, T1_CHANNELS, &h));
  assert_ok(h, coil_destroy(h));

  /* Refusals leave the config as it was. */
  before = c;
  assert_fails(NULL, coil_config_set_experimental(&c, 999, 1.0), COIL_ERR_INVALID_ARGUMENT, "knob");
  assert_fails(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_KAPPA, -1.0),
               COIL_ERR_INVALID_ARGUMENT, "COIL_EXPERIMENTAL_KAPPA");
  assert_fails(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_KAPPA, NAN),
               COIL_ERR_INVALID_ARGUMENT, "COIL_EXPERIMENTAL_KAPPA");
  assert_fails(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_MI_SMOOTHING, 2),
               COIL_ERR_INVALID_ARGUMENT, "COIL_EXPERIMENTAL_MI_SMOOTHING");
  assert_fails(NULL,
               coil_config_set_experimental(&c, COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES, 0.5),
               COIL_ERR_INVALID_ARGUMENT, "whole number");
  assert_fails(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_ITEM_PROTOTYPE, -1),
               COIL_ERR_INVALID_ARGUMENT, "COIL_EXPERIMENTAL_ITEM_PROTOTYPE");
  assert_memory_equal(&before, &c, sizeof c);
  assert_fails(NULL, coil_config_set_experimental(NULL, COIL_EXPERIMENTAL_KAPPA, 1.0),
               COIL_ERR_NULL_ARGUMENT, "config");
  assert_fails(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_KAPPA, NULL),
               COIL_ERR_NULL_ARGUMENT, "out_value");
  assert_fails(NULL, coil_config_get_experimental(NULL, COIL_EXPERIMENTAL_KAPPA, &v),
               COIL_ERR_NULL_ARGUMENT, "config");
  assert_fails(NULL, coil_config_get_experimental(&c, 1005, &v), COIL_ERR_INVALID_ARGUMENT, "knob");
  c.struct_size = 8;
  assert_fails(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_KAPPA, 1.0),
               COIL_ERR_STRUCT_SIZE, "config->struct_size");
  assert_fails(NULL, coil_config_get_experimental(&c, COIL_EXPERIMENTAL_KAPPA, &v),
               COIL_ERR_STRUCT_SIZE, "config->struct_size");
}

/* ------------------------------------------------------------------ */
/* The clock.                                                          */
/* ------------------------------------------------------------------ */

/* After a step at DBL_MAX no later timestamp can increase: the host
 * restarts the clock and goes on, with what was learned kept. */
static void test_clock_after_dbl_max(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock c = demo_start();
  snapshot before, after;
  (void)state;
  demo_run(h, &c, 5, 30.0);
  /* An A-event open at the last step, which is at DBL_MAX: its end is no
   * finite time after it, so the reset drops it rather than filing it. */
  assert_ok(h, coil_channel_push(h, T1_ROTATION, 1.0));
  assert_ok(h, coil_step(h, DBL_MAX, NULL));
  snapshot_take(h, &before);
  assert_true(before.items > 0);
  assert_fails(h, coil_step(h, DBL_MAX, NULL), COIL_ERR_TIMESTAMP, "coil_clock_reset");
  assert_fails(h, coil_step(h, 0.0, NULL), COIL_ERR_TIMESTAMP, "does not increase");
  assert_ok(h, coil_clock_reset(h));
  snapshot_take(h, &after);
  assert_same_learning(&before, &after);
  assert_int_equal(after.stats.a_events, before.stats.a_events);
  assert_int_equal(after.stats.clock_resets, 1);
  /* Any finite time now, then increasing again; learning goes on. */
  assert_ok(h, coil_step(h, -1e300, NULL));
  assert_fails(h, coil_step(h, -1e300, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_ok(h, coil_clock_reset(h));
  c.tick = 0;
  demo_run(h, &c, 6, 30.0);
  snapshot_free(&after);
  snapshot_take(h, &after);
  assert_true(after.stats.a_events > before.stats.a_events);
  snapshot_free(&before);
  snapshot_free(&after);
  assert_ok(h, coil_destroy(h));
}

/* t + dt that rounds to t: the timestamps stop increasing. */
static void test_clock_precision_exhausted(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  (void)state;
  assert_ok(h, coil_step(h, 1e17, NULL));
  assert_true(1e17 + 0.1 == 1e17);
  assert_fails(h, coil_step(h, 1e17 + 0.1, NULL), COIL_ERR_TIMESTAMP, "does not increase");
  assert_ok(h, coil_clock_reset(h));
  assert_ok(h, coil_step(h, 0.0, NULL));
  assert_ok(h, coil_step(h, 0.1, NULL));
  assert_int_equal(stats_of(h).ticks, 3);
  assert_ok(h, coil_destroy(h));
}

/* Observe mode, mid-event: the open A-event is closed at the end of the
 * last tick and filed, as a mode switch would; a control instance that
 * switches mode instead learns exactly the same. */
static void test_clock_reset_mid_event(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  coil_t* control = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock c = demo_start(), cc = demo_start();
  snapshot mine, theirs;
  coil_stats before;
  (void)state;
  demo_run(h, &c, 9, 40.0);
  demo_run(control, &cc, 9, 40.0);
  /* Open an A-event: rotate for three ticks. */
  demo_hold(h, &c, 1, 0, 100, 3);
  demo_hold(control, &cc, 1, 0, 100, 3);
  before = stats_of(h);
  assert_ok(h, coil_clock_reset(h));
  assert_ok(control, coil_mode_set(control, COIL_MODE_ACT));
  assert_ok(control, coil_mode_set(control, COIL_MODE_OBSERVE));
  assert_int_equal(stats_of(h).a_events, before.a_events + 1); /* filed */
  snapshot_take(h, &mine);
  snapshot_take(control, &theirs);
  assert_same_learning(&mine, &theirs);
  assert_int_equal(mine.stats.clock_resets, 1);
  assert_int_equal(theirs.stats.clock_resets, 2);
  snapshot_free(&mine);
  snapshot_free(&theirs);
  /* The host's clock starts again at 0; both go on learning alike. */
  c.tick = 0;
  cc.tick = 0;
  {
    int32_t mode = 99;
    assert_ok(h, coil_mode_get(h, &mode));
    assert_int_equal(mode, COIL_MODE_OBSERVE);
  }
  demo_run(h, &c, 10, 20.0);
  demo_run(control, &cc, 10, 20.0);
  snapshot_take(h, &mine);
  snapshot_take(control, &theirs);
  assert_same_learning(&mine, &theirs);
  snapshot_free(&mine);
  snapshot_free(&theirs);
  assert_ok(h, coil_destroy(h));
  assert_ok(control, coil_destroy(control));
}

/* The first tick of unknown length: a reset after a single step with an
 * action on drops that A-event (no length to read) and changes nothing. */
static void test_clock_reset_after_one_step(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  coil_stats s;
  (void)state;
  assert_ok(h, coil_clock_reset(h)); /* before any step: nothing to do */
  assert_ok(h, coil_channel_push(h, T1_ROTATION, 1.0));
  assert_ok(h, coil_step(h, 7.0, NULL));
  assert_ok(h, coil_clock_reset(h));
  s = stats_of(h);
  assert_int_equal(s.a_events, 0);
  assert_int_equal(s.clock_resets, 2);
  assert_ok(h, coil_step(h, 0.0, NULL));
  assert_fails(NULL, coil_clock_reset(NULL), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_ok(h, coil_destroy(h));
}

/* Act mode: the reset keeps the last decision (the next unchanged state is
 * REPEATED) and what the policy says. */
static void test_clock_reset_in_act_mode(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock c = demo_start();
  double a[2];
  coil_decision d = decision_into(a, 2);
  snapshot before, after;
  (void)state;
  demo_run(h, &c, 3, 40.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_ok(h, coil_channel_push(h, T1_BEARING, 0.0));
  assert_ok(h, coil_step(h, 100.0, &d));
  assert_true(d.outcome != COIL_OUTCOME_NONE && d.outcome != COIL_OUTCOME_REPEATED);
  snapshot_take(h, &before);
  assert_ok(h, coil_clock_reset(h));
  assert_ok(h, coil_step(h, 0.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
  snapshot_take(h, &after);
  assert_same_learning(&before, &after);
  snapshot_free(&before);
  snapshot_free(&after);
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* The policy's cap.                                                   */
/* ------------------------------------------------------------------ */

static const double kSixteen[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
static const char* const kNames[] = {"p0", "p1", "p2", "p3", "p4", "p5"};

/* One action and `n` perception channels of 16 labels (and one of 2 when
 * `extra`): 16^n (x 2) policy rows. */
static coil_t* create_wide(uint32_t n, int extra) {
  coil_channel_def ch[8];
  coil_t* h = NULL;
  ch[0] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  for (uint32_t i = 0; i < n; ++i)
    ch[1 + i] = channel_def(COIL_KIND_PERCEPTION, kNames[i], kSixteen, 16, 0.0);
  if (extra) ch[1 + n] = channel_def(COIL_KIND_PERCEPTION, "p5", kSixteen, 2, 0.0);
  assert_ok(NULL, coil_create(NULL, ch, 1 + n + (extra ? 1 : 0), &h));
  return h;
}

static void test_policy_cap(void** state) {
  coil_t* h = create_wide(5, 0); /* 16^5 = 2^20 rows: exactly the cap */
  coil_policy_table t;
  int32_t* outcome = (int32_t*)calloc(COIL_MAX_POLICY_ROWS, sizeof(int32_t));
  (void)state;
  assert_non_null(outcome);
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  assert_fails(h, coil_policy_get(h, &t), COIL_ERR_BUFFER_TOO_SMALL, "row_capacity");
  assert_int_equal(t.row_count, COIL_MAX_POLICY_ROWS);
  t.row_capacity = COIL_MAX_POLICY_ROWS;
  t.outcome = outcome;
  assert_ok(h, coil_policy_get(h, &t));
  assert_int_equal(outcome[COIL_MAX_POLICY_ROWS - 1], COIL_OUTCOME_NO_MATCH);
  assert_ok(h, coil_destroy(h));

  /* Twice the cap: refused before anything is computed or written. */
  h = create_wide(5, 1);
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  t.row_count = 12345;
  t.row_capacity = UINT32_MAX;
  t.outcome = outcome;
  outcome[0] = -77;
  assert_fails(h, coil_policy_get(h, &t), COIL_ERR_OUT_OF_RANGE, "COIL_MAX_POLICY_ROWS");
  assert_error_names(h, "coil_query");
  assert_int_equal(t.row_count, 12345);
  assert_int_equal(t.perception_count, 0);
  assert_int_equal(outcome[0], -77);
  /* A query for one state still works. */
  {
    double p[6] = {0, 0, 0, 0, 0, 1}, a[1];
    coil_decision d = decision_into(a, 1);
    assert_ok(h, coil_query(h, p, 6, &d));
  }
  free(outcome);
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* Label names.                                                        */
/* ------------------------------------------------------------------ */

static void test_label_names(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  /* 87 bytes with their NULs: more than the 64 the estimate rounds to. */
  char names[3][40] = {"turning anticlockwise, to the left", "not turning at all",
                       "turning clockwise, to the right"};
  const char* ptrs[3] = {names[0], names[1], names[2]};
  const char* got = "unset";
  coil_t* h = NULL;
  uint64_t with = 0, without = 0;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_memory_estimate(NULL, ch, T1_CHANNELS, &without));
  ch[T1_ROTATION].label_names = ptrs;
  assert_ok(NULL, coil_memory_estimate(NULL, ch, T1_CHANNELS, &with));
  assert_true(with > without); /* the copies are in the estimate */
  assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
  strcpy(names[2], "changed"); /* the instance holds its own copies */
  assert_ok(h, coil_channel_get_label_name(h, T1_ROTATION, 2, &got));
  assert_string_equal(got, "turning clockwise, to the right");
  assert_ok(h, coil_channel_get_label_name(h, T1_ROTATION, 0, &got));
  assert_string_equal(got, "turning anticlockwise, to the left");
  /* A channel declared without names: NULL. */
  assert_ok(h, coil_channel_get_label_name(h, T1_BEARING, 3, &got));
  assert_null(got);
  assert_fails(h, coil_channel_get_label_name(h, T1_ROTATION, 3, &got), COIL_ERR_OUT_OF_RANGE,
               "label_index");
  assert_fails(h, coil_channel_get_label_name(h, T1_CHANNELS, 0, &got), COIL_ERR_UNKNOWN_CHANNEL,
               "index");
  assert_fails(h, coil_channel_get_label_name(h, T1_ROTATION, 0, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_name");
  assert_fails(NULL, coil_channel_get_label_name(NULL, 0, 0, &got), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_ok(h, coil_destroy(h));
}

/* Every label name of an instance together, NULs included, fits in
 * COIL_MAX_LABEL_NAMES_BYTES. */
static void test_label_names_bound(void** state) {
  static double labels[255];
  static char text[255][201];
  static const char* ptrs[255];
  coil_channel_def ch[3];
  coil_t* h = NULL;
  (void)state;
  for (int k = 0; k < 255; ++k) {
    labels[k] = k;
    memset(text[k], 'a' + k % 26, 200);
    text[k][0] = (char)('A' + k % 26);
    text[k][1] = (char)('A' + k / 26);
    text[k][200] = '\0';
    ptrs[k] = text[k];
  }
  ch[0] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[1] = channel_def(COIL_KIND_PERCEPTION, "one", labels, 255, 0.0);
  ch[1].label_names = ptrs; /* 255 x 201 = 51255 bytes: fits */
  assert_ok(NULL, coil_create(NULL, ch, 2, &h));
  assert_ok(h, coil_destroy(h));
  ch[2] = channel_def(COIL_KIND_PERCEPTION, "two", labels, 255, 0.0);
  ch[2].label_names = ptrs; /* twice that: over */
  h = NULL;
  assert_fails(NULL, coil_create(NULL, ch, 3, &h), COIL_ERR_INVALID_ARGUMENT,
               "COIL_MAX_LABEL_NAMES_BYTES");
  assert_error_names(NULL, "channels[2]");
  assert_null(h);
}

/* ------------------------------------------------------------------ */
/* Item ids.                                                           */
/* ------------------------------------------------------------------ */

/* Ids start at 1 and are found by coil_item_find while LTM holds them;
 * an evicted item's id is not found, and not reused. */
static void test_item_ids(void** state) {
  coil_config config;
  coil_t* h;
  demo_clock c = demo_start();
  uint32_t n = 0, max_id = 0, gone = 0;
  coil_item_info info;
  double values[3];
  (void)state;
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  config.ltm_capacity = 2; /* so that items are evicted */
  h = create_task1(&config, COIL_SCALE_NOMINAL);
  memset(&info, 0, sizeof info);
  info.struct_size = (uint32_t)sizeof info;
  assert_fails(h, coil_item_find(h, COIL_NO_ITEM, &info), COIL_ERR_NOT_FOUND, "COIL_NO_ITEM");
  assert_fails(h, coil_item_find(h, 1, &info), COIL_ERR_NOT_FOUND, "id 1");
  assert_fails(h, coil_item_find(h, 1, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  assert_fails(NULL, coil_item_find(NULL, 1, &info), COIL_ERR_NULL_ARGUMENT, "coil");
  while (stats_of(h).items_evicted == 0 && c.tick < 20000) demo_run(h, &c, c.tick + 1, 20.0);
  assert_true(stats_of(h).items_evicted > 0);
  assert_ok(h, coil_item_count(h, &n));
  assert_true(n >= 1 && n <= 2);
  for (uint32_t i = 0; i < n; ++i) {
    coil_item_info by_index, by_id;
    memset(&by_index, 0, sizeof by_index);
    by_index.struct_size = (uint32_t)sizeof by_index;
    by_index.prototype = values;
    by_index.prototype_capacity = 3;
    assert_ok(h, coil_item_get(h, i, &by_index));
    assert_true(by_index.id >= 1);
    by_id = by_index;
    by_id.id = 0;
    by_id.support = 0;
    assert_ok(h, coil_item_find(h, by_index.id, &by_id));
    assert_int_equal(by_id.id, by_index.id);
    assert_int_equal(by_id.support, by_index.support);
    if (by_index.id > max_id) max_id = by_index.id;
  }
  /* An eviction means more items were filed than LTM holds: some ids up to
   * the largest are gone, and not found. */
  assert_true(max_id > n);
  for (uint32_t id = 1; id <= max_id; ++id) {
    int held = 0;
    for (uint32_t i = 0; i < n; ++i) {
      coil_item_info it = item_info_into(NULL, 0);
      assert_ok(h, coil_item_get(h, i, &it));
      held |= it.id == id;
    }
    if (!held) {
      assert_fails(h, coil_item_find(h, id, &info), COIL_ERR_NOT_FOUND, "no item has id");
      gone++;
    }
  }
  assert_true(gone >= max_id - n);
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* The order of refusals: coil_memory_estimate answers as coil_create.  */
/* ------------------------------------------------------------------ */

static void test_estimate_and_create_refuse_alike(void** state) {
  coil_config config;
  coil_channel_def ch[T1_CHANNELS];
  coil_t* h = NULL;
  uint64_t bytes = 0;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  /* Over the work bound and over the budget: the budget is named first. */
  config.max_segments_per_subevent = 1024;
  config.timeline_capacity = 2048;
  config.memory_budget = 4096;
  assert_fails(NULL, coil_memory_estimate(&config, ch, T1_CHANNELS, &bytes), COIL_ERR_OUT_OF_MEMORY,
               "config->memory_budget");
  assert_true(bytes > 4096); /* still says what it would need */
  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &h), COIL_ERR_OUT_OF_MEMORY,
               "config->memory_budget");
  /* Within the budget: both name the cap to lower. */
  config.memory_budget = 0;
  assert_fails(NULL, coil_memory_estimate(&config, ch, T1_CHANNELS, &bytes),
               COIL_ERR_INVALID_ARGUMENT, "lower config->");
  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT,
               "lower config->");
  assert_null(h);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_stride_too_large),
      cmocka_unit_test(test_newer_channel_defs),
      cmocka_unit_test(test_newer_structs),
      cmocka_unit_test(test_experimental_knobs),
      cmocka_unit_test(test_clock_after_dbl_max),
      cmocka_unit_test(test_clock_precision_exhausted),
      cmocka_unit_test(test_clock_reset_mid_event),
      cmocka_unit_test(test_clock_reset_after_one_step),
      cmocka_unit_test(test_clock_reset_in_act_mode),
      cmocka_unit_test(test_policy_cap),
      cmocka_unit_test(test_label_names),
      cmocka_unit_test(test_label_names_bound),
      cmocka_unit_test(test_item_ids),
      cmocka_unit_test(test_estimate_and_create_refuse_alike),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
