/* An instance's life through the public API: what it asks for (the
 * estimate is the allocation; the default instance fits in 256 KiB), what
 * it keeps (copied names and labels; items across mode switches), how it
 * decides (matched, then repeated; the no-match policies on a fresh
 * instance; random repeatable from the seed), that it is deterministic and
 * shares nothing with another instance, and that it logs. */
#include <stddef.h>

#include "api_support.h"

/* ------------------------------------------------------------------ */
/* Memory.                                                             */
/* ------------------------------------------------------------------ */

typedef struct recorder {
  uint64_t calls, frees;
  size_t size, align, freed_size;
  void* block;
} recorder;

static void* recorder_alloc(void* user, size_t size, size_t align) {
  recorder* r = (recorder*)user;
  unsigned char* base = (unsigned char*)malloc(size + 128);
  unsigned char* p;
  r->calls++;
  r->size = size;
  r->align = align;
  if (base == NULL) return NULL;
  p = base + 64 - (uintptr_t)base % 64; /* 64-aligned, and room for the base */
  memcpy(p - sizeof base, &base, sizeof base);
  r->block = p;
  return p;
}

static void recorder_free(void* user, void* ptr, size_t size, size_t align) {
  recorder* r = (recorder*)user;
  unsigned char* base;
  r->frees++;
  r->freed_size = size;
  assert_ptr_equal(ptr, r->block);
  assert_int_equal(align, r->align);
  memcpy(&base, (unsigned char*)ptr - sizeof base, sizeof base);
  free(base);
}

/* coil_memory_estimate says exactly what coil_create asks the allocator
 * for, and coil_stats reports it. */
static void check_estimate(coil_config* config, const coil_channel_def* ch, uint32_t count) {
  recorder r;
  coil_t* h = NULL;
  uint64_t estimate = 0;
  coil_stats st;
  memset(&r, 0, sizeof r);
  config->allocator.alloc = recorder_alloc;
  config->allocator.free = recorder_free;
  config->allocator.user = &r;
  assert_ok(NULL, coil_memory_estimate(config, ch, count, &estimate));
  assert_ok(NULL, coil_create(config, ch, count, &h));
  assert_int_equal(r.calls, 1);
  assert_int_equal(r.size, estimate);
  st = stats_of(h);
  assert_int_equal(st.arena_bytes, estimate);
  assert_true(st.arena_bytes_in_use <= st.arena_bytes);
  assert_true(st.arena_high_water >= st.arena_bytes_in_use);
  assert_true(st.arena_high_water <= st.arena_bytes);
  assert_int_equal(st.allocator_calls, 1);
  assert_ok(h, coil_destroy(h));
  assert_int_equal(r.frees, 1);
  assert_int_equal(r.freed_size, estimate);
  memset(&config->allocator, 0, sizeof config->allocator);
}

