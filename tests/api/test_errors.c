/* Bad input through the public API (issue 2, "Bad input"): every bad call
 * gets its status and a sentence that names the argument, and never
 * corrupts an instance or loses what it learned. */
#include <float.h>
#include <stddef.h>

#include "api_support.h"

static const double kNaN = NAN;
static const double kInf = INFINITY;

/* A non-NULL coil_t* that is not an instance, to see that failures reset it. */
static int g_sentinel_storage;
#define SENTINEL ((coil_t*)(void*)&g_sentinel_storage)

/* ------------------------------------------------------------------ */
/* Version, status strings, coil_error_get.                           */
/* ------------------------------------------------------------------ */

static void test_version(void** state) {
  char expected[32];
  (void)state;
  assert_int_equal(coil_version_get(), COIL_VERSION_NUMBER);
  assert_int_equal(COIL_VERSION_NUMBER,
                   COIL_VERSION_MAJOR * 10000 + COIL_VERSION_MINOR * 100 + COIL_VERSION_PATCH);
  snprintf(expected, sizeof expected, "%d.%d.%d", COIL_VERSION_MAJOR, COIL_VERSION_MINOR,
           COIL_VERSION_PATCH);
  assert_non_null(coil_version_get_string());
  assert_string_equal(coil_version_get_string(), expected);
}

static void test_status_strings(void** state) {
  const coil_status all[] = {COIL_OK,
                             COIL_ERR_NULL_ARGUMENT,
                             COIL_ERR_STRUCT_SIZE,
                             COIL_ERR_INVALID_ARGUMENT,
                             COIL_ERR_OUT_OF_MEMORY,
                             COIL_ERR_UNKNOWN_CHANNEL,
                             COIL_ERR_BAD_VALUE,
                             COIL_ERR_TIMESTAMP,
                             COIL_ERR_BUFFER_TOO_SMALL,
                             COIL_ERR_WRONG_LENGTH,
                             COIL_ERR_OUT_OF_RANGE,
                             COIL_ERR_INTERNAL,
                             COIL_ERR_NOT_FOUND};
  const size_t n = sizeof all / sizeof all[0];
  (void)state;
  /* The pinned values. */
  assert_int_equal(COIL_OK, 0);
  for (size_t i = 1; i < n; ++i) assert_int_equal(all[i], -(int)i);
  for (size_t i = 0; i < n; ++i) {
    const char* s = coil_status_get_string(all[i]);
    assert_non_null(s);
    assert_true(strlen(s) > 0);
    for (size_t j = 0; j < i; ++j) {
      if (strcmp(s, coil_status_get_string(all[j])) == 0) {
        print_error("status %d and %d share the string \"%s\"\n", all[i], all[j], s);
        fail();
      }
    }
  }
  /* Unknown statuses still get a static string. */
  assert_non_null(coil_status_get_string(1));
  assert_non_null(coil_status_get_string(-12));
  assert_non_null(coil_status_get_string(INT32_MIN));
  assert_non_null(coil_status_get_string(INT32_MAX));
}

