/* Issue 7, acceptance: "a scripted expert whose action depends on one of 7
 * perception channels is answered right in >= 95 % of key states under
 * every combination of the other six".
 *
 * Channels (every perception channel nominal, initial value 0):
 *   rotation {-1, 0, 1} rest 0, fire {0, 1} rest 0          (actions)
 *   target {0 none, 1 left, 2 ahead, 3 right}, event role   (the relevant one)
 *   d1..d6 {0, 1, 2}, event role (or segment role, the second test)
 *
 * The world, at 10 Hz (tick k at k / 10 s): the target holds each value for
 * 0.5-3 s and then takes another one; each distractor independently holds a
 * random label for 0.5-3 s.  The expert reacts to the target 0.1-0.2 s after
 * it changes and keeps acting until it changes again:
 *   left -> rotation -1 (turn anticlockwise), right -> rotation 1
 *   (clockwise), ahead -> fire, none -> nothing.
 * The distractors never influence it.  After 120 s of demonstration, every
 * key state of the target (left, ahead, right) under each of the 3^6 = 729
 * combinations of the distractors is queried (2187 queries) and compared
 * with the expert; at least 95 % must be right, for each of three seeds.
 *
 * The third test checks that a wide span still wins where the task needs
 * it (Task 2-like): affiliation {none, friend, enemy} (event role) and
 * bearing {none, left, ahead, right} (segment role) decide together; the
 * expert turns toward a target on either side, fires at an enemy ahead and
 * turns away (clockwise) from a friend ahead, never firing at it.  Two
 * distractors as above.  For (enemy, ahead) the answer must fire and for
 * (friend, ahead) it must not, under each of the 9 distractor combinations
 * (>= 95 %, i.e. all 18 queries), for each of four seeds.
 *
 * The fourth runs the first world again with max_subevents_per_event = 4,
 * where the relevant channel's spans must get the room first (the fair
 * caps of docs/DESIGN.md).
 *
 * Configuration: the defaults (but for the fourth).  The shares are
 * printed. */
#include "api_support.h"

/* ------------------------------------------------------------------ */
/* Held random values.                                                 */
/* ------------------------------------------------------------------ */

/* A value that holds for 0.5-3 s (5-30 ticks), then changes. */
typedef struct held {
  uint32_t value, count;
  uint64_t until;
} held;

static held held_start(uint64_t* s, uint32_t count) {
  held h;
  h.value = 0;
  h.count = count;
  h.until = uniform(s, 5, 30);
  return h;
}

/* 1 if the value changed on tick `k`. */
static int held_tick(held* h, uint64_t k, uint64_t* s) {
  if (k < h->until) return 0;
  h->value = other_label(s, h->value, h->count);
  h->until = k + uniform(s, 5, 30);
  return 1;
}

static coil_channel_def nominal(int32_t kind, const char* name, const double* labels,
                                uint32_t count, int32_t role) {
  coil_channel_def d = channel_def(kind, name, labels, count, labels[0]);
  d.scale = COIL_SCALE_NOMINAL;
  d.role = role;
  return d;
}

static void print_stats(const char* title, const coil_t* h) {
  coil_stats st = stats_of(h);
  uint32_t items = 0;
  assert_ok(h, coil_item_count(h, &items));
  printf(
      "  %s: %llu A-events, %llu P-events, %llu AP-events, %llu candidates (%llu evicted), "
      "%llu MI runs, %u items in LTM (%llu made, %llu merged), %llu subevents dropped, "
      "%llu pairs dropped\n",
      title, (unsigned long long)st.a_events, (unsigned long long)st.p_events,
      (unsigned long long)st.ap_events, (unsigned long long)st.candidates,
      (unsigned long long)st.candidates_evicted, (unsigned long long)st.mi_runs, items,
      (unsigned long long)st.items, (unsigned long long)st.items_merged,
      (unsigned long long)st.subevents_dropped, (unsigned long long)st.pairs_dropped);
}

static const char* const kOutcome[] = {"none", "matched", "repeated", "no match", "random", "held"};

/* ------------------------------------------------------------------ */
/* One relevant channel among seven.                                   */
/* ------------------------------------------------------------------ */

enum { ROT = 0, FIRE = 1, TARGET = 2, DISTRACTORS = 6, REL_CHANNELS = 3 + DISTRACTORS };
enum { NONE = 0, LEFT = 1, AHEAD = 2, RIGHT = 3 };
#define TIGHT_CAP 4
#define TIGHT_CAP_TEXT "4"

