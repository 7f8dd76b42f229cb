/* Shared by the tests of shared models and actors: the README's demo
 * (examples/readme/main.c) as a learner, and comparing decisions.
 * Header-only, static inline. */
#ifndef COIL_TESTS_ACTOR_SUPPORT_H
#define COIL_TESTS_ACTOR_SUPPORT_H

#include "api_support.h"

static const double kReadmeMoves[] = {-1, 0, 1}, kReadmeBearings[] = {-1, 0, 1, 100};

/* The README's channels: rotation, motion (actions), bearing (perception). */
static inline void readme_channels(coil_channel_def ch[3], int32_t bearing_scale) {
  static const char* const names[] = {"rotation", "motion", "bearing"};
  for (int i = 0; i < 3; i++) {
    assert_int_equal(coil_channel_def_init(&ch[i], sizeof ch[i]), COIL_OK);
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = names[i];
    ch[i].labels = i < 2 ? kReadmeMoves : kReadmeBearings;
    ch[i].label_count = i < 2 ? 3 : 4;
    ch[i].rest = i < 2 ? 0 : 100;
    ch[i].role = COIL_ROLE_EVENT;
  }
  ch[2].scale = bearing_scale;
}

typedef struct readme_demo {
  coil_t* coil;
  int tick, ticks;
  uint32_t random;
} readme_demo;

static inline int readme_between(readme_demo* d, int lo, int hi) {
  d->random = d->random * 1664525u + 1013904223u;
  return lo + (int)((d->random >> 16) % (uint32_t)(hi - lo + 1));
}

static inline void readme_hold(readme_demo* d, int n, double rotation, double motion,
                               double bearing) {
  const double tick[3] = {rotation, motion, bearing};
  for (; n > 0 && d->tick < d->ticks; n--, d->tick++) {
    for (uint32_t c = 0; c < 3; c++) assert_ok(d->coil, coil_channel_push(d->coil, c, tick[c]));
    assert_ok(d->coil, coil_step(d->coil, d->tick / 10.0, NULL));
  }
}

/* An instance that watched the README's expert for `ticks` ticks of 0.1 s
 * (600 in the README), with this no-match policy, left in act mode. */
static inline coil_t* readme_learner(int ticks, int32_t no_match, int32_t bearing_scale) {
  coil_channel_def ch[3];
  readme_channels(ch, bearing_scale);
  coil_config cfg;
  assert_ok(NULL, coil_config_init(&cfg, sizeof cfg));
  cfg.no_match_policy = no_match;
  readme_demo d = {NULL, 0, ticks, 1};
  assert_ok(NULL, coil_create(&cfg, ch, 3, &d.coil));
  while (d.tick < d.ticks) {
    readme_hold(&d, readme_between(&d, 2, 4), 0, 0, 100);
    readme_hold(&d, readme_between(&d, 4, 10), 1, 0, 100);
    int side = readme_between(&d, 0, 1) ? 1 : -1;
    readme_hold(&d, readme_between(&d, 0, 1), 1, 0, side);
    readme_hold(&d, readme_between(&d, 1, 3), 0, 0, side);
    readme_hold(&d, readme_between(&d, 4, 8), side, 0, side);
    readme_hold(&d, readme_between(&d, 0, 1), side, 0, 0);
    readme_hold(&d, readme_between(&d, 1, 3), 0, 0, 0);
    readme_hold(&d, readme_between(&d, 5, 15), 0, 1, 0);
    readme_hold(&d, readme_between(&d, 0, 1), 0, 1, 100);
  }
  assert_ok(d.coil, coil_mode_set(d.coil, COIL_MODE_ACT));
  return d.coil;
}

/* Every field of two decisions of the README's two actions is the same. */
#define assert_same_decision(a, b) assert_same_decision_at((a), (b), __FILE__, __LINE__)
static inline void assert_same_decision_at(const coil_decision* a, const coil_decision* b,
                                           const char* file, int line) {
  int same = a->outcome == b->outcome && a->item_id == b->item_id && a->item_kind == b->item_kind &&
             a->mutual_information == b->mutual_information && a->action_count == b->action_count;
  for (uint32_t k = 0; same && k < a->action_count; k++) same = a->actions[k] == b->actions[k];
  if (!same) {
    print_error("%s:%d: decisions differ: outcome %d/%d item %u/%u I %g/%g actions %g,%g/%g,%g\n",
                file, line, (int)a->outcome, (int)b->outcome, (unsigned)a->item_id,
                (unsigned)b->item_id, a->mutual_information, b->mutual_information, a->actions[0],
                a->actions[1], b->actions[0], b->actions[1]);
    fail();
  }
}

/* An actor of `model` with this seed. */
static inline coil_actor* actor_seeded(const coil_model* model, uint64_t seed) {
  coil_actor_options o;
  assert_ok(NULL, coil_actor_options_init(&o, sizeof o));
  o.seed = seed;
  coil_actor* a = NULL;
  assert_ok(NULL, coil_actor_create(model, &o, &a));
  assert_non_null(a);
  return a;
}

/* The bearing of step i of a state sequence drawn from `seed`. */
static inline double bearing_at(uint64_t* rng) { return kReadmeBearings[uniform(rng, 0, 3)]; }

#endif