static void test_last_error_never_null(void** state) {
  coil_t* a;
  coil_t* b;
  uint32_t n = 0;
  (void)state;
  assert_non_null(coil_error_get(NULL));
  a = create_task1(NULL, COIL_SCALE_NOMINAL);
  b = create_task1(NULL, COIL_SCALE_NOMINAL);
  /* A fresh instance has no error: "" and not NULL. */
  assert_non_null(coil_error_get(a));
  assert_string_equal(coil_error_get(a), "");
  /* An error on one instance is that instance's: not the other's, not the
   * thread's. */
  assert_ok(NULL, coil_channel_count(a, &n));
  assert_fails(a, coil_channel_push(a, 99, 0.0), COIL_ERR_UNKNOWN_CHANNEL, "channel");
  assert_string_equal(coil_error_get(b), "");
  assert_fails(NULL, coil_channel_count(NULL, &n), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_error_names(a, "channel");
  assert_ok(a, coil_destroy(a));
  assert_ok(b, coil_destroy(b));
  assert_non_null(coil_error_get(NULL));
}

/* ------------------------------------------------------------------ */
/* NULL for every pointer argument.                                    */
/* ------------------------------------------------------------------ */

static void test_null_set_up(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  coil_config config;
  uint64_t bytes = 0;
  coil_t* out = SENTINEL;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));

  assert_fails(NULL, coil_config_init(NULL, (uint32_t)sizeof config), COIL_ERR_NULL_ARGUMENT,
               "config");
  assert_fails(NULL, coil_channel_def_init(NULL, (uint32_t)sizeof ch[0]), COIL_ERR_NULL_ARGUMENT,
               "def");

  assert_fails(NULL, coil_memory_estimate(&config, ch, T1_CHANNELS, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_bytes");
  assert_fails(NULL, coil_memory_estimate(&config, NULL, T1_CHANNELS, &bytes),
               COIL_ERR_NULL_ARGUMENT, "channels");
  /* config may be NULL: the defaults. */
  assert_ok(NULL, coil_memory_estimate(NULL, ch, T1_CHANNELS, &bytes));
  assert_true(bytes > 0);

  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  assert_fails(NULL, coil_create(&config, NULL, T1_CHANNELS, &out), COIL_ERR_NULL_ARGUMENT,
               "channels");
  assert_null(out);

  /* A channel's name and labels. */
  {
    coil_channel_def bad[T1_CHANNELS];
    const char* names[4] = {"left", "ahead", NULL, "none"};
    memcpy(bad, ch, sizeof bad);
    bad[1].name = NULL;
    out = SENTINEL;
    assert_fails(NULL, coil_create(NULL, bad, T1_CHANNELS, &out), COIL_ERR_NULL_ARGUMENT,
                 "channels[1].name");
    assert_null(out);
    memcpy(bad, ch, sizeof bad);
    bad[2].labels = NULL;
    assert_fails(NULL, coil_create(NULL, bad, T1_CHANNELS, &out), COIL_ERR_NULL_ARGUMENT, "labels");
    assert_fails(NULL, coil_memory_estimate(NULL, bad, T1_CHANNELS, &bytes), COIL_ERR_NULL_ARGUMENT,
                 "labels");
    memcpy(bad, ch, sizeof bad);
    bad[2].label_names = names;
    assert_fails(NULL, coil_create(NULL, bad, T1_CHANNELS, &out), COIL_ERR_NULL_ARGUMENT,
                 "label_names[2]");
    assert_null(out);
  }
  /* destroy accepts NULL. */
  assert_ok(NULL, coil_destroy(NULL));
}

static void test_null_instance_calls(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  uint32_t n = 0, index = 0;
  int32_t kind = 0, mode = 0;
  const char* name = NULL;
  double labels[4], perception = 100.0, actions[2];
  coil_decision d;
  coil_policy_table table;
  coil_item_info info;
  coil_stats stats;
  (void)state;
  memset(&d, 0, sizeof d);
  d.struct_size = (uint32_t)sizeof d;
  d.actions = actions;
  d.actions_capacity = 2;
  memset(&table, 0, sizeof table);
  table.struct_size = (uint32_t)sizeof table;
  memset(&info, 0, sizeof info);
  info.struct_size = (uint32_t)sizeof info;
  memset(&stats, 0, sizeof stats);
  stats.struct_size = (uint32_t)sizeof stats;

  /* coil == NULL: every function that takes an instance; the sentence is
   * the thread's. */
  assert_fails(NULL, coil_channel_count(NULL, &n), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_channel_find(NULL, "bearing", &index), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_channel_get_kind(NULL, 0, &kind), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_channel_get_label_count(NULL, 0, &n), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_channel_get_name(NULL, 0, &name), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_channel_get_labels(NULL, 0, labels, 4, &n), COIL_ERR_NULL_ARGUMENT,
               "coil");
  assert_fails(NULL, coil_channel_push(NULL, 0, 0.0), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_step(NULL, 0.0, NULL), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_mode_set(NULL, COIL_MODE_ACT), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_mode_get(NULL, &mode), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_query(NULL, &perception, 1, &d), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_policy_get(NULL, &table), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_item_count(NULL, &n), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_item_get(NULL, 0, &info), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_stats_get(NULL, &stats), COIL_ERR_NULL_ARGUMENT, "coil");

  /* Every other pointer; the sentence is the instance's. */
  assert_fails(h, coil_channel_count(h, NULL), COIL_ERR_NULL_ARGUMENT, "out_count");
  assert_fails(h, coil_channel_find(h, NULL, &index), COIL_ERR_NULL_ARGUMENT, "name");
  assert_fails(h, coil_channel_find(h, "bearing", NULL), COIL_ERR_NULL_ARGUMENT, "out_index");
  assert_fails(h, coil_channel_get_kind(h, 0, NULL), COIL_ERR_NULL_ARGUMENT, "out_kind");
  assert_fails(h, coil_channel_get_label_count(h, 0, NULL), COIL_ERR_NULL_ARGUMENT, "out_count");
  kind = -1;
  n = 0;
  assert_ok(h, coil_channel_get_kind(h, 2, &kind));
  assert_int_equal(kind, COIL_KIND_PERCEPTION);
  assert_ok(h, coil_channel_get_label_count(h, 2, &n));
  assert_int_equal(n, 4);
  assert_fails(h, coil_channel_get_name(h, 0, NULL), COIL_ERR_NULL_ARGUMENT, "out_name");
  assert_fails(h, coil_channel_get_labels(h, 0, labels, 4, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_count");
  assert_fails(h, coil_channel_get_labels(h, 0, NULL, 4, &n), COIL_ERR_NULL_ARGUMENT, "labels");
  /* labels NULL with capacity 0 asks for the count. */
  n = 0;
  assert_fails(h, coil_channel_get_labels(h, 2, NULL, 0, &n), COIL_ERR_BUFFER_TOO_SMALL,
               "capacity");
  assert_int_equal(n, 4);
  assert_fails(h, coil_mode_get(h, NULL), COIL_ERR_NULL_ARGUMENT, "out_mode");
  assert_fails(h, coil_query(h, NULL, 1, &d), COIL_ERR_NULL_ARGUMENT, "perception");
  assert_fails(h, coil_query(h, &perception, 1, NULL), COIL_ERR_NULL_ARGUMENT, "decision");
  d.actions = NULL;
  assert_fails(h, coil_query(h, &perception, 1, &d), COIL_ERR_NULL_ARGUMENT, "decision->actions");
  assert_fails(h, coil_step(h, 0.0, &d), COIL_ERR_NULL_ARGUMENT, "decision->actions");
  /* actions NULL with capacity 0 is allowed. */
  d.actions_capacity = 0;
  assert_ok(h, coil_query(h, &perception, 1, &d));
  assert_int_equal(d.action_count, 2);
  assert_fails(h, coil_policy_get(h, NULL), COIL_ERR_NULL_ARGUMENT, "table");
  assert_fails(h, coil_item_count(h, NULL), COIL_ERR_NULL_ARGUMENT, "out_count");
  assert_fails(h, coil_item_get(h, 0, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  assert_fails(h, coil_stats_get(h, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  /* The step's decision may be NULL. */
  assert_ok(h, coil_step(h, 0.0, NULL));

  /* coil_item_get's means: NULL with a capacity (needs an item). */
  {
    demo_clock c = demo_start();
    c.tick = 10; /* after the step at 0.0 above */
    demo_run(h, &c, 3, 30.0);
    assert_ok(h, coil_item_count(h, &n));
    assert_true(n > 0);
    info.prototype = NULL;
    info.prototype_capacity = 3;
    assert_fails(h, coil_item_get(h, 0, &info), COIL_ERR_NULL_ARGUMENT, "prototype");
    info.prototype_capacity = 0; /* no prototype wanted: fine */
    assert_ok(h, coil_item_get(h, 0, &info));
  }

  /* The feature helpers (the rest of their paths are in test_features.c). */
  {
    coil_view_cone cone;
    double out = 0.0, xy[2] = {1.0, 0.0};
    memset(&cone, 0, sizeof cone);
    cone.struct_size = (uint32_t)sizeof cone;
    cone.half_angle = 1.0;
    cone.ahead_half_angle = 0.1;
    assert_fails(NULL, coil_feature_wrap_angle(1.0, NULL), COIL_ERR_NULL_ARGUMENT, "out");
    assert_fails(NULL, coil_feature_classify_turn(0, 1, 1, 0, NULL), COIL_ERR_NULL_ARGUMENT,
                 "out_label");
    assert_fails(NULL, coil_feature_classify_motion(1, 0, 1, 0, 0, 1, NULL), COIL_ERR_NULL_ARGUMENT,
                 "out_label");
    assert_fails(NULL, coil_feature_classify_bearing(0, 0, 0, NULL, xy, 1, &out, NULL),
                 COIL_ERR_NULL_ARGUMENT, "cone");
    assert_fails(NULL, coil_feature_classify_bearing(0, 0, 0, &cone, NULL, 1, &out, NULL),
                 COIL_ERR_NULL_ARGUMENT, "targets_xy");
    assert_fails(NULL, coil_feature_classify_bearing(0, 0, 0, &cone, xy, 1, NULL, NULL),
                 COIL_ERR_NULL_ARGUMENT, "out_label");
    /* out_target_index is optional. */
    assert_ok(NULL, coil_feature_classify_bearing(0, 0, 0, &cone, xy, 1, &out, NULL));
  }
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* struct_size.                                                        */
/* ------------------------------------------------------------------ */

static void test_struct_size(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  coil_config config;
  coil_t* out = SENTINEL;
  uint64_t bytes = 0;
  const uint32_t def_v1 = (uint32_t)(offsetof(coil_channel_def, weight) + sizeof(double));
  const uint32_t config_small[] = {0, 4, (uint32_t)offsetof(coil_config, log_user)};
  const uint32_t def_small[] = {0, 4, (uint32_t)offsetof(coil_channel_def, weight)};
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);

  for (size_t i = 0; i < 3; ++i) {
    /* init */
    assert_fails(NULL, coil_config_init(&config, config_small[i]), COIL_ERR_STRUCT_SIZE,
                 "struct_size");
    {
      coil_channel_def def;
      assert_fails(NULL, coil_channel_def_init(&def, def_small[i]), COIL_ERR_STRUCT_SIZE,
                   "struct_size");
    }
    /* create and estimate */
    assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
    config.struct_size = config_small[i];
    out = SENTINEL;
    assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &out), COIL_ERR_STRUCT_SIZE,
                 "config->struct_size");
    assert_null(out);
    assert_fails(NULL, coil_memory_estimate(&config, ch, T1_CHANNELS, &bytes), COIL_ERR_STRUCT_SIZE,
                 "config->struct_size");
    task1_channels(ch, COIL_SCALE_NOMINAL);
    ch[1].struct_size = def_small[i];
    out = SENTINEL;
    assert_fails(NULL, coil_create(NULL, ch, T1_CHANNELS, &out), COIL_ERR_STRUCT_SIZE,
                 "channels[1].struct_size");
    assert_null(out);
    assert_fails(NULL, coil_memory_estimate(NULL, ch, T1_CHANNELS, &bytes), COIL_ERR_STRUCT_SIZE,
                 "channels[1].struct_size");
    task1_channels(ch, COIL_SCALE_NOMINAL);
  }

  /* init writes only the bytes it was given, and create reads only those. */
  {
    unsigned char raw[sizeof(coil_config) + 16];
    coil_config* c = (coil_config*)(void*)raw;
    memset(raw, 0xAB, sizeof raw);
    assert_ok(NULL, coil_config_init(c, (uint32_t)sizeof(coil_config)));
    assert_int_equal(c->struct_size, sizeof(coil_config));
    for (size_t k = sizeof(coil_config); k < sizeof raw; ++k) assert_int_equal(raw[k], 0xAB);
    assert_int_equal(c->stm_capacity, 25);
    out = NULL;
    assert_ok(NULL, coil_create(c, ch, T1_CHANNELS, &out));
    assert_ok(out, coil_destroy(out));
  }
  {
    unsigned char raw[sizeof(coil_channel_def) + 16];
    coil_channel_def* d = (coil_channel_def*)(void*)raw;
    memset(raw, 0xCD, sizeof raw);
    assert_ok(NULL, coil_channel_def_init(d, def_v1));
    assert_int_equal(d->struct_size, def_v1);
    for (size_t k = def_v1; k < sizeof raw; ++k) assert_int_equal(raw[k], 0xCD);
  }
  /* A newer caller's larger struct: init fills what it knows and zeroes
   * the rest of the caller's struct, whose size it keeps. */
  {
    unsigned char raw[sizeof(coil_config) + 16];
    coil_config* c = (coil_config*)(void*)raw;
    memset(raw, 0xAB, sizeof raw);
    assert_ok(NULL, coil_config_init(c, (uint32_t)sizeof raw));
    assert_int_equal(c->struct_size, sizeof raw);
    for (size_t k = sizeof(coil_config); k < sizeof raw; ++k) assert_int_equal(raw[k], 0);
  }

  /* The outputs of an instance. */
  {
    coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
    double actions[2], perception = 1.0, means[3];
    demo_clock c = demo_start();
    demo_run(h, &c, 2, 30.0);
    for (size_t i = 0; i < 2; ++i) {
      coil_decision d;
      coil_policy_table t;
      coil_item_info info;
      coil_stats st;
      coil_view_cone cone;
      double label = 0.0, xy[2] = {1.0, 0.0};
      memset(&d, 0, sizeof d);
      d.struct_size = i == 0 ? 0u : (uint32_t)offsetof(coil_decision, action_count);
      d.actions = actions;
      d.actions_capacity = 2;
      assert_fails(h, coil_query(h, &perception, 1, &d), COIL_ERR_STRUCT_SIZE,
                   "decision->struct_size");
      assert_fails(h, coil_step(h, demo_now(&c) + 1.0, &d), COIL_ERR_STRUCT_SIZE,
                   "decision->struct_size");

      memset(&t, 0, sizeof t);
      t.struct_size =
          i == 0 ? 0u : (uint32_t)offsetof(coil_policy_table, runner_up_mutual_information);
      t.row_capacity = 0;
      assert_fails(h, coil_policy_get(h, &t), COIL_ERR_STRUCT_SIZE, "table->struct_size");
      assert_int_equal(t.row_count, 0); /* nothing written */

      memset(&info, 0, sizeof info);
      info.struct_size = i == 0 ? 0u : (uint32_t)offsetof(coil_item_info, prototype_count);
      info.prototype = means;
      info.prototype_capacity = 3;
      assert_fails(h, coil_item_get(h, 0, &info), COIL_ERR_STRUCT_SIZE, "out->struct_size");

      memset(&st, 0, sizeof st);
      st.struct_size = i == 0 ? 0u : (uint32_t)offsetof(coil_stats, allocator_calls);
      assert_fails(h, coil_stats_get(h, &st), COIL_ERR_STRUCT_SIZE, "out->struct_size");
      assert_int_equal(st.ticks, 0); /* nothing written */

      memset(&cone, 0, sizeof cone);
      cone.struct_size = i == 0 ? 0u : (uint32_t)offsetof(coil_view_cone, range);
      cone.half_angle = 1.0;
      cone.ahead_half_angle = 0.1;
      assert_fails(NULL, coil_feature_classify_bearing(0, 0, 0, &cone, xy, 1, &label, NULL),
                   COIL_ERR_STRUCT_SIZE, "cone->struct_size");
    }
    assert_ok(h, coil_destroy(h));
  }
}

/* ------------------------------------------------------------------ */
/* Channel definitions.                                                */
/* ------------------------------------------------------------------ */

/* coil_create and coil_memory_estimate both refuse `ch` with `status` and a
 * sentence naming `word`; coil_create leaves *out NULL. */
#define assert_bad_channels(ch, count, status, word)                                              \
  do {                                                                                            \
    coil_t* bad_out_ = SENTINEL;                                                                  \
    uint64_t bad_bytes_ = 0;                                                                      \
    assert_fails(NULL, coil_create(NULL, (ch), (count), &bad_out_), (status), (word));            \
    assert_null(bad_out_);                                                                        \
    assert_fails(NULL, coil_memory_estimate(NULL, (ch), (count), &bad_bytes_), (status), (word)); \
  } while (0)

static void test_bad_channels(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  const double one[] = {0.0};
  const double with_nan[] = {-1.0, 0.0, NAN, 100.0};
  const double with_inf[] = {-1.0, 0.0, 1.0, INFINITY};
  const double with_minus_inf[] = {-INFINITY, 0.0, 1.0};
  const double repeated[] = {-1.0, 0.0, 1.0, 0.0};
  coil_channel_def many[65];
  char names[65][8];
  (void)state;

  /* Zero channels. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_bad_channels(ch, 0, COIL_ERR_INVALID_ARGUMENT, "channel_count");
  /* More than 64. */
  for (int i = 0; i < 65; ++i) {
    snprintf(names[i], sizeof names[i], "c%d", i);
    many[i] =
        channel_def(i == 0 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION, names[i], kMoves, 3, 0.0);
  }
  assert_bad_channels(many, 65, COIL_ERR_INVALID_ARGUMENT, "channel_count");
  /* 64 is fine. */
  {
    coil_t* h = NULL;
    assert_ok(NULL, coil_create(NULL, many, 64, &h));
    assert_ok(h, coil_destroy(h));
  }

  /* Names: duplicate, empty, not UTF-8. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].name = "rotation";
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "channels[2].name");
  ch[2].name = "";
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "channels[2].name");
  ch[2].name = "bear\xff";
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "channels[2].name");
  ch[2].name = "bear\xc3"; /* truncated sequence */
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "channels[2].name");
  ch[2].name = "\x80x"; /* stray continuation byte */
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "channels[2].name");
  /* Longer than COIL_MAX_NAME_BYTES: refused, with the limit; at it, fine. */
  {
    char name[COIL_MAX_NAME_BYTES + 2];
    coil_t* h = NULL;
    uint32_t index = 9;
    memset(name, 'b', COIL_MAX_NAME_BYTES + 1);
    name[COIL_MAX_NAME_BYTES + 1] = '\0';
    ch[2].name = name;
    assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "channels[2].name");
    assert_error_names(NULL, "255");
    name[COIL_MAX_NAME_BYTES] = '\0';
    assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
    assert_ok(h, coil_channel_find(h, name, &index));
    assert_int_equal(index, 2);
    assert_ok(h, coil_destroy(h));
  }
  /* Valid multi-byte UTF-8 is fine. */
  {
    coil_t* h = NULL;
    uint32_t index = 9;
    ch[2].name = "\xc3\xa9l\xc3\xa8ve \xe2\x86\x92 \xf0\x9f\x8e\xaf";
    assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
    assert_ok(h, coil_channel_find(h, "\xc3\xa9l\xc3\xa8ve \xe2\x86\x92 \xf0\x9f\x8e\xaf", &index));
    assert_int_equal(index, 2);
    assert_fails(h, coil_channel_find(h, "elephant", &index), COIL_ERR_UNKNOWN_CHANNEL, "name");
    assert_ok(h, coil_destroy(h));
  }

  /* Rest not among the labels: action and perception. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[0].rest = 0.5;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "rest");
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].rest = 7.0;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "rest");

  /* No labels, or too few for an action channel. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[0].label_count = 0;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "label_count");
  ch[0].labels = one;
  ch[0].label_count = 1;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "label_count");
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].label_count = 0;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "label_count");
  ch[2].label_count = 256;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "label_count");
  /* One label is enough for a perception channel. */
  {
    coil_t* h = NULL;
    task1_channels(ch, COIL_SCALE_NOMINAL);
    ch[2].labels = one;
    ch[2].label_count = 1;
    ch[2].rest = 0.0;
    assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
    assert_ok(h, coil_destroy(h));
  }

  /* NaN, infinite and repeated labels. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].labels = with_nan;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_BAD_VALUE, "labels[2]");
  ch[2].labels = with_inf;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_BAD_VALUE, "labels[3]");
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[1].labels = with_minus_inf;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_BAD_VALUE, "labels[0]");
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].labels = repeated;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "labels[3]");

  /* Label names: not UTF-8. */
  {
    const char* label_names[4] = {"anticlockwise", "ahead", "clock\xfe", "none"};
    task1_channels(ch, COIL_SCALE_NOMINAL);
    ch[2].label_names = label_names;
    assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "label_names[2]");
  }

  /* No action channel; no perception channel. */
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_bad_channels(ch + 2, 1, COIL_ERR_INVALID_ARGUMENT, "action");
  assert_bad_channels(ch, 2, COIL_ERR_INVALID_ARGUMENT, "perception");
  ch[0].kind = COIL_KIND_PERCEPTION;
  ch[1].kind = COIL_KIND_PERCEPTION;
  assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "action");

  /* Bad kind, role, scale, snap, weight. */
  {
    const int32_t bad_enums[] = {-1, 2, 7, INT32_MAX};
    for (size_t i = 0; i < sizeof bad_enums / sizeof bad_enums[0]; ++i) {
      task1_channels(ch, COIL_SCALE_NOMINAL);
      ch[1].kind = bad_enums[i];
      assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "kind");
      task1_channels(ch, COIL_SCALE_NOMINAL);
      ch[2].role = bad_enums[i];
      assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "role");
      task1_channels(ch, COIL_SCALE_NOMINAL);
      ch[0].scale = bad_enums[i];
      assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "scale");
      task1_channels(ch, COIL_SCALE_NOMINAL);
      ch[2].snap = bad_enums[i];
      assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "snap");
    }
  }
  {
    /* Past 1e100, two channels' weighted distances summed overflowed to
     * infinity. */
    const double bad_weights[] = {0.0, -1.0, -0.0, NAN, INFINITY, -INFINITY, 1e-101, 2e100, 1e308};
    for (size_t i = 0; i < sizeof bad_weights / sizeof bad_weights[0]; ++i) {
      task1_channels(ch, COIL_SCALE_NOMINAL);
      ch[1].weight = bad_weights[i];
      assert_bad_channels(ch, T1_CHANNELS, COIL_ERR_INVALID_ARGUMENT, "weight");
    }
  }
}

