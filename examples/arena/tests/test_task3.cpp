// Task 3 (vials, friends and enemies in one world): the scorer on
// hand-made decisions, and the optimal policy table against what the
// expert does in scripted states -- each of the ten perceptual classes held
// in front of the expert, the imitator's sensors labelling it, and the
// expert's commands compared with the class's optimal action.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "check.hpp"
#include "expert.hpp"
#include "features.hpp"
#include "scoring.hpp"
#include "task1.hpp"
#include "task2.hpp"
#include "world.hpp"

using namespace arena;

namespace {

StateDecision act(double rot, double mot, double fire, bool decided = true) {
  StateDecision d;
  d.best.decided = decided;
  d.best.actions = {rot, mot, fire};
  return d;
}

// The optimal decision of class k, made by hand from the table in
// docs/ARENA.md (not from task3_key()).
StateDecision optimal(int k) {
  switch (k) {
    case 0:  // none visible: search
      return act(1, 0, 0);
    case 1:  // vial ACW
      return act(-1, 0, 0);
    case 2:  // vial ahead
      return act(0, 1, 0);
    case 3:  // vial CW
      return act(1, 0, 0);
    case 4:  // friend ACW
    case 5:  // friend ahead
    case 6:  // friend CW
      return act(-1, 0, 0);
    case 7:  // enemy ACW
      return act(-1, 0, 0);
    case 8:  // enemy ahead
      return act(0, 0, 1);
    case 9:  // enemy CW
      return act(1, 0, 0);
  }
  return act(0, 0, 0, false);
}

Policy3 policy_of(StateDecision (*make)(int)) {
  Policy3 p;
  for (std::size_t k = 0; k < task3_classes().size(); ++k) {
    const Task3Class& cl = task3_classes()[k];
    p[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.kind)] =
        make(static_cast<int>(k));
  }
  return p;
}

StateDecision& at(Policy3& p, int k) {
  const Task3Class& cl = task3_classes()[static_cast<std::size_t>(k)];
  return p[static_cast<std::size_t>(cl.bearing)][static_cast<std::size_t>(cl.kind)];
}

void test_classes() {
  // Ten classes: none (bearing 100) and the nine of three kinds x three
  // bearings, each once.
  CHECK(task3_classes().size() == 10);
  int seen[kBearings][kKinds] = {};
  for (const Task3Class& cl : task3_classes()) {
    CHECK(cl.bearing >= 0 && cl.bearing < kBearings && cl.kind >= 0 && cl.kind < kKinds);
    ++seen[cl.bearing][cl.kind];
    CHECK((cl.bearing == 3) == (cl.kind == 0));
  }
  for (int b = 0; b < kBearings; ++b) {
    for (int k = 0; k < kKinds; ++k) CHECK(seen[b][k] <= 1);
  }
}

void test_scorer() {
  // The optimal policy scores 100 %.
  Policy3 best = policy_of(optimal);
  Score3 s = score_task3(best);
  CHECK(s.percent == 100.0);
  CHECK(s.ties == 0);
  for (double c : s.credit) CHECK(c == 1.0);
  // No decision anywhere: 0 %.
  Policy3 none = policy_of([](int) { return act(0, 0, 0, false); });
  CHECK(score_task3(none).percent == 0.0);
  // One class wrong: 90 %, and that class's credit 0.
  Policy3 p = best;
  at(p, 1) = act(1, 0, 0);  // vial ACW: turning CW is wrong
  s = score_task3(p);
  CHECK(std::fabs(s.percent - 90.0) < 1e-9);
  CHECK(s.credit[1] == 0.0 && s.credit[0] == 1.0);
  // A tie between right and wrong counts half: 95 %.
  p = best;
  at(p, 8).tie = true;
  at(p, 8).runner_up.decided = true;
  at(p, 8).runner_up.actions = {0, 0, 0};  // enemy ahead, not firing
  s = score_task3(p);
  CHECK(std::fabs(s.percent - 95.0) < 1e-9);
  CHECK(s.credit[8] == 0.5 && s.ties == 1);
  // Per class, by hand.
  CHECK(task3_correct(0, act(-1, 0, 0).best) && task3_correct(0, act(1, 0, 0).best));
  CHECK(!task3_correct(0, act(0, 0, 0).best));  // none visible: standing still
  CHECK(!task3_correct(0, act(1, 1, 0).best));  // none visible: turning while running
  CHECK(!task3_correct(0, act(1, 0, 1).best));  // none visible: firing
  CHECK(task3_correct(2, act(0, 1, 0).best));
  CHECK(!task3_correct(2, act(1, 1, 0).best));   // vial ahead: turning while running
  CHECK(!task3_correct(2, act(0, 1, 1).best));   // vial ahead: firing
  CHECK(!task3_correct(2, act(0, -1, 0).best));  // vial ahead: backward
  CHECK(!task3_correct(1, act(-1, 1, 0).best));  // vial ACW: running
  CHECK(task3_correct(5, act(1, 0, 0).best) && task3_correct(5, act(-1, 0, 0).best));
  CHECK(!task3_correct(5, act(0, 0, 1).best));   // friend ahead: firing
  CHECK(!task3_correct(5, act(0, 0, 0).best));   // friend ahead: standing
  CHECK(!task3_correct(4, act(-1, 0, 1).best));  // friend ACW: firing
  CHECK(task3_correct(8, act(0, 0, 1).best) && task3_correct(8, act(1, 0, 1).best) &&
        task3_correct(8, act(-1, 0, 1).best));
  CHECK(!task3_correct(8, act(0, 1, 1).best));         // enemy ahead: firing on the run
  CHECK(!task3_correct(8, act(0, 0, 0).best));         // enemy ahead: holding fire
  CHECK(!task3_correct(7, act(-1, 0, 1).best));        // enemy ACW: firing off-centre
  CHECK(!task3_correct(9, act(-1, 0, 0).best));        // enemy CW: turning the wrong way
  CHECK(!task3_correct(9, act(1, 0, 0, false).best));  // no decision is never right
  // The key in code agrees with the hand-made optimal decisions.
  for (int k = 0; k < kTask3Classes; ++k) CHECK(task3_correct(k, optimal(k).best));
}

