// The world, the sensors and the expert, without the learner: the feature
// helpers agree with the world's geometry, the expert does the task with
// pauses that end A-events, and the same seed gives the same trial.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "check.hpp"
#include "expert.hpp"
#include "features.hpp"
#include "imitator.hpp"
#include "rng.hpp"
#include "task1.hpp"
#include "task2.hpp"
#include "world.hpp"

using namespace arena;

namespace {

void test_rng() {
  Rng a(42), b(42), c(43);
  bool same = true, differ = false;
  for (int i = 0; i < 100; ++i) {
    std::uint64_t x = a.next(), y = b.next(), z = c.next();
    same = same && x == y;
    differ = differ || x != z;
  }
  CHECK(same);
  CHECK(differ);
  Rng r(7);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    double v = r.normal(0.0, 1.0);
    sum += v;
    sq += v * v;
  }
  CHECK(std::fabs(sum / n) < 0.05);
  CHECK(std::fabs(sq / n - 1.0) < 0.05);
  for (int i = 0; i < 1000; ++i) {
    double u = r.uniform();
    CHECK(u >= 0.0 && u < 1.0);
  }
}

void test_bearing() {
  WorldParams w;
  coil_view_cone cone = make_cone(w);
  Body o;
  o.x = 5;
  o.y = 5;
  o.heading = 0;
  // Ahead, anticlockwise side (y up = left of an x-facing observer), clockwise side, behind.
  struct Case {
    double x, y, label;
  } cases[] = {{10, 5.2, 0}, {10, 7, -1}, {10, 3, 1}, {0, 5, 100}};
  for (const Case& k : cases) {
    Bearing b = bearing_of(o, cone, {k.x, k.y}, {0});
    CHECK(b.label == k.label);
    CHECK((b.target == 0) == (k.label != 100));
    const double rel = relative_angle(o, k.x, k.y);
    CHECK((k.label == -1) == (rel > w.ahead_half_angle && rel <= w.view_half_angle));
  }
  // The nearest to the centre of view wins.
  Bearing b = bearing_of(o, cone, {10, 8, 10, 4.5}, {3, 9});
  CHECK(b.target == 9 && b.label == 0);
}

void test_labels() {
  WorldParams w;
  FeatureParams f;
  ExpertObserver obs(w, f);
  VialField field(w);
  Body expert, imitator;
  expert.x = 10;
  expert.y = 7;
  expert.heading = 0;
  imitator = expert;
  imitator.x -= 2;
  obs.observe1(imitator, expert, field);  // primes
  // A clockwise turn lowers the heading: label 1.
  expert.heading -= w.turn_rate * w.sensor_dt();
  Task1Labels l = obs.observe1(imitator, expert, field);
  CHECK(l.rotation == 1.0 && l.motion == 0.0);
  // Running forward.
  expert.x += w.run_speed * w.sensor_dt() * std::cos(expert.heading);
  expert.y += w.run_speed * w.sensor_dt() * std::sin(expert.heading);
  l = obs.observe1(imitator, expert, field);
  CHECK(l.rotation == 0.0 && l.motion == 1.0);
}

struct DemoStats {
  int vials = 0;
  int rest_ticks = 0;  // neither turning nor moving
  int boundaries = 0;  // action -> rest transitions (A-events closed)
  int bearing_seen[4] = {0, 0, 0, 0};
  bool inside = true;
  std::vector<double> trace;
};

DemoStats demo1(Tactic tac, std::uint64_t seed) {
  WorldParams w;
  NoiseModel n;
  FeatureParams f;
  VialField field(w);
  Body expert;
  expert.x = 10;
  expert.y = 7;
  expert.heading = 0.3;
  Body imitator = expert;
  imitator.x -= 2;
  Expert1 ex(tac, n, w, seed);
  ExpertObserver obs(w, f);
  DemoStats s;
  int picked = 0;
  bool acting = false;
  const int ticks = static_cast<int>(w.demo_seconds * w.sensor_hz);
  for (int k = 0; k < ticks; ++k) {
    Task1Labels l = obs.observe1(imitator, expert, field);
    const bool act = l.rotation != 0.0 || l.motion != 0.0;
    if (!act) ++s.rest_ticks;
    if (acting && !act) ++s.boundaries;
    acting = act;
    s.bearing_seen[l.bearing == 100 ? 3 : static_cast<int>(l.bearing) + 1]++;
    s.trace.push_back(expert.x);
    s.trace.push_back(l.rotation + 3 * l.motion + 9 * l.bearing);
    for (int j = 0; j < w.physics_substeps; ++j) {
      const double tp = k * w.sensor_dt() + j * w.physics_dt();
      Command c = ex.control(tp, expert, field, picked);
      expert.step(c, w.physics_dt(), w);
      follow(imitator, expert, w, w.physics_dt());
      picked = field.update(tp + w.physics_dt(), expert);
      s.vials += picked;
      s.inside = s.inside && expert.x >= 0 && expert.x <= w.width && expert.y >= 0 &&
                 expert.y <= w.height && imitator.x >= 0 && imitator.x <= w.width;
    }
  }
  return s;
}