/* Strict UTF-8 (RFC 3629): overlong forms, surrogates and code points past
 * U+10FFFF are not UTF-8 either. */
static void test_bad_channel_names_strict_utf8(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  const char* const invalid[] = {
      "\xc0\x80",         /* overlong NUL */
      "\xc1\xbf",         /* overlong */
      "\xe0\x80\xaf",     /* overlong '/' */
      "\xf0\x80\x80\xaf", /* overlong '/' */
      "\xed\xa0\x80",     /* UTF-16 surrogate U+D800 */
      "\xf4\x90\x80\x80", /* U+110000 */
      "\xf5\x80\x80\x80", /* lead byte past F4 */
      "\xf8\x88\x80\x80\x80",
  };
  int accepted = 0;
  (void)state;
  for (size_t i = 0; i < sizeof invalid / sizeof invalid[0]; ++i) {
    coil_t* out = NULL;
    coil_status s;
    task1_channels(ch, COIL_SCALE_NOMINAL);
    ch[2].name = invalid[i];
    s = coil_create(NULL, ch, T1_CHANNELS, &out);
    if (s == COIL_OK) {
      const unsigned char* b = (const unsigned char*)invalid[i];
      printf("  accepted as a channel name:");
      for (; *b; ++b) printf(" %02X", *b);
      printf("\n");
      ++accepted;
      assert_ok(out, coil_destroy(out));
    } else {
      assert_int_equal(s, COIL_ERR_INVALID_ARGUMENT);
      assert_error_names(NULL, "channels[2].name");
      assert_null(out);
    }
  }
  /* Every malformed sequence (overlong, surrogate, past U+10FFFF) is
   * refused. */
  assert_int_equal(accepted, 0);
}