// ---------------------------------------------------------------- expert

// What an observer's feature helpers make of a command: rotation label 1
// is clockwise (a negative turn rate), motion 1 forward, firing 1.
Choice labels_of(const Command& c) {
  Choice x;
  x.decided = true;
  x.actions = {c.turn > 0 ? -1.0 : (c.turn < 0 ? 1.0 : 0.0),
               c.speed > 0 ? 1.0 : (c.speed < 0 ? -1.0 : 0.0), c.fire ? 1.0 : 0.0};
  return x;
}

struct Scene {
  int kind_index;               // 0 none, 1 vial, 2 friend, 3 enemy
  double rel;                   // relative angle of the object, radians (positive: ACW)
  double dist;                  // m
  bool held;                    // kept at that relative angle and distance every step
  bool friend_between = false;  // a friend halfway to the enemy, in the line of fire
};

Target bot(Team team, double x, double y, const WorldParams& w) {
  Target t;
  t.team = team;
  t.health = w.hits_to_down;
  t.body.x = x;
  t.body.y = y;
  return t;
}

// The scene's world around `expert`: the object, and the other bots far
// behind the expert (out of view); vials absent unless the object is one.
void place(const Scene& s, const Body& expert, const WorldParams& w, VialField& vials,
           BotField& bots) {
  const double ox = expert.x + s.dist * std::cos(expert.heading + s.rel);
  const double oy = expert.y + s.dist * std::sin(expert.heading + s.rel);
  std::vector<Vial> vs(4);
  for (Vial& v : vs) {
    v.x = expert.x - 3.0 * std::cos(expert.heading);
    v.y = expert.y - 3.0 * std::sin(expert.heading);
    v.present = false;
    v.respawn_at = 1e9;
  }
  std::vector<Target> ts;
  const double bx = expert.x - 4.0 * std::cos(expert.heading);
  const double by = expert.y - 4.0 * std::sin(expert.heading);
  ts.push_back(bot(Team::Friend, bx, by, w));  // behind: out of view
  ts.push_back(bot(Team::Enemy, bx, by, w));
  if (s.kind_index == 1) {
    vs[0].x = ox;
    vs[0].y = oy;
    vs[0].present = true;
  } else if (s.kind_index == 2) {
    ts.push_back(bot(Team::Friend, ox, oy, w));
  } else if (s.kind_index == 3) {
    ts.push_back(bot(Team::Enemy, ox, oy, w));
    if (s.friend_between) {
      ts.push_back(
          bot(Team::Friend, expert.x + 0.5 * (ox - expert.x), expert.y + 0.5 * (oy - expert.y), w));
    }
  }
  vials.set_vials(vs);
  bots.set_targets(ts);
}

struct SceneResult {
  double bearing = 0, kind = 0;  // the imitator's labels at the start
  int steps = 0, correct = 0, fired = 0;
};