static void test_estimate_is_the_allocation(void** state) {
  coil_channel_def t1[T1_CHANNELS], t2[4];
  coil_config config;
  uint64_t with_null = 0, with_defaults = 0;
  (void)state;
  task1_channels(t1, COIL_SCALE_ORDINAL);
  task2_channels(t2);
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  check_estimate(&config, t1, T1_CHANNELS);
  check_estimate(&config, t2, 4);
  task1_channels(t1, COIL_SCALE_NOMINAL);
  check_estimate(&config, t1, T1_CHANNELS);
  config.stm_capacity = 3;
  config.mtm_capacity = 1000;
  config.ltm_capacity = 200;
  config.timeline_capacity = 2;
  config.max_subevents_per_event = 1;
  config.max_pairs_per_ap_event = 1;
  check_estimate(&config, t2, 4);
  config.stm_capacity = 25;
  config.timeline_capacity = 1024;
  config.max_subevents_per_event = 256;
  config.max_pairs_per_ap_event = 64;
  check_estimate(&config, t1, T1_CHANNELS);
  /* Past the bound on one tick's work (docs/DESIGN.md "Bounded cost"):
   * rejected with a sentence that names the cap to lower. */
  config.stm_capacity = 100;
  config.timeline_capacity = 4096;
  config.max_subevents_per_event = 4096;
  config.max_pairs_per_ap_event = 1024;
  {
    uint64_t estimate = 0;
    coil_t* h = NULL;
    assert_int_equal(coil_memory_estimate(&config, t1, T1_CHANNELS, &estimate),
                     COIL_ERR_INVALID_ARGUMENT);
    assert_non_null(strstr(coil_error_get(NULL), "stm_capacity"));
    assert_int_equal(coil_create(&config, t1, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT);
    assert_null(h);
    assert_non_null(strstr(coil_error_get(NULL), "lower config->"));
  }
  /* Capacities change the estimate. */
  {
    uint64_t small = 0, large = 0;
    assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
    config.mtm_capacity = 16;
    assert_ok(NULL, coil_memory_estimate(&config, t1, T1_CHANNELS, &small));
    config.mtm_capacity = 1024;
    assert_ok(NULL, coil_memory_estimate(&config, t1, T1_CHANNELS, &large));
    assert_true(large > small);
  }
  /* config NULL is the defaults. */
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  assert_ok(NULL, coil_memory_estimate(NULL, t2, 4, &with_null));
  assert_ok(NULL, coil_memory_estimate(&config, t2, 4, &with_defaults));
  assert_int_equal(with_null, with_defaults);
}

static void test_default_memory_per_instance(void** state) {
  coil_channel_def t1[T1_CHANNELS], t2[4];
  uint64_t bytes[3] = {0, 0, 0};
  const char* what[3] = {"Task 1 (ordinal bearing)", "Task 1 (nominal bearing)", "Task 2"};
  (void)state;
  task1_channels(t1, COIL_SCALE_ORDINAL);
  assert_ok(NULL, coil_memory_estimate(NULL, t1, T1_CHANNELS, &bytes[0]));
  task1_channels(t1, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_memory_estimate(NULL, t1, T1_CHANNELS, &bytes[1]));
  task2_channels(t2);
  assert_ok(NULL, coil_memory_estimate(NULL, t2, 4, &bytes[2]));
  for (int i = 0; i < 3; ++i) {
    printf("  default memory per instance, %s: %llu bytes (%.1f KiB; limit 256 KiB)\n", what[i],
           (unsigned long long)bytes[i], (double)bytes[i] / 1024.0);
    assert_true(bytes[i] > 0);
    assert_true(bytes[i] <= 256u * 1024u);
  }
  /* The SVII-A tree's share (the default; COIL_NO_MATCH_NONE carves none
   * of it): its nodes are kept, what growing it needs comes from the
   * scratch a decision has anyway. */
  {
    coil_config none;
    uint64_t without = 0;
    assert_ok(NULL, coil_config_init(&none, sizeof none));
    none.no_match_policy = COIL_NO_MATCH_NONE;
    assert_ok(NULL, coil_memory_estimate(&none, t2, 4, &without));
    printf("  without the tree, Task 2: %llu bytes (%.1f KiB)\n", (unsigned long long)without,
           (double)without / 1024.0);
    assert_true(without < bytes[2]);
    assert_true(bytes[2] - without <= 64u * 1024u);
  }
  /* And what the instance holds is what was estimated. */
  {
    coil_t* h = NULL;
    coil_stats st;
    assert_ok(NULL, coil_create(NULL, t2, 4, &h));
    st = stats_of(h);
    assert_int_equal(st.arena_bytes, bytes[2]);
    assert_ok(h, coil_destroy(h));
  }
}

/* ------------------------------------------------------------------ */
/* Channels are copied.                                                */
/* ------------------------------------------------------------------ */

static void test_channels_are_copied(void** state) {
  char names[3][16];
  double labels[3][4];
  char label_names[4][16];
  const char* label_name_ptrs[4];
  coil_channel_def ch[3];
  coil_t* h = NULL;
  uint32_t n = 0, index = 0, count = 0;
  int32_t kind = -1;
  const char* name = NULL;
  double got[4];
  (void)state;
  strcpy(names[0], "rotation");
  strcpy(names[1], "motion");
  strcpy(names[2], "bearing");
  memcpy(labels[0], kMoves, sizeof kMoves);
  memcpy(labels[1], kMoves, sizeof kMoves);
  memcpy(labels[2], kBearings, sizeof kBearings);
  for (int i = 0; i < 4; ++i) {
    snprintf(label_names[i], sizeof label_names[i], "label%d", i);
    label_name_ptrs[i] = label_names[i];
  }
  ch[0] = channel_def(COIL_KIND_ACTION, names[0], labels[0], 3, 0.0);
  ch[1] = channel_def(COIL_KIND_ACTION, names[1], labels[1], 3, 0.0);
  ch[2] = channel_def(COIL_KIND_PERCEPTION, names[2], labels[2], 4, 100.0);
  ch[2].label_names = label_name_ptrs;
  assert_ok(NULL, coil_create(NULL, ch, 3, &h));
  /* Scribble over everything the caller passed. */
  memset(names, 'x', sizeof names);
  memset(labels, 0x7F, sizeof labels);
  memset(label_names, 'y', sizeof label_names);
  memset(ch, 0, sizeof ch);

  assert_ok(h, coil_channel_count(h, &count));
  assert_int_equal(count, 3);
  assert_ok(h, coil_channel_find(h, "bearing", &index));
  assert_int_equal(index, 2);
  assert_ok(h, coil_channel_find(h, "rotation", &index));
  assert_int_equal(index, 0);
  assert_ok(h, coil_channel_get_name(h, 1, &name));
  assert_string_equal(name, "motion");
  assert_ok(h, coil_channel_get_kind(h, 2, &kind));
  assert_ok(h, coil_channel_get_label_count(h, 2, &n));
  assert_int_equal(kind, COIL_KIND_PERCEPTION);
  assert_int_equal(n, 4);
  assert_ok(h, coil_channel_get_kind(h, 0, &kind));
  assert_ok(h, coil_channel_get_label_count(h, 0, &n));
  assert_int_equal(kind, COIL_KIND_ACTION);
  assert_int_equal(n, 3);
  assert_ok(h, coil_channel_get_labels(h, 2, got, 4, &n));
  assert_int_equal(n, 4);
  assert_memory_equal(got, kBearings, sizeof kBearings);
  assert_ok(h, coil_channel_get_labels(h, 1, got, 4, &n));
  assert_int_equal(n, 3);
  assert_memory_equal(got, kMoves, sizeof kMoves);
  /* It still learns and decides on the copied labels. */
  {
    demo_clock c = demo_start();
    double a[2];
    demo_run(h, &c, 61, 20.0);
    (void)query1(h, 100.0, a);
  }
  /* The name stays valid while the instance lives. */
  assert_ok(h, coil_channel_get_name(h, 2, &name));
  assert_string_equal(name, "bearing");
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* Determinism and independence.                                       */
/* ------------------------------------------------------------------ */

static void test_determinism(void** state) {
  snapshot s[3];
  (void)state;
  for (int i = 0; i < 3; ++i) {
    coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
    demo_clock c = demo_start();
    demo_run(h, &c, 71, 60.0);
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    snapshot_take(h, &s[i]);
    assert_ok(h, coil_destroy(h));
  }
  assert_true(s[0].items > 0);
  assert_same_learning(&s[0], &s[1]);
  assert_same_learning(&s[0], &s[2]);
  assert_same_counters(&s[0].stats, &s[1].stats);
  for (int i = 0; i < 3; ++i) snapshot_free(&s[i]);
}

/* A Task 2 pattern, tick by tick: enemy or friend, seen clockwise then
 * ahead; the expert turns toward it and fires at an enemy ahead. */
static void task2_tick(coil_t* h, uint64_t k) {
  const uint64_t e = k / 40, i = k % 40;
  const double affiliation = i < 6 ? 0.0 : (e % 2 ? 1.0 : 2.0);
  const double bearing = i < 6 ? 100.0 : i < 18 ? (e % 3 == 1 ? -1.0 : 1.0) : 0.0;
  const double rotation = i >= 8 && i < 18 ? (e % 3 == 1 ? -1.0 : 1.0) : 0.0;
  const double firing = affiliation == 2.0 && i >= 21 && i < 30 ? 1.0 : 0.0;
  assert_ok(h, coil_channel_push(h, 0, rotation));
  assert_ok(h, coil_channel_push(h, 1, firing));
  assert_ok(h, coil_channel_push(h, 2, affiliation));
  assert_ok(h, coil_channel_push(h, 3, bearing));
  assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
}

static coil_t* create_task2(void) {
  coil_channel_def ch[4];
  coil_t* h = NULL;
  task2_channels(ch);
  assert_ok(NULL, coil_create(NULL, ch, 4, &h));
  return h;
}

static void test_instances_independent(void** state) {
  demo_recording ra = demo_record(81, 60.0), rc = demo_record(82, 50.0);
  const size_t nb = 700;
  snapshot alone[3], together[3];
  coil_t* h[3];
  (void)state;
  /* Each alone. */
  h[0] = create_task1(NULL, COIL_SCALE_NOMINAL);
  for (size_t k = 0; k < ra.count; ++k) demo_play_tick(h[0], &ra, k);
  h[1] = create_task2();
  for (size_t k = 0; k < nb; ++k) task2_tick(h[1], k);
  h[2] = create_task1(NULL, COIL_SCALE_NOMINAL);
  for (size_t k = 0; k < rc.count; ++k) demo_play_tick(h[2], &rc, k);
  for (int i = 0; i < 3; ++i) {
    snapshot_take(h[i], &alone[i]);
    assert_ok(h[i], coil_destroy(h[i]));
  }
  assert_true(alone[0].items > 0);
  assert_true(alone[1].items > 0);
  assert_true(alone[2].items > 0);
  /* All three at once, a tick of each in turn, with reads in between. */
  h[0] = create_task1(NULL, COIL_SCALE_NOMINAL);
  h[1] = create_task2();
  h[2] = create_task1(NULL, COIL_SCALE_NOMINAL);
  for (size_t k = 0; k < ra.count || k < nb || k < rc.count; ++k) {
    if (k < rc.count) demo_play_tick(h[2], &rc, k);
    if (k < ra.count) demo_play_tick(h[0], &ra, k);
    if (k < nb) task2_tick(h[1], k);
    if (k % 50 == 0) {
      double a[2];
      (void)query1(h[0], 1.0, a);
      (void)query1(h[2], 0.0, a);
      (void)coil_channel_push(h[2], 0, NAN); /* an error on one of them */
    }
  }
  for (int i = 0; i < 3; ++i) {
    snapshot_take(h[i], &together[i]);
    assert_same_learning(&alone[i], &together[i]);
    assert_same_counters(&alone[i].stats, &together[i].stats);
    assert_ok(h[i], coil_destroy(h[i]));
    snapshot_free(&alone[i]);
    snapshot_free(&together[i]);
  }
  free(ra.rows);
  free(rc.rows);
}

/* ------------------------------------------------------------------ */
/* Modes.                                                              */
/* ------------------------------------------------------------------ */

static void test_mode_round_trip_keeps_items(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock c = demo_start();
  snapshot s0, s1, s2, s3;
  coil_stats before, after;
  int32_t mode = -1;
  (void)state;
  assert_ok(h, coil_mode_get(h, &mode));
  assert_int_equal(mode, COIL_MODE_OBSERVE);
  demo_run(h, &c, 91, 50.0);
  /* Leaving observe mode inside an A-event closes it and files it. */
  demo_hold(h, &c, 1, 0, 1, 6);
  before = stats_of(h);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  after = stats_of(h);
  assert_int_equal(after.a_events, before.a_events + 1);
  assert_int_equal(after.ticks, before.ticks);
  assert_ok(h, coil_mode_get(h, &mode));
  assert_int_equal(mode, COIL_MODE_ACT);
  snapshot_take(h, &s0);
  assert_true(s0.items > 0);
  /* The same mode again changes nothing. */
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  snapshot_take(h, &s1);
  assert_same_learning(&s0, &s1);
  /* Act mode ticks do not learn. */
  {
    const double bearings[] = {100, 1, 1, 0, -1, 100};
    for (size_t i = 0; i < 60; ++i) {
      assert_ok(h, coil_channel_push(h, T1_BEARING, bearings[(i / 4) % 6]));
      assert_ok(h, coil_channel_push(h, T1_ROTATION, i % 3 == 0 ? 1.0 : 0.0));
      assert_ok(h, coil_step(h, demo_now(&c), NULL));
      c.tick++;
    }
  }
  snapshot_take(h, &s2);
  assert_same_learning(&s0, &s2);
  assert_int_equal(s2.stats.a_events, s0.stats.a_events);
  assert_int_equal(s2.stats.decisions, s0.stats.decisions + 60);
  /* Back to observe and act again: nothing lost, nothing filed (no A-event
   * opened in between). */
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  assert_ok(h, coil_mode_get(h, &mode));
  assert_int_equal(mode, COIL_MODE_OBSERVE);
  snapshot_take(h, &s3);
  assert_same_learning(&s0, &s3);
  snapshot_free(&s3);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  snapshot_take(h, &s3);
  assert_same_learning(&s0, &s3);
  snapshot_free(&s3);
  /* And observe mode learns on from there. */
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  demo_run(h, &c, 92, 30.0);
  snapshot_take(h, &s3);
  assert_true(s3.stats.a_events > s0.stats.a_events);
  assert_true(s3.stats.ticks > s2.stats.ticks);
  snapshot_free(&s0);
  snapshot_free(&s1);
  snapshot_free(&s2);
  snapshot_free(&s3);
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* Decisions.                                                          */
/* ------------------------------------------------------------------ */

static void test_observe_step_decision(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  double a[3] = {-9, -9, -9};
  coil_decision d = decision_into(a, 3);
  (void)state;
  assert_ok(h, coil_channel_push(h, T1_ROTATION, 1.0));
  d.outcome = 99;
  d.item_id = 99;
  assert_ok(h, coil_step(h, 0.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_NONE);
  assert_int_equal(d.item_id, COIL_NO_ITEM);
  assert_int_equal(d.item_kind, COIL_ITEM_NONE);
  assert_true(d.mutual_information == 0.0);
  assert_int_equal(d.action_count, 2);
  assert_true(a[0] == 0.0 && a[1] == 0.0); /* rest labels */
  assert_true(a[2] == -9);                 /* past action_count: untouched */
  assert_ok(h, coil_destroy(h));
}

static int32_t kind_of_item(const coil_t* h, uint32_t id) {
  coil_item_info it = item_info_into(NULL, 0);
  assert_ok(h, coil_item_find(h, id, &it));
  assert_int_equal(it.id, id);
  return it.kind;
}

static void test_matched_then_repeated(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock c = demo_start();
  const double bearings[] = {1, 1, 1, 0, 0, 0, 0, -1, -1, 100, 100, 1, 1};
  double prev[2] = {0, 0};
  coil_decision last;
  int matched = 0, repeated = 0;
  coil_stats before, after;
  (void)state;
  demo_run(h, &c, 101, 60.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  before = stats_of(h);
  memset(&last, 0, sizeof last);
  for (size_t i = 0; i < sizeof bearings / sizeof bearings[0]; ++i) {
    double a[2] = {-9, -9}, q[2] = {-9, -9};
    coil_decision d = decision_into(a, 2), expected = query1(h, bearings[i], q);
    assert_ok(h, coil_channel_push(h, T1_BEARING, bearings[i]));
    assert_ok(h, coil_step(h, demo_now(&c), &d));
    c.tick++;
    assert_int_equal(d.action_count, 2);
    if (i > 0 && bearings[i] == bearings[i - 1]) {
      /* Unchanged state: the last decision again. */
      assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
      assert_int_equal(d.item_id, last.item_id);
      assert_int_equal(d.item_kind, last.item_kind);
      assert_true(d.mutual_information == last.mutual_information);
      assert_memory_equal(a, prev, sizeof a);
      ++repeated;
    } else {
      /* A new state: what coil_query says for it. */
      assert_int_equal(d.outcome, expected.outcome);
      assert_int_equal(d.item_id, expected.item_id);
      assert_int_equal(d.item_kind, expected.item_kind);
      assert_true(d.mutual_information == expected.mutual_information);
      assert_memory_equal(a, q, sizeof a);
      if (d.outcome == COIL_OUTCOME_MATCHED) {
        ++matched;
        assert_true(d.item_id != COIL_NO_ITEM);
        assert_true(d.mutual_information > 0.0);
        assert_int_equal(d.item_kind, kind_of_item(h, d.item_id));
      }
    }
    last = d;
    memcpy(prev, a, sizeof prev);
  }
  assert_true(matched >= 4);
  assert_int_equal(repeated, 8);
  after = stats_of(h);
  assert_int_equal(after.decisions - before.decisions, sizeof bearings / sizeof bearings[0]);
  assert_ok(h, coil_destroy(h));
}

static coil_t* fresh(int32_t policy, uint64_t seed) {
  coil_config config;
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  config.no_match_policy = policy;
  config.seed = seed;
  return create_task1(&config, COIL_SCALE_NOMINAL);
}

static coil_decision act_step(coil_t* h, double t, double bearing, double a[2]) {
  coil_decision d = decision_into(a, 2);
  assert_ok(h, coil_channel_push(h, T1_BEARING, bearing));
  assert_ok(h, coil_step(h, t, &d));
  return d;
}

static int is_label(double v) { return v == -1.0 || v == 0.0 || v == 1.0; }

static void test_no_match_none(void** state) {
  coil_t* h = fresh(COIL_NO_MATCH_NONE, 1);
  const double bearings[] = {-1, 0, 1, 100};
  double a[2];
  coil_decision d;
  (void)state;
  for (int i = 0; i < 4; ++i) {
    a[0] = a[1] = -9;
    d = query1(h, bearings[i], a);
    assert_int_equal(d.outcome, COIL_OUTCOME_NO_MATCH);
    assert_int_equal(d.item_id, COIL_NO_ITEM);
    assert_int_equal(d.item_kind, COIL_ITEM_NONE);
    assert_true(d.mutual_information == 0.0);
    assert_true(a[0] == 0.0 && a[1] == 0.0);
  }
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  d = act_step(h, 0.0, 1.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_NO_MATCH);
  assert_true(a[0] == 0.0 && a[1] == 0.0);
  assert_int_equal(d.item_id, COIL_NO_ITEM);
  d = act_step(h, 0.1, 1.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
  assert_true(a[0] == 0.0 && a[1] == 0.0);
  d = act_step(h, 0.2, 0.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_NO_MATCH);
  assert_ok(h, coil_destroy(h));
}

static void test_no_match_hold_fresh(void** state) {
  coil_t* h = fresh(COIL_NO_MATCH_HOLD, 1);
  double a[2];
  coil_decision d;
  (void)state;
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  /* Nothing to hold yet: no decision, rest labels. */
  d = act_step(h, 0.0, 1.0, a);
  assert_true(d.outcome == COIL_OUTCOME_NO_MATCH || d.outcome == COIL_OUTCOME_HELD);
  assert_true(a[0] == 0.0 && a[1] == 0.0);
  assert_int_equal(d.item_id, COIL_NO_ITEM);
  /* A new state, still nothing learned: the last action (rest) held. */
  d = act_step(h, 0.1, 0.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_HELD);
  assert_true(a[0] == 0.0 && a[1] == 0.0);
  assert_int_equal(d.item_id, COIL_NO_ITEM);
  d = act_step(h, 0.2, 0.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
  assert_ok(h, coil_destroy(h));
}

/* Only "vial clockwise -> turn clockwise" and "vial ahead -> forward" are
 * demonstrated (an anticlockwise vial never appears); in act mode the last
 * action is held into a state that matches nothing. */
static void test_no_match_hold_after_match(void** state) {
  coil_t* h = fresh(COIL_NO_MATCH_HOLD, 1);
  coil_t* none = fresh(COIL_NO_MATCH_NONE, 1);
  coil_t* both[2] = {h, none};
  double a[2];
  coil_decision d;
  (void)state;
  for (int j = 0; j < 2; ++j) {
    demo_clock c = demo_start();
    for (uint32_t e = 0; e < 30; ++e) {
      demo_hold(both[j], &c, 0, 0, 100, 6);
      demo_hold(both[j], &c, 0, 0, 1, 2); /* reaction delay */
      demo_hold(both[j], &c, 1, 0, 1, 5 + e % 3);
      demo_hold(both[j], &c, 0, 0, 0, 2); /* reaction delay */
      demo_hold(both[j], &c, 0, 1, 0, 6 + e % 4);
    }
    demo_hold(both[j], &c, 0, 0, 100, 6);
  }
  print_items(none, "clockwise and ahead only");
  {
    double q[2];
    d = query1(none, 1.0, q);
    assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
    assert_true(q[0] == 1.0 && q[1] == 0.0);
    /* Never demonstrated: nothing should match.  (If this fails, a learned
     * P-category covers states that were never seen.) */
    d = query1(none, -1.0, q);
    if (d.outcome != COIL_OUTCOME_NO_MATCH) {
      print_error("bearing -1 was never seen but item %d matches it (rotation %g motion %g)\n",
                  d.item_id, q[0], q[1]);
      fail();
    }
  }
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  d = act_step(h, 1000.0, 1.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
  assert_true(a[0] == 1.0 && a[1] == 0.0);
  d = act_step(h, 1000.1, -1.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_HELD);
  assert_true(a[0] == 1.0 && a[1] == 0.0);
  assert_int_equal(d.item_id, COIL_NO_ITEM);
  assert_ok(h, coil_destroy(h));
  assert_ok(none, coil_destroy(none));
}

static void test_no_match_random(void** state) {
  const double bearings[] = {-1, 0, 1, 100};
  coil_t* a1 = fresh(COIL_NO_MATCH_RANDOM, 12345);
  coil_t* a2 = fresh(COIL_NO_MATCH_RANDOM, 12345);
  double first[4][2];
  int distinct = 0;
  (void)state;
  /* Queries: random, declared labels, repeatable, the same on an instance
   * with the same seed, and what the policy table says. */
  for (int i = 0; i < 4; ++i) {
    double x[2], y[2], z[2];
    coil_decision d = query1(a1, bearings[i], x);
    assert_int_equal(d.outcome, COIL_OUTCOME_RANDOM);
    assert_int_equal(d.item_id, COIL_NO_ITEM);
    assert_true(is_label(x[0]) && is_label(x[1]));
    (void)query1(a1, bearings[i], y);
    assert_memory_equal(x, y, sizeof x);
    (void)query1(a2, bearings[i], z);
    assert_memory_equal(x, z, sizeof x);
    memcpy(first[i], x, sizeof x);
  }
  {
    snapshot s;
    snapshot_take(a1, &s);
    assert_int_equal(s.rows, 4);
    for (uint32_t r = 0; r < 4; ++r) {
      assert_true(s.perception[r] == bearings[r]);
      assert_int_equal(s.outcome[r], COIL_OUTCOME_RANDOM);
      assert_memory_equal(&s.choice[2 * r], first[r], sizeof first[r]);
    }
    snapshot_free(&s);
  }
  /* Different seeds give different actions (over enough seeds), and never
   * both channels at rest (0): an embodied bot would stand in an unseen
   * state for ever, since act mode repeats a decision while the state
   * holds.  Uniform draws would give rest 1 time in 9 (14 of these 128). */
  for (uint64_t seed = 1; seed <= 32; ++seed) {
    coil_t* h = fresh(COIL_NO_MATCH_RANDOM, seed);
    double x[2];
    (void)query1(h, 1.0, x);
    if (x[0] != first[2][0] || x[1] != first[2][1]) ++distinct;
    for (int i = 0; i < 4; ++i) {
      (void)query1(h, bearings[i], x);
      assert_false(x[0] == 0.0 && x[1] == 0.0);
    }
    assert_ok(h, coil_destroy(h));
  }
  assert_true(distinct > 0);
  /* Act mode: random decisions, repeated while the state holds, and the
   * same sequence on both instances. */
  assert_ok(a1, coil_mode_set(a1, COIL_MODE_ACT));
  assert_ok(a2, coil_mode_set(a2, COIL_MODE_ACT));
  {
    const double seq[] = {100, 1, 1, 0, -1, -1, 100, 0, 1, 100, 0, 1};
    double prev[2] = {0, 0};
    for (size_t i = 0; i < sizeof seq / sizeof seq[0]; ++i) {
      double x[2], y[2];
      coil_decision d1 = act_step(a1, (double)i, seq[i], x);
      coil_decision d2 = act_step(a2, (double)i, seq[i], y);
      assert_int_equal(d1.outcome, d2.outcome);
      assert_memory_equal(x, y, sizeof x);
      assert_true(is_label(x[0]) && is_label(x[1]));
      if (i > 0 && seq[i] == seq[i - 1]) {
        assert_int_equal(d1.outcome, COIL_OUTCOME_REPEATED);
        assert_memory_equal(x, prev, sizeof x);
      } else {
        assert_int_equal(d1.outcome, COIL_OUTCOME_RANDOM);
      }
      memcpy(prev, x, sizeof prev);
    }
  }
  assert_ok(a1, coil_destroy(a1));
  assert_ok(a2, coil_destroy(a2));
}

/* ------------------------------------------------------------------ */
/* Logging.                                                            */
/* ------------------------------------------------------------------ */

typedef struct log_record {
  uint32_t magic;
  unsigned count, by_level[3], bad, mentions_item;
  char last[256];
} log_record;

static void on_log(void* user, int32_t level, const char* message) {
  log_record* r = (log_record*)user;
  if (r == NULL || r->magic != 0x106u) return;
  r->count++;
  if (level < COIL_LOG_DEBUG || level > COIL_LOG_WARNING || message == NULL || message[0] == '\0') {
    r->bad++;
    return;
  }
  r->by_level[level]++;
  if (strstr(message, "item") != NULL) r->mentions_item++;
  snprintf(r->last, sizeof r->last, "%s", message);
}

static log_record learn_logging(int32_t level, coil_log_fn fn) {
  coil_config config;
  log_record r;
  coil_t* h;
  demo_clock c = demo_start();
  memset(&r, 0, sizeof r);
  r.magic = 0x106u;
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  config.log = fn;
  config.log_user = &r;
  config.log_level = level;
  h = create_task1(&config, COIL_SCALE_NOMINAL);
  demo_run(h, &c, 111, 40.0);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_ok(h, coil_destroy(h));
  return r;
}

static void test_log_callback(void** state) {
  log_record r;
  (void)state;
  r = learn_logging(COIL_LOG_DEBUG, on_log);
  printf("  %u log messages (debug %u, info %u, warning %u); last: %s\n", r.count, r.by_level[0],
         r.by_level[1], r.by_level[2], r.last);
  assert_true(r.count > 0);
  assert_int_equal(r.bad, 0);
  assert_true(r.mentions_item > 0);
  r = learn_logging(COIL_LOG_INFO, on_log);
  assert_true(r.by_level[COIL_LOG_INFO] > 0);
  assert_int_equal(r.by_level[COIL_LOG_DEBUG], 0);
  r = learn_logging(COIL_LOG_WARNING, on_log);
  assert_int_equal(r.by_level[COIL_LOG_DEBUG] + r.by_level[COIL_LOG_INFO], 0);
  r = learn_logging(COIL_LOG_DEBUG, NULL); /* no callback: nothing, no crash */
  assert_int_equal(r.count, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_estimate_is_the_allocation),
      cmocka_unit_test(test_default_memory_per_instance),
      cmocka_unit_test(test_channels_are_copied),
      cmocka_unit_test(test_determinism),
      cmocka_unit_test(test_instances_independent),
      cmocka_unit_test(test_mode_round_trip_keeps_items),
      cmocka_unit_test(test_observe_step_decision),
      cmocka_unit_test(test_matched_then_repeated),
      cmocka_unit_test(test_no_match_none),
      cmocka_unit_test(test_no_match_hold_fresh),
      cmocka_unit_test(test_no_match_hold_after_match),
      cmocka_unit_test(test_no_match_random),
      cmocka_unit_test(test_log_callback),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