/* ------------------------------------------------------------------ */
/* Configuration.                                                      */
/* ------------------------------------------------------------------ */

static void* dummy_alloc(void* user, size_t size, size_t align) {
  (void)user;
  (void)size;
  (void)align;
  return NULL;
}
static void dummy_free(void* user, void* p, size_t size, size_t align) {
  (void)user;
  (void)p;
  (void)size;
  (void)align;
}

typedef void (*config_edit)(coil_config* c);
typedef struct bad_config {
  const char* what;
  config_edit edit;
  coil_status status;
  const char* word;
} bad_config;

#define EDIT(name, body) \
  static void name(coil_config* c) { body; }
EDIT(stm_zero, c->stm_capacity = 0)
EDIT(t_a_negative, c->t_a = -0.5)
EDIT(t_a_nan, c->t_a = kNaN)
EDIT(t_a_inf, c->t_a = kInf)
EDIT(t_p_negative, c->t_p = -1e-9)
EDIT(t_p_nan, c->t_p = kNaN)
EDIT(t_p_inf, c->t_p = kInf)
EDIT(mtm_capacity_zero, c->mtm_capacity = 0)
EDIT(mtm_min_zero, c->mtm_min = 0)
EDIT(mi_threshold_nan, c->mi_threshold = kNaN)
EDIT(mi_threshold_inf, c->mi_threshold = kInf)
EDIT(mi_threshold_negative, c->mi_threshold = -0.1)
/* The experimental knobs' private storage, written past the setter. */
EDIT(kappa_nan, c->experimental[0] = kNaN)
EDIT(kappa_negative, c->experimental[0] = -1.0)
EDIT(kappa_inf, c->experimental[0] = kInf)
EDIT(max_segments_zero, c->max_segments_per_subevent = 0)
EDIT(max_span_zero, c->max_span_channels = 0)
EDIT(max_span_65, c->max_span_channels = 65)
EDIT(max_a_event_nan, c->max_a_event_seconds = kNaN)
EDIT(max_a_event_negative, c->max_a_event_seconds = -1.0)
EDIT(max_a_event_inf, c->max_a_event_seconds = kInf)
EDIT(fallback_2, c->expectation_fallback = 2)
EDIT(fallback_minus1, c->expectation_fallback = -1)
EDIT(no_match_7, c->no_match_policy = 7)
EDIT(no_match_minus1, c->no_match_policy = -1)
EDIT(ltm_zero, c->ltm_capacity = 0)
EDIT(timeline_zero, c->timeline_capacity = 0)
EDIT(timeline_one, c->timeline_capacity = 1)
EDIT(pairs_zero, c->max_pairs_per_ap_event = 0)
EDIT(subevents_zero, c->max_subevents_per_event = 0)
EDIT(smoothing_2, c->experimental[1] = 2)
EDIT(measure_2, c->mi_measure = 2)
EDIT(measure_minus1, c->mi_measure = -1)
EDIT(conflict_2, c->conflict_rule = 3)
EDIT(prototype_3, c->experimental[3] = 3)
EDIT(min_sub_neg, c->min_a_subevent_seconds = -0.1)
EDIT(min_sub_nan, c->min_a_subevent_seconds = NAN)
EDIT(alpha_negative, c->relevance_alpha = -0.1)
EDIT(alpha_above_one, c->relevance_alpha = 1.5)
EDIT(alpha_nan, c->relevance_alpha = NAN)
EDIT(unused_slot_set, c->experimental[5] = 1)
EDIT(skip_half, c->experimental[2] = 0.5)
EDIT(only_alloc, c->allocator.alloc = dummy_alloc)
EDIT(only_free, c->allocator.free = dummy_free)
EDIT(log_level_99, c->log_level = 99)
EDIT(log_level_minus1, c->log_level = -1)