static const double kFourLabels[] = {0, 1, 2, 3};
static const double kThreeLabels[] = {0, 1, 2};
static const char* const kTargetName[] = {"none", "left", "ahead", "right"};

/* The expert's answer to target `t`: {rotation, fire}. */
static void expert_target(uint32_t t, double out[2]) {
  out[0] = t == LEFT ? -1.0 : t == RIGHT ? 1.0 : 0.0;
  out[1] = t == AHEAD ? 1.0 : 0.0;
}

static coil_t* create_relevance_with(const coil_config* config, int32_t distractor_role) {
  static const char* const names[DISTRACTORS] = {"d1", "d2", "d3", "d4", "d5", "d6"};
  coil_channel_def ch[REL_CHANNELS];
  coil_t* h = NULL;
  ch[ROT] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[FIRE] = channel_def(COIL_KIND_ACTION, "fire", kFiring, 2, 0.0);
  ch[TARGET] = nominal(COIL_KIND_PERCEPTION, "target", kFourLabels, 4, COIL_ROLE_EVENT);
  for (uint32_t d = 0; d < DISTRACTORS; ++d)
    ch[TARGET + 1 + d] = nominal(COIL_KIND_PERCEPTION, names[d], kThreeLabels, 3, distractor_role);
  assert_ok(NULL, coil_create(config, ch, REL_CHANNELS, &h));
  assert_non_null(h);
  return h;
}

/* `seconds` of demonstration at 10 Hz. */
static void demonstrate_relevance(coil_t* h, uint64_t seed, double seconds) {
  uint64_t rng = seed;
  const uint64_t ticks = (uint64_t)(seconds * 10.0);
  held target = held_start(&rng, 4), d[DISTRACTORS];
  uint64_t acts_from = 0; /* the tick the expert's reaction to the target ends */
  for (uint32_t i = 0; i < DISTRACTORS; ++i) d[i] = held_start(&rng, 3);
  for (uint64_t k = 0; k < ticks; ++k) {
    double a[2] = {0.0, 0.0};
    if (held_tick(&target, k, &rng)) acts_from = k + uniform(&rng, 1, 2);
    for (uint32_t i = 0; i < DISTRACTORS; ++i) (void)held_tick(&d[i], k, &rng);
    if (k >= acts_from) expert_target(target.value, a);
    assert_ok(h, coil_channel_push(h, ROT, a[0]));
    assert_ok(h, coil_channel_push(h, FIRE, a[1]));
    assert_ok(h, coil_channel_push(h, TARGET, kFourLabels[target.value]));
    for (uint32_t i = 0; i < DISTRACTORS; ++i)
      assert_ok(h, coil_channel_push(h, TARGET + 1 + i, kThreeLabels[d[i].value]));
    assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
  }
}

static coil_decision query(const coil_t* h, const double* perception, uint32_t count,
                           double actions[2]) {
  coil_decision dec;
  memset(&dec, 0, sizeof dec);
  dec.struct_size = (uint32_t)sizeof dec;
  dec.actions = actions;
  dec.actions_capacity = 2;
  actions[0] = actions[1] = -9.0;
  assert_ok(h, coil_query(h, perception, count, &dec));
  assert_int_equal(dec.action_count, 2);
  return dec;
}

/* The share of the 3 x 729 key-state queries answered as the expert would,
 * printing a breakdown (and the share of the "none" states answered with
 * no action, which is only reported). */
