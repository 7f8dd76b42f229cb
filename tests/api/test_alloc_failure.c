/* The host allocator (config.allocator) through the public API:
 *  - allocation failure injected at every allocation point, SQLite style:
 *    for N = 1, 2, ... the N-th call fails, until coil_create succeeds;
 *    each failure is COIL_ERR_OUT_OF_MEMORY with *out NULL, and nothing
 *    leaks (every block freed once, with the size and align it was given);
 *  - after warm-up, learning (hundreds of ticks, A-events closing, MI
 *    filtering), queries, the policy, item reads and mode switches make no
 *    allocator call at all -- counted by the hook, by coil_stats and, on
 *    glibc without AddressSanitizer, by interposing malloc itself, so that
 *    memory taken behind the hook's back (operator new, std::vector) shows;
 *  - an allocator returning misaligned memory is refused cleanly;
 *  - two instances with their own allocators get their own user pointers. */
#include <stdint.h>

#include "api_support.h"

/* ------------------------------------------------------------------ */
/* malloc interposition (glibc, not under ASan, which owns malloc).    */
/* ------------------------------------------------------------------ */
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define COIL_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define COIL_TEST_ASAN 1
#endif

#if defined(__GLIBC__) && !defined(COIL_TEST_ASAN)
#define COIL_TEST_COUNT_MALLOC 1
extern void* __libc_malloc(size_t size);
extern void* __libc_calloc(size_t n, size_t size);
extern void* __libc_realloc(void* p, size_t size);
extern void* __libc_memalign(size_t align, size_t size);
extern void __libc_free(void* p);

static volatile int g_counting_malloc;
static volatile unsigned long g_malloc_calls;