static void test_bad_config(void** state) {
  static const bad_config cases[] = {
      {"stm_capacity 0", stm_zero, COIL_ERR_INVALID_ARGUMENT, "config->stm_capacity"},
      {"t_a < 0", t_a_negative, COIL_ERR_INVALID_ARGUMENT, "config->t_a"},
      {"t_a NaN", t_a_nan, COIL_ERR_INVALID_ARGUMENT, "config->t_a"},
      {"t_a inf", t_a_inf, COIL_ERR_INVALID_ARGUMENT, "config->t_a"},
      {"t_p < 0", t_p_negative, COIL_ERR_INVALID_ARGUMENT, "config->t_p"},
      {"t_p NaN", t_p_nan, COIL_ERR_INVALID_ARGUMENT, "config->t_p"},
      {"t_p inf", t_p_inf, COIL_ERR_INVALID_ARGUMENT, "config->t_p"},
      {"mtm_capacity 0", mtm_capacity_zero, COIL_ERR_INVALID_ARGUMENT, "config->mtm_capacity"},
      {"mtm_min 0", mtm_min_zero, COIL_ERR_INVALID_ARGUMENT, "config->mtm_min"},
      {"mi_threshold NaN", mi_threshold_nan, COIL_ERR_INVALID_ARGUMENT, "config->mi_threshold"},
      {"mi_threshold inf", mi_threshold_inf, COIL_ERR_INVALID_ARGUMENT, "config->mi_threshold"},
      {"mi_threshold < 0", mi_threshold_negative, COIL_ERR_INVALID_ARGUMENT,
       "config->mi_threshold"},
      {"kappa NaN", kappa_nan, COIL_ERR_INVALID_ARGUMENT, "config->experimental[0]"},
      {"kappa < 0", kappa_negative, COIL_ERR_INVALID_ARGUMENT, "config->experimental[0]"},
      {"kappa inf", kappa_inf, COIL_ERR_INVALID_ARGUMENT, "config->experimental[0]"},
      {"max_segments_per_subevent 0", max_segments_zero, COIL_ERR_INVALID_ARGUMENT,
       "config->max_segments_per_subevent"},
      {"max_span_channels 0", max_span_zero, COIL_ERR_INVALID_ARGUMENT,
       "config->max_span_channels"},
      {"max_span_channels 65", max_span_65, COIL_ERR_INVALID_ARGUMENT, "config->max_span_channels"},
      {"max_a_event_seconds NaN", max_a_event_nan, COIL_ERR_INVALID_ARGUMENT,
       "config->max_a_event_seconds"},
      {"max_a_event_seconds < 0", max_a_event_negative, COIL_ERR_INVALID_ARGUMENT,
       "config->max_a_event_seconds"},
      {"max_a_event_seconds inf", max_a_event_inf, COIL_ERR_INVALID_ARGUMENT,
       "config->max_a_event_seconds"},
      {"expectation_fallback 2", fallback_2, COIL_ERR_INVALID_ARGUMENT,
       "config->expectation_fallback"},
      {"expectation_fallback -1", fallback_minus1, COIL_ERR_INVALID_ARGUMENT,
       "config->expectation_fallback"},
      {"no_match_policy 7", no_match_7, COIL_ERR_INVALID_ARGUMENT, "config->no_match_policy"},
      {"no_match_policy -1", no_match_minus1, COIL_ERR_INVALID_ARGUMENT, "config->no_match_policy"},
      {"ltm_capacity 0", ltm_zero, COIL_ERR_INVALID_ARGUMENT, "config->ltm_capacity"},
      {"timeline_capacity 0", timeline_zero, COIL_ERR_INVALID_ARGUMENT,
       "config->timeline_capacity"},
      {"timeline_capacity 1", timeline_one, COIL_ERR_INVALID_ARGUMENT, "config->timeline_capacity"},
      {"max_pairs_per_ap_event 0", pairs_zero, COIL_ERR_INVALID_ARGUMENT,
       "config->max_pairs_per_ap_event"},
      {"max_subevents_per_event 0", subevents_zero, COIL_ERR_INVALID_ARGUMENT,
       "config->max_subevents_per_event"},
      {"mi_smoothing 2", smoothing_2, COIL_ERR_INVALID_ARGUMENT, "config->experimental[1]"},
      {"mi_measure 2", measure_2, COIL_ERR_INVALID_ARGUMENT, "config->mi_measure"},
      {"mi_measure -1", measure_minus1, COIL_ERR_INVALID_ARGUMENT, "config->mi_measure"},
      {"conflict_rule 3", conflict_2, COIL_ERR_INVALID_ARGUMENT, "config->conflict_rule"},
      {"item_prototype 3", prototype_3, COIL_ERR_INVALID_ARGUMENT, "config->experimental[3]"},
      {"min_a_subevent_seconds -0.1", min_sub_neg, COIL_ERR_INVALID_ARGUMENT,
       "config->min_a_subevent_seconds"},
      {"min_a_subevent_seconds NaN", min_sub_nan, COIL_ERR_INVALID_ARGUMENT,
       "config->min_a_subevent_seconds"},
      {"relevance_alpha < 0", alpha_negative, COIL_ERR_INVALID_ARGUMENT, "config->relevance_alpha"},
      {"relevance_alpha > 1", alpha_above_one, COIL_ERR_INVALID_ARGUMENT,
       "config->relevance_alpha"},
      {"relevance_alpha NaN", alpha_nan, COIL_ERR_INVALID_ARGUMENT, "config->relevance_alpha"},
      {"unused experimental slot", unused_slot_set, COIL_ERR_INVALID_ARGUMENT,
       "config->experimental[5]"},
      {"skip_universal_categories 0.5", skip_half, COIL_ERR_INVALID_ARGUMENT,
       "config->experimental[2]"},
      {"allocator.alloc only", only_alloc, COIL_ERR_NULL_ARGUMENT, "config->allocator"},
      {"allocator.free only", only_free, COIL_ERR_NULL_ARGUMENT, "config->allocator"},
      {"log_level 99", log_level_99, COIL_ERR_INVALID_ARGUMENT, "config->log_level"},
      {"log_level -1", log_level_minus1, COIL_ERR_INVALID_ARGUMENT, "config->log_level"},
  };
  coil_channel_def ch[T1_CHANNELS];
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    coil_config config;
    coil_t* out = SENTINEL;
    uint64_t bytes = 0;
    coil_status s;
    assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
    cases[i].edit(&config);
    s = coil_create(&config, ch, T1_CHANNELS, &out);
    if (s != cases[i].status || strstr(coil_error_get(NULL), cases[i].word) == NULL) {
      print_error("%s: coil_create returned %d, expected %d; sentence \"%s\" should name %s\n",
                  cases[i].what, s, cases[i].status, coil_error_get(NULL), cases[i].word);
      fail();
    }
    assert_null(out);
    s = coil_memory_estimate(&config, ch, T1_CHANNELS, &bytes);
    if (s != cases[i].status || strstr(coil_error_get(NULL), cases[i].word) == NULL) {
      print_error("%s: coil_memory_estimate returned %d, expected %d; sentence \"%s\"\n",
                  cases[i].what, s, cases[i].status, coil_error_get(NULL));
      fail();
    }
  }
}

