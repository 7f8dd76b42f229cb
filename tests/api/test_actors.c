/* Shared models and actors (docs/ACTORS.md): an actor decides exactly as
 * the act-mode instance whose learned state its model holds -- for every
 * perceptual state, and step by step, with RANDOM draws, from a model made
 * from the instance or from its saved file -- and actors of one model do
 * not interfere. */
#define _POSIX_C_SOURCE 200809L /* posix_memalign */
#include <stdint.h>

#include "actor_support.h"

enum { kSteps = 400 };

/* coil_query on the learner and coil_actor_query agree on every state. */
static void assert_queries_agree(coil_t* learner, const coil_model* model) {
  coil_actor* actor = actor_seeded(model, 7);
  for (int b = 0; b < 4; b++) {
    double la[2], aa[2];
    coil_decision ld = decision_into(la, 2), ad = decision_into(aa, 2);
    assert_ok(learner, coil_query(learner, &kReadmeBearings[b], 1, &ld));
    assert_ok(NULL, coil_actor_query(actor, &kReadmeBearings[b], 1, &ad));
    assert_same_decision(&ld, &ad);
  }
  assert_ok(NULL, coil_actor_destroy(actor));
}

/* The learner (in act mode, fresh) and an actor seeded with its
 * config.seed, pushed the same states at the same times, step to the same
 * decisions; returns how many were RANDOM. */
static int assert_steps_agree(coil_t* learner, const coil_model* model, uint64_t states) {
  coil_actor* actor = actor_seeded(model, 0x5EED); /* coil_config_init's seed */
  int random = 0;
  for (int i = 0; i < kSteps; i++) {
    /* A state held for a step or two, so REPEATED comes up too. */
    const double bearing = bearing_at(&states);
    double la[2], aa[2];
    coil_decision ld = decision_into(la, 2), ad = decision_into(aa, 2);
    assert_ok(learner, coil_channel_push(learner, 2, bearing));
    assert_ok(NULL, coil_actor_channel_push(actor, 2, bearing));
    assert_ok(learner, coil_step(learner, 1000.0 + i / 10.0, &ld));
    assert_ok(NULL, coil_actor_step(actor, 1000.0 + i / 10.0, &ad));
    assert_same_decision(&ld, &ad);
    random += ad.outcome == COIL_OUTCOME_RANDOM;
  }
  assert_ok(NULL, coil_actor_destroy(actor));
  return random;
}

/* A model made from the learner, and one loaded from its saved model (a
 * buffer and a file): the same decisions as the learner. */
static void check_learner(int ticks, int32_t no_match, int32_t scale, int* random) {
  coil_t* learner = readme_learner(ticks, no_match, scale);
  coil_model* from_instance = NULL;
  assert_ok(NULL, coil_model_create(learner, &from_instance));
  uint64_t size = 0;
  assert_int_equal(coil_save(learner, NULL, 0, &size), COIL_ERR_BUFFER_TOO_SMALL);
  void* bytes = malloc(size);
  assert_non_null(bytes);
  assert_ok(learner, coil_save(learner, bytes, size, &size));
  coil_model* from_buffer = NULL;
  assert_ok(NULL, coil_model_load(bytes, size, NULL, &from_buffer));
  char path[64];
  snprintf(path, sizeof path, "test_actors_%d_%d_%d.coil", ticks, (int)no_match, (int)scale);
  assert_ok(learner, coil_save_file(learner, path));
  coil_model* from_file = NULL;
  assert_ok(NULL, coil_model_load_file(path, NULL, &from_file));
  remove(path);

  const coil_model* models[] = {from_instance, from_buffer, from_file};
  for (int m = 0; m < 3; m++) {
    uint32_t items = 0, learned = 0;
    assert_ok(NULL, coil_model_item_count(models[m], &items));
    assert_ok(learner, coil_item_count(learner, &learned));
    assert_int_equal(items, learned);
    assert_queries_agree(learner, models[m]);
    /* A fresh learner for each run of steps: one loaded from the same
     * bytes, so its clock, last decision and random stream start where
     * the original's did. */
    coil_t* twin = NULL;
    assert_ok(NULL, coil_load(bytes, size, NULL, &twin));
    *random += assert_steps_agree(twin, models[m], 0xACE0u + (uint64_t)m);
    assert_ok(twin, coil_destroy(twin));
  }
  free(bytes);
  for (int m = 0; m < 3; m++) assert_ok(NULL, coil_model_destroy((coil_model*)models[m]));
  assert_ok(learner, coil_destroy(learner));
}