void test_expert1() {
  for (Tactic t : {Tactic::CW, Tactic::ACW, Tactic::Mix}) {
    for (std::uint64_t seed : {1ull, 2ull, 3ull}) {
      DemoStats s = demo1(t, seed);
      std::printf(
          "task 1 %s seed %llu: %d vials, %d rest ticks, %d A-event ends, bearing "
          "ACW/ahead/CW/none %d/%d/%d/%d\n",
          tactic_name(t), static_cast<unsigned long long>(seed), s.vials, s.rest_ticks,
          s.boundaries, s.bearing_seen[0], s.bearing_seen[1], s.bearing_seen[2], s.bearing_seen[3]);
      CHECK(s.vials >= 5);
      CHECK(s.boundaries >= 4);
      CHECK(s.inside);
      CHECK(s.bearing_seen[1] > 0 && s.bearing_seen[3] > 0);
    }
  }
  CHECK(demo1(Tactic::Mix, 9).trace == demo1(Tactic::Mix, 9).trace);
}

void test_expert2() {
  WorldParams w;
  NoiseModel n;
  int finished = 0;
  for (Tactic t : {Tactic::CW, Tactic::ACW, Tactic::Mix}) {
    for (std::uint64_t seed : {1ull, 2ull, 3ull}) {
      Body expert;
      expert.x = w.width / 2;
      expert.y = w.height / 2;
      BotField bots(w, seed * 7, expert.pos());
      Expert2 ex(t, n, w, seed);
      Rng spread(seed);
      Tally tally;
      bool downed = false;
      double next_shot = 0;
      double t_end = 0;
      for (double tp = 0; tp < w.task2_cap && bots.enemies_alive() > 0; tp += w.physics_dt()) {
        Command c = ex.control(tp, expert, bots, downed);
        downed = false;
        expert.step(c, w.physics_dt(), w);
        bots.step(w.physics_dt());
        if (c.fire && tp + 1e-9 >= next_shot) {
          next_shot = tp + 1.0 / w.fire_rate;
          ShotResult r = bots.shoot(expert, spread.normal(0, w.shot_spread));
          tally.add(r, bots);
          downed = r.downed;
        }
        t_end = tp;
      }
      std::printf("task 2 %s seed %llu: %.1f s, %d shots, enemies down %d, friend hits %d\n",
                  tactic_name(t), static_cast<unsigned long long>(seed), t_end, tally.shots,
                  tally.enemies_down, tally.friend_hits);
      finished += bots.enemies_alive() == 0 ? 1 : 0;
      CHECK(tally.enemies_down >= 4);
      CHECK(tally.friend_hits <= tally.enemy_hits);
    }
  }
  CHECK(finished >= 7);
}

// The classes of a friend hit: the line of fire only with an enemy ahead.
void test_shot_context() {
  Task2Labels l;
  l.bearing = 0.0;
  l.affiliation = kAffEnemy;
  l.friend_in_line = 1.0;
  CHECK(shot_context(l) == ShotContext::InLine);
  l.bearing = 1.0;  // an enemy to the side, a friend in line: not the held shot
  CHECK(shot_context(l) == ShotContext::Other);
  l.bearing = 0.0;
  l.friend_in_line = 0.0;  // a clear shot: the spread hit a friend
  CHECK(shot_context(l) == ShotContext::Other);
  l.affiliation = kAffFriend;
  CHECK(shot_context(l) == ShotContext::AttendingFriend);
  l.bearing = -1.0;
  CHECK(shot_context(l) == ShotContext::AttendingFriend);
  l.affiliation = kAffNone;
  l.bearing = COIL_BEARING_NONE;
  CHECK(shot_context(l) == ShotContext::Other);
}

}  // namespace

int main() {
  test_rng();
  test_shot_context();
  test_bearing();
  test_labels();
  test_expert1();
  test_expert2();
  return checks_exit_status("arena world");
}