static void test_memory_budget(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  coil_config config;
  uint64_t bytes = 0;
  coil_t* out = SENTINEL;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  assert_ok(NULL, coil_memory_estimate(&config, ch, T1_CHANNELS, &bytes));
  config.memory_budget = bytes - 1;
  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &out), COIL_ERR_OUT_OF_MEMORY,
               "memory_budget");
  assert_null(out);
  config.memory_budget = 1;
  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &out), COIL_ERR_OUT_OF_MEMORY,
               "memory_budget");
  assert_null(out);
  /* Exactly enough is enough. */
  config.memory_budget = bytes;
  assert_ok(NULL, coil_create(&config, ch, T1_CHANNELS, &out));
  assert_non_null(out);
  assert_ok(out, coil_destroy(out));
  /* Capacities too large for any budget: out of memory, not a crash. */
  config.memory_budget = 0;
  config.mtm_capacity = 1u << 20;
  config.ltm_capacity = 1u << 20;
  config.memory_budget = 1u << 20;
  out = SENTINEL;
  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &out), COIL_ERR_OUT_OF_MEMORY,
               "memory_budget");
  assert_null(out);
}

/* ------------------------------------------------------------------ */
/* Bad calls on a working instance never change it.                    */
/* ------------------------------------------------------------------ */

/* Every bad call the instance can get.  last_t: the previous step's
 * timestamp.  None of these may change anything. */
static void fire_bad_calls(coil_t* h, double last_t) {
  double actions[2] = {0, 0}, short_actions[1] = {0};
  double perception[2] = {1.0, 1.0};
  coil_decision d;
  coil_policy_table t;
  coil_item_info info;
  coil_stats st;
  double means[3], labels[4];
  uint32_t n = 0, items = 0, index = 0;
  int32_t kind = 0;
  const char* name = NULL;
  const double bad_values[] = {NAN, -NAN, INFINITY, -INFINITY};
  const double bad_times[] = {last_t, last_t - 0.05, last_t - 1e6, nextafter(last_t, -INFINITY),
                              NAN,    INFINITY,      -INFINITY};

  memset(&d, 0, sizeof d);
  d.struct_size = (uint32_t)sizeof d;
  d.actions = actions;
  d.actions_capacity = 2;

  /* Push: NaN, infinities, undeclared labels, unknown channels. */
  for (uint32_t c = 0; c < T1_CHANNELS; ++c)
    for (size_t i = 0; i < 4; ++i)
      assert_fails(h, coil_channel_push(h, c, bad_values[i]), COIL_ERR_BAD_VALUE, "value");
  assert_fails(h, coil_channel_push(h, T1_ROTATION, 0.5), COIL_ERR_BAD_VALUE, "label");
  assert_fails(h, coil_channel_push(h, T1_MOTION, 2.0), COIL_ERR_BAD_VALUE, "label");
  assert_fails(h, coil_channel_push(h, T1_BEARING, 99.0), COIL_ERR_BAD_VALUE, "label");
  assert_fails(h, coil_channel_push(h, T1_BEARING, DBL_MAX), COIL_ERR_BAD_VALUE, "label");
  assert_fails(h, coil_channel_push(h, T1_CHANNELS, 0.0), COIL_ERR_UNKNOWN_CHANNEL, "channel");
  assert_fails(h, coil_channel_push(h, UINT32_MAX, 0.0), COIL_ERR_UNKNOWN_CHANNEL, "channel");

  /* Step: timestamps that do not increase or are not finite; bad decisions. */
  for (size_t i = 0; i < sizeof bad_times / sizeof bad_times[0]; ++i) {
    if (isnan(last_t) && isfinite(bad_times[i])) continue;
    assert_fails(h, coil_step(h, bad_times[i], NULL), COIL_ERR_TIMESTAMP, "timestamp");
    assert_fails(h, coil_step(h, bad_times[i], &d), COIL_ERR_TIMESTAMP, "timestamp");
  }
  d.actions = short_actions;
  d.actions_capacity = 1;
  assert_fails(h, coil_step(h, last_t + 1.0, &d), COIL_ERR_BUFFER_TOO_SMALL, "actions_capacity");
  d.struct_size = 0;
  assert_fails(h, coil_step(h, last_t + 1.0, &d), COIL_ERR_STRUCT_SIZE, "struct_size");
  d.struct_size = (uint32_t)sizeof d;

  /* Mode. */
  assert_fails(h, coil_mode_set(h, 2), COIL_ERR_INVALID_ARGUMENT, "mode");
  assert_fails(h, coil_mode_set(h, -1), COIL_ERR_INVALID_ARGUMENT, "mode");
  assert_fails(h, coil_mode_set(h, INT32_MIN), COIL_ERR_INVALID_ARGUMENT, "mode");

  /* Query: wrong length, bad values, small decision. */
  assert_fails(h, coil_query(h, perception, 0, &d), COIL_ERR_BUFFER_TOO_SMALL, "actions");
  d.actions = actions;
  d.actions_capacity = 2;
  assert_fails(h, coil_query(h, perception, 0, &d), COIL_ERR_WRONG_LENGTH, "perception_count");
  assert_fails(h, coil_query(h, perception, 2, &d), COIL_ERR_WRONG_LENGTH, "perception_count");
  assert_fails(h, coil_query(h, perception, UINT32_MAX, &d), COIL_ERR_WRONG_LENGTH,
               "perception_count");
  perception[0] = 0.5;
  assert_fails(h, coil_query(h, perception, 1, &d), COIL_ERR_BAD_VALUE, "perception[0]");
  for (size_t i = 0; i < 4; ++i) {
    perception[0] = bad_values[i];
    assert_fails(h, coil_query(h, perception, 1, &d), COIL_ERR_BAD_VALUE, "perception[0]");
  }
  perception[0] = 1.0;
  d.actions = short_actions;
  d.actions_capacity = 1;
  assert_fails(h, coil_query(h, perception, 1, &d), COIL_ERR_BUFFER_TOO_SMALL, "actions_capacity");
  /* One byte short of the first layout (up to action_count). */
  d.struct_size = (uint32_t)(offsetof(coil_decision, action_count) + sizeof(uint32_t) - 1);
  assert_fails(h, coil_query(h, perception, 1, &d), COIL_ERR_STRUCT_SIZE, "struct_size");

  /* Policy: too few rows; row_count still says how many. */
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  t.row_capacity = 3;
  t.actions = actions; /* would overflow if written */
  assert_fails(h, coil_policy_get(h, &t), COIL_ERR_BUFFER_TOO_SMALL, "row_capacity");
  assert_int_equal(t.row_count, 4);
  assert_int_equal(t.perception_count, 1);
  assert_int_equal(t.action_count, 2);
  t.row_capacity = 0;
  t.row_count = 0;
  assert_fails(h, coil_policy_get(h, &t), COIL_ERR_BUFFER_TOO_SMALL, "row_capacity");
  assert_int_equal(t.row_count, 4);
  t.struct_size = 0;
  assert_fails(h, coil_policy_get(h, &t), COIL_ERR_STRUCT_SIZE, "struct_size");

  /* Items: out of range, small means. */
  assert_ok(h, coil_item_count(h, &items));
  memset(&info, 0, sizeof info);
  info.struct_size = (uint32_t)sizeof info;
  info.prototype = means;
  info.prototype_capacity = 3;
  assert_fails(h, coil_item_get(h, items, &info), COIL_ERR_OUT_OF_RANGE, "index");
  assert_fails(h, coil_item_get(h, UINT32_MAX, &info), COIL_ERR_OUT_OF_RANGE, "index");
  if (items > 0) {
    info.prototype_capacity = 2;
    assert_fails(h, coil_item_get(h, 0, &info), COIL_ERR_BUFFER_TOO_SMALL, "prototype_capacity");
  }
  info.struct_size = 0;
  assert_fails(h, coil_item_get(h, 0, &info), COIL_ERR_STRUCT_SIZE, "struct_size");

  /* Stats. */
  memset(&st, 0, sizeof st);
  assert_fails(h, coil_stats_get(h, &st), COIL_ERR_STRUCT_SIZE, "struct_size");

  /* Channels: unknown index or name, small buffer. */
  assert_fails(h, coil_channel_get_kind(h, T1_CHANNELS, &kind), COIL_ERR_UNKNOWN_CHANNEL, "index");
  assert_fails(h, coil_channel_get_label_count(h, T1_CHANNELS, &n), COIL_ERR_UNKNOWN_CHANNEL,
               "index");
  assert_fails(h, coil_channel_get_name(h, UINT32_MAX, &name), COIL_ERR_UNKNOWN_CHANNEL, "index");
  assert_fails(h, coil_channel_get_labels(h, 7, labels, 4, &n), COIL_ERR_UNKNOWN_CHANNEL, "index");
  assert_fails(h, coil_channel_get_labels(h, T1_BEARING, labels, 3, &n), COIL_ERR_BUFFER_TOO_SMALL,
               "capacity");
  assert_int_equal(n, 4);
  assert_fails(h, coil_channel_find(h, "Bearing", &index), COIL_ERR_UNKNOWN_CHANNEL, "Bearing");
  assert_fails(h, coil_channel_find(h, "", &index), COIL_ERR_UNKNOWN_CHANNEL, "name");

  /* NULL handle and NULL outputs. */
  assert_fails(h, coil_mode_get(h, NULL), COIL_ERR_NULL_ARGUMENT, "out_mode");
  assert_fails(h, coil_item_count(h, NULL), COIL_ERR_NULL_ARGUMENT, "out_count");
  assert_fails(h, coil_query(h, NULL, 1, &d), COIL_ERR_NULL_ARGUMENT, "perception");
  assert_fails(h, coil_policy_get(h, NULL), COIL_ERR_NULL_ARGUMENT, "table");
}