void* malloc(size_t size) {
  if (g_counting_malloc) g_malloc_calls++;
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  if (g_counting_malloc) g_malloc_calls++;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  if (g_counting_malloc) g_malloc_calls++;
  return __libc_realloc(p, size);
}
void* aligned_alloc(size_t align, size_t size) {
  if (g_counting_malloc) g_malloc_calls++;
  return __libc_memalign(align, size);
}
void* memalign(size_t align, size_t size) {
  if (g_counting_malloc) g_malloc_calls++;
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, size_t align, size_t size) {
  void* p;
  if (g_counting_malloc) g_malloc_calls++;
  p = __libc_memalign(align, size);
  if (p == NULL) return 12; /* ENOMEM */
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
#endif

static void malloc_count_start(void) {
#ifdef COIL_TEST_COUNT_MALLOC
  g_malloc_calls = 0;
  g_counting_malloc = 1;
#endif
}
/* Calls to malloc and friends since malloc_count_start. */
static unsigned long malloc_count_stop(void) {
#ifdef COIL_TEST_COUNT_MALLOC
  g_counting_malloc = 0;
  return g_malloc_calls;
#else
  return 0;
#endif
}

/* ------------------------------------------------------------------ */
/* A counting allocator.                                               */
/* ------------------------------------------------------------------ */

#define MAGIC 0xC011A110u
#define MAX_LIVE 64

typedef struct live_block {
  void* ptr;  /* what alloc returned */
  void* base; /* what it got from the C library */
  size_t size, align;
} live_block;

typedef struct counting {
  uint32_t magic;
  const char* name;
  uint64_t fail_at;   /* the call (1-based) that fails; 0: none */
  size_t misalign;    /* add this to the returned pointer */
  uint64_t calls;     /* alloc calls */
  uint64_t frees;     /* free calls */
  uint64_t failures;  /* NULLs returned */
  size_t outstanding; /* bytes allocated and not freed */
  size_t largest;
  live_block live[MAX_LIVE];
  size_t live_count;
  unsigned errors; /* bad align asked, unknown or mismatched free, wrong user */
} counting;

static counting* counting_of(void* user) {
  counting* c = (counting*)user;
  if (c == NULL || c->magic != MAGIC) {
    print_error("allocator called with a user pointer that is not its own\n");
    return NULL;
  }
  return c;
}

static void* counting_alloc(void* user, size_t size, size_t align) {
  counting* c = counting_of(user);
  void* base;
  if (c == NULL) return NULL;
  c->calls++;
  if (align == 0 || (align & (align - 1)) != 0 || align > 64) {
    print_error("%s: alloc asked for align %zu\n", c->name, align);
    c->errors++;
  }
  if (c->fail_at != 0 && c->calls == c->fail_at) {
    c->failures++;
    return NULL;
  }
  if (c->live_count == MAX_LIVE) return NULL;
  /* 64-aligned (the most alloc may be asked for), then misaligned on request. */
  base = malloc(size + 128);
  if (base == NULL) return NULL;
  c->live[c->live_count].base = base;
  c->live[c->live_count].ptr =
      (unsigned char*)base + ((64 - (uintptr_t)base % 64) % 64) + c->misalign;
  c->live[c->live_count].size = size;
  c->live[c->live_count].align = align;
  c->outstanding += size;
  if (size > c->largest) c->largest = size;
  return c->live[c->live_count++].ptr;
}

static void counting_free(void* user, void* ptr, size_t size, size_t align) {
  counting* c = counting_of(user);
  if (c == NULL) return;
  c->frees++;
  for (size_t i = 0; i < c->live_count; ++i) {
    if (c->live[i].ptr != ptr) continue;
    if (c->live[i].size != size || c->live[i].align != align) {
      print_error("%s: block of %zu bytes (align %zu) freed as %zu bytes (align %zu)\n", c->name,
                  c->live[i].size, c->live[i].align, size, align);
      c->errors++;
    }
    c->outstanding -= c->live[i].size;
    free(c->live[i].base);
    c->live[i] = c->live[--c->live_count];
    return;
  }
  print_error("%s: free of a pointer it never returned (%p)\n", c->name, ptr);
  c->errors++;
}

static void counting_init(counting* c, const char* name) {
  memset(c, 0, sizeof *c);
  c->magic = MAGIC;
  c->name = name;
}

static void config_with(coil_config* config, counting* c) {
  assert_ok(NULL, coil_config_init(config, (uint32_t)sizeof *config));
  config->allocator.alloc = counting_alloc;
  config->allocator.free = counting_free;
  config->allocator.user = c;
}

static void assert_balanced(const counting* c) {
  assert_int_equal(c->errors, 0);
  assert_int_equal(c->outstanding, 0);
  assert_int_equal(c->live_count, 0);
  assert_int_equal(c->calls - c->failures, c->frees);
}

/* ------------------------------------------------------------------ */
/* Failure at every allocation point.                                  */
/* ------------------------------------------------------------------ */

static void inject_failures(coil_channel_def* ch, uint32_t count, coil_config* base) {
  uint64_t n;
  for (n = 1; n < 1000; ++n) {
    counting c;
    coil_config config = *base;
    coil_t* h = (coil_t*)(void*)&c; /* not NULL: a failure must reset it */
    coil_status s;
    counting_init(&c, "failing");
    c.fail_at = n;
    config.allocator.alloc = counting_alloc;
    config.allocator.free = counting_free;
    config.allocator.user = &c;
    s = coil_create(&config, ch, count, &h);
    if (s != COIL_OK) {
      assert_int_equal(s, COIL_ERR_OUT_OF_MEMORY);
      assert_null(h);
      assert_error_names(NULL, "alloc");
      assert_int_equal(c.failures, 1);
      assert_true(c.calls >= n);
      assert_balanced(&c);
      continue;
    }
    /* Created: the allocations before the failing one are all it needed.
     * It works, and gives everything back. */
    assert_non_null(h);
    assert_int_equal(c.failures, 0);
    assert_true(c.calls < n);
    {
      demo_clock clock = demo_start();
      coil_stats st;
      if (count == T1_CHANNELS) demo_run(h, &clock, 11, 20.0);
      st = stats_of(h);
      assert_int_equal(st.allocator_calls, c.calls);
    }
    assert_ok(h, coil_destroy(h));
    assert_balanced(&c);
    printf("  coil_create makes %llu allocation(s); failure injected at each of them\n",
           (unsigned long long)c.calls);
    return;
  }
  fail_msg("coil_create never succeeded");
}

static void test_failure_at_every_allocation(void** state) {
  coil_channel_def t1[T1_CHANNELS], t2[4];
  coil_config config;
  (void)state;
  task1_channels(t1, COIL_SCALE_NOMINAL);
  task2_channels(t2);
  assert_ok(NULL, coil_config_init(&config, (uint32_t)sizeof config));
  inject_failures(t1, T1_CHANNELS, &config);
  inject_failures(t2, 4, &config);
  config.stm_capacity = 5;
  config.mtm_capacity = 2000;
  config.ltm_capacity = 3;
  inject_failures(t1, T1_CHANNELS, &config);
}

/* An allocator that always fails, and one that fails only the first time:
 * the instance made afterwards with the same allocator works. */
static void test_allocator_returns_null(void** state) {
  counting c;
  coil_config config;
  coil_channel_def ch[T1_CHANNELS];
  coil_t* h = (coil_t*)(void*)&c;
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  counting_init(&c, "null");
  config_with(&config, &c);
  c.fail_at = 1;
  assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &h), COIL_ERR_OUT_OF_MEMORY, "alloc");
  assert_null(h);
  assert_balanced(&c);
  assert_ok(NULL, coil_create(&config, ch, T1_CHANNELS, &h));
  assert_ok(h, coil_destroy(h));
  assert_balanced(&c);
  assert_int_equal(c.calls, 2);
}