// Runs the expert 2 s in the scene and scores its commands from 1.0 s on
// (after the reaction delay, pauses and settling) against class k.
SceneResult run_scene(const Scene& s, int k, Tactic tactic, std::uint64_t seed) {
  WorldParams w;
  w.target_speed = 0.0;
  NoiseModel n;
  Body expert;
  expert.x = w.width / 2;
  expert.y = w.height / 2;
  expert.heading = deg(30);
  VialField vials(w);
  BotField bots(w, seed, expert.pos());
  place(s, expert, w, vials, bots);
  SceneResult r;
  ExpertObserver obs(w, FeatureParams{});
  const Task3Labels l = obs.observe3(expert, expert, false, vials, bots);
  r.bearing = l.bearing;
  r.kind = l.kind;
  Expert3 ex(tactic, n, w, seed);
  const double dt = w.physics_dt();
  for (int step = 0; step * dt < 2.0; ++step) {
    const double t = step * dt;
    if (s.held) place(s, expert, w, vials, bots);
    const Command c = ex.control(t, expert, vials, bots, 0, false);
    if (t >= 1.0) {
      ++r.steps;
      r.correct += task3_correct(k, labels_of(c)) ? 1 : 0;
      r.fired += c.fire ? 1 : 0;
    }
    expert.step(c, dt, w);
  }
  return r;
}

void test_expert_follows_the_table() {
  // Per class: the scene, in task3_classes() order.  Off-centre objects at
  // 25 degrees, held there (the expert keeps turning toward or away from
  // them); objects ahead left in place, far enough that the expert neither
  // reaches the vial nor turns off the enemy within the 2 s.
  const Scene scenes[kTask3Classes] = {
      {0, 0.0, 5.0, true},       // none visible
      {1, deg(25), 5.0, true},   // vial ACW
      {1, 0.0, 10.0, false},     // vial ahead
      {1, -deg(25), 5.0, true},  // vial CW
      {2, deg(25), 5.0, true},   // friend ACW
      {2, 0.0, 5.0, true},       // friend ahead
      {2, -deg(25), 5.0, true},  // friend CW
      {3, deg(25), 5.0, true},   // enemy ACW
      {3, 0.0, 6.0, false},      // enemy ahead
      {3, -deg(25), 5.0, true},  // enemy CW
  };
  for (int k = 0; k < kTask3Classes; ++k) {
    const Task3Class& cl = task3_classes()[static_cast<std::size_t>(k)];
    int scenes_ok = 0, runs = 0;
    for (Tactic t : {Tactic::CW, Tactic::ACW, Tactic::Mix}) {
      for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const SceneResult r = run_scene(scenes[k], k, t, seed);
        // The imitator's sensors put the scene in class k.
        CHECK(r.bearing == kTask2Bearings[static_cast<std::size_t>(cl.bearing)]);
        CHECK(r.kind == kTask3Kinds[static_cast<std::size_t>(cl.kind)]);
        ++runs;
        // Most of the expert's commands are the class's optimal action.
        if (2 * r.correct > r.steps) ++scenes_ok;
      }
    }
    std::printf("task 3 %-13s optimal \"%s\": the expert did it in %d/%d scripted runs\n", cl.name,
                cl.optimal, scenes_ok, runs);
    CHECK(scenes_ok == runs);
  }
}

void test_never_fires_with_a_friend_in_line() {
  // An enemy ahead with a friend halfway to it: the imitator's labels say
  // "enemy ahead" (the expert attends to the enemy), and the expert holds
  // fire -- the one place where it departs from the key, on information
  // the two channels do not carry (docs/ARENA.md).
  const Scene s{3, 0.0, 6.0, false, true};
  for (Tactic t : {Tactic::CW, Tactic::ACW, Tactic::Mix}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const SceneResult r = run_scene(s, 8, t, seed);
      CHECK(r.kind == kKindEnemy && r.bearing == 0.0);
      CHECK(r.fired == 0);
    }
  }
}

void test_attention_order() {
  // Enemy before vial before friend, whichever is nearer the centre.
  WorldParams w;
  Body me;
  me.x = 10;
  me.y = 7;
  me.heading = 0;
  Candidates3 c;
  c.friend_xy = {15, 7};  // dead ahead
  c.friend_.push_back(0);
  c.vial_xy = {15, 8};  // a little ACW (11 degrees)
  c.vial.push_back(0);
  double b = 0, kind = 0;
  attend3(me, make_cone(w), c, b, kind);
  CHECK(kind == kKindVial && b == -1.0);
  c.enemy_xy = {15, 5};  // CW (22 degrees)
  c.enemy.push_back(1);
  attend3(me, make_cone(w), c, b, kind);
  CHECK(kind == kKindEnemy && b == 1.0);
  c.enemy_xy = {5, 7};  // behind: out of view, so the vial again
  attend3(me, make_cone(w), c, b, kind);
  CHECK(kind == kKindVial && b == -1.0);
  c.clear();
  attend3(me, make_cone(w), c, b, kind);
  CHECK(kind == kKindNone && b == 100.0);
}

}  // namespace

int main() {
  test_classes();
  test_scorer();
  test_attention_order();
  test_expert_follows_the_table();
  test_never_fires_with_a_friend_in_line();
  return checks_exit_status("arena task 3");
}
