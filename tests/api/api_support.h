/* Shared by the public-API tests: the paper's channel sets, a scripted
 * Task-1-like expert, snapshots of what an instance learned, and the
 * assertion that an error sentence names an argument, result structs and
 * a generator.  Header-only (static
 * inline, so a test that uses part of it does not warn about the rest). */
#ifndef COIL_TESTS_API_SUPPORT_H
#define COIL_TESTS_API_SUPPORT_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmocka_all.h"
#include "coil/coil.h"

/* ------------------------------------------------------------------ */
/* Error sentences.                                                    */
/* ------------------------------------------------------------------ */

/* coil_error_get(h) is not empty and contains `word`. */
#define assert_error_names(h, word) assert_error_names_at((h), (word), __FILE__, __LINE__)
static inline void assert_error_names_at(const coil_t* h, const char* word, const char* file,
                                         int line) {
  const char* text = coil_error_get(h);
  if (text == NULL) {
    print_error("%s:%d: coil_error_get returned NULL\n", file, line);
    fail();
  }
  if (text[0] == '\0' || strstr(text, word) == NULL) {
    print_error("%s:%d: error sentence \"%s\" does not name \"%s\"\n", file, line, text, word);
    fail();
  }
}

/* The call returned `status` and its sentence names `word`. */
#define assert_fails(h, call, status, word)                                                   \
  do {                                                                                        \
    coil_status fails_s_ = (call);                                                            \
    if (fails_s_ != (status)) {                                                               \
      print_error("%s:%d: %s returned %d (%s), expected %d; error: %s\n", __FILE__, __LINE__, \
                  #call, (int)fails_s_, coil_status_get_string(fails_s_), (int)(status),      \
                  coil_error_get(h));                                                         \
      fail();                                                                                 \
    }                                                                                         \
    assert_error_names_at((h), (word), __FILE__, __LINE__);                                   \
  } while (0)

#define assert_ok(h, call)                                                                   \
  do {                                                                                       \
    coil_status ok_s_ = (call);                                                              \
    if (ok_s_ != COIL_OK) {                                                                  \
      print_error("%s:%d: %s returned %d (%s): %s\n", __FILE__, __LINE__, #call, (int)ok_s_, \
                  coil_status_get_string(ok_s_), coil_error_get(h));                         \
      fail();                                                                                \
    }                                                                                        \
  } while (0)

/* ------------------------------------------------------------------ */
/* Result structs and a generator.                                     */
/* ------------------------------------------------------------------ */

/* The counters of an instance (asserting that coil_stats_get succeeds). */
static inline coil_stats stats_of(const coil_t* h) {
  coil_stats st;
  memset(&st, 0, sizeof st);
  st.struct_size = (uint32_t)sizeof st;
  assert_ok(h, coil_stats_get(h, &st));
  return st;
}

/* A new instance loaded from what `h` saves (coil_save into a buffer). */
static inline coil_t* saved_and_loaded(const coil_t* h) {
  uint64_t size = 0;
  coil_t* loaded = NULL;
  assert_int_equal(coil_save(h, NULL, 0, &size), COIL_ERR_BUFFER_TOO_SMALL);
  void* bytes = malloc((size_t)size);
  assert_non_null(bytes);
  assert_ok(h, coil_save(h, bytes, size, &size));
  assert_ok(NULL, coil_load(bytes, size, NULL, &loaded));
  free(bytes);
  return loaded;
}

/* An empty decision that takes up to `capacity` actions into `actions`. */
static inline coil_decision decision_into(double* actions, uint32_t capacity) {
  coil_decision d;
  memset(&d, 0, sizeof d);
  d.struct_size = (uint32_t)sizeof d;
  d.actions = actions;
  d.actions_capacity = capacity;
  return d;
}

/* An empty item info that takes up to `capacity` prototype values. */
static inline coil_item_info item_info_into(double* prototype, uint32_t capacity) {
  coil_item_info it;
  memset(&it, 0, sizeof it);
  it.struct_size = (uint32_t)sizeof it;
  it.prototype = prototype;
  it.prototype_capacity = capacity;
  return it;
}