static void test_actor_decides_as_the_learner(void** state) {
  (void)state;
  const int32_t policies[] = {COIL_NO_MATCH_NONE, COIL_NO_MATCH_HOLD, COIL_NO_MATCH_RANDOM};
  int random = 0;
  for (int p = 0; p < 3; p++) {
    check_learner(600, policies[p], COIL_SCALE_ORDINAL, &random); /* the README's 60 s */
    check_learner(600, policies[p], COIL_SCALE_NOMINAL, &random);
  }
  assert_int_equal(random, 0); /* the README's model matches every state */
}

/* A short demonstration leaves states no item matches: the RANDOM draws of
 * an actor seeded with the learner's seed are the learner's. */
static void test_random_draws_follow_the_seed(void** state) {
  (void)state;
  int random = 0;
  check_learner(40, COIL_NO_MATCH_RANDOM, COIL_SCALE_ORDINAL, &random);
  check_learner(0, COIL_NO_MATCH_RANDOM, COIL_SCALE_NOMINAL, &random); /* learned nothing */
  check_learner(40, COIL_NO_MATCH_HOLD, COIL_SCALE_NOMINAL, &random);
  assert_true(random > 100);
}

/* The learner may go on learning after coil_model_create: the model keeps
 * what was learned when it was made. */