static void barrage_before_step(coil_t* h, demo_clock* c) {
  fire_bad_calls(h, c->tick == 0 ? NAN : demo_prev(c));
}

static void test_bad_calls_never_corrupt(void** state) {
  coil_t* victim = create_task1(NULL, COIL_SCALE_NOMINAL);
  coil_t* control = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock cv = demo_start(), cc = demo_start();
  snapshot before, after, reference;
  (void)state;

  /* Bad calls on a fresh instance. */
  fire_bad_calls(victim, NAN);

  demo_run(victim, &cv, 7, 30.0);
  demo_run(control, &cc, 7, 30.0);
  snapshot_take(victim, &before);
  assert_true(before.items > 0);
  assert_true(before.stats.mi_runs > 0);

  fire_bad_calls(victim, demo_prev(&cv));
  snapshot_take(victim, &after);
  assert_same_learning(&before, &after);
  assert_same_counters(&before.stats, &after.stats);
  snapshot_free(&after);

  /* More learning, with the whole barrage before every step of the victim:
   * it ends exactly where the control does. */
  cv.before_step = barrage_before_step;
  demo_run(victim, &cv, 8, 20.0);
  demo_run(control, &cc, 8, 20.0);
  snapshot_take(victim, &after);
  snapshot_take(control, &reference);
  assert_same_learning(&after, &reference);
  assert_same_counters(&after.stats, &reference.stats);
  snapshot_free(&after);
  snapshot_free(&reference);

  /* Act mode: the same barrage, then the same decisions. */
  assert_ok(victim, coil_mode_set(victim, COIL_MODE_ACT));
  assert_ok(control, coil_mode_set(control, COIL_MODE_ACT));
  {
    const double bearings[] = {100, 1, 1, 0, 0, -1, 100, 100, 0};
    for (size_t i = 0; i < sizeof bearings / sizeof bearings[0]; ++i) {
      double av[2] = {-9, -9}, ac[2] = {-7, -7};
      coil_decision dv, dc;
      double t = demo_now(&cv);
      memset(&dv, 0, sizeof dv);
      dv.struct_size = (uint32_t)sizeof dv;
      dv.actions = av;
      dv.actions_capacity = 2;
      dc = dv;
      dc.actions = ac;
      assert_ok(victim, coil_channel_push(victim, T1_BEARING, bearings[i]));
      assert_ok(control, coil_channel_push(control, T1_BEARING, bearings[i]));
      /* The mode switch restarted the clock: before the first act-mode
       * step any finite timestamp is good. */
      fire_bad_calls(victim, i == 0 ? NAN : demo_prev(&cv));
      assert_ok(victim, coil_step(victim, t, &dv));
      assert_ok(control, coil_step(control, t, &dc));
      cv.tick++;
      assert_int_equal(dv.outcome, dc.outcome);
      assert_int_equal(dv.item_id, dc.item_id);
      assert_memory_equal(av, ac, sizeof av);
    }
  }
  snapshot_take(victim, &after);
  snapshot_take(control, &reference);
  assert_same_learning(&after, &reference);
  assert_same_counters(&after.stats, &reference.stats);
  snapshot_free(&after);
  snapshot_free(&reference);
  snapshot_free(&before);
  assert_ok(victim, coil_destroy(victim));
  assert_ok(control, coil_destroy(control));
}

