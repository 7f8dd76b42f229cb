#include "world.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace arena {

double wrap(double angle) {
  double r = std::remainder(angle, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  if (r > kPi) r = kPi;
  return r;
}

namespace {

struct Field {
  const char* name;
  double WorldParams::*d;
  int WorldParams::*i;
  bool angle;
};

const Field kFields[] = {
    {"width", &WorldParams::width, nullptr, false},
    {"height", &WorldParams::height, nullptr, false},
    {"sensor_hz", &WorldParams::sensor_hz, nullptr, false},
    {"physics_substeps", nullptr, &WorldParams::physics_substeps, false},
    {"physics_hz", &WorldParams::physics_hz, nullptr, false},
    {"bot_radius", &WorldParams::bot_radius, nullptr, false},
    {"view_half_angle", &WorldParams::view_half_angle, nullptr, true},
    {"ahead_half_angle", &WorldParams::ahead_half_angle, nullptr, true},
    {"view_range", &WorldParams::view_range, nullptr, false},
    {"run_speed", &WorldParams::run_speed, nullptr, false},
    {"turn_rate", &WorldParams::turn_rate, nullptr, true},
    {"demo_seconds", &WorldParams::demo_seconds, nullptr, false},
    {"act_seconds", &WorldParams::act_seconds, nullptr, false},
    {"task2_cap", &WorldParams::task2_cap, nullptr, false},
    {"task3_seconds", &WorldParams::task3_seconds, nullptr, false},
    {"vial_inset", &WorldParams::vial_inset, nullptr, false},
    {"vial_respawn", &WorldParams::vial_respawn, nullptr, false},
    {"pickup_radius", &WorldParams::pickup_radius, nullptr, false},
    {"friends", nullptr, &WorldParams::friends, false},
    {"enemies", nullptr, &WorldParams::enemies, false},
    {"target_speed", &WorldParams::target_speed, nullptr, false},
    {"hits_to_down", nullptr, &WorldParams::hits_to_down, false},
    {"fire_rate", &WorldParams::fire_rate, nullptr, false},
    {"shot_spread", &WorldParams::shot_spread, nullptr, true},
    {"follow_back", &WorldParams::follow_back, nullptr, false},
    {"follow_side", &WorldParams::follow_side, nullptr, false},
    {"follower_speed", &WorldParams::follower_speed, nullptr, false},
    {"follower_turn", &WorldParams::follower_turn, nullptr, true},
};

}  // namespace

bool set_world_param(WorldParams& p, const std::string& name, const std::string& value,
                     std::string* error) {
  for (const Field& f : kFields) {
    if (name != f.name) continue;
    char* end = nullptr;
    double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v)) {
      if (error) *error = "world parameter " + name + ": '" + value + "' is not a number";
      return false;
    }
    if (f.i) {
      p.*(f.i) = static_cast<int>(v);
    } else {
      p.*(f.d) = f.angle ? deg(v) : v;
    }
    if (f.i == &WorldParams::physics_substeps) p.physics_substeps_set = true;
    // The physics step stays 1/physics_hz at every sensor rate (as near as
    // a whole number of steps per sensor cycle allows).
    if (!p.physics_substeps_set && p.sensor_hz > 0 && p.physics_hz > 0 &&
        (f.d == &WorldParams::sensor_hz || f.d == &WorldParams::physics_hz)) {
      p.physics_substeps = static_cast<int>(std::fmax(1.0, std::round(p.physics_hz / p.sensor_hz)));
    }
    bool ok = p.width > 2 * p.bot_radius && p.height > 2 * p.bot_radius && p.sensor_hz > 0 &&
              p.physics_hz > 0 && p.physics_substeps >= 1 && p.view_half_angle > 0 &&
              p.ahead_half_angle >= 0 && p.turn_rate > 0 && p.demo_seconds > 0 &&
              p.task3_seconds > 0 && p.act_seconds >= 0 && p.friends >= 0 && p.enemies >= 1 &&
              p.hits_to_down >= 1 && p.fire_rate > 0;
    if (!ok && error) *error = "world parameter " + name + "=" + value + " is out of range";
    return ok;
  }
  if (error) *error = "unknown world parameter '" + name + "'";
  return false;
}

std::vector<std::string> describe_world(const WorldParams& p) {
  std::vector<std::string> out;
  for (const Field& f : kFields) {
    char buf[96];
    if (f.i) {
      std::snprintf(buf, sizeof buf, "%s=%d", f.name, p.*(f.i));
    } else {
      double v = p.*(f.d);
      std::snprintf(buf, sizeof buf, "%s=%g", f.name, f.angle ? to_deg(v) : v);
    }
    out.emplace_back(buf);
  }
  return out;
}

void clamp_to_cavern(double& x, double& y, double r, const WorldParams& w) {
  if (x < r) x = r;
  if (x > w.width - r) x = w.width - r;
  if (y < r) y = r;
  if (y > w.height - r) y = w.height - r;
}

void Body::step(const Command& c, double dt, const WorldParams& w) {
  turn = c.turn;
  heading = wrap(heading + c.turn * dt);
  double nx = x + c.speed * std::cos(heading) * dt;
  double ny = y + c.speed * std::sin(heading) * dt;
  clamp_to_cavern(nx, ny, w.bot_radius, w);
  speed = std::hypot(nx - x, ny - y) / dt;
  x = nx;
  y = ny;
}

double relative_angle(const Body& b, double tx, double ty) {
  double dx = tx - b.x, dy = ty - b.y;
  if (dx == 0.0 && dy == 0.0) return 0.0;
  return wrap(std::atan2(dy, dx) - b.heading);
}

double distance(const Body& b, double tx, double ty) { return std::hypot(tx - b.x, ty - b.y); }

bool in_view(const Body& b, double tx, double ty, const WorldParams& w) {
  if (std::fabs(relative_angle(b, tx, ty)) > w.view_half_angle) return false;
  return w.view_range <= 0.0 || distance(b, tx, ty) <= w.view_range;
}

}  // namespace arena
