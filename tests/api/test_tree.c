/* COIL_NO_MATCH_TREE (docs/DESIGN.md "The SVII-A tree") through the public
 * API:
 *  - a demonstration worked by hand (test_candidates.c's: turn clockwise
 *    while a vial is clockwise, move while it is ahead, nothing else): the
 *    states no item matches are decided by the majority of MTM's
 *    candidates, counted here from coil_experimental_candidate_get, with
 *    outcome TREE, no item and the confidence of that majority by C4.5's
 *    estimate of a leaf's accuracy (worked below); the states items match are
 *    decided by them, as with COIL_NO_MATCH_NONE;
 *  - coil_step, coil_query and coil_policy_get agree, on the leaf and its
 *    evidence too, and a repeated decision keeps them (also once saved and
 *    loaded);
 *  - an actor of a shared model and a saved and loaded instance decide the
 *    same in every state (the tree is copied, and refitted after a load);
 *  - before any candidate, and with fewer than mtm_min, the tree has
 *    nothing to say: NO_MATCH.
 * Against an independent C4.5 (the arena's): arena_test_library_tree. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define COIL_EXPERIMENTAL_API
#include "api_support.h"
#include "coil/coil_experimental.h"

/* C4.5's estimate of a leaf's accuracy (docs/API.md "Confidence") for
 * e >= 1 errors among n > e + 0.5 cases: 1 - the upper limit at 0.25 of the
 * error rate, by the normal approximation (z the upper 0.25 quantile). */
static double c45_accuracy(double n, double e) {
  const double z = 0.6744897501960817, f = (e + 0.5) / n;
  const double r =
      (f + z * z / (2 * n) + z * sqrt(f / n - f * f / n + z * z / (4 * n * n))) / (1 + z * z / n);
  return 1.0 - r;
}

static coil_t* hand_worked(int32_t policy, uint32_t episodes) {
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  c.no_match_policy = policy;
  coil_t* h = create_task1(&c, COIL_SCALE_NOMINAL);
  demo_turn_then_move(h, episodes);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  return h;
}

static void test_hand_worked(void** state) {
  (void)state;
  coil_t* tree = hand_worked(COIL_NO_MATCH_TREE, 12);
  coil_t* none = hand_worked(COIL_NO_MATCH_NONE, 12);
  /* The candidates: turns (rotation 1) seen with bearing 1, moves (motion
   * 1) with bearing 0 (test_candidates.c).  A bearing no candidate had is
   * decided by the root's majority: the more numerous kind; on a tie the
   * action labels declared first, (rotation 0, motion 1) before (1, 0). */
  uint32_t n = 0, turns = 0, moves = 0;
  assert_ok(tree, coil_experimental_candidate_count(tree, &n));
  for (uint32_t i = 0; i < n; ++i) {
    double labels[T1_CHANNELS];
    coil_experimental_candidate c;
    memset(&c, 0, sizeof c);
    c.struct_size = (uint32_t)sizeof c;
    c.labels = labels;
    c.label_capacity = T1_CHANNELS;
    assert_ok(tree, coil_experimental_candidate_get(tree, i, &c));
    if (labels[T1_ROTATION] == 1.0) ++turns;
    if (labels[T1_MOTION] == 1.0) ++moves;
  }
  assert_true(turns > 0 && moves > 0 && turns + moves == n);
  const double majority_rotation = turns > moves ? 1.0 : 0.0;
  const double majority_motion = turns > moves ? 0.0 : 1.0;
  uint32_t by_tree = 0;
  for (uint32_t b = 0; b < 4; ++b) {
    double x[2], y[2];
    const coil_decision dt = query1(tree, kBearings[b], x);
    const coil_decision dn = query1(none, kBearings[b], y);
    if (dn.outcome == COIL_OUTCOME_MATCHED) {
      /* an item matches: it decides, whatever the policy */
      assert_int_equal(dt.outcome, COIL_OUTCOME_MATCHED);
      assert_int_equal(dt.item_id, dn.item_id);
      assert_memory_equal(x, y, sizeof x);
      assert_true(dt.tree_leaf == 0 && dt.tree_leaf_cases == 0.0 && dt.tree_leaf_agreeing == 0.0);
      continue;
    }
    assert_int_equal(dn.outcome, COIL_OUTCOME_NO_MATCH);
    assert_int_equal(dt.outcome, COIL_OUTCOME_TREE);
    assert_int_equal(dt.item_id, COIL_NO_ITEM);
    assert_int_equal(dt.item_kind, COIL_ITEM_NONE);
    /* The root decides: its cases are every candidate (each A-event
     * brought one), the minority its errors. */
    const double e = turns < moves ? turns : moves;
    assert_true(fabs(dt.confidence - c45_accuracy(turns + moves, e)) < 1e-9);
    assert_true(dt.confidence > 0.0 && dt.confidence < 1.0);
    /* ... leaf 1 (the root), its evidence every case and the majority. */
    assert_int_equal(dt.tree_leaf, 1);
    assert_true(dt.tree_leaf_cases == (double)(turns + moves));
    assert_true(dt.tree_leaf_agreeing == (double)(turns > moves ? turns : moves));
    /* The tree's branches are bearing 1 (turn) and 0 (move); -1 and 100
     * are labels no candidate had. */
    assert_true(kBearings[b] == -1.0 || kBearings[b] == 100.0);
    assert_true(x[0] == majority_rotation && x[1] == majority_motion);
    ++by_tree;
  }
  assert_true(by_tree >= 1);
  assert_ok(tree, coil_destroy(tree));
  assert_ok(none, coil_destroy(none));
}

