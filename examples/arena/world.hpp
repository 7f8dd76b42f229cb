// The simulated cavern: an axis-aligned rectangle, bots with a pose, a turn
// rate and a speed, view cones, and time advanced in fixed physics steps
// inside a slower sensor cycle.  Angles are radians, measured anticlockwise
// (x right, y up), as libcoil's feature helpers measure them; a clockwise
// turn rate is negative here and has label 1 in the rotation channel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace arena {

constexpr double kPi = 3.14159265358979323846;
inline constexpr double deg(double d) { return d * kPi / 180.0; }
inline constexpr double to_deg(double r) { return r * 180.0 / kPi; }

// angle wrapped into (-pi, pi].
double wrap(double angle);

// Every number the simulation uses that is not part of the expert's noise
// model (expert.hpp).  Defaults are the ones in docs/ARENA.md; `--world
// name=value` changes them.
struct WorldParams {
  double width = 20.0;        // m, cavern extent along x
  double height = 14.0;       // m, along y
  double sensor_hz = 10.0;    // sensor cycles per second
  int physics_substeps = 10;  // fixed physics steps per sensor cycle
  // The physics rate physics_substeps follows when sensor_hz changes (unless
  // physics_substeps was set itself), so that the world, the expert and the
  // bots move the same way at every sensor rate; only the sampling changes.
  double physics_hz = 100.0;
  bool physics_substeps_set = false;
  double bot_radius = 0.4;            // m
  double view_half_angle = deg(45);   // view cone: 90 degrees wide
  double ahead_half_angle = deg(10);  // within this of the heading: "ahead"
  double view_range = 0.0;            // m; <= 0: unlimited
  double run_speed = 4.0;             // m/s, forward
  double turn_rate = deg(120);        // rad/s, full turn rate
  double demo_seconds = 60.0;         // Task 1 demonstration; Task 2's cap is task2_cap
  double act_seconds = 60.0;          // imitator acting alone
  double task2_cap = 120.0;           // s, Task 2 demonstration ends by then
  double task3_seconds = 120.0;       // s, Task 3 demonstration (vials, friends, enemies)
  // Task 1
  double vial_inset = 2.5;     // m from each of the two nearest walls
  double vial_respawn = 10.0;  // s after pick-up
  double pickup_radius = 0.8;  // m
  // Task 2
  int friends = 8;
  int enemies = 8;
  double target_speed = 0.25;  // m/s, wandering
  int hits_to_down = 8;
  double fire_rate = 2.5;         // shots per second while the trigger is held
  double shot_spread = deg(1.5);  // s.d. of a shot's direction
  // The imitator while observing
  double follow_back = 2.0;         // m behind the expert
  double follow_side = 1.0;         // m to its right
  double follower_speed = 7.0;      // m/s, at most
  double follower_turn = deg(240);  // rad/s, at most

  double sensor_dt() const { return 1.0 / sensor_hz; }
  double physics_dt() const { return sensor_dt() / physics_substeps; }
};

// Sets one WorldParams field by name (angles in degrees); false if unknown
// or the value does not parse.
bool set_world_param(WorldParams& p, const std::string& name, const std::string& value,
                     std::string* error);
// "name=value" lines for every field, for --help and the report.
std::vector<std::string> describe_world(const WorldParams& p);

struct Vec2 {
  double x = 0.0, y = 0.0;
};

// What a bot does during one physics step.
struct Command {
  double turn = 0.0;   // rad/s, positive anticlockwise
  double speed = 0.0;  // m/s along the heading, negative backward
  bool fire = false;   // trigger held
};

struct Body {
  double x = 0.0, y = 0.0, heading = 0.0;
  double turn = 0.0, speed = 0.0;  // the rates of the last step
  void step(const Command& c, double dt, const WorldParams& w);
  Vec2 pos() const { return {x, y}; }
};

// Keeps a point of radius r inside the cavern.
void clamp_to_cavern(double& x, double& y, double r, const WorldParams& w);

// Relative angle of (tx, ty) seen from body, positive = anticlockwise side.
double relative_angle(const Body& b, double tx, double ty);
double distance(const Body& b, double tx, double ty);
// Inside the body's view cone (half angle and range of w).
bool in_view(const Body& b, double tx, double ty, const WorldParams& w);

}  // namespace arena
