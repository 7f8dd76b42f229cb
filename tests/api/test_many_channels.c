/* Issue 7: the learner on a real bot's perception — many channels,
 * irrelevant channels, long events.  Through the public API only; no
 * timing assertions (tests/bench/bench_channels.cpp measures the costs).
 *
 * 1. Many channels.  One action channel, rotation {-1, 0, 1}, and 1, 8, 16,
 *    32 or 63 perception channels (default config): "target" {0 none,
 *    1 left, 2 right} (nominal), which the expert turns toward after a
 *    0.1-0.2 s reaction, and binary channels p1.. {0, 1}, of which three
 *    change every 0.3-1 s and the rest now and then (one of them flips
 *    about every 5 s).  60 s of demonstration, then act mode (every
 *    decision checked: outcome, item, labels, REPEATED exactly when the
 *    state did not change, the same answer as coil_query), queries (a
 *    target on a side must be answered by turning toward it, with the
 *    binary channels as they are and all at 0), and
 *    coil_policy_get (every row checked against coil_query) when it has at most
 *    4096 rows.  The counters must agree (ticks, decisions, A-events,
 *    AP-events, candidates and items made, the single allocation of
 *    coil_memory_estimate bytes and none in a tick), and no item may report
 *    a NaN or infinite radius, I or mean.
 * 2. The same sizes where every channel (the action, the target and every
 *    binary channel) changes on the same tick, every 0.3 s, for 40 s.
 * 3. A long P-event: ten minutes at 10 Hz in which the event-role channel
 *    never changes while a segment-role bearing changes every 0.5-0.7 s and
 *    the expert acts on the bearing.  Candidates must still be made in the
 *    last two minutes (at least a quarter as many as in the first two), and
 *    the policy must answer each bearing as the expert does.
 * 4. Labels of unusual scales: {0, 10, 20} (metres), {-1e308, 0, 1e308} and
 *    {1e-300, 2e-300}, each beside a -1/0/1 channel; the expert depends on
 *    one of the two (both ways round).  Every combination of the two
 *    channels must be answered as the expert does, and no item may report
 *    a non-finite radius, I or mean. */
#include "api_support.h"

/* ------------------------------------------------------------------ */
/* Shared helpers.                                                     */
/* ------------------------------------------------------------------ */

/* Counts the allocator's calls and the size asked for. */
typedef struct counting_allocator {
  uint32_t allocs, frees;
  size_t last_size;
} counting_allocator;

/* Plain C99: over-allocate, align by hand, keep the malloc'd pointer just
 * before the block. */
static void* counting_alloc(void* user, size_t size, size_t align) {
  counting_allocator* c = (counting_allocator*)user;
  unsigned char* raw;
  uintptr_t at;
  if (align < sizeof(void*)) align = sizeof(void*);
  raw = (unsigned char*)malloc(size + align + sizeof(void*));
  if (raw == NULL) return NULL;
  at = ((uintptr_t)(raw + sizeof(void*)) + align - 1) & ~(uintptr_t)(align - 1);
  memcpy((unsigned char*)at - sizeof(void*), &raw, sizeof raw);
  ++c->allocs;
  c->last_size = size;
  return (void*)at;
}

static void counting_free(void* user, void* p, size_t size, size_t align) {
  counting_allocator* c = (counting_allocator*)user;
  void* raw;
  (void)size;
  (void)align;
  ++c->frees;
  if (p == NULL) return;
  memcpy(&raw, (unsigned char*)p - sizeof(void*), sizeof raw);
  free(raw);
}

/* Every item: finite radii and I (I > 0), spans inside the declared
 * channels (A-span on action channels, P-span on perception channels, both
 * non-empty), a finite mean within the declared labels on every spanned
 * channel and NaN elsewhere. */