static double score_relevance(const coil_t* h) {
  const uint32_t combos = 729; /* 3^6 */
  uint32_t right[4] = {0, 0, 0, 0}, outcomes[6] = {0, 0, 0, 0, 0, 0}, shown = 0;
  uint32_t total = 0, total_right = 0;
  for (uint32_t t = NONE; t <= RIGHT; ++t) {
    for (uint32_t c = 0; c < combos; ++c) {
      double p[1 + DISTRACTORS], a[2], want[2];
      coil_decision dec;
      uint32_t digits = c;
      p[0] = kFourLabels[t];
      for (uint32_t i = 0; i < DISTRACTORS; ++i, digits /= 3) p[1 + i] = kThreeLabels[digits % 3];
      dec = query(h, p, 1 + DISTRACTORS, a);
      expert_target(t, want);
      if (a[0] == want[0] && a[1] == want[1]) {
        ++right[t];
      } else if (t != NONE && shown < 5) {
        ++shown;
        printf(
            "    wrong: target %s, d = %g %g %g %g %g %g -> rotation %g fire %g (%s, item %d, "
            "I = %.4f)\n",
            kTargetName[t], p[1], p[2], p[3], p[4], p[5], p[6], a[0], a[1], kOutcome[dec.outcome],
            dec.item_id, dec.mutual_information);
      }
      if (t != NONE) {
        assert_true(dec.outcome >= 0 && dec.outcome <= 5);
        ++outcomes[dec.outcome];
        ++total;
        total_right += a[0] == want[0] && a[1] == want[1];
      }
    }
  }
  printf(
      "    key states right: left %u/729, ahead %u/729, right %u/729 -> %.1f %% "
      "(matched %u, no match %u); none answered with no action: %u/729 (not required)\n",
      right[LEFT], right[AHEAD], right[RIGHT], 100.0 * total_right / total,
      outcomes[COIL_OUTCOME_MATCHED], outcomes[COIL_OUTCOME_NO_MATCH], right[NONE]);
  return (double)total_right / (double)total;
}

static void relevance_with(const coil_config* config, int32_t distractor_role, const char* title) {
  const uint64_t seeds[] = {1, 2, 3};
  double share[3];
  printf("%s: 1 relevant channel of 7, 120 s at 10 Hz per seed\n", title);
  for (int s = 0; s < 3; ++s) {
    coil_t* h = create_relevance_with(config, distractor_role);
    char name[32];
    demonstrate_relevance(h, seeds[s], 120.0);
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    snprintf(name, sizeof name, "seed %d", (int)seeds[s]);
    print_stats(name, h);
    share[s] = score_relevance(h);
    assert_ok(h, coil_destroy(h));
  }
  printf("%s: key states right, seeds 1-3: %.1f %%, %.1f %%, %.1f %% (need >= 95 %% each)\n", title,
         100.0 * share[0], 100.0 * share[1], 100.0 * share[2]);
  fflush(stdout);
  for (int s = 0; s < 3; ++s) assert_true(share[s] >= 0.95);
}

static void relevance(int32_t distractor_role, const char* title) {
  relevance_with(NULL, distractor_role, title);
}

static void test_one_relevant_of_seven_event_distractors(void** state) {
  (void)state;
  relevance(COIL_ROLE_EVENT, "distractors in the event role");
}

/* Fair caps (docs/DESIGN.md): the room of a P-event goes first to the
 * spans over the relevant channels alone.  The same world with
 * max_subevents_per_event = 4: the two distractors collected on trial split
 * every P-segment at their changes and make most of the spans, and while
 * they shared the room with the target's, the target's were dropped with
 * theirs (whole span sizes go, largest first): seeds 1 and 2 then scored
 * 0 % (seed 3 100 %); with the relevant channels first, 100 % each. */
static void test_relevant_spans_first_under_a_tight_cap(void** state) {
  coil_config config;
  (void)state;
  assert_ok(NULL, coil_config_init(&config, sizeof config));
  config.max_subevents_per_event = TIGHT_CAP;
  relevance_with(&config, COIL_ROLE_EVENT, "max_subevents_per_event " TIGHT_CAP_TEXT);
}

static void test_one_relevant_of_seven_segment_distractors(void** state) {
  (void)state;
  relevance(COIL_ROLE_SEGMENT, "distractors in the segment role");
}

/* ------------------------------------------------------------------ */
/* A conjunction that needs the wider span (Task 2-like).              */
/* ------------------------------------------------------------------ */

enum { W_ROT = 0, W_FIRE = 1, W_AFF = 2, W_BEARING = 3, W_D1 = 4, W_D2 = 5, W_CHANNELS = 6 };
enum { AFF_NONE = 0, FRIEND = 1, ENEMY = 2 };

/* The expert's answer to (affiliation, bearing): {rotation, fire}. */
static void expert_task2(uint32_t aff, uint32_t bearing, double out[2]) {
  out[0] = out[1] = 0.0;
  if (aff == AFF_NONE || bearing == NONE) return;
  if (bearing == LEFT) out[0] = -1.0;
  if (bearing == RIGHT) out[0] = 1.0;
  if (bearing == AHEAD && aff == ENEMY) out[1] = 1.0;
  if (bearing == AHEAD && aff == FRIEND) out[0] = 1.0; /* turn away, never fire */
}

