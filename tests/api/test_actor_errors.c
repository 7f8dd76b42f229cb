/* Every error path of shared models and actors, each with its sentence in
 * the calling thread's coil_error_get(NULL); bad input changes neither
 * object. */
#define _POSIX_C_SOURCE 200809L /* posix_memalign */
#include <stdint.h>

#include "actor_support.h"

typedef struct fixture {
  coil_t* learner;
  coil_model* model;
  coil_actor* actor;
} fixture;

static int setup(void** state) {
  static fixture f;
  f.learner = readme_learner(600, COIL_NO_MATCH_NONE, COIL_SCALE_ORDINAL);
  assert_ok(NULL, coil_model_create(f.learner, &f.model));
  f.actor = actor_seeded(f.model, 1);
  *state = &f;
  return 0;
}

static int teardown(void** state) {
  fixture* f = *state;
  assert_ok(NULL, coil_actor_destroy(f->actor));
  assert_ok(NULL, coil_model_destroy(f->model));
  assert_ok(f->learner, coil_destroy(f->learner));
  return 0;
}

static void test_model_null_arguments(void** state) {
  fixture* f = *state;
  coil_model* m = (coil_model*)1;
  uint32_t n = 0;
  int32_t kind = 0;
  uint64_t bytes = 0;
  assert_fails(NULL, coil_model_create(f->learner, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  assert_fails(NULL, coil_model_create(NULL, &m), COIL_ERR_NULL_ARGUMENT, "coil is NULL");
  assert_null(m);
  assert_fails(NULL, coil_model_load(NULL, 10, NULL, &m), COIL_ERR_NULL_ARGUMENT, "data");
  assert_fails(NULL, coil_model_load_file(NULL, NULL, &m), COIL_ERR_NULL_ARGUMENT, "path");
  assert_fails(NULL, coil_model_load_stream(NULL, NULL, NULL, &m), COIL_ERR_NULL_ARGUMENT, "read");
  assert_fails(NULL, coil_model_load_file("x", NULL, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  assert_fails(NULL, coil_model_channel_count(NULL, &n), COIL_ERR_NULL_ARGUMENT, "model");
  assert_fails(NULL, coil_model_channel_count(f->model, NULL), COIL_ERR_NULL_ARGUMENT, "out_count");
  assert_fails(NULL, coil_model_channel_find(f->model, NULL, &n), COIL_ERR_NULL_ARGUMENT, "name");
  assert_fails(NULL, coil_model_channel_find(f->model, "bearing", NULL), COIL_ERR_NULL_ARGUMENT,
               "out_index");
  assert_fails(NULL, coil_model_channel_find(f->model, "nope", &n), COIL_ERR_UNKNOWN_CHANNEL,
               "nope");
  assert_fails(NULL, coil_model_channel_get_kind(f->model, 3, &kind), COIL_ERR_UNKNOWN_CHANNEL,
               "index is 3");
  assert_fails(NULL, coil_model_channel_get_kind(f->model, 0, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_kind");
  const char* name = NULL;
  assert_fails(NULL, coil_model_channel_get_name(f->model, 3, &name), COIL_ERR_UNKNOWN_CHANNEL,
               "index is 3");
  assert_fails(NULL, coil_model_channel_get_name(f->model, 1, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_name");
  assert_ok(NULL, coil_model_channel_get_name(f->model, 1, &name));
  assert_string_equal(name, "motion");
  assert_fails(NULL, coil_model_item_count(f->model, NULL), COIL_ERR_NULL_ARGUMENT, "out_count");
  assert_fails(NULL, coil_model_get_actor_bytes(f->model, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_bytes");
  assert_fails(NULL, coil_model_get_actor_bytes(NULL, &bytes), COIL_ERR_NULL_ARGUMENT, "model");
  assert_fails(NULL, coil_model_get_actor_count(f->model, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_count");
  assert_ok(NULL, coil_model_destroy(NULL));
}

static void test_model_load_refusals(void** state) {
  (void)state;
  coil_model* m = (coil_model*)1;
  const unsigned char junk[64] = {1, 2, 3};
  assert_fails(NULL, coil_model_load(junk, sizeof junk, NULL, &m), COIL_ERR_BAD_MODEL,
               "coil_model_load:");
  assert_null(m);
  assert_fails(NULL, coil_model_load_file("/nonexistent/model.coil", NULL, &m), COIL_ERR_IO,
               "coil_model_load_file: cannot open");
  coil_load_options o;
  assert_ok(NULL, coil_load_options_init(&o, sizeof o));
  o.struct_size = 3;
  assert_fails(NULL, coil_model_load(junk, sizeof junk, &o, &m), COIL_ERR_STRUCT_SIZE,
               "options->struct_size");
}

static void test_model_destroy_with_live_actors(void** state) {
  fixture* f = *state;
  coil_actor* second = actor_seeded(f->model, 2);
  assert_fails(NULL, coil_model_destroy(f->model), COIL_ERR_INVALID_ARGUMENT,
               "still has 2 live actors");
  assert_ok(NULL, coil_actor_destroy(second));
  assert_fails(NULL, coil_model_destroy(f->model), COIL_ERR_INVALID_ARGUMENT,
               "still has 1 live actors");
  /* The model is left as it is: its actor still steps. */
  double a[2];
  coil_decision d = decision_into(a, 2);
  assert_ok(NULL, coil_actor_step(f->actor, 0.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
  assert_ok(NULL, coil_actor_clock_reset(f->actor));
}

static void test_actor_options(void** state) {
  fixture* f = *state;
  coil_actor* a = (coil_actor*)1;
  coil_actor_options o;
  assert_fails(NULL, coil_actor_options_init(NULL, sizeof o), COIL_ERR_NULL_ARGUMENT, "options");
  assert_fails(NULL, coil_actor_options_init(&o, 4), COIL_ERR_STRUCT_SIZE, "struct_size is 4");
  assert_fails(NULL, coil_actor_options_init(&o, COIL_MAX_STRUCT_SIZE + 1), COIL_ERR_STRUCT_SIZE,
               "coil_actor_options");
  assert_ok(NULL, coil_actor_options_init(&o, sizeof o));
  assert_true(o.seed == 0 && o.reserved0 == 0 && o.allocator.alloc == NULL);
  assert_fails(NULL, coil_actor_create(f->model, &o, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  assert_fails(NULL, coil_actor_create(NULL, &o, &a), COIL_ERR_NULL_ARGUMENT, "model is NULL");
  assert_null(a);
  o.struct_size = 8;
  assert_fails(NULL, coil_actor_create(f->model, &o, &a), COIL_ERR_STRUCT_SIZE,
               "options->struct_size");
  o.struct_size = sizeof o;
  o.reserved0 = 5;
  assert_fails(NULL, coil_actor_create(f->model, &o, &a), COIL_ERR_INVALID_ARGUMENT,
               "options->reserved0");
  o.reserved0 = 0;
  o.allocator.free = (void (*)(void*, void*, size_t, size_t))1;
  assert_fails(NULL, coil_actor_create(f->model, &o, &a), COIL_ERR_INVALID_ARGUMENT,
               "options->allocator");
  uint32_t live = 0;
  assert_ok(NULL, coil_model_get_actor_count(f->model, &live));
  assert_int_equal(live, 1); /* the fixture's alone */
  assert_ok(NULL, coil_actor_destroy(NULL));
}

static void test_actor_push(void** state) {
  fixture* f = *state;
  assert_fails(NULL, coil_actor_channel_push(NULL, 2, 0), COIL_ERR_NULL_ARGUMENT, "actor");
  assert_fails(NULL, coil_actor_channel_push(f->actor, 3, 0), COIL_ERR_UNKNOWN_CHANNEL,
               "channel is 3");
  assert_fails(NULL, coil_actor_channel_push(f->actor, 0, 1), COIL_ERR_INVALID_ARGUMENT,
               "action channel");
  assert_fails(NULL, coil_actor_channel_push(f->actor, 2, NAN), COIL_ERR_BAD_VALUE, "bearing");
  assert_fails(NULL, coil_actor_channel_push(f->actor, 2, 0.5), COIL_ERR_BAD_VALUE,
               "not a declared label");
  /* None of them changed the state: still the rest label, bearing 100. */
  double a[2];
  coil_decision d = decision_into(a, 2), q = decision_into(a, 2);
  assert_ok(NULL, coil_actor_step(f->actor, 0.0, &d));
  const double rest = 100;
  double qa[2];
  q = decision_into(qa, 2);
  assert_ok(NULL, coil_actor_query(f->actor, &rest, 1, &q));
  assert_int_equal(d.item_id, q.item_id);
}

static void test_actor_step(void** state) {
  fixture* f = *state;
  double a[2];
  coil_decision d = decision_into(a, 2);
  assert_fails(NULL, coil_actor_step(NULL, 0, &d), COIL_ERR_NULL_ARGUMENT, "actor");
  assert_fails(NULL, coil_actor_step(f->actor, INFINITY, &d), COIL_ERR_TIMESTAMP, "finite");
  assert_ok(NULL, coil_actor_step(f->actor, 1.0, NULL));
  assert_fails(NULL, coil_actor_step(f->actor, 1.0, &d), COIL_ERR_TIMESTAMP,
               "timestamp 1 does not increase");
  assert_fails(NULL, coil_actor_step(f->actor, 0.5, &d), COIL_ERR_TIMESTAMP, "previous step");
  coil_decision bad = decision_into(a, 2);
  bad.struct_size = 4;
  assert_fails(NULL, coil_actor_step(f->actor, 2.0, &bad), COIL_ERR_STRUCT_SIZE,
               "decision->struct_size");
  bad = decision_into(a, 1);
  assert_fails(NULL, coil_actor_step(f->actor, 2.0, &bad), COIL_ERR_BUFFER_TOO_SMALL,
               "decision->actions_capacity");
  bad = decision_into(NULL, 2);
  assert_fails(NULL, coil_actor_step(f->actor, 2.0, &bad), COIL_ERR_NULL_ARGUMENT,
               "decision->actions is NULL");
  /* The refused steps left the clock at 1.0. */
  assert_ok(NULL, coil_actor_step(f->actor, 1.5, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
  assert_fails(NULL, coil_actor_clock_reset(NULL), COIL_ERR_NULL_ARGUMENT, "actor");
  assert_ok(NULL, coil_actor_clock_reset(f->actor));
  assert_ok(NULL, coil_actor_step(f->actor, -5.0, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
}

static void test_actor_query(void** state) {
  fixture* f = *state;
  double a[2];
  const double p[2] = {0, 0};
  coil_decision d = decision_into(a, 2);
  assert_fails(NULL, coil_actor_query(NULL, p, 1, &d), COIL_ERR_NULL_ARGUMENT, "actor");
  assert_fails(NULL, coil_actor_query(f->actor, NULL, 1, &d), COIL_ERR_NULL_ARGUMENT, "perception");
  assert_fails(NULL, coil_actor_query(f->actor, p, 1, NULL), COIL_ERR_NULL_ARGUMENT, "decision");
  assert_fails(NULL, coil_actor_query(f->actor, p, 2, &d), COIL_ERR_WRONG_LENGTH,
               "perception_count is 2");
  const double off = 0.25;
  assert_fails(NULL, coil_actor_query(f->actor, &off, 1, &d), COIL_ERR_BAD_VALUE, "perception[0]");
  d.struct_size = 2;
  assert_fails(NULL, coil_actor_query(f->actor, p, 1, &d), COIL_ERR_STRUCT_SIZE,
               "decision->struct_size");
}

/* An allocator that fails its n-th call. */
typedef struct failing {
  int calls, fail_at, held;
} failing;
static void* f_alloc(void* user, size_t size, size_t align) {
  failing* f = user;
  if (++f->calls == f->fail_at) return NULL;
  void* p = NULL;
  if (posix_memalign(&p, align, size) != 0) return NULL;
  f->held++;
  return p;
}
static void f_free(void* user, void* p, size_t size, size_t align) {
  (void)size;
  (void)align;
  ((failing*)user)->held--;
  free(p);
}
static void* misaligned_alloc(void* user, size_t size, size_t align) {
  (void)align;
  unsigned char* p = malloc(size + 1);
  *(unsigned char**)user = p;
  return p + 1;
}
static void misaligned_free(void* user, void* p, size_t size, size_t align) {
  (void)p;
  (void)size;
  (void)align;
  free(*(unsigned char**)user);
}

static void test_allocation_failure(void** state) {
  (void)state;
  /* The model: from an instance made with a failing allocator. */
  failing fm = {0, 0, 0};
  coil_channel_def ch[3];
  readme_channels(ch, COIL_SCALE_ORDINAL);
  coil_config cfg;
  assert_ok(NULL, coil_config_init(&cfg, sizeof cfg));
  cfg.allocator.alloc = f_alloc;
  cfg.allocator.free = f_free;
  cfg.allocator.user = &fm;
  coil_t* h = NULL;
  assert_ok(NULL, coil_create(&cfg, ch, 3, &h));
  fm.fail_at = fm.calls + 1;
  coil_model* m = (coil_model*)1;
  assert_fails(NULL, coil_model_create(h, &m), COIL_ERR_OUT_OF_MEMORY, "model's");
  assert_null(m);
  assert_int_equal(fm.held, 1); /* the instance's block alone */
  fm.fail_at = 0;
  assert_ok(NULL, coil_model_create(h, &m));
  assert_int_equal(fm.held, 2);

  /* A load: every allocation point of it fails in turn, cleanly. */
  uint64_t size = 0;
  assert_int_equal(coil_save(h, NULL, 0, &size), COIL_ERR_BUFFER_TOO_SMALL);
  void* bytes = malloc(size);
  assert_ok(h, coil_save(h, bytes, size, &size));
  int failures = 0;
  for (int at = 1;; at++) {
    failing fl = {0, at, 0};
    coil_load_options lo;
    assert_ok(NULL, coil_load_options_init(&lo, sizeof lo));
    lo.allocator.alloc = f_alloc;
    lo.allocator.free = f_free;
    lo.allocator.user = &fl;
    coil_model* lm = NULL;
    coil_status s = coil_model_load(bytes, size, &lo, &lm);
    if (s == COIL_OK) {
      assert_int_equal(fl.held, 1); /* the model alone: the instance it was read into is gone */
      assert_ok(NULL, coil_model_destroy(lm));
      assert_int_equal(fl.held, 0);
      break;
    }
    assert_int_equal(s, COIL_ERR_OUT_OF_MEMORY);
    assert_error_names(NULL, "coil_model_load:");
    assert_null(lm);
    assert_int_equal(fl.held, 0);
    failures++;
  }
  assert_true(failures >= 2); /* at least the instance's block and the model's */
  free(bytes);

  /* The actor: its options' allocator, else the model's. */
  failing fa = {0, 1, 0};
  coil_actor_options o;
  assert_ok(NULL, coil_actor_options_init(&o, sizeof o));
  o.allocator.alloc = f_alloc;
  o.allocator.free = f_free;
  o.allocator.user = &fa;
  coil_actor* a = (coil_actor*)1;
  assert_fails(NULL, coil_actor_create(m, &o, &a), COIL_ERR_OUT_OF_MEMORY, "actor's");
  assert_null(a);
  uint32_t live = 9;
  assert_ok(NULL, coil_model_get_actor_count(m, &live));
  assert_int_equal(live, 0);
  fm.fail_at = fm.calls + 1;
  assert_fails(NULL, coil_actor_create(m, NULL, &a), COIL_ERR_OUT_OF_MEMORY, "actor's");
  fm.fail_at = 0;
  assert_ok(NULL, coil_actor_create(m, NULL, &a));
  assert_int_equal(fm.held, 3);
  assert_ok(NULL, coil_actor_destroy(a));
  unsigned char* raw = NULL;
  o.allocator.alloc = misaligned_alloc;
  o.allocator.free = misaligned_free;
  o.allocator.user = &raw;
  assert_fails(NULL, coil_actor_create(m, &o, &a), COIL_ERR_INVALID_ARGUMENT, "not aligned");
  assert_ok(NULL, coil_model_destroy(m));
  assert_ok(h, coil_destroy(h));
  assert_int_equal(fm.held, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_model_null_arguments, setup, teardown),
      cmocka_unit_test(test_model_load_refusals),
      cmocka_unit_test_setup_teardown(test_model_destroy_with_live_actors, setup, teardown),
      cmocka_unit_test_setup_teardown(test_actor_options, setup, teardown),
      cmocka_unit_test_setup_teardown(test_actor_push, setup, teardown),
      cmocka_unit_test_setup_teardown(test_actor_step, setup, teardown),
      cmocka_unit_test_setup_teardown(test_actor_query, setup, teardown),
      cmocka_unit_test(test_allocation_failure),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
