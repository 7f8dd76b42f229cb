#include "expert.hpp"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace arena {

const char* tactic_name(Tactic t) {
  switch (t) {
    case Tactic::CW:
      return "CW";
    case Tactic::ACW:
      return "ACW";
    case Tactic::Mix:
      return "Mix";
  }
  return "?";
}

bool set_noise_param(NoiseModel& n, const std::string& name, const std::string& value,
                     std::string* error) {
  struct Field {
    const char* name;
    double NoiseModel::*field;
    bool angle;
  };
  static const Field fields[] = {
      {"reaction_mean", &NoiseModel::reaction_mean, false},
      {"reaction_sd", &NoiseModel::reaction_sd, false},
      {"aim_sd", &NoiseModel::aim_sd, true},
      {"run_tolerance", &NoiseModel::run_tolerance, true},
      {"p_pause_before_run", &NoiseModel::p_pause_before_run, false},
      {"p_pause_after_pickup", &NoiseModel::p_pause_after_pickup, false},
      {"p_hesitate_search", &NoiseModel::p_hesitate_search, false},
      {"steer_start", &NoiseModel::steer_start, true},
      {"steer_stop", &NoiseModel::steer_stop, true},
      {"blip_rate", &NoiseModel::blip_rate, false},
      {"p_pause_before_fire", &NoiseModel::p_pause_before_fire, false},
      {"p_pause_after_kill", &NoiseModel::p_pause_after_kill, false},
      {"fire_aim_fraction", &NoiseModel::fire_aim_fraction, false},
  };
  for (const Field& f : fields) {
    if (name != f.name) continue;
    char* end = nullptr;
    double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v)) {
      if (error) *error = "--noise " + name + ": '" + value + "' is not a number";
      return false;
    }
    n.*(f.field) = f.angle ? deg(v) : v;
    return true;
  }
  if (error) *error = "unknown noise parameter '" + name + "'";
  return false;
}

int attended_vial(const Body& body, const VialField& field, const WorldParams& w) {
  int best = -1;
  double best_abs = 0.0;
  const auto& vials = field.vials();
  for (std::size_t i = 0; i < vials.size(); ++i) {
    if (!vials[i].present || !in_view(body, vials[i].x, vials[i].y, w)) continue;
    double a = std::fabs(relative_angle(body, vials[i].x, vials[i].y));
    if (best < 0 || a < best_abs) {
      best = static_cast<int>(i);
      best_abs = a;
    }
  }
  return best;
}

Percept2 attended_bots(const Body& body, const BotField& field, const WorldParams& w) {
  Percept2 p;
  double best_any = 0.0, best_enemy = 0.0;
  const auto& ts = field.targets();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const Target& t = ts[i];
    if (!t.alive() || !in_view(body, t.body.x, t.body.y, w)) continue;
    double a = std::fabs(relative_angle(body, t.body.x, t.body.y));
    if (p.centre < 0 || a < best_any) {
      p.centre = static_cast<int>(i);
      best_any = a;
    }
    if (t.team == Team::Enemy && (p.enemy < 0 || a < best_enemy)) {
      p.enemy = static_cast<int>(i);
      best_enemy = a;
    }
  }
  return p;
}

// ---------------------------------------------------------------- turning

double TurningExpert::search_direction() {
  switch (tactic_) {
    case Tactic::CW:
      return -1.0;
    case Tactic::ACW:
      return 1.0;
    case Tactic::Mix:
      break;
  }
  return rng_.chance(0.5) ? -1.0 : 1.0;
}

void TurningExpert::turn_to_search(double now) {
  dir_ = search_direction();
  rate_ = rng_.uniform(n_.turn_rate_min, 1.0) * w_->turn_rate;
  if (rng_.chance(n_.p_hesitate_search)) {
    pause_until_ = std::fmax(pause_until_, now + rng_.uniform(n_.hesitate_min, n_.hesitate_max));
  }
}