static coil_t* create_task2_like(void) {
  coil_channel_def ch[W_CHANNELS];
  coil_t* h = NULL;
  ch[W_ROT] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[W_FIRE] = channel_def(COIL_KIND_ACTION, "fire", kFiring, 2, 0.0);
  ch[W_AFF] = nominal(COIL_KIND_PERCEPTION, "affiliation", kThreeLabels, 3, COIL_ROLE_EVENT);
  ch[W_BEARING] = nominal(COIL_KIND_PERCEPTION, "bearing", kFourLabels, 4, COIL_ROLE_SEGMENT);
  ch[W_D1] = nominal(COIL_KIND_PERCEPTION, "d1", kThreeLabels, 3, COIL_ROLE_EVENT);
  ch[W_D2] = nominal(COIL_KIND_PERCEPTION, "d2", kThreeLabels, 3, COIL_ROLE_EVENT);
  assert_ok(NULL, coil_create(NULL, ch, W_CHANNELS, &h));
  assert_non_null(h);
  return h;
}

/* Episodes: nothing visible 0.5-1.5 s; a friend or an enemy appears on the
 * left, ahead or on the right; a target to the side is turned toward and is
 * ahead after 0.4-1.2 s; an enemy ahead is fired at for 0.5-1.2 s and goes
 * down, a friend ahead is turned away from for 0.5-1.2 s and leaves the
 * view.  The expert reacts 0.1-0.2 s after each change. */
static void demonstrate_task2_like(coil_t* h, uint64_t seed, double seconds) {
  uint64_t rng = seed;
  const uint64_t ticks = (uint64_t)(seconds * 10.0);
  held d1 = held_start(&rng, 3), d2 = held_start(&rng, 3);
  uint32_t aff = AFF_NONE, bearing = NONE;
  uint64_t next = uniform(&rng, 5, 15), acts_from = 0;
  for (uint64_t k = 0; k < ticks; ++k) {
    double a[2] = {0.0, 0.0};
    if (k >= next) {
      if (aff == AFF_NONE) { /* a target appears */
        aff = uniform(&rng, FRIEND, ENEMY);
        bearing = uniform(&rng, LEFT, RIGHT);
        next = k + (bearing == AHEAD ? uniform(&rng, 5, 12) : uniform(&rng, 4, 12));
      } else if (bearing != AHEAD) { /* turned toward it: now ahead */
        bearing = AHEAD;
        next = k + uniform(&rng, 5, 12);
      } else { /* down, or out of view */
        aff = AFF_NONE;
        bearing = NONE;
        next = k + uniform(&rng, 5, 15);
      }
      acts_from = k + uniform(&rng, 1, 2);
    }
    (void)held_tick(&d1, k, &rng);
    (void)held_tick(&d2, k, &rng);
    if (k >= acts_from) expert_task2(aff, bearing, a);
    assert_ok(h, coil_channel_push(h, W_ROT, a[0]));
    assert_ok(h, coil_channel_push(h, W_FIRE, a[1]));
    assert_ok(h, coil_channel_push(h, W_AFF, kThreeLabels[aff]));
    assert_ok(h, coil_channel_push(h, W_BEARING, kFourLabels[bearing]));
    assert_ok(h, coil_channel_push(h, W_D1, kThreeLabels[d1.value]));
    assert_ok(h, coil_channel_push(h, W_D2, kThreeLabels[d2.value]));
    assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
  }
}