static void assert_items_well_formed(const coil_t* h, const coil_channel_def* ch,
                                     uint32_t channels) {
  uint32_t n = 0;
  double means[64];
  uint64_t action_bits = 0, perception_bits = 0;
  for (uint32_t c = 0; c < channels; ++c) {
    if (ch[c].kind == COIL_KIND_ACTION)
      action_bits |= (uint64_t)1 << c;
    else
      perception_bits |= (uint64_t)1 << c;
  }
  assert_ok(h, coil_item_count(h, &n));
  for (uint32_t i = 0; i < n; ++i) {
    coil_item_info it = item_info_into(means, 64);
    assert_ok(h, coil_item_get(h, i, &it));
    assert_int_equal(it.prototype_count, channels);
    assert_true(it.kind == COIL_ITEM_MOTIVATION || it.kind == COIL_ITEM_EXPECTATION);
    assert_true(it.support >= 1);
    if (!isfinite(it.radius_a) || !isfinite(it.radius_p) || !isfinite(it.mutual_information)) {
      print_error("item %u (id %u): r_a = %g, r_p = %g, I = %g\n", i, it.id, it.radius_a,
                  it.radius_p, it.mutual_information);
      fail();
    }
    assert_true(it.radius_a >= 0.0 && it.radius_p >= 0.0);
    assert_true(it.mutual_information > 0.0);
    assert_true(it.a_span != 0 && (it.a_span & ~action_bits) == 0);
    assert_true(it.p_span != 0 && (it.p_span & ~perception_bits) == 0);
    for (uint32_t c = 0; c < channels; ++c) {
      const int in = (int)(((it.a_span | it.p_span) >> c) & 1);
      double lo = ch[c].labels[0], hi = ch[c].labels[0];
      for (uint32_t l = 1; l < ch[c].label_count; ++l) {
        if (ch[c].labels[l] < lo) lo = ch[c].labels[l];
        if (ch[c].labels[l] > hi) hi = ch[c].labels[l];
      }
      if (in && (!isfinite(means[c]) || means[c] < lo || means[c] > hi)) {
        print_error("item %u (id %u): mean %g on spanned channel %u (%s), labels %g..%g\n", i,
                    it.id, means[c], c, ch[c].name, lo, hi);
        fail();
      }
      if (!in) assert_true(isnan(means[c]));
    }
  }
}

/* A decision is well formed: a known outcome, one label per action channel
 * and only declared labels; an item exactly when one matched (with its I
 * finite and positive); the rest labels when nothing matched. */
static void assert_decision_well_formed(const coil_decision* d, const coil_channel_def* ch,
                                        uint32_t channels, uint32_t action_count) {
  assert_int_equal(d->action_count, action_count);
  assert_true(d->outcome == COIL_OUTCOME_MATCHED || d->outcome == COIL_OUTCOME_REPEATED ||
              d->outcome == COIL_OUTCOME_TREE || d->outcome == COIL_OUTCOME_NO_MATCH);
  assert_true(isfinite(d->mutual_information));
  if (d->outcome == COIL_OUTCOME_MATCHED) {
    assert_true(d->item_id != COIL_NO_ITEM);
    assert_true(d->item_kind == COIL_ITEM_MOTIVATION || d->item_kind == COIL_ITEM_EXPECTATION);
    assert_true(d->mutual_information > 0.0);
  }
  if (d->outcome == COIL_OUTCOME_NO_MATCH || d->outcome == COIL_OUTCOME_TREE) {
    assert_int_equal(d->item_id, COIL_NO_ITEM);
    assert_int_equal(d->item_kind, COIL_ITEM_NONE);
  }
  /* The tree (the default for a state no item matches) names its leaf. */
  if (d->outcome == COIL_OUTCOME_TREE) assert_true(d->tree_leaf > 0);
  for (uint32_t c = 0, a = 0; c < channels; ++c) {
    int found = 0;
    if (ch[c].kind != COIL_KIND_ACTION) continue;
    for (uint32_t l = 0; l < ch[c].label_count; ++l) found |= ch[c].labels[l] == d->actions[a];
    assert_true(found);
    if (d->outcome == COIL_OUTCOME_NO_MATCH) assert_true(d->actions[a] == ch[c].rest);
    ++a;
  }
}

/* decision_into, with the outputs poisoned so that a field the call leaves
 * unwritten shows. */
static coil_decision poisoned_decision(double* actions, uint32_t capacity) {
  coil_decision d = decision_into(actions, capacity);
  d.item_id = 7777;
  for (uint32_t k = 0; k < capacity; ++k) actions[k] = -99.0;
  return d;
}

/* The whole policy table, each row against coil_query for the same state;
 * rows in odometer order.  `rows` is the expected count. */