/* ------------------------------------------------------------------ */
/* No allocation after warm-up.                                        */
/* ------------------------------------------------------------------ */

static void every_read(const coil_t* h) {
  double a[2], p = 0;
  double perception[4], actions[8], mi[4], ru[8], rumi[4], means[3], labels[4];
  int32_t outcome[4], kind, mode;
  uint32_t item[4], ruid[4];
  uint32_t n = 0, index = 0;
  const char* name = NULL;
  coil_policy_table t;
  const double bearings[] = {-1, 0, 1, 100};
  for (int i = 0; i < 4; ++i) (void)query1(h, bearings[i], a);
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  t.row_capacity = 4;
  t.perception = perception;
  t.actions = actions;
  t.outcome = outcome;
  t.item_id = item;
  t.mutual_information = mi;
  t.runner_up_actions = ru;
  t.runner_up_item_id = ruid;
  t.runner_up_mutual_information = rumi;
  assert_ok(h, coil_policy_get(h, &t));
  assert_ok(h, coil_item_count(h, &n));
  for (uint32_t i = 0; i < n; ++i) {
    coil_item_info info = item_info_into(means, 3);
    assert_ok(h, coil_item_get(h, i, &info));
  }
  (void)stats_of(h);
  assert_ok(h, coil_channel_count(h, &n));
  assert_ok(h, coil_channel_find(h, "bearing", &index));
  assert_ok(h, coil_channel_get_kind(h, 0, &kind));
  assert_ok(h, coil_channel_get_label_count(h, 0, &n));
  assert_ok(h, coil_channel_get_name(h, 1, &name));
  assert_ok(h, coil_channel_get_labels(h, 2, labels, 4, &n));
  assert_ok(h, coil_mode_get(h, &mode));
  /* Failures write sentences; that must not allocate either. */
  assert_int_equal(coil_item_get(h, 999, NULL), COIL_ERR_NULL_ARGUMENT);
  assert_int_equal(coil_channel_find(h, "no such channel, with a long name to format", &index),
                   COIL_ERR_UNKNOWN_CHANNEL);
  p = 0.5;
  {
    coil_decision d;
    memset(&d, 0, sizeof d);
    d.struct_size = (uint32_t)sizeof d;
    d.actions = a;
    d.actions_capacity = 2;
    assert_int_equal(coil_query(h, &p, 1, &d), COIL_ERR_BAD_VALUE);
  }
  assert_int_equal(coil_channel_count(NULL, &n), COIL_ERR_NULL_ARGUMENT);
  (void)coil_error_get(h);
  (void)coil_error_get(NULL);
}

static void act_ticks(coil_t* h, demo_clock* clock, int count) {
  const double bearings[] = {100, 1, 0, -1, 0, 100};
  double a[2];
  coil_decision d;
  memset(&d, 0, sizeof d);
  d.struct_size = (uint32_t)sizeof d;
  d.actions = a;
  d.actions_capacity = 2;
  for (int i = 0; i < count; ++i) {
    assert_ok(h, coil_channel_push(h, T1_BEARING, bearings[(i / 3) % 6]));
    assert_ok(h, coil_step(h, demo_now(clock), &d));
    clock->tick++;
  }
}