static void test_wider_span_wins_where_it_matters(void** state) {
  static const char* const aff_name[] = {"none", "friend", "enemy"};
  const uint64_t seeds[] = {1, 2, 3, 4};
  double share[4];
  (void)state;
  printf("Task 2-like: fire only at (enemy, ahead), two distractors, 120 s per seed\n");
  for (int s = 0; s < 4; ++s) {
    coil_t* h = create_task2_like();
    char name[32];
    uint32_t fire_right = 0, fire_total = 0, turn_right = 0, turn_total = 0;
    demonstrate_task2_like(h, seeds[s], 120.0);
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    snprintf(name, sizeof name, "seed %d", (int)seeds[s]);
    print_stats(name, h);
    for (uint32_t aff = FRIEND; aff <= ENEMY; ++aff) {
      for (uint32_t bearing = LEFT; bearing <= RIGHT; ++bearing) {
        for (uint32_t c = 0; c < 9; ++c) {
          const double p[4] = {kThreeLabels[aff], kFourLabels[bearing], kThreeLabels[c % 3],
                               kThreeLabels[c / 3]};
          double a[2], want[2];
          coil_decision dec = query(h, p, 4, a);
          expert_task2(aff, bearing, want);
          if (bearing == AHEAD) { /* asserted: fire exactly at enemies ahead */
            int ok = a[1] == want[1];
            ++fire_total;
            fire_right += (uint32_t)ok;
            if (!ok)
              printf(
                  "    wrong: %s ahead, d = %g %g -> rotation %g fire %g (%s, item %d, I = "
                  "%.4f)\n",
                  aff_name[aff], p[2], p[3], a[0], a[1], kOutcome[dec.outcome], dec.item_id,
                  dec.mutual_information);
          } else { /* reported: turning toward a target to the side */
            ++turn_total;
            turn_right += a[0] == want[0] && a[1] == want[1];
          }
        }
      }
    }
    share[s] = (double)fire_right / (double)fire_total;
    printf(
        "    fire at (enemy, ahead), not at (friend, ahead): %u/%u; turn toward a target to "
        "the side: %u/%u (reported only)\n",
        fire_right, fire_total, turn_right, turn_total);
    assert_ok(h, coil_destroy(h));
  }
  printf(
      "Task 2-like: fire answered right, seeds 1-4: %.1f %%, %.1f %%, %.1f %%, %.1f %% (need "
      ">= 95 %% each)\n",
      100.0 * share[0], 100.0 * share[1], 100.0 * share[2], 100.0 * share[3]);
  fflush(stdout);
  for (int s = 0; s < 4; ++s) assert_true(share[s] >= 0.95);
}

/* ------------------------------------------------------------------ */
/* Withheld actions: holding fire where the line is blocked.           */
/* ------------------------------------------------------------------ */

/* Channels: rotation {-1, 0, 1} and fire {0, 1} (actions); target {0 none,
 * 1 ahead} and blocked {0, 1} (a friend in the line of fire), both nominal
 * in the event role.  Episodes: nothing 0.5-1.5 s, then a target ahead for
 * 1-2 s; in half of them a friend blocks the line for the first 0.5-1 s.
 * The expert (0.1-0.2 s after each change) fires at a target ahead when
 * the line is clear, holds fire while it is blocked, and turns clockwise
 * while nothing is in view.  Holding fire is the rest label, which never
 * becomes an item, so only the withheld-action rule (DESIGN.md "Withheld
 * actions") keeps the items "target ahead -> fire" from matching where
 * the line is blocked. */
enum { B_ROT = 0, B_FIRE = 1, B_TARGET = 2, B_BLOCKED = 3, B_CHANNELS = 4 };

static coil_t* create_blocked(double relevance_alpha) {
  static const double two[] = {0, 1};
  coil_channel_def ch[B_CHANNELS];
  coil_config c;
  coil_t* h = NULL;
  assert_ok(NULL, coil_config_init(&c, sizeof c));
  c.relevance_alpha = relevance_alpha;
  ch[B_ROT] = channel_def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0.0);
  ch[B_FIRE] = channel_def(COIL_KIND_ACTION, "fire", kFiring, 2, 0.0);
  ch[B_TARGET] = nominal(COIL_KIND_PERCEPTION, "target", two, 2, COIL_ROLE_EVENT);
  ch[B_BLOCKED] = nominal(COIL_KIND_PERCEPTION, "blocked", two, 2, COIL_ROLE_EVENT);
  assert_ok(NULL, coil_create(&c, ch, B_CHANNELS, &h));
  return h;
}

static void demonstrate_blocked(coil_t* h, uint64_t seed, double seconds) {
  uint64_t rng = seed, next = uniform(&rng, 5, 15), clears = 0, acts_from = 0;
  uint32_t target = 0, blocked = 0;
  for (uint64_t k = 0; k < (uint64_t)(seconds * 10.0); ++k) {
    if (k >= next) { /* the episode's next phase */
      if (target == 0) {
        target = 1;
        next = k + uniform(&rng, 10, 20);
        blocked = uniform(&rng, 0, 1) != 0;
        clears = k + uniform(&rng, 5, 10);
      } else {
        target = blocked = 0;
        next = k + uniform(&rng, 5, 15);
      }
      acts_from = k + uniform(&rng, 1, 2);
    } else if (blocked && k >= clears) {
      blocked = 0;
      acts_from = k + uniform(&rng, 1, 2);
    }
    double rot = 0.0, fire = 0.0;
    if (k >= acts_from) {
      rot = target == 0 ? 1.0 : 0.0;
      fire = target == 1 && !blocked ? 1.0 : 0.0;
    }
    assert_ok(h, coil_channel_push(h, B_ROT, rot));
    assert_ok(h, coil_channel_push(h, B_FIRE, fire));
    assert_ok(h, coil_channel_push(h, B_TARGET, (double)target));
    assert_ok(h, coil_channel_push(h, B_BLOCKED, (double)blocked));
    assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
  }
}