static void check_policy(const coil_t* h, const coil_channel_def* ch, uint32_t channels,
                         uint32_t perceptions, uint32_t actions, uint32_t rows) {
  coil_policy_table t;
  double *perception, *choice, *mi;
  int32_t* outcome;
  uint32_t* item;
  uint32_t pidx[64];
  memset(&t, 0, sizeof t);
  t.struct_size = (uint32_t)sizeof t;
  assert_int_equal(coil_policy_get(h, &t), COIL_ERR_BUFFER_TOO_SMALL);
  assert_int_equal(t.row_count, rows);
  assert_int_equal(t.perception_count, perceptions);
  assert_int_equal(t.action_count, actions);
  perception = (double*)calloc((size_t)rows * perceptions, sizeof(double));
  choice = (double*)calloc((size_t)rows * actions, sizeof(double));
  mi = (double*)calloc(rows, sizeof(double));
  outcome = (int32_t*)calloc(rows, sizeof(int32_t));
  item = (uint32_t*)calloc(rows, sizeof(uint32_t));
  assert_true(perception && choice && mi && outcome && item);
  t.row_capacity = rows;
  t.perception = perception;
  t.actions = choice;
  t.mutual_information = mi;
  t.outcome = outcome;
  t.item_id = item;
  assert_ok(h, coil_policy_get(h, &t));
  assert_int_equal(t.row_count, rows);
  for (uint32_t c = 0, k = 0; c < channels; ++c)
    if (ch[c].kind == COIL_KIND_PERCEPTION) pidx[k++] = c;
  for (uint32_t r = 0; r < rows; ++r) {
    double a[64];
    coil_decision d = poisoned_decision(a, 64);
    uint32_t digits = r;
    /* Odometer: the last perception channel varies fastest. */
    for (uint32_t k = perceptions; k-- > 0;) {
      const coil_channel_def* c = &ch[pidx[k]];
      assert_true(perception[(size_t)r * perceptions + k] == c->labels[digits % c->label_count]);
      digits /= c->label_count;
    }
    assert_ok(h, coil_query(h, perception + (size_t)r * perceptions, perceptions, &d));
    assert_decision_well_formed(&d, ch, channels, actions);
    assert_int_equal(outcome[r], d.outcome);
    assert_int_equal(item[r], d.item_id);
    assert_true(mi[r] == d.mutual_information);
    assert_memory_equal(choice + (size_t)r * actions, a, sizeof(double) * actions);
  }
  free(perception);
  free(choice);
  free(mi);
  free(outcome);
  free(item);
}

/* ------------------------------------------------------------------ */
/* 1-2. Many perception channels.                                      */
/* ------------------------------------------------------------------ */

enum { MC_MAX_PERCEPTIONS = 63, MC_BUSY = 3 };
static const double kTarget3[] = {0, 1, 2}; /* none, left, right */
static const double kBinary[] = {0, 1};

typedef struct many {
  uint32_t perceptions, channels;
  coil_channel_def ch[64];
  char names[64][16];
  uint32_t value[64]; /* label index per channel (index 0: the action) */
  counting_allocator counter;
  coil_t* h;
  uint64_t ticks;
} many;

static double target_rotation(uint32_t target) {
  return target == 1 ? -1.0 : target == 2 ? 1.0 : 0.0;
}

static void many_create(many* m, uint32_t perceptions) {
  coil_config cfg;
  uint64_t estimate = 0;
  memset(m, 0, sizeof *m);
  m->perceptions = perceptions;
  m->channels = perceptions + 1;
  m->ch[0] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  m->ch[1] = channel_def(COIL_KIND_PERCEPTION, "target", kTarget3, 3, 0.0);
  m->ch[1].scale = COIL_SCALE_NOMINAL;
  for (uint32_t c = 2; c < m->channels; ++c) {
    snprintf(m->names[c], sizeof m->names[c], "p%u", (unsigned)((c - 1) % 100u));
    m->ch[c] = channel_def(COIL_KIND_PERCEPTION, m->names[c], kBinary, 2, 0.0);
  }
  assert_ok(NULL, coil_config_init(&cfg, (uint32_t)sizeof cfg));
  cfg.allocator.alloc = counting_alloc;
  cfg.allocator.free = counting_free;
  cfg.allocator.user = &m->counter;
  assert_ok(NULL, coil_memory_estimate(&cfg, m->ch, m->channels, &estimate));
  assert_true(estimate > 0);
  assert_ok(NULL, coil_create(&cfg, m->ch, m->channels, &m->h));
  assert_non_null(m->h);
  /* The one allocation, of the estimated size. */
  assert_int_equal(m->counter.allocs, 1);
  assert_true((uint64_t)m->counter.last_size == estimate);
}

static void many_push_all(many* m) {
  for (uint32_t c = 0; c < m->channels; ++c)
    assert_ok(m->h, coil_channel_push(m->h, c, m->ch[c].labels[m->value[c]]));
}

static void many_step(many* m, coil_decision* d) {
  assert_ok(m->h, coil_step(m->h, (double)m->ticks / 10.0, d));
  ++m->ticks;
}