/* A small deterministic generator (splitmix64). */
static inline uint64_t splitmix64(uint64_t* s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* Uniform in [lo, hi]. */
static inline uint32_t uniform(uint64_t* s, uint32_t lo, uint32_t hi) {
  return lo + (uint32_t)(splitmix64(s) % (uint64_t)(hi - lo + 1));
}

/* A label index other than `current`, among `count`. */
static inline uint32_t other_label(uint64_t* s, uint32_t current, uint32_t count) {
  uint32_t v = uniform(s, 0, count - 2);
  return v >= current ? v + 1 : v;
}

/* ------------------------------------------------------------------ */
/* Channels.                                                           */
/* ------------------------------------------------------------------ */

static const double kMoves[] = {-1.0, 0.0, 1.0};
static const double kBearings[] = {-1.0, 0.0, 1.0, 100.0};
static const double kFiring[] = {0.0, 1.0};
static const double kAffiliation[] = {0.0, 1.0, 2.0};

static inline coil_channel_def channel_def(int32_t kind, const char* name, const double* labels,
                                           uint32_t count, double rest) {
  coil_channel_def def;
  memset(&def, 0, sizeof def);
  assert_int_equal(coil_channel_def_init(&def, (uint32_t)sizeof def), COIL_OK);
  def.kind = kind;
  def.name = name;
  def.labels = labels;
  def.label_count = count;
  def.rest = rest;
  def.role = COIL_ROLE_EVENT;
  return def;
}

/* Task 1: rotation, motion (actions), bearing (perception, event role). */
enum { T1_ROTATION = 0, T1_MOTION = 1, T1_BEARING = 2, T1_CHANNELS = 3 };
static inline void task1_channels(coil_channel_def ch[T1_CHANNELS], int32_t bearing_scale) {
  ch[0] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[1] = channel_def(COIL_KIND_ACTION, "motion", kMoves, 3, 0.0);
  ch[2] = channel_def(COIL_KIND_PERCEPTION, "bearing", kBearings, 4, 100.0);
  ch[2].scale = bearing_scale;
}

/* Task 2: rotation, firing (actions); affiliation (nominal, event role),
 * bearing (segment role). */
static inline void task2_channels(coil_channel_def ch[4]) {
  ch[0] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[1] = channel_def(COIL_KIND_ACTION, "firing", kFiring, 2, 0.0);
  ch[2] = channel_def(COIL_KIND_PERCEPTION, "affiliation", kAffiliation, 3, 0.0);
  ch[2].scale = COIL_SCALE_NOMINAL;
  ch[3] = channel_def(COIL_KIND_PERCEPTION, "bearing", kBearings, 4, 100.0);
  ch[3].role = COIL_ROLE_SEGMENT;
}

static inline coil_t* create_task1(const coil_config* config, int32_t bearing_scale) {
  coil_channel_def ch[T1_CHANNELS];
  coil_t* h = NULL;
  task1_channels(ch, bearing_scale);
  assert_ok(NULL, coil_create(config, ch, T1_CHANNELS, &h));
  assert_non_null(h);
  return h;
}

/* ------------------------------------------------------------------ */
/* A scripted Task-1-like expert at 10 Hz.                             */
/* ------------------------------------------------------------------ */

typedef struct demo_clock {
  uint64_t tick; /* timestamps are tick / 10.0, so they never drift */
  /* Optional: the value actually pushed for (channel, value) at this tick
   * (e.g. off-label noise for snapping channels). */
  double (*noise)(uint32_t channel, double value, uint64_t tick);
  /* Optional: called after the pushes and before each step. */
  void (*before_step)(coil_t* h, struct demo_clock* c);
  void* user;
  /* Optional: record the ticks here instead of feeding an instance (h may
   * then be NULL). */
  struct demo_recording* record;
} demo_clock;

/* A demonstration as one (rotation, motion, bearing) row per tick. */
typedef struct demo_recording {
  double (*rows)[T1_CHANNELS];
  size_t count, capacity;
} demo_recording;

static inline void demo_record_row(demo_recording* r, const double v[T1_CHANNELS]) {
  if (r->count == r->capacity) {
    r->capacity = r->capacity ? 2 * r->capacity : 1024;
    r->rows = (double(*)[T1_CHANNELS])realloc(r->rows, r->capacity * sizeof *r->rows);
    assert_non_null(r->rows);
  }
  memcpy(r->rows[r->count++], v, sizeof *r->rows);
}

/* Feed tick `k` of a recording (push every channel, then step at k / 10). */
static inline void demo_play_tick(coil_t* h, const demo_recording* r, size_t k) {
  for (uint32_t ch = 0; ch < T1_CHANNELS; ++ch)
    assert_ok(h, coil_channel_push(h, ch, r->rows[k][ch]));
  assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
}

static inline demo_clock demo_start(void) {
  demo_clock c;
  memset(&c, 0, sizeof c);
  return c;
}

static inline double demo_now(const demo_clock* c) { return (double)c->tick / 10.0; }
/* The timestamp of the step before (exactly as it was passed). */
static inline double demo_prev(const demo_clock* c) { return (double)(c->tick - 1) / 10.0; }

/* Hold (rotation, motion, bearing) for `ticks` ticks of 0.1 s. */
static inline void demo_hold(coil_t* h, demo_clock* c, double rotation, double motion,
                             double bearing, uint32_t ticks) {
  const double v[T1_CHANNELS] = {rotation, motion, bearing};
  if (c->record != NULL) {
    for (uint32_t k = 0; k < ticks; ++k, c->tick++) demo_record_row(c->record, v);
    return;
  }
  for (uint32_t k = 0; k < ticks; ++k) {
    for (uint32_t ch = 0; ch < T1_CHANNELS; ++ch)
      if (k == 0 || c->noise != NULL)
        assert_ok(h, coil_channel_push(h, ch, c->noise ? c->noise(ch, v[ch], c->tick) : v[ch]));
    if (c->before_step) c->before_step(h, c);
    assert_ok(h, coil_step(h, demo_now(c), NULL));
    c->tick++;
  }
}

static inline uint32_t demo_rand(uint64_t* s, uint32_t lo, uint32_t hi) {
  *s = *s * 6364136223846793005ull + 1442695040888963407ull;
  return lo + (uint32_t)((*s >> 33) % (uint64_t)(hi - lo + 1));
}

/* One episode: nothing visible, the expert turns clockwise; a vial appears
 * clockwise (keeps turning) or anticlockwise (turns back toward it after a
 * reaction delay); ahead, it stops turning and moves forward; picks it up
 * (nothing visible).  Now and then a short pause with everything at rest:
 * after the pick-up, or in the search, when the vial may appear during the
 * pause (then the turn toward it starts after it is seen). */
static inline void demo_episode(coil_t* h, demo_clock* c, uint64_t* rng, int anticlockwise) {
  const double side = anticlockwise ? -1 : 1;
  demo_hold(h, c, 1, 0, 100, demo_rand(rng, 8, 15)); /* search clockwise */
  if (demo_rand(rng, 0, 3) == 0) {
    demo_hold(h, c, 0, 0, 100, demo_rand(rng, 2, 4));  /* pause */
    demo_hold(h, c, 0, 0, side, demo_rand(rng, 2, 3)); /* seen, reaction delay */
    demo_hold(h, c, side, 0, side, demo_rand(rng, 3, 6));
  } else if (anticlockwise) {
    demo_hold(h, c, 1, 0, -1, demo_rand(rng, 1, 2)); /* reaction delay */
    demo_hold(h, c, -1, 0, -1, demo_rand(rng, 3, 6));
  } else {
    demo_hold(h, c, 1, 0, 1, demo_rand(rng, 3, 6));
  }
  demo_hold(h, c, 0, 1, 0, demo_rand(rng, 8, 12)); /* forward to the vial */
  if (demo_rand(rng, 0, 2) == 0) demo_hold(h, c, 0, 0, 100, demo_rand(rng, 2, 4)); /* pause */
}

/* A demonstration worked by hand (tests/api/test_candidates.c,
 * test_tree.c): (rotation, motion, bearing) held for 5 ticks each: rest
 * with nothing visible, turn CW with the vial CW, rest with nothing
 * visible, move with the vial ahead; `episodes` times, then rest (the last
 * A-event closes).  Each act is an A-event inside one P-event of its own,
 * so the only candidates are (turn CW, vial CW) and (move, vial ahead). */
static inline void demo_turn_then_move(coil_t* h, uint32_t episodes) {
  demo_clock clock = demo_start();
  for (uint32_t e = 0; e < episodes; ++e) {
    demo_hold(h, &clock, 0, 0, 100, 5);
    demo_hold(h, &clock, 1, 0, 1, 5);
    demo_hold(h, &clock, 0, 0, 100, 5);
    demo_hold(h, &clock, 0, 1, 0, 5);
  }
  demo_hold(h, &clock, 0, 0, 100, 5);
}

/* About `seconds` of demonstration, one anticlockwise episode in three. */
static inline void demo_run(coil_t* h, demo_clock* c, uint64_t seed, double seconds) {
  uint64_t rng = seed;
  uint32_t n = 0;
  double end = demo_now(c) + seconds;
  while (demo_now(c) < end) demo_episode(h, c, &rng, (n++ % 3) == 1);
}

/* About `seconds` of demo_run's demonstration (seeded), as rows. */
static inline demo_recording demo_record(uint64_t seed, double seconds) {
  demo_recording r;
  demo_clock c = demo_start();
  memset(&r, 0, sizeof r);
  c.record = &r;
  demo_run(NULL, &c, seed, seconds);
  return r;
}

/* ------------------------------------------------------------------ */
/* Snapshots of what an instance learned.                              */
/* ------------------------------------------------------------------ */

typedef struct snapshot {
  uint32_t rows, perceptions, actions, channels, items;
  double* perception;
  double* choice;
  int32_t* outcome;
  uint32_t* item_id;
  double* mi;
  double* runner_up;
  uint32_t* runner_up_id;
  double* runner_up_mi;
  coil_item_info* info; /* prototype pointers cleared, so infos compare bytewise */
  double* prototype;    /* items x channels */
  coil_stats stats;
} snapshot;

static inline void snapshot_take(const coil_t* h, snapshot* s) {
  coil_policy_table t;
  memset(s, 0, sizeof *s);
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  assert_int_equal(coil_policy_get(h, &t), COIL_ERR_BUFFER_TOO_SMALL);
  s->rows = t.row_count;
  s->perceptions = t.perception_count;
  s->actions = t.action_count;
  assert_true(s->rows > 0);
  s->perception = (double*)calloc((size_t)s->rows * s->perceptions, sizeof(double));
  s->choice = (double*)calloc((size_t)s->rows * s->actions, sizeof(double));
  s->runner_up = (double*)calloc((size_t)s->rows * s->actions, sizeof(double));
  s->outcome = (int32_t*)calloc(s->rows, sizeof(int32_t));
  s->item_id = (uint32_t*)calloc(s->rows, sizeof(uint32_t));
  s->runner_up_id = (uint32_t*)calloc(s->rows, sizeof(uint32_t));
  s->mi = (double*)calloc(s->rows, sizeof(double));
  s->runner_up_mi = (double*)calloc(s->rows, sizeof(double));
  t.row_capacity = s->rows;
  t.perception = s->perception;
  t.actions = s->choice;
  t.outcome = s->outcome;
  t.item_id = s->item_id;
  t.mutual_information = s->mi;
  t.runner_up_actions = s->runner_up;
  t.runner_up_item_id = s->runner_up_id;
  t.runner_up_mutual_information = s->runner_up_mi;
  assert_ok(h, coil_policy_get(h, &t));
  assert_int_equal(t.row_count, s->rows);

  assert_ok(h, coil_channel_count(h, &s->channels));
  assert_ok(h, coil_item_count(h, &s->items));
  s->info = (coil_item_info*)calloc(s->items + 1, sizeof(coil_item_info));
  s->prototype = (double*)calloc((size_t)(s->items + 1) * s->channels, sizeof(double));
  for (uint32_t i = 0; i < s->items; ++i) {
    coil_item_info* it = &s->info[i];
    *it = item_info_into(s->prototype + (size_t)i * s->channels, s->channels);
    assert_ok(h, coil_item_get(h, i, it));
    assert_int_equal(it->prototype_count, s->channels);
    it->prototype = NULL;
  }
  memset(&s->stats, 0, sizeof s->stats);
  s->stats.struct_size = (uint32_t)sizeof s->stats;
  assert_ok(h, coil_stats_get(h, &s->stats));
}

static inline void snapshot_free(snapshot* s) {
  free(s->perception);
  free(s->choice);
  free(s->outcome);
  free(s->item_id);
  free(s->mi);
  free(s->runner_up);
  free(s->runner_up_id);
  free(s->runner_up_mi);
  free(s->info);
  free(s->prototype);
  memset(s, 0, sizeof *s);
}

/* The policy table and the items are bit-identical (means compared as bits,
 * so NaN outside a span compares equal to itself). */
static inline void assert_same_learning(const snapshot* a, const snapshot* b) {
  assert_int_equal(a->rows, b->rows);
  assert_int_equal(a->perceptions, b->perceptions);
  assert_int_equal(a->actions, b->actions);
  assert_int_equal(a->channels, b->channels);
  assert_memory_equal(a->perception, b->perception, sizeof(double) * a->rows * a->perceptions);
  assert_memory_equal(a->choice, b->choice, sizeof(double) * a->rows * a->actions);
  assert_memory_equal(a->runner_up, b->runner_up, sizeof(double) * a->rows * a->actions);
  assert_memory_equal(a->outcome, b->outcome, sizeof(int32_t) * a->rows);
  assert_memory_equal(a->item_id, b->item_id, sizeof(uint32_t) * a->rows);
  assert_memory_equal(a->runner_up_id, b->runner_up_id, sizeof(uint32_t) * a->rows);
  assert_memory_equal(a->mi, b->mi, sizeof(double) * a->rows);
  assert_memory_equal(a->runner_up_mi, b->runner_up_mi, sizeof(double) * a->rows);
  assert_int_equal(a->items, b->items);
  if (a->items > 0) {
    assert_memory_equal(a->info, b->info, sizeof(coil_item_info) * a->items);
    assert_memory_equal(a->prototype, b->prototype, sizeof(double) * a->items * a->channels);
  }
}

/* The learning counters (everything but the scratch high-water mark) agree. */
static inline void assert_same_counters(const coil_stats* a, const coil_stats* b) {
  assert_int_equal(a->ticks, b->ticks);
  assert_int_equal(a->a_events, b->a_events);
  assert_int_equal(a->a_events_cut, b->a_events_cut);
  assert_int_equal(a->p_events, b->p_events);
  assert_int_equal(a->ap_events, b->ap_events);
  assert_int_equal(a->stm_evicted, b->stm_evicted);
  assert_int_equal(a->candidates, b->candidates);
  assert_int_equal(a->candidates_evicted, b->candidates_evicted);
  assert_int_equal(a->mi_runs, b->mi_runs);
  assert_int_equal(a->items, b->items);
  assert_int_equal(a->items_merged, b->items_merged);
  assert_int_equal(a->items_evicted, b->items_evicted);
  assert_int_equal(a->timeline_evicted, b->timeline_evicted);
  assert_int_equal(a->subevents_dropped, b->subevents_dropped);
  assert_int_equal(a->pairs_dropped, b->pairs_dropped);
  assert_int_equal(a->decisions, b->decisions);
  assert_int_equal(a->arena_bytes, b->arena_bytes);
  assert_int_equal(a->allocator_calls, b->allocator_calls);
}

/* Print LTM, one item a line, so that a failure can be diagnosed. */
static inline void print_items(const coil_t* h, const char* title) {
  uint32_t n = 0, channels = 0;
  double means[64];
  const char* kinds[] = {"Motivation", "Expectation"};
  assert_ok(h, coil_item_count(h, &n));
  assert_ok(h, coil_channel_count(h, &channels));
  printf("%s: %u items\n", title, n);
  for (uint32_t i = 0; i < n; ++i) {
    coil_item_info it = item_info_into(means, 64);
    assert_ok(h, coil_item_get(h, i, &it));
    printf("  item %u (id %u) %-11s I=%.4f support=%u r_a=%.4f r_p=%.4f t=%.1f  ", i, it.id,
           kinds[it.kind == COIL_ITEM_EXPECTATION], it.mutual_information, it.support, it.radius_a,
           it.radius_p, it.created_at);
    for (uint32_t c = 0; c < it.prototype_count; ++c) {
      const char* name = "?";
      (void)coil_channel_get_name(h, c, &name);
      if (isnan(means[c]))
        printf(" %s=-", name);
      else
        printf(" %s=%.3g%s", name, means[c], ((it.a_span | it.p_span) >> c) & 1 ? "" : "(?)");
    }
    printf("\n");
  }
}

/* The decision for one perceptual state (Task 1: one perception channel). */
static inline coil_decision query1(const coil_t* h, double bearing, double actions[2]) {
  coil_decision d = decision_into(actions, 2);
  assert_ok(h, coil_query(h, &bearing, 1, &d));
  assert_int_equal(d.action_count, 2);
  return d;
}

#endif