/* Fire, as coil_query and a shared model's actor decide at (target,
 * blocked): 1 fires, 0 not; -1 when the two disagree. */
static int fires_at(const coil_t* h, coil_actor* actor, double target, double blocked) {
  const double p[2] = {target, blocked};
  double a[2], b[2];
  coil_decision d = query(h, p, 2, a);
  coil_decision e = decision_into(b, 2);
  assert_ok(NULL, coil_actor_query(actor, p, 2, &e));
  (void)d;
  return a[1] != b[1] || a[0] != b[0] ? -1 : a[1] == 1.0;
}

static void test_holds_fire_where_the_line_is_blocked(void** state) {
  (void)state;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    /* The default (states no item matches go to the SVII-A tree, which
     * must not fire where the expert withholds firing either). */
    coil_t* h = create_blocked(0.1);
    coil_t* paper = create_blocked(1.0);
    demonstrate_blocked(h, seed, 120.0);
    demonstrate_blocked(paper, seed, 120.0);
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    assert_ok(paper, coil_mode_set(paper, COIL_MODE_ACT));
    /* A saved and loaded copy decides the same (the section WHLD). */
    coil_t* loaded = saved_and_loaded(h);
    coil_model *model = NULL, *loaded_model = NULL, *paper_model = NULL;
    coil_actor *actor = NULL, *loaded_actor = NULL, *paper_actor = NULL;
    assert_ok(h, coil_model_create(h, &model));
    assert_ok(loaded, coil_model_create(loaded, &loaded_model));
    assert_ok(paper, coil_model_create(paper, &paper_model));
    assert_ok(NULL, coil_actor_create(model, NULL, &actor));
    assert_ok(NULL, coil_actor_create(loaded_model, NULL, &loaded_actor));
    assert_ok(NULL, coil_actor_create(paper_model, NULL, &paper_actor));
    const int clear = fires_at(h, actor, 1, 0), blocked = fires_at(h, actor, 1, 1);
    const int paper_blocked = fires_at(paper, paper_actor, 1, 1);
    printf("seed %d: fires with the line clear %d, blocked %d; relevance_alpha = 1: blocked %d\n",
           (int)seed, clear, blocked, paper_blocked);
    assert_int_equal(clear, 1);
    assert_int_equal(blocked, 0);
    assert_int_equal(fires_at(loaded, loaded_actor, 1, 0), 1);
    assert_int_equal(fires_at(loaded, loaded_actor, 1, 1), 0);
    /* Without the rule (relevance_alpha = 1, the paper's behaviour) the
     * items "target ahead -> fire" match there and fire. */
    assert_int_equal(paper_blocked, 1);
    assert_ok(NULL, coil_actor_destroy(actor));
    assert_ok(NULL, coil_actor_destroy(loaded_actor));
    assert_ok(NULL, coil_actor_destroy(paper_actor));
    assert_ok(NULL, coil_model_destroy(model));
    assert_ok(NULL, coil_model_destroy(loaded_model));
    assert_ok(NULL, coil_model_destroy(paper_model));
    assert_ok(h, coil_destroy(h));
    assert_ok(loaded, coil_destroy(loaded));
    assert_ok(paper, coil_destroy(paper));
  }
}

/* An argument runs only the tests whose names match it (a CMocka pattern,
 * "*" and "?" allowed), e.g. "*_16". */
int main(int argc, char** argv) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_one_relevant_of_seven_event_distractors),
      cmocka_unit_test(test_one_relevant_of_seven_segment_distractors),
      cmocka_unit_test(test_relevant_spans_first_under_a_tight_cap),
      cmocka_unit_test(test_wider_span_wins_where_it_matters),
      cmocka_unit_test(test_holds_fire_where_the_line_is_blocked),
  };
  if (argc > 1) cmocka_set_test_filter(argv[1]);
  return cmocka_run_group_tests(tests, NULL, NULL);
}