/* The typical demonstration: the target changes every 0.5-2 s, the expert
 * turns toward it after 0.1-0.2 s; MC_BUSY binary channels change every
 * 0.3-1 s, and about every 5 s one of the others flips. */
static void many_demonstrate(many* m, uint64_t seed, double seconds) {
  uint64_t rng = seed, target_until = 5, acts_from = 0, busy_until[MC_BUSY];
  const uint64_t end = m->ticks + (uint64_t)(seconds * 10.0);
  const uint32_t first_quiet = 2 + MC_BUSY;
  for (uint32_t b = 0; b < MC_BUSY; ++b) busy_until[b] = uniform(&rng, 3, 10);
  for (; m->ticks < end;) {
    const uint64_t k = m->ticks;
    if (k >= target_until) {
      m->value[1] = other_label(&rng, m->value[1], 3);
      target_until = k + uniform(&rng, 5, 20);
      acts_from = k + uniform(&rng, 1, 2);
    }
    for (uint32_t b = 0; b < MC_BUSY && 2 + b < m->channels; ++b)
      if (k >= busy_until[b]) {
        m->value[2 + b] ^= 1u;
        busy_until[b] = k + uniform(&rng, 3, 10);
      }
    if (m->channels > first_quiet && uniform(&rng, 0, 49) == 0)
      m->value[uniform(&rng, first_quiet, m->channels - 1)] ^= 1u;
    m->value[0] = k >= acts_from ? (uint32_t)(target_rotation(m->value[1]) + 1.0) : 1u;
    many_push_all(m);
    many_step(m, NULL);
  }
}

/* Every channel changes on the same tick, every 0.3 s: the target cycles
 * left, right, none; the expert turns with it at once; every binary channel
 * flips. */
static void many_demonstrate_all_at_once(many* m, double seconds) {
  const uint64_t end = m->ticks + (uint64_t)(seconds * 10.0);
  uint32_t phase = 0;
  for (; m->ticks < end;) {
    if (m->ticks % 3 == 0) {
      m->value[1] = phase % 3 == 0 ? 1u : phase % 3 == 1 ? 2u : 0u;
      m->value[0] = (uint32_t)(target_rotation(m->value[1]) + 1.0);
      for (uint32_t c = 2; c < m->channels; ++c) m->value[c] ^= 1u;
      ++phase;
    }
    many_push_all(m);
    many_step(m, NULL);
  }
}

/* Act mode for `ticks` ticks: every 5 ticks the target and one binary
 * channel change.  Each decision is checked, and compared with coil_query
 * for the same state. */
static void many_act(many* m, uint64_t seed, uint32_t ticks) {
  uint64_t rng = seed;
  double last = 0.0;
  const coil_stats before = stats_of(m->h);
  uint32_t matched = 0, repeated = 0, no_match = 0, tree = 0;
  assert_ok(m->h, coil_mode_set(m->h, COIL_MODE_ACT));
  for (uint32_t k = 0; k < ticks; ++k) {
    double a[1], qa[1], p[MC_MAX_PERCEPTIONS];
    coil_decision d = poisoned_decision(a, 1), q = poisoned_decision(qa, 1);
    const int changes = k % 5 == 0;
    if (changes) {
      m->value[1] = other_label(&rng, m->value[1], 3);
      if (m->channels > 2) m->value[uniform(&rng, 2, m->channels - 1)] ^= 1u;
      for (uint32_t c = 1; c < m->channels; ++c)
        assert_ok(m->h, coil_channel_push(m->h, c, m->ch[c].labels[m->value[c]]));
    }
    many_step(m, &d);
    assert_decision_well_formed(&d, m->ch, m->channels, 1);
    if (!changes) {
      assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
      assert_true(a[0] == last);
      ++repeated;
      continue;
    }
    assert_true(d.outcome != COIL_OUTCOME_REPEATED);
    matched += d.outcome == COIL_OUTCOME_MATCHED;
    no_match += d.outcome == COIL_OUTCOME_NO_MATCH;
    tree += d.outcome == COIL_OUTCOME_TREE;
    for (uint32_t c = 1; c < m->channels; ++c) p[c - 1] = m->ch[c].labels[m->value[c]];
    assert_ok(m->h, coil_query(m->h, p, m->perceptions, &q));
    assert_int_equal(q.outcome, d.outcome);
    assert_int_equal(q.item_id, d.item_id);
    assert_true(qa[0] == a[0]);
    last = a[0];
  }
  {
    const coil_stats after = stats_of(m->h);
    assert_true(after.decisions == before.decisions + ticks);
    assert_true(after.ticks == before.ticks + ticks);
  }
  printf("    act mode, %u ticks: %u matched, %u by the tree, %u no match, %u repeated\n", ticks,
         matched, tree, no_match, repeated);
}