/* The decisions of every Task 1 state by coil_query. */
static void decisions(const coil_t* h, coil_decision out[4], double actions[4][2]) {
  for (uint32_t b = 0; b < 4; ++b) out[b] = query1(h, kBearings[b], actions[b]);
}

/* A step at `t` in the state held repeats the last decision, with the
 * tree's leaf and evidence of `first`. */
static void assert_repeats(coil_t* h, double t, const coil_decision* first) {
  double a[2];
  coil_decision d = decision_into(a, 2);
  assert_ok(h, coil_step(h, t, &d));
  assert_int_equal(d.outcome, COIL_OUTCOME_REPEATED);
  assert_true(d.tree_leaf == first->tree_leaf && d.tree_leaf_cases == first->tree_leaf_cases &&
              d.tree_leaf_agreeing == first->tree_leaf_agreeing);
}

static void test_everywhere_the_same(void** state) {
  (void)state;
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  c.no_match_policy = COIL_NO_MATCH_TREE;
  /* The tree waits for mtm_min candidates, as the MI filter does; fewer
   * let it decide after the short demonstration below. */
  c.mtm_min = 2;
  uint32_t by_tree = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    coil_t* h = create_task1(&c, COIL_SCALE_NOMINAL);
    demo_clock clock = demo_start();
    demo_run(h, &clock, seed, seed == 4 ? 6.0 : 25.0);
    assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
    coil_decision q[4];
    double qa[4][2];
    decisions(h, q, qa);
    for (uint32_t b = 0; b < 4; ++b) by_tree += q[b].outcome == COIL_OUTCOME_TREE;

    /* The policy table. */
    coil_policy_table t;
    double perception[4], choice[8];
    int32_t outcome[4];
    uint32_t leaf[4];
    memset(&t, 0, sizeof t);
    t.struct_size = (uint32_t)sizeof t;
    t.row_capacity = 4;
    t.perception = perception;
    t.actions = choice;
    t.outcome = outcome;
    t.tree_leaf = leaf;
    assert_ok(h, coil_policy_get(h, &t));
    for (uint32_t r = 0; r < 4; ++r) {
      assert_int_equal(outcome[r], q[r].outcome);
      assert_int_equal(leaf[r], q[r].tree_leaf);
      assert_true((leaf[r] != 0) == (q[r].outcome == COIL_OUTCOME_TREE));
      assert_memory_equal(&choice[2 * r], qa[r], sizeof qa[r]);
    }
    /* A step in each state decides the same. */
    for (uint32_t b = 0; b < 4; ++b) {
      double a[2];
      coil_decision d = decision_into(a, 2);
      assert_ok(h, coil_channel_push(h, T1_BEARING, kBearings[b]));
      assert_ok(h, coil_step(h, (double)b, &d));
      assert_int_equal(d.outcome, q[b].outcome);
      assert_memory_equal(a, qa[b], sizeof a);
      assert_true(d.tree_leaf == q[b].tree_leaf && d.tree_leaf_cases == q[b].tree_leaf_cases &&
                  d.tree_leaf_agreeing == q[b].tree_leaf_agreeing &&
                  d.confidence == q[b].confidence);
    }
    /* The last state's decision repeats with its leaf and evidence. */
    assert_repeats(h, 4.0, &q[3]);
    /* An actor of a shared model. */
    coil_model* model = NULL;
    assert_ok(h, coil_model_create(h, &model));
    coil_actor* actor = NULL;
    assert_ok(NULL, coil_actor_create(model, NULL, &actor));
    for (uint32_t b = 0; b < 4; ++b) {
      double a[2];
      coil_decision d = decision_into(a, 2);
      assert_ok(NULL, coil_actor_query(actor, &kBearings[b], 1, &d));
      assert_int_equal(d.outcome, q[b].outcome);
      assert_int_equal(d.tree_leaf, q[b].tree_leaf);
      assert_memory_equal(a, qa[b], sizeof a);
    }
    assert_ok(NULL, coil_actor_destroy(actor));
    assert_ok(NULL, coil_model_destroy(model));
    /* Saved and loaded: the tree is refitted on the same candidates. */
    coil_t* loaded = saved_and_loaded(h);
    assert_repeats(loaded, 5.0, &q[3]); /* its last decision (the repeat above) too */
    coil_decision l[4];
    double la[4][2];
    decisions(loaded, l, la);
    for (uint32_t b = 0; b < 4; ++b) {
      assert_int_equal(l[b].outcome, q[b].outcome);
      assert_memory_equal(la[b], qa[b], sizeof la[b]);
      assert_int_equal(l[b].tree_leaf, q[b].tree_leaf);
    }
    assert_ok(loaded, coil_destroy(loaded));
    assert_ok(h, coil_destroy(h));
  }
  assert_true(by_tree >= 2); /* the short demonstrations leave states to the tree */
}