/* A rejected push leaves the held value alone (act mode makes it visible). */
static void test_rejected_push_keeps_value(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock c = demo_start();
  double a[2], q[2];
  coil_decision d, expected;
  (void)state;
  demo_run(h, &c, 4, 40.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  expected = query1(h, 0.0, q);
  assert_int_equal(expected.outcome, COIL_OUTCOME_MATCHED);
  memset(&d, 0, sizeof d);
  d.struct_size = (uint32_t)sizeof d;
  d.actions = a;
  d.actions_capacity = 2;
  assert_ok(h, coil_channel_push(h, T1_BEARING, 0.0));
  assert_fails(h, coil_channel_push(h, T1_BEARING, NAN), COIL_ERR_BAD_VALUE, "value");
  assert_fails(h, coil_channel_push(h, T1_BEARING, 0.25), COIL_ERR_BAD_VALUE, "label");
  assert_fails(h, coil_channel_push(h, T1_BEARING, -INFINITY), COIL_ERR_BAD_VALUE, "value");
  assert_ok(h, coil_step(h, demo_now(&c), &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
  assert_int_equal(d.item_id, expected.item_id);
  assert_memory_equal(a, q, sizeof a);
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* Snapping channels accept off-label values and snap them.            */
/* ------------------------------------------------------------------ */

/* Off-label but nearest to the intended label. */
static double noisy(uint32_t channel, double v, uint64_t tick) {
  const double jitter = (double)(tick % 7) / 20.0 - 0.15; /* -0.15 .. 0.15 */
  (void)channel;
  if (v == 100.0) return tick % 2 ? 55.0 : 1e9; /* nearer 100 than 1 */
  if (v == 1.0 && channel != T1_BEARING) return tick % 3 ? 0.7 + jitter : 42.0;
  return v + jitter + (jitter == 0.0 ? 0.01 : 0.0);
}

static void test_snapping(void** state) {
  coil_channel_def ch[T1_CHANNELS];
  coil_t *exact, *snapping;
  demo_clock ce = demo_start(), cs = demo_start();
  snapshot se, ss;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &exact));
  for (int i = 0; i < T1_CHANNELS; ++i) ch[i].snap = 1;
  assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &snapping));

  /* The non-snapping instance refuses what the snapping one accepts. */
  assert_fails(exact, coil_channel_push(exact, T1_BEARING, 55.0), COIL_ERR_BAD_VALUE, "label");
  assert_fails(exact, coil_channel_push(exact, T1_ROTATION, 0.6), COIL_ERR_BAD_VALUE, "label");
  assert_ok(snapping, coil_channel_push(snapping, T1_BEARING, 55.0));
  assert_ok(snapping, coil_channel_push(snapping, T1_ROTATION, 0.6));
  assert_ok(snapping, coil_channel_push(snapping, T1_ROTATION, -1e300));
  /* Still not NaN or infinite. */
  assert_fails(snapping, coil_channel_push(snapping, T1_BEARING, NAN), COIL_ERR_BAD_VALUE, "value");
  assert_fails(snapping, coil_channel_push(snapping, T1_BEARING, INFINITY), COIL_ERR_BAD_VALUE,
               "value");
  assert_ok(snapping, coil_channel_push(snapping, T1_BEARING, 100.0));
  assert_ok(snapping, coil_channel_push(snapping, T1_ROTATION, 0.0));

  /* The same demonstration, exact on one, noisy on the other: the same
   * learning. */
  cs.noise = noisy;
  demo_run(exact, &ce, 5, 45.0);
  demo_run(snapping, &cs, 5, 45.0);
  snapshot_take(exact, &se);
  snapshot_take(snapping, &ss);
  assert_true(se.items > 0);
  assert_same_learning(&se, &ss);
  assert_same_counters(&se.stats, &ss.stats);

  /* Queries snap too. */
  {
    const double off[] = {-3.0, -0.6, 0.2, 0.45, 0.55, 1.7, 50.6, 1e12};
    const double on[] = {-1.0, -1.0, 0.0, 0.0, 1.0, 1.0, 100.0, 100.0};
    for (size_t i = 0; i < sizeof off / sizeof off[0]; ++i) {
      double a[2], b[2];
      coil_decision x = query1(snapping, off[i], a), y = query1(snapping, on[i], b);
      assert_int_equal(x.outcome, y.outcome);
      assert_int_equal(x.item_id, y.item_id);
      assert_memory_equal(a, b, sizeof a);
      {
        coil_decision dd;
        double p = off[i], aa[2];
        memset(&dd, 0, sizeof dd);
        dd.struct_size = (uint32_t)sizeof dd;
        dd.actions = aa;
        dd.actions_capacity = 2;
        assert_fails(exact, coil_query(exact, &p, 1, &dd), COIL_ERR_BAD_VALUE, "perception[0]");
      }
    }
  }
  /* And act mode: a decision for 0.9 is the decision for 1. */
  assert_ok(snapping, coil_mode_set(snapping, COIL_MODE_ACT));
  {
    double a[2], q[2];
    coil_decision d, expected = query1(snapping, 1.0, q);
    memset(&d, 0, sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    d.actions = a;
    d.actions_capacity = 2;
    assert_ok(snapping, coil_channel_push(snapping, T1_BEARING, 0.9));
    assert_ok(snapping, coil_step(snapping, demo_now(&cs), &d));
    assert_int_equal(d.outcome, expected.outcome);
    assert_int_equal(d.item_id, expected.item_id);
    assert_memory_equal(a, q, sizeof a);
  }
  snapshot_free(&se);
  snapshot_free(&ss);
  assert_ok(exact, coil_destroy(exact));
  assert_ok(snapping, coil_destroy(snapping));
}

/* ------------------------------------------------------------------ */
/* Timestamps.                                                         */
/* ------------------------------------------------------------------ */

static void test_timestamps(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  coil_stats st;
  (void)state;
  /* The first step: any finite time, negative included; not NaN or inf. */
  assert_fails(h, coil_step(h, NAN, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_fails(h, coil_step(h, INFINITY, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_fails(h, coil_step(h, -INFINITY, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_ok(h, coil_step(h, -5.0, NULL));
  assert_fails(h, coil_step(h, -5.0, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_fails(h, coil_step(h, -6.0, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_ok(h, coil_step(h, nextafter(-5.0, 0.0), NULL));
  assert_fails(h, coil_step(h, -5.0, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_ok(h, coil_step(h, 0.0, NULL));
  /* -0.0 == 0.0: does not increase. */
  assert_fails(h, coil_step(h, -0.0, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  assert_ok(h, coil_step(h, 1e9, NULL));
  assert_fails(h, coil_step(h, 1e9, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  /* The sentence says how to restart the clock. */
  assert_fails(h, coil_step(h, 0.0, NULL), COIL_ERR_TIMESTAMP, "coil_clock_reset");
  /* A mode switch restarts the clock: any finite time next, then it must
   * increase again. */
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_ok(h, coil_step(h, 5.0, NULL));
  assert_fails(h, coil_step(h, 5.0, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  /* Setting the current mode changes nothing, the clock included. */
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_fails(h, coil_step(h, 4.0, NULL), COIL_ERR_TIMESTAMP, "timestamp");
  memset(&st, 0, sizeof st);
  st.struct_size = (uint32_t)sizeof st;
  assert_ok(h, coil_stats_get(h, &st));
  assert_int_equal(st.ticks, 5); /* only the accepted steps */
  assert_int_equal(st.clock_resets, 1);
  assert_ok(h, coil_destroy(h));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_version),
      cmocka_unit_test(test_status_strings),
      cmocka_unit_test(test_last_error_never_null),
      cmocka_unit_test(test_null_set_up),
      cmocka_unit_test(test_null_instance_calls),
      cmocka_unit_test(test_struct_size),
      cmocka_unit_test(test_bad_channels),
      cmocka_unit_test(test_bad_channel_names_strict_utf8),
      cmocka_unit_test(test_bad_config),
      cmocka_unit_test(test_memory_budget),
      cmocka_unit_test(test_bad_calls_never_corrupt),
      cmocka_unit_test(test_rejected_push_keeps_value),
      cmocka_unit_test(test_snapping),
      cmocka_unit_test(test_timestamps),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