static void many_check_and_destroy(many* m, uint64_t observed, const char* title) {
  const coil_stats st = stats_of(m->h);
  uint32_t items = 0;
  uint64_t rows = 3;
  assert_ok(m->h, coil_item_count(m->h, &items));
  printf(
      "  %s, %u perception channels: %llu ticks, %llu A-events, %llu P-events, %llu "
      "AP-events, %llu candidates, %llu MI runs, %u items (%llu made), %llu subevents "
      "dropped, %llu pairs dropped, %.1f KiB\n",
      title, m->perceptions, (unsigned long long)st.ticks, (unsigned long long)st.a_events,
      (unsigned long long)st.p_events, (unsigned long long)st.ap_events,
      (unsigned long long)st.candidates, (unsigned long long)st.mi_runs, items,
      (unsigned long long)st.items, (unsigned long long)st.subevents_dropped,
      (unsigned long long)st.pairs_dropped, (double)st.arena_bytes / 1024.0);
  /* Counters that must agree with what was fed. */
  assert_true(st.ticks == observed);
  assert_true(st.a_events > 0);
  assert_true(st.p_events > 0);
  assert_true(st.ap_events >= st.a_events); /* an A-event overlaps at least one P-event */
  assert_true(st.a_events_cut <= st.a_events);
  assert_true(st.candidates > 0);
  assert_true(st.candidates_evicted <= st.candidates);
  assert_true(st.mi_runs > 0);
  assert_true(st.items > 0);
  assert_true(items > 0 && items <= st.items);
  assert_true(st.arena_bytes_in_use <= st.arena_bytes);
  assert_true(st.arena_high_water <= st.arena_bytes);
  assert_true(st.allocator_calls == 1);
  assert_int_equal(m->counter.allocs, 1); /* a tick never allocates */
  assert_true((uint64_t)m->counter.last_size == st.arena_bytes);
  assert_items_well_formed(m->h, m->ch, m->channels);

  many_act(m, observed, 50);

  /* Queries: each target label with the binary channels as they are and
   * all at 0.  A target on a side must be answered by turning toward it
   * (the binary channels never mattered to the expert). */
  {
    uint32_t right = 0;
    for (uint32_t t = 0; t < 3; ++t) {
      for (int zero = 0; zero < 2; ++zero) {
        double a[1], b[1], p[MC_MAX_PERCEPTIONS];
        coil_decision d = poisoned_decision(a, 1), e = poisoned_decision(b, 1);
        p[0] = kTarget3[t];
        for (uint32_t c = 2; c < m->channels; ++c) p[c - 1] = zero ? 0.0 : kBinary[m->value[c]];
        assert_ok(m->h, coil_query(m->h, p, m->perceptions, &d));
        assert_decision_well_formed(&d, m->ch, m->channels, 1);
        assert_true(d.outcome != COIL_OUTCOME_REPEATED);
        assert_ok(m->h, coil_query(m->h, p, m->perceptions, &e)); /* no side effect */
        assert_int_equal(e.outcome, d.outcome);
        assert_int_equal(e.item_id, d.item_id);
        assert_true(a[0] == b[0]);
        if (t == 0) continue;
        if (a[0] == target_rotation(t))
          ++right;
        else
          printf("    wrong: target %s, binary channels %s -> rotation %g (outcome %d, item %d)\n",
                 t == 1 ? "left" : "right", zero ? "at 0" : "as they are", a[0], (int)d.outcome,
                 d.item_id);
      }
    }
    printf("    target on a side answered by turning toward it: %u/4\n", right);
    assert_int_equal(right, 4);
  }
  /* A query of the wrong length is refused. */
  {
    double a[1], p[64] = {0};
    coil_decision d = poisoned_decision(a, 1);
    assert_int_equal(coil_query(m->h, p, m->perceptions + 1, &d), COIL_ERR_WRONG_LENGTH);
  }

  /* The policy: whole when small, else at least its size (or a refusal). */
  /* 3 x 2^(n-1) rows; counting stops once past 2^32. */
  for (uint32_t c = 2; c < m->channels && rows <= 0xFFFFFFFFull; ++c) rows *= 2;
  if (rows <= 4096) {
    check_policy(m->h, m->ch, m->channels, m->perceptions, 1, (uint32_t)rows);
  } else {
    coil_policy_table t;
    coil_status s;
    memset(&t, 0, sizeof t);
    t.struct_size = (uint32_t)sizeof t;
    s = coil_policy_get(m->h, &t);
    assert_true(s != COIL_OK);
    /* BUFFER_TOO_SMALL must say how many rows are needed, so it cannot be
     * the answer when that number does not fit row_count. */
    if (s == COIL_ERR_BUFFER_TOO_SMALL) assert_true((uint64_t)t.row_count == rows);
  }
  assert_ok(m->h, coil_destroy(m->h));
  assert_int_equal(m->counter.frees, 1);
  fflush(stdout);
}