static void zero_allocations(int32_t no_match_policy, int32_t mi_measure) {
  counting c;
  coil_config config;
  coil_channel_def ch[T1_CHANNELS];
  coil_t* h = NULL;
  demo_clock clock = demo_start();
  coil_stats before, after;
  unsigned long mallocs;
  uint64_t calls;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  counting_init(&c, "counting");
  config_with(&config, &c);
  config.no_match_policy = no_match_policy;
  config.mi_measure = mi_measure;
  config.mtm_capacity = 64; /* so that MTM fills and evicts within the run */
  assert_ok(NULL, coil_create(&config, ch, T1_CHANNELS, &h));
  /* Warm-up: one of everything, outside the count (the first use of the
   * thread's error sentence may make the C library set up TLS). */
  demo_run(h, &clock, 21, 5.0);
  every_read(h);
  calls = c.calls;
  before = stats_of(h);
  assert_int_equal(before.allocator_calls, calls);

  malloc_count_start();
  demo_run(h, &clock, 22, 60.0);
  every_read(h);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  act_ticks(h, &clock, 60);
  every_read(h);
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  demo_run(h, &clock, 23, 30.0);
  /* Leave observe mode in the middle of an A-event: it is closed and filed. */
  demo_hold(h, &clock, 1, 0, 1, 5);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  act_ticks(h, &clock, 30);
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  demo_run(h, &clock, 24, 30.0);
  every_read(h);
  mallocs = malloc_count_stop();

  after = stats_of(h);
  /* The window did real work. */
  assert_true(after.ticks - before.ticks > 1000);
  assert_true(after.a_events - before.a_events > 20);
  assert_true(after.mi_runs - before.mi_runs > 5);
  assert_true(after.candidates - before.candidates > 50);
  assert_true(after.candidates_evicted > 0);
  assert_true(after.decisions - before.decisions >= 90);
  /* And asked nobody for memory. */
  assert_int_equal(c.calls, calls);
  assert_int_equal(after.allocator_calls, before.allocator_calls);
  if (mallocs != 0) {
    print_error("%lu calls to malloc and friends during the window\n", mallocs);
    fail();
  }
  printf(
      "  %llu ticks, %llu A-events, %llu MI runs, %llu decisions: 0 allocator calls, "
      "%s\n",
      (unsigned long long)(after.ticks - before.ticks),
      (unsigned long long)(after.a_events - before.a_events),
      (unsigned long long)(after.mi_runs - before.mi_runs),
      (unsigned long long)(after.decisions - before.decisions),
#ifdef COIL_TEST_COUNT_MALLOC
      "0 malloc calls"
#else
      "malloc not counted (sanitizer build)"
#endif
  );
  assert_ok(h, coil_destroy(h));
  assert_balanced(&c);
}

static void test_no_allocation_after_warm_up(void** state) {
  (void)state;
  zero_allocations(COIL_NO_MATCH_NONE, COIL_MI_BITS);
  zero_allocations(COIL_NO_MATCH_RANDOM, COIL_MI_NORMALISED_MIN);
  zero_allocations(COIL_NO_MATCH_HOLD, COIL_MI_BITS);
  zero_allocations(COIL_NO_MATCH_TREE, COIL_MI_NORMALISED_MIN);
}

/* The library's default allocator: no malloc after coil_create either. */
static void test_default_allocator_no_malloc_after_create(void** state) {
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  demo_clock clock = demo_start();
  unsigned long mallocs;
  coil_stats st;
  (void)state;
  demo_run(h, &clock, 31, 2.0);
  every_read(h);
  malloc_count_start();
  demo_run(h, &clock, 32, 40.0);
  every_read(h);
  mallocs = malloc_count_stop();
  assert_int_equal(mallocs, 0);
  st = stats_of(h);
  assert_int_equal(st.allocator_calls, 1);
  assert_ok(h, coil_destroy(h));
#ifdef COIL_TEST_COUNT_MALLOC
  /* The count sees the library's own calls: coil_create with the default
   * allocator is one. */
  malloc_count_start();
  h = create_task1(NULL, COIL_SCALE_NOMINAL);
  mallocs = malloc_count_stop();
  assert_true(mallocs >= 1);
  assert_ok(h, coil_destroy(h));
#endif
}