static void test_model_is_a_snapshot(void** state) {
  (void)state;
  coil_t* learner = readme_learner(600, COIL_NO_MATCH_NONE, COIL_SCALE_ORDINAL);
  coil_model* model = NULL;
  assert_ok(NULL, coil_model_create(learner, &model));
  uint32_t before = 0, after = 0, held = 0;
  assert_ok(learner, coil_item_count(learner, &before));
  assert_ok(learner, coil_mode_set(learner, COIL_MODE_OBSERVE));
  /* Teach the opposite: turn away from the item. */
  for (int i = 0; i < 600; i++) {
    const double b = kReadmeBearings[(i / 7) % 3];
    assert_ok(learner, coil_channel_push(learner, 0, -b));
    assert_ok(learner, coil_channel_push(learner, 2, b));
    assert_ok(learner, coil_step(learner, 100.0 + i / 10.0, NULL));
  }
  assert_ok(learner, coil_item_count(learner, &after));
  assert_ok(NULL, coil_model_item_count(model, &held));
  assert_int_equal(held, before);
  assert_true(after != before);
  assert_ok(learner, coil_destroy(learner)); /* the model outlives its learner */
  coil_actor* actor = actor_seeded(model, 1);
  double a[2];
  coil_decision d = decision_into(a, 2);
  assert_ok(NULL, coil_actor_channel_push(actor, 2, -1));
  assert_ok(NULL, coil_actor_step(actor, 0.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
  assert_true(a[0] == -1 && a[1] == 0); /* the README's: turn toward it */
  assert_ok(NULL, coil_actor_destroy(actor));
  assert_ok(NULL, coil_model_destroy(model));
}

/* Many actors of one model stepped interleaved decide as each would alone. */
enum { kActors = 16, kRounds = 300 };
static void run_actor(coil_actor* a, uint64_t* states, int round, coil_decision* d) {
  assert_ok(NULL, coil_actor_channel_push(a, 2, bearing_at(states)));
  assert_ok(NULL, coil_actor_step(a, round / 10.0, d));
}

static void test_actors_do_not_interfere(void** state) {
  (void)state;
  coil_t* learner = readme_learner(40, COIL_NO_MATCH_RANDOM, COIL_SCALE_ORDINAL);
  coil_model* model = NULL;
  assert_ok(NULL, coil_model_create(learner, &model));
  static double alone[kActors][kRounds][2];
  static int32_t alone_outcome[kActors][kRounds];
  for (int k = 0; k < kActors; k++) {
    coil_actor* a = actor_seeded(model, (uint64_t)k * 977u);
    uint64_t states = (uint64_t)k;
    for (int r = 0; r < kRounds; r++) {
      coil_decision d = decision_into(alone[k][r], 2);
      run_actor(a, &states, r, &d);
      alone_outcome[k][r] = d.outcome;
    }
    assert_ok(NULL, coil_actor_destroy(a));
  }
  coil_actor* actors[kActors];
  uint64_t states[kActors];
  for (int k = 0; k < kActors; k++) {
    actors[k] = actor_seeded(model, (uint64_t)k * 977u);
    states[k] = (uint64_t)k;
  }
  uint32_t live = 0;
  assert_ok(NULL, coil_model_get_actor_count(model, &live));
  assert_int_equal(live, kActors);
  int differ = 0;
  for (int r = 0; r < kRounds; r++)
    for (int k = 0; k < kActors; k++) {
      double a[2];
      coil_decision d = decision_into(a, 2);
      run_actor(actors[k], &states[k], r, &d);
      assert_int_equal(d.outcome, alone_outcome[k][r]);
      assert_true(a[0] == alone[k][r][0] && a[1] == alone[k][r][1]);
      differ += k > 0 && (a[0] != alone[0][r][0] || a[1] != alone[0][r][1]);
    }
  assert_true(differ > 0); /* the actors' states and seeds do differ */
  for (int k = 0; k < kActors; k++) assert_ok(NULL, coil_actor_destroy(actors[k]));
  assert_ok(NULL, coil_model_destroy(model));
  assert_ok(learner, coil_destroy(learner));
}

/* The model's channels, as the instance's; an actor is a few hundred bytes. */
static void test_model_introspection(void** state) {
  (void)state;
  coil_t* learner = readme_learner(600, COIL_NO_MATCH_NONE, COIL_SCALE_ORDINAL);
  coil_model* model = NULL;
  assert_ok(NULL, coil_model_create(learner, &model));
  uint32_t count = 0, index = 99;
  int32_t kind = -1;
  assert_ok(NULL, coil_model_channel_count(model, &count));
  assert_int_equal(count, 3);
  assert_ok(NULL, coil_model_channel_find(model, "bearing", &index));
  assert_int_equal(index, 2);
  assert_ok(NULL, coil_model_channel_get_kind(model, 0, &kind));
  assert_int_equal(kind, COIL_KIND_ACTION);
  assert_ok(NULL, coil_model_channel_get_kind(model, 2, &kind));
  assert_int_equal(kind, COIL_KIND_PERCEPTION);
  uint64_t bytes = 0;
  assert_ok(NULL, coil_model_get_actor_bytes(model, &bytes));
  assert_true(bytes > 0 && bytes <= 256);
  assert_ok(NULL, coil_model_destroy(model));
  assert_ok(learner, coil_destroy(learner));
}

/* A counting allocator: push and step never call it. */
typedef struct counting {
  unsigned long allocs, frees;
} counting;
static void* count_alloc(void* user, size_t size, size_t align) {
  ((counting*)user)->allocs++;
  void* p = NULL;
  return posix_memalign(&p, align, size) == 0 ? p : NULL;
}
static void count_free(void* user, void* p, size_t size, size_t align) {
  (void)size;
  (void)align;
  ((counting*)user)->frees++;
  free(p);
}

static void test_step_allocates_nothing(void** state) {
  (void)state;
  coil_t* learner = readme_learner(600, COIL_NO_MATCH_RANDOM, COIL_SCALE_NOMINAL);
  coil_model* model = NULL;
  assert_ok(NULL, coil_model_create(learner, &model));
  counting c = {0, 0};
  coil_actor_options o;
  assert_ok(NULL, coil_actor_options_init(&o, sizeof o));
  o.allocator.alloc = count_alloc;
  o.allocator.free = count_free;
  o.allocator.user = &c;
  coil_actor* a = NULL;
  assert_ok(NULL, coil_actor_create(model, &o, &a));
  assert_int_equal(c.allocs, 1);
  uint64_t states = 3;
  for (int r = 0; r < 1000; r++) {
    double act[2];
    coil_decision d = decision_into(act, 2);
    run_actor(a, &states, r, &d);
    assert_ok(NULL, coil_actor_query(a, &kReadmeBearings[r % 4], 1, &d));
  }
  assert_int_equal(c.allocs, 1);
  assert_int_equal(c.frees, 0);
  assert_ok(NULL, coil_actor_destroy(a));
  assert_int_equal(c.frees, 1);
  assert_ok(NULL, coil_model_destroy(model));
  assert_ok(learner, coil_destroy(learner));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_actor_decides_as_the_learner),
      cmocka_unit_test(test_random_draws_follow_the_seed),
      cmocka_unit_test(test_model_is_a_snapshot),
      cmocka_unit_test(test_actors_do_not_interfere),
      cmocka_unit_test(test_model_introspection),
      cmocka_unit_test(test_step_allocates_nothing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