void TurningExpert::turn_to_face(double rel, bool correction) {
  dir_ = rel >= 0.0 ? 1.0 : -1.0;
  if (correction) {
    rate_ = rng_.uniform(n_.correction_rate_min, n_.correction_rate_max) * w_->turn_rate;
    aim_error_ = rng_.normal(0.0, n_.aim_sd * 0.5);
  } else {
    rate_ = rng_.uniform(n_.turn_rate_min, 1.0) * w_->turn_rate;
    aim_error_ = rng_.normal(0.0, n_.aim_sd);
  }
}

// ---------------------------------------------------------------- Task 1

Expert1::Expert1(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed)
    : TurningExpert(tactic, noise, w, seed) {}

void Expert1::begin_search(double now) {
  mode_ = Mode::Search;
  turn_to_search(now);
}

void Expert1::begin_orient(double rel, bool correction) {
  mode_ = Mode::Orient;
  turn_to_face(rel, correction);
  steering_ = false;
}

bool Expert1::has_vial(const VialField& field) const {
  const int t = percept_.believed();
  return t >= 0 && field.vials()[static_cast<std::size_t>(t)].present;
}

Command Expert1::control(double now, const Body& self, const VialField& field, int picked) {
  Command c;
  if (picked > 0) picked_pending_ = true;
  const int truth = attended_vial(self, field, *w_);
  const int before = percept_.believed();
  bool changed = percept_.observe(truth, now, rng_, n_);
  const int target = percept_.believed();
  const bool target_ok = target >= 0 && field.vials()[static_cast<std::size_t>(target)].present;
  const double rel =
      target_ok ? relative_angle(self, field.vials()[target].x, field.vials()[target].y) : 0.0;
  if (!started_) {
    started_ = true;
    changed = true;
  }
  if (changed) {
    if (picked_pending_ && before >= 0 && rng_.chance(n_.p_pause_after_pickup)) {
      pause_until_ = now + rng_.uniform(n_.pause_after_pickup_min, n_.pause_after_pickup_max);
    }
    picked_pending_ = false;
    if (target_ok) {
      begin_orient(rel, false);
    } else {
      begin_search(now);
    }
  }
  if (now < pause_until_) return c;

  if (!target_ok) {
    // Nothing attended (or it vanished and the expert has not noticed yet):
    // a run carries on straight, a search keeps turning.
    if (mode_ == Mode::Run) {
      c.speed = w_->run_speed;
    } else {
      if (mode_ != Mode::Search) begin_search(now);
      if (now < pause_until_) return c;
      c.turn = dir_ * rate_;
    }
    return c;
  }

  switch (mode_) {
    case Mode::Search:
      begin_orient(rel, false);
      [[fallthrough]];
    case Mode::Orient: {
      double progress = dir_ * rel;  // > 0: the target is still ahead of the turn
      if (progress <= -aim_error_) {
        mode_ = Mode::Settle;
        if (std::fabs(rel) <= n_.run_tolerance) {
          settle_then_run_ = true;
          settle_until_ = rng_.chance(n_.p_pause_before_run)
                              ? now + rng_.uniform(n_.pause_before_run_min, n_.pause_before_run_max)
                              : now;
        } else {
          settle_then_run_ = false;
          settle_until_ = now + rng_.uniform(n_.settle_min, n_.settle_max);
        }
        if (settle_until_ > now) return c;
      } else {
        c.turn = dir_ * rate_;
        return c;
      }
    }
      [[fallthrough]];
    case Mode::Settle:
      if (now < settle_until_) return c;
      if (settle_then_run_) {
        mode_ = Mode::Run;
        steering_ = false;
        blip_until_ = -1.0;
      } else {
        begin_orient(rel, true);
        c.turn = dir_ * rate_;
        return c;
      }
      [[fallthrough]];
    case Mode::Run: {
      if (std::fabs(rel) > deg(30)) {
        begin_orient(rel, false);
        c.turn = dir_ * rate_;
        return c;
      }
      c.speed = w_->run_speed;
      const double dt = w_->physics_dt();
      if (now < blip_until_) {
        c.turn = blip_dir_ * n_.steer_rate;
        return c;
      }
      if (rng_.chance(n_.blip_rate * dt)) {
        blip_until_ = now + rng_.uniform(n_.blip_min, n_.blip_max);
        blip_dir_ = rng_.chance(0.5) ? 1.0 : -1.0;
        c.turn = blip_dir_ * n_.steer_rate;
        return c;
      }
      if (steering_ && std::fabs(rel) <= n_.steer_stop) steering_ = false;
      if (!steering_ && std::fabs(rel) > n_.steer_start) steering_ = true;
      if (steering_) c.turn = (rel >= 0.0 ? 1.0 : -1.0) * n_.steer_rate;
      return c;
    }
  }
  return c;
}