static void many_channels(uint32_t perceptions) {
  many m;
  many_create(&m, perceptions);
  many_demonstrate(&m, 17 + perceptions, 60.0);
  many_check_and_destroy(&m, 600, "typical");
}

static void many_all_at_once(uint32_t perceptions) {
  many m;
  many_create(&m, perceptions);
  many_demonstrate_all_at_once(&m, 40.0);
  many_check_and_destroy(&m, 400, "all at once");
}

static void test_perceptions_1(void** state) {
  (void)state;
  many_channels(1);
}
static void test_perceptions_8(void** state) {
  (void)state;
  many_channels(8);
}
static void test_perceptions_16(void** state) {
  (void)state;
  many_channels(16);
}
static void test_perceptions_32(void** state) {
  (void)state;
  many_channels(32);
}
static void test_perceptions_63(void** state) {
  (void)state;
  many_channels(63);
}
static void test_all_change_at_once_1(void** state) {
  (void)state;
  many_all_at_once(1);
}
static void test_all_change_at_once_8(void** state) {
  (void)state;
  many_all_at_once(8);
}
static void test_all_change_at_once_16(void** state) {
  (void)state;
  many_all_at_once(16);
}
static void test_all_change_at_once_32(void** state) {
  (void)state;
  many_all_at_once(32);
}
static void test_all_change_at_once_63(void** state) {
  (void)state;
  many_all_at_once(63);
}

/* ------------------------------------------------------------------ */
/* 3. A long P-event.                                                  */
/* ------------------------------------------------------------------ */

enum { LP_ROT = 0, LP_FIRE = 1, LP_ROOM = 2, LP_BEARING = 3, LP_CHANNELS = 4 };
static const double kBearing3[] = {-1, 0, 1}; /* left, ahead, right */

/* The expert's answer to a bearing: {rotation, fire}. */
static void expert_bearing(uint32_t b, double out[2]) {
  out[0] = b == 0 ? -1.0 : b == 2 ? 1.0 : 0.0;
  out[1] = b == 1 ? 1.0 : 0.0;
}

