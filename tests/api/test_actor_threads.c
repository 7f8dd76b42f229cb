/* One model shared by several threads, each stepping its own actors (and
 * making and destroying some) at once: every actor decides as it does
 * alone on one thread.  Run under the sanitizer build; under
 * ThreadSanitizer it also shows the model is only read. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>

#include "actor_support.h"

enum { kThreads = 4, kActorsPerThread = 8, kRounds = 500 };

typedef struct worker {
  const coil_model* model;
  int first;      /* the index of its first actor among all */
  uint64_t* hash; /* one per actor: a hash of its decisions */
  int failed;
} worker;

static uint64_t mix(uint64_t h, const coil_decision* d) {
  uint64_t v = (uint64_t)d->outcome * 31u + d->item_id;
  for (uint32_t k = 0; k < d->action_count; k++) v = v * 7u + (uint64_t)(d->actions[k] + 2);
  return splitmix64(&h) ^ v;
}

/* The decisions of actors first..first+count-1 stepped round-robin. */
static int run_actors(const coil_model* model, int first, int count, uint64_t* hash) {
  coil_actor* actors[kActorsPerThread];
  uint64_t states[kActorsPerThread];
  for (int k = 0; k < count; k++) {
    coil_actor_options o;
    if (coil_actor_options_init(&o, sizeof o) != COIL_OK) return 1;
    o.seed = 1000u + (uint64_t)(first + k);
    if (coil_actor_create(model, &o, &actors[k]) != COIL_OK) return 1;
    states[k] = (uint64_t)(first + k);
    hash[k] = 0;
  }
  for (int r = 0; r < kRounds; r++)
    for (int k = 0; k < count; k++) {
      double a[2];
      coil_decision d = decision_into(a, 2);
      if (coil_actor_channel_push(actors[k], 2, bearing_at(&states[k])) != COIL_OK) return 1;
      if (coil_actor_step(actors[k], r / 10.0, &d) != COIL_OK) return 1;
      hash[k] = mix(hash[k], &d);
      if (r % 100 == 0) { /* a passer-by: made, stepped and destroyed */
        coil_actor* p = NULL;
        if (coil_actor_create(model, NULL, &p) != COIL_OK) return 1;
        if (coil_actor_step(p, 0.0, &d) != COIL_OK || coil_actor_destroy(p) != COIL_OK) return 1;
      }
    }
  for (int k = 0; k < count; k++)
    if (coil_actor_destroy(actors[k]) != COIL_OK) return 1;
  return 0;
}

static void* work(void* arg) {
  worker* w = arg;
  w->failed = run_actors(w->model, w->first, kActorsPerThread, w->hash);
  return NULL;
}

static void test_threads_share_one_model(void** state) {
  (void)state;
  coil_t* learner = readme_learner(40, COIL_NO_MATCH_RANDOM, COIL_SCALE_NOMINAL);
  coil_model* model = NULL;
  assert_ok(NULL, coil_model_create(learner, &model));
  uint64_t alone[kThreads * kActorsPerThread], shared[kThreads * kActorsPerThread];
  for (int t = 0; t < kThreads; t++)
    assert_int_equal(
        run_actors(model, t * kActorsPerThread, kActorsPerThread, alone + t * kActorsPerThread), 0);
  pthread_t threads[kThreads];
  worker workers[kThreads];
  for (int t = 0; t < kThreads; t++) {
    workers[t] = (worker){model, t * kActorsPerThread, shared + t * kActorsPerThread, 0};
    assert_int_equal(pthread_create(&threads[t], NULL, work, &workers[t]), 0);
  }
  for (int t = 0; t < kThreads; t++) {
    assert_int_equal(pthread_join(threads[t], NULL), 0);
    assert_int_equal(workers[t].failed, 0);
  }
  for (int i = 0; i < kThreads * kActorsPerThread; i++) assert_true(alone[i] == shared[i]);
  assert_true(alone[0] != alone[1]);
  uint32_t live = 1;
  assert_ok(NULL, coil_model_get_actor_count(model, &live));
  assert_int_equal(live, 0);
  assert_ok(NULL, coil_model_destroy(model));
  assert_ok(learner, coil_destroy(learner));
}

/* A thread's error sentence is its own. */
static void* fail_on_thread(void* arg) {
  coil_actor_channel_push((coil_actor*)arg, 99, 0);
  return NULL;
}

static void test_errors_stay_on_their_thread(void** state) {
  (void)state;
  coil_t* learner = readme_learner(40, COIL_NO_MATCH_NONE, COIL_SCALE_ORDINAL);
  coil_model* model = NULL;
  assert_ok(NULL, coil_model_create(learner, &model));
  coil_actor* actor = actor_seeded(model, 1);
  assert_fails(NULL, coil_actor_channel_push(actor, 0, 0), COIL_ERR_INVALID_ARGUMENT,
               "action channel");
  pthread_t t;
  assert_int_equal(pthread_create(&t, NULL, fail_on_thread, actor), 0);
  assert_int_equal(pthread_join(t, NULL), 0);
  assert_error_names(NULL, "action channel"); /* not the other thread's "channel is 99" */
  assert_ok(NULL, coil_actor_destroy(actor));
  assert_ok(NULL, coil_model_destroy(model));
  assert_ok(learner, coil_destroy(learner));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_threads_share_one_model),
      cmocka_unit_test(test_errors_stay_on_their_thread),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