/* ------------------------------------------------------------------ */
/* Misaligned memory.                                                  */
/* ------------------------------------------------------------------ */

static void test_misaligned_memory_refused(void** state) {
  const size_t offsets[] = {1, 8, 16, 32, 48};
  coil_channel_def ch[T1_CHANNELS];
  (void)state;
  task1_channels(ch, COIL_SCALE_NOMINAL);
  for (size_t i = 0; i < sizeof offsets / sizeof offsets[0]; ++i) {
    counting c;
    coil_config config;
    coil_t* h = (coil_t*)(void*)&c;
    counting_init(&c, "misaligned");
    c.misalign = offsets[i];
    config_with(&config, &c);
    assert_fails(NULL, coil_create(&config, ch, T1_CHANNELS, &h), COIL_ERR_INVALID_ARGUMENT,
                 "align");
    assert_error_names(NULL, "config->allocator");
    assert_null(h);
    assert_int_equal(c.calls, 1);
    assert_int_equal(c.frees, 1); /* the refused block went back */
    assert_balanced(&c);
  }
}

/* ------------------------------------------------------------------ */
/* Two instances, two allocators.                                      */
/* ------------------------------------------------------------------ */

static void test_two_allocators(void** state) {
  counting ca, cb;
  coil_config config_a, config_b;
  coil_channel_def t1[T1_CHANNELS], t2[4];
  coil_t *a = NULL, *b = NULL;
  demo_clock clock = demo_start();
  uint64_t bytes_a = 0, bytes_b = 0;
  coil_stats st;
  (void)state;
  task1_channels(t1, COIL_SCALE_NOMINAL);
  task2_channels(t2);
  counting_init(&ca, "A");
  counting_init(&cb, "B");
  config_with(&config_a, &ca);
  config_with(&config_b, &cb);
  config_b.stm_capacity = 7;
  assert_ok(NULL, coil_memory_estimate(&config_a, t1, T1_CHANNELS, &bytes_a));
  assert_ok(NULL, coil_memory_estimate(&config_b, t2, 4, &bytes_b));

  assert_ok(NULL, coil_create(&config_a, t1, T1_CHANNELS, &a));
  assert_int_equal(ca.calls, 1);
  assert_int_equal(cb.calls, 0);
  assert_int_equal(ca.outstanding, bytes_a);
  assert_ok(NULL, coil_create(&config_b, t2, 4, &b));
  assert_int_equal(ca.calls, 1);
  assert_int_equal(cb.calls, 1);
  assert_int_equal(cb.outstanding, bytes_b);
  st = stats_of(a);
  assert_int_equal(st.arena_bytes, bytes_a);
  st = stats_of(b);
  assert_int_equal(st.arena_bytes, bytes_b);

  /* Work on A does not touch B's allocator, nor B's on A's. */
  demo_run(a, &clock, 41, 20.0);
  for (int i = 0; i < 50; ++i) {
    assert_ok(b, coil_channel_push(b, 0, (i / 5) % 2 ? 1.0 : 0.0));
    assert_ok(b, coil_channel_push(b, 2, (double)((i / 7) % 3)));
    assert_ok(b, coil_step(b, (double)i, NULL));
  }
  assert_int_equal(ca.calls + cb.calls, 2);

  /* Destroying A returns A's block to A's allocator only. */
  assert_ok(a, coil_destroy(a));
  assert_int_equal(ca.frees, 1);
  assert_int_equal(cb.frees, 0);
  assert_balanced(&ca);
  assert_int_equal(cb.outstanding, bytes_b);
  assert_ok(b, coil_step(b, 1000.0, NULL));
  assert_ok(b, coil_destroy(b));
  assert_int_equal(ca.frees, 1);
  assert_int_equal(cb.frees, 1);
  assert_balanced(&cb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_failure_at_every_allocation),
      cmocka_unit_test(test_allocator_returns_null),
      cmocka_unit_test(test_no_allocation_after_warm_up),
      cmocka_unit_test(test_default_allocator_no_malloc_after_create),
      cmocka_unit_test(test_misaligned_memory_refused),
      cmocka_unit_test(test_two_allocators),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