static void test_long_p_event(void** state) {
  coil_channel_def ch[LP_CHANNELS];
  coil_t* h = NULL;
  uint64_t rng = 7, next = 5, acts_from = 0;
  uint32_t bearing = 1;
  coil_stats at2, at8, at10;
  const uint64_t ticks = 6000; /* 10 minutes at 10 Hz */
  (void)state;
  ch[LP_ROT] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[LP_FIRE] = channel_def(COIL_KIND_ACTION, "fire", kFiring, 2, 0.0);
  ch[LP_ROOM] = channel_def(COIL_KIND_PERCEPTION, "room", kBinary, 2, 0.0);
  ch[LP_ROOM].scale = COIL_SCALE_NOMINAL;
  ch[LP_BEARING] = channel_def(COIL_KIND_PERCEPTION, "bearing", kBearing3, 3, 0.0);
  ch[LP_BEARING].scale = COIL_SCALE_NOMINAL;
  ch[LP_BEARING].role = COIL_ROLE_SEGMENT;
  assert_ok(NULL, coil_create(NULL, ch, LP_CHANNELS, &h));
  memset(&at2, 0, sizeof at2);
  at8 = at2;
  for (uint64_t k = 0; k < ticks; ++k) {
    double a[2] = {0.0, 0.0};
    if (k >= next) {
      bearing = other_label(&rng, bearing, 3);
      next = k + uniform(&rng, 5, 7);
      acts_from = k + 1;
    }
    if (k >= acts_from) expert_bearing(bearing, a);
    assert_ok(h, coil_channel_push(h, LP_ROT, a[0]));
    assert_ok(h, coil_channel_push(h, LP_FIRE, a[1]));
    assert_ok(h, coil_channel_push(h, LP_BEARING, kBearing3[bearing]));
    assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
    if (k + 1 == 1200) at2 = stats_of(h);
    if (k + 1 == 4800) at8 = stats_of(h);
  }
  at10 = stats_of(h);
  printf(
      "long P-event: candidates after 2 min %llu, 8 min %llu, 10 min %llu; %llu P-events, "
      "%llu A-events (%llu cut), %llu items, %llu subevents dropped, %llu timeline records "
      "dropped\n",
      (unsigned long long)at2.candidates, (unsigned long long)at8.candidates,
      (unsigned long long)at10.candidates, (unsigned long long)at10.p_events,
      (unsigned long long)at10.a_events, (unsigned long long)at10.a_events_cut,
      (unsigned long long)at10.items, (unsigned long long)at10.subevents_dropped,
      (unsigned long long)at10.timeline_evicted);
  assert_true(at10.ticks == ticks);
  assert_true(at10.a_events > 0);
  assert_true(at2.candidates > 0);
  /* Still learning at the end: the last two minutes make candidates, at
   * least a quarter as many as the first two. */
  assert_true(at10.candidates > at8.candidates);
  assert_true(4 * (at10.candidates - at8.candidates) >= at2.candidates);
  assert_items_well_formed(h, ch, LP_CHANNELS);

  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  print_items(h, "long P-event");
  for (uint32_t b = 0; b < 3; ++b) {
    const double p[2] = {0.0, kBearing3[b]};
    double a[2], want[2];
    coil_decision d = poisoned_decision(a, 2);
    assert_ok(h, coil_query(h, p, 2, &d));
    assert_decision_well_formed(&d, ch, LP_CHANNELS, 2);
    expert_bearing(b, want);
    printf("  bearing %2g -> rotation %2g fire %g (outcome %d, item %d, I = %.4f)\n", p[1], a[0],
           a[1], (int)d.outcome, d.item_id, d.mutual_information);
    assert_int_equal(d.outcome, COIL_OUTCOME_MATCHED);
    assert_true(a[0] == want[0] && a[1] == want[1]);
  }
  check_policy(h, ch, LP_CHANNELS, 2, 2, 6);
  assert_ok(h, coil_destroy(h));
}

/* ------------------------------------------------------------------ */
/* 4. Labels of unusual scales.                                        */
/* ------------------------------------------------------------------ */

enum { US_ROT = 0, US_FIRE = 1, US_ODD = 2, US_TRI = 3, US_CHANNELS = 4 };
static const double kMetres[] = {0, 10, 20};
static const double kHuge[] = {-1e308, 0, 1e308};
static const double kTiny[] = {1e-300, 2e-300};

/* The expert's answer to label `i` of a channel of `count` labels: the
 * first turns anticlockwise, the last clockwise, a middle one fires. */
static void expert_label(uint32_t i, uint32_t count, double out[2]) {
  out[0] = i == 0 ? -1.0 : i == count - 1 ? 1.0 : 0.0;
  out[1] = i != 0 && i != count - 1 ? 1.0 : 0.0;
}

/* `odd` beside tri {-1, 0, 1} (both ordinal, event role); the expert acts
 * on channel `relevant` (US_ODD or US_TRI) after 0.1-0.2 s; the relevant
 * channel holds 0.5-2 s, the other 0.5-3 s, independently.  90 s. */