static void test_nothing_to_say_yet(void** state) {
  (void)state;
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  c.no_match_policy = COIL_NO_MATCH_TREE;
  coil_t* h = create_task1(&c, COIL_SCALE_NOMINAL);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  double a[2];
  const coil_decision d = query1(h, 1.0, a);
  assert_int_equal(d.outcome, COIL_OUTCOME_NO_MATCH);
  assert_true(a[0] == 0.0 && a[1] == 0.0);
  assert_ok(h, coil_destroy(h));
  /* Nor with fewer than mtm_min candidates (a tree on a handful is noise,
   * as MI on them would be): the hand-worked demonstration's n candidates
   * decide where mtm_min is n, and nothing where it is n + 1. */
  uint32_t n = 0;
  coil_t* worked = hand_worked(COIL_NO_MATCH_TREE, 12);
  assert_ok(worked, coil_experimental_candidate_count(worked, &n));
  assert_ok(worked, coil_destroy(worked));
  for (uint32_t extra = 0; extra <= 1; ++extra) {
    coil_config m;
    assert_ok(NULL, coil_config_init(&m, (uint32_t)sizeof m));
    m.mtm_min = n + extra;
    coil_t* g = create_task1(&m, COIL_SCALE_NOMINAL);
    demo_turn_then_move(g, 12);
    assert_ok(g, coil_mode_set(g, COIL_MODE_ACT));
    uint32_t held = 0;
    assert_ok(g, coil_experimental_candidate_count(g, &held));
    assert_int_equal(held, n);
    const coil_decision none_seen = query1(g, 100.0, a); /* a bearing no candidate had */
    assert_int_equal(none_seen.outcome, extra ? COIL_OUTCOME_NO_MATCH : COIL_OUTCOME_TREE);
    assert_ok(g, coil_destroy(g));
  }
  /* The value past the last policy is refused, naming the field. */
  c.no_match_policy = COIL_NO_MATCH_TREE + 1;
  coil_t* bad = NULL;
  coil_channel_def ch[T1_CHANNELS];
  task1_channels(ch, COIL_SCALE_NOMINAL);
  assert_int_equal(coil_create(&c, ch, T1_CHANNELS, &bad), COIL_ERR_INVALID_ARGUMENT);
  assert_null(bad);
  assert_error_names(NULL, "config->no_match_policy");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hand_worked),
      cmocka_unit_test(test_everywhere_the_same),
      cmocka_unit_test(test_nothing_to_say_yet),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