// ---------------------------------------------------------------- Task 2

Expert2::Expert2(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed)
    : TurningExpert(tactic, noise, w, seed) {}

void Expert2::begin_search(double now) {
  mode_ = Mode::Search;
  turn_to_search(now);
}

void Expert2::begin_orient(double rel, bool correction) {
  mode_ = Mode::Orient;
  turn_to_face(rel, correction);
}

bool Expert2::friend_ahead(const Body& self, const BotField& field) const {
  const int c = percept_.believed().centre;
  if (c < 0) return false;
  const Target& t = field.targets()[static_cast<std::size_t>(c)];
  if (!t.alive() || t.team != Team::Friend) return false;
  return std::fabs(relative_angle(self, t.body.x, t.body.y)) <= w_->ahead_half_angle;
}

bool Expert2::friend_in_line(const Body& self, const BotField& field, double range) const {
  for (const Target& t : field.targets()) {
    if (!t.alive() || t.team != Team::Friend) continue;
    const double d = distance(self, t.body.x, t.body.y);
    if (d >= range) continue;
    // The friend's disc plus a hand's breadth (0.15 m) of margin.
    const double clearance = std::atan((w_->bot_radius + 0.15) / std::fmax(d, w_->bot_radius));
    if (std::fabs(relative_angle(self, t.body.x, t.body.y)) <= clearance) return true;
  }
  return false;
}

void Expert2::plan(double now, const Body& self, const BotField& field) {
  const Percept2& p = percept_.believed();
  const auto& ts = field.targets();
  const bool enemy_ok = p.enemy >= 0 && ts[static_cast<std::size_t>(p.enemy)].alive();
  if (friend_ahead(self, field)) {
    // Faced with a friend: never fire; sweep on toward the enemy if one is
    // in view, else turn away from the friend.
    const Target& f = ts[static_cast<std::size_t>(p.centre)];
    mode_ = Mode::Avoid;
    if (enemy_ok) {
      const Target& e = ts[static_cast<std::size_t>(p.enemy)];
      dir_ = relative_angle(self, e.body.x, e.body.y) >= 0.0 ? 1.0 : -1.0;
    } else {
      double rf = relative_angle(self, f.body.x, f.body.y);
      dir_ = rf > 0.0 ? -1.0 : (rf < 0.0 ? 1.0 : search_direction());
    }
    rate_ = rng_.uniform(n_.turn_rate_min, 1.0) * w_->turn_rate;
    return;
  }
  if (enemy_ok) {
    const Target& e = ts[static_cast<std::size_t>(p.enemy)];
    double rel = relative_angle(self, e.body.x, e.body.y);
    if (std::fabs(rel) <= w_->ahead_half_angle) {
      mode_ = Mode::Settle;  // then fire
      settle_until_ = rng_.chance(n_.p_pause_before_fire)
                          ? now + rng_.uniform(n_.pause_before_fire_min, n_.pause_before_fire_max)
                          : now;
    } else {
      begin_orient(rel, false);
    }
    return;
  }
  begin_search(now);
}

bool Expert2::has_enemy(const BotField& field) const {
  const int e = percept_.believed().enemy;
  return e >= 0 && field.targets()[static_cast<std::size_t>(e)].alive();
}