static void unusual(const double* odd, uint32_t odd_count, double odd_rest, uint32_t relevant,
                    const char* title) {
  coil_channel_def ch[US_CHANNELS];
  coil_t* h = NULL;
  uint64_t rng = 99, until[US_CHANNELS] = {0, 0, 7, 11}, acts_from = 0;
  uint32_t value[US_CHANNELS] = {0, 0, 0, 1}, right = 0, total = 0;
  ch[US_ROT] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[US_FIRE] = channel_def(COIL_KIND_ACTION, "fire", kFiring, 2, 0.0);
  ch[US_ODD] = channel_def(COIL_KIND_PERCEPTION, "odd", odd, odd_count, odd_rest);
  ch[US_TRI] = channel_def(COIL_KIND_PERCEPTION, "tri", kMoves, 3, 0.0);
  for (uint32_t l = 0; l < odd_count; ++l)
    if (odd[l] == odd_rest) value[US_ODD] = l;
  assert_ok(NULL, coil_create(NULL, ch, US_CHANNELS, &h));
  for (uint64_t k = 0; k < 900; ++k) {
    double a[2] = {0.0, 0.0};
    for (uint32_t c = US_ODD; c <= US_TRI; ++c) {
      if (k < until[c]) continue;
      value[c] = other_label(&rng, value[c], ch[c].label_count);
      until[c] = k + (c == relevant ? uniform(&rng, 5, 20) : uniform(&rng, 5, 30));
      if (c == relevant) acts_from = k + uniform(&rng, 1, 2);
    }
    if (k >= acts_from) expert_label(value[relevant], ch[relevant].label_count, a);
    assert_ok(h, coil_channel_push(h, US_ROT, a[0]));
    assert_ok(h, coil_channel_push(h, US_FIRE, a[1]));
    for (uint32_t c = US_ODD; c <= US_TRI; ++c)
      assert_ok(h, coil_channel_push(h, c, ch[c].labels[value[c]]));
    assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
  }
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_items_well_formed(h, ch, US_CHANNELS);
  for (uint32_t i = 0; i < odd_count; ++i) {
    for (uint32_t j = 0; j < 3; ++j) {
      const double p[2] = {odd[i], kMoves[j]};
      double a[2], want[2];
      coil_decision d = poisoned_decision(a, 2);
      int ok;
      assert_ok(h, coil_query(h, p, 2, &d));
      assert_decision_well_formed(&d, ch, US_CHANNELS, 2);
      expert_label(relevant == US_ODD ? i : j, ch[relevant].label_count, want);
      ok = a[0] == want[0] && a[1] == want[1];
      right += (uint32_t)ok;
      ++total;
      if (!ok)
        printf(
            "  wrong: odd %g, tri %g -> rotation %g fire %g (expected %g %g; outcome %d, "
            "item %d)\n",
            p[0], p[1], a[0], a[1], want[0], want[1], (int)d.outcome, d.item_id);
    }
  }
  {
    uint32_t items = 0;
    assert_ok(h, coil_item_count(h, &items));
    printf("%s: %u items, %u/%u states answered as the expert\n", title, items, right, total);
  }
  fflush(stdout);
  check_policy(h, ch, US_CHANNELS, 2, 2, 3 * odd_count);
  assert_int_equal(right, total);
  assert_ok(h, coil_destroy(h));
}

static void test_metres_relevant(void** state) {
  (void)state;
  unusual(kMetres, 3, 0.0, US_ODD, "metres {0, 10, 20} relevant, tri beside");
}
static void test_metres_beside(void** state) {
  (void)state;
  unusual(kMetres, 3, 0.0, US_TRI, "tri relevant, metres {0, 10, 20} beside");
}
static void test_huge_relevant(void** state) {
  (void)state;
  unusual(kHuge, 3, 0.0, US_ODD, "huge {-1e308, 0, 1e308} relevant, tri beside");
}
static void test_huge_beside(void** state) {
  (void)state;
  unusual(kHuge, 3, 0.0, US_TRI, "tri relevant, huge {-1e308, 0, 1e308} beside");
}
static void test_tiny_relevant(void** state) {
  (void)state;
  unusual(kTiny, 2, 1e-300, US_ODD, "tiny {1e-300, 2e-300} relevant, tri beside");
}
static void test_tiny_beside(void** state) {
  (void)state;
  unusual(kTiny, 2, 1e-300, US_TRI, "tri relevant, tiny {1e-300, 2e-300} beside");
}

/* An argument runs only the tests whose names match it (a CMocka pattern,
 * "*" and "?" allowed), e.g. "*_16". */
int main(int argc, char** argv) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_perceptions_1),         cmocka_unit_test(test_perceptions_8),
      cmocka_unit_test(test_perceptions_16),        cmocka_unit_test(test_perceptions_32),
      cmocka_unit_test(test_perceptions_63),        cmocka_unit_test(test_all_change_at_once_1),
      cmocka_unit_test(test_all_change_at_once_8),  cmocka_unit_test(test_all_change_at_once_16),
      cmocka_unit_test(test_all_change_at_once_32), cmocka_unit_test(test_all_change_at_once_63),
      cmocka_unit_test(test_long_p_event),          cmocka_unit_test(test_metres_relevant),
      cmocka_unit_test(test_metres_beside),         cmocka_unit_test(test_huge_relevant),
      cmocka_unit_test(test_huge_beside),           cmocka_unit_test(test_tiny_relevant),
      cmocka_unit_test(test_tiny_beside),
  };
  if (argc > 1) cmocka_set_test_filter(argv[1]);
  return cmocka_run_group_tests(tests, NULL, NULL);
}