Command Expert2::control(double now, const Body& self, const BotField& field, bool downed) {
  Command c;
  if (downed) kill_pending_ = true;
  const Percept2 truth = attended_bots(self, field, *w_);
  bool changed = percept_.observe(truth, now, rng_, n_);
  if (!started_) {
    started_ = true;
    changed = true;
  }
  if (changed) {
    if (kill_pending_ && rng_.chance(n_.p_pause_after_kill)) {
      pause_until_ = now + rng_.uniform(n_.pause_after_kill_min, n_.pause_after_kill_max);
    }
    kill_pending_ = false;
    plan(now, self, field);
  }
  if (now < pause_until_) return c;

  const Percept2& p = percept_.believed();
  const auto& ts = field.targets();
  const bool enemy_ok = p.enemy >= 0 && ts[static_cast<std::size_t>(p.enemy)].alive();
  // What changes continuously (a friend drifting into or out of the centre,
  // a target that died unnoticed) re-plans too.
  if (mode_ == Mode::Avoid && !friend_ahead(self, field)) plan(now, self, field);
  if (mode_ != Mode::Avoid && mode_ != Mode::Search && friend_ahead(self, field)) {
    plan(now, self, field);
  }
  if ((mode_ == Mode::Orient || mode_ == Mode::Settle || mode_ == Mode::Fire) && !enemy_ok) {
    // The target is down but the expert has not noticed: it holds still.
    return c;
  }
  if (now < pause_until_) return c;

  for (int pass = 0; pass < 2; ++pass) {
    switch (mode_) {
      case Mode::Search:
        if (enemy_ok && pass == 0) {
          plan(now, self, field);
          if (now < pause_until_) return c;
          if (mode_ != Mode::Search) continue;
        }
        c.turn = dir_ * rate_;
        return c;
      case Mode::Avoid:
        c.turn = dir_ * rate_;
        return c;
      case Mode::Orient: {
        const Target& e = ts[static_cast<std::size_t>(p.enemy)];
        double rel = relative_angle(self, e.body.x, e.body.y);
        if (dir_ * rel <= -aim_error_) {
          mode_ = Mode::Settle;
          settle_until_ = now + rng_.uniform(n_.settle_min, n_.settle_max);
          if (std::fabs(rel) <= w_->ahead_half_angle && !rng_.chance(n_.p_pause_before_fire)) {
            settle_until_ = now;
          }
          return c;
        }
        c.turn = dir_ * rate_;
        return c;
      }
      case Mode::Settle: {
        if (now < settle_until_) return c;
        const Target& e = ts[static_cast<std::size_t>(p.enemy)];
        double rel = relative_angle(self, e.body.x, e.body.y);
        if (std::fabs(rel) <= w_->ahead_half_angle) {
          mode_ = Mode::Fire;
        } else {
          begin_orient(rel, true);
          c.turn = dir_ * rate_;
          return c;
        }
      }
        [[fallthrough]];
      case Mode::Fire: {
        const Target& e = ts[static_cast<std::size_t>(p.enemy)];
        double rel = relative_angle(self, e.body.x, e.body.y);
        if (std::fabs(rel) > 1.5 * w_->ahead_half_angle) {
          begin_orient(rel, false);
          c.turn = dir_ * rate_;
          return c;
        }
        // A friend in the line of fire, nearer than the target: hold fire.
        c.fire = !friend_in_line(self, field, distance(self, e.body.x, e.body.y));
        double d = std::fmax(distance(self, e.body.x, e.body.y), w_->bot_radius);
        double radius = std::atan(w_->bot_radius / d);
        if (std::fabs(rel) > n_.fire_aim_fraction * radius) {
          c.turn = (rel >= 0.0 ? 1.0 : -1.0) * n_.steer_rate;
        }
        return c;
      }
    }
  }
  return c;
}

// ---------------------------------------------------------------- Task 3

Expert3::Expert3(Tactic tactic, const NoiseModel& noise, const WorldParams& w, std::uint64_t seed)
    : fighter_(tactic, noise, w, derive_seed(seed, 2)),
      collector_(tactic, noise, w, derive_seed(seed, 1)) {}

Command Expert3::control(double now, const Body& self, const VialField& vials, const BotField& bots,
                         int picked, bool downed) {
  // Both are stepped every time, so that each one's percept and reaction
  // delay run on whichever drives.
  const Command fight = fighter_.control(now, self, bots, downed);
  const Command collect = collector_.control(now, self, vials, picked);
  if (fighter_.has_enemy(bots)) {
    driver_ = 2;
    return fight;
  }
  if (collector_.has_vial(vials)) {
    driver_ = 1;
    return collect;
  }
  driver_ = 0;
  return fight;
}

}  // namespace arena
