#include "features.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace arena {

namespace {

void check(coil_status s, const char* what) {
  if (s == COIL_OK) return;
  throw std::runtime_error(std::string(what) + ": " + coil_status_get_string(s) + ": " +
                           coil_error_get(nullptr));
}

}  // namespace

bool set_feature_param(FeatureParams& f, const std::string& name, const std::string& value,
                       std::string* error) {
  char* end = nullptr;
  double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v) || v < 0) {
    if (error) *error = "--features " + name + ": '" + value + "' is not a number >= 0";
    return false;
  }
  if (name == "turn_dead_band") {
    f.turn_dead_band = deg(v);
  } else if (name == "motion_dead_band") {
    f.motion_dead_band = v;
  } else if (name == "forward_half_angle") {
    f.forward_half_angle = deg(v);
  } else {
    if (error) *error = "unknown feature parameter '" + name + "'";
    return false;
  }
  return true;
}

coil_view_cone make_cone(const WorldParams& w) {
  coil_view_cone cone{};
  cone.struct_size = sizeof cone;
  cone.half_angle = w.view_half_angle;
  cone.ahead_half_angle = w.ahead_half_angle;
  cone.range = w.view_range;
  return cone;
}

Bearing bearing_of(const Body& observer, const coil_view_cone& cone, const std::vector<double>& xy,
                   const std::vector<int>& index) {
  Bearing b;
  int32_t chosen = -1;
  check(coil_feature_classify_bearing(observer.x, observer.y, observer.heading, &cone,
                                      xy.empty() ? nullptr : xy.data(),
                                      static_cast<uint32_t>(index.size()), &b.label, &chosen),
        "coil_feature_classify_bearing");
  b.target = chosen >= 0 ? index[static_cast<std::size_t>(chosen)] : -1;
  return b;
}

double distance_band(double metres) {
  if (metres <= 2.0) return kDistWithin2;
  if (metres <= 5.0) return kDistWithin5;
  if (metres <= 10.0) return kDistWithin10;
  return kDistFar;
}

double friend_in_line(const Body& observer, const BotField& field, const std::vector<double>& xy,
                      const std::vector<int>& index, int attended, const WorldParams& w) {
  // The attended target's range, from the same positions.
  double range = -1.0;
  for (std::size_t i = 0; i < index.size(); ++i) {
    if (index[i] == attended) range = distance(observer, xy[2 * i], xy[2 * i + 1]);
  }
  if (range < 0.0) return 0.0;  // nothing attended
  const auto& ts = field.targets();
  for (std::size_t i = 0; i < index.size(); ++i) {
    if (index[i] == attended || ts[static_cast<std::size_t>(index[i])].team != Team::Friend) {
      continue;
    }
    const double tx = xy[2 * i], ty = xy[2 * i + 1];
    const double d = distance(observer, tx, ty);
    if (d >= range) continue;
    // The expert's rule (expert.cpp): the friend's disc plus 0.15 m.
    const double clearance = std::atan((w.bot_radius + 0.15) / std::fmax(d, w.bot_radius));
    if (std::fabs(relative_angle(observer, tx, ty)) <= clearance) return 1.0;
  }
  return 0.0;
}

void ExpertObserver::motion_labels(const Body& expert, double& rotation, double* motion) {
  const double dt = w_->sensor_dt();
  if (!primed_) {
    primed_ = true;
    last_ = expert;
    rotation = 0.0;
    if (motion) *motion = 0.0;
    return;
  }
  check(coil_feature_classify_turn(last_.heading, expert.heading, dt, f_.turn_dead_band, &rotation),
        "coil_feature_classify_turn");
  if (motion) {
    check(coil_feature_classify_motion(expert.x - last_.x, expert.y - last_.y, dt, expert.heading,
                                       f_.motion_dead_band, f_.forward_half_angle, motion),
          "coil_feature_classify_motion");
  }
  last_ = expert;
}

Task1Labels ExpertObserver::observe1(const Body& imitator, const Body& expert,
                                     const VialField& field) {
  Task1Labels l;
  motion_labels(expert, l.rotation, &l.motion);
  // Only the vials in the imitator's own view cone are known to it.
  xy_.clear();
  index_.clear();
  const auto& vials = field.vials();
  for (std::size_t i = 0; i < vials.size(); ++i) {
    if (!vials[i].present || !in_view(imitator, vials[i].x, vials[i].y, *w_)) continue;
    xy_.push_back(vials[i].x);
    xy_.push_back(vials[i].y);
    index_.push_back(static_cast<int>(i));
  }
  const Bearing b = bearing_of(expert, cone_, xy_, index_);
  l.bearing = b.label;
  if (b.target >= 0) {
    const Vial& v = vials[static_cast<std::size_t>(b.target)];
    l.distance = distance_band(distance(expert, v.x, v.y));
  }
  return l;
}

Task2Labels ExpertObserver::observe2(const Body& imitator, const Body& expert, bool expert_firing,
                                     const BotField& field) {
  Task2Labels l;
  motion_labels(expert, l.rotation, nullptr);
  l.firing = expert_firing ? 1.0 : 0.0;
  xy_.clear();
  index_.clear();
  const auto& ts = field.targets();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (!ts[i].alive() || !in_view(imitator, ts[i].body.x, ts[i].body.y, *w_)) continue;
    xy_.push_back(ts[i].body.x);
    xy_.push_back(ts[i].body.y);
    index_.push_back(static_cast<int>(i));
  }
  Bearing b = bearing_of(expert, cone_, xy_, index_);
  l.bearing = b.label;
  if (b.target >= 0) {
    l.affiliation =
        ts[static_cast<std::size_t>(b.target)].team == Team::Enemy ? kAffEnemy : kAffFriend;
  }
  l.friend_in_line = friend_in_line(expert, field, xy_, index_, b.target, *w_);
  return l;
}

ShotContext shot_context(const Task2Labels& seen) {
  if (seen.affiliation == double(kAffEnemy) && seen.bearing == 0.0 && seen.friend_in_line == 1.0)
    return ShotContext::InLine;
  if (seen.affiliation == double(kAffFriend)) return ShotContext::AttendingFriend;
  return ShotContext::Other;
}

Task1Labels own_perception1(const Body& self, const VialField& field, const WorldParams& w) {
  std::vector<double> xy;
  std::vector<int> index;
  field.present(xy, index);
  const Bearing b = bearing_of(self, make_cone(w), xy, index);
  Task1Labels l;
  l.bearing = b.label;
  if (b.target >= 0) {
    const Vial& v = field.vials()[static_cast<std::size_t>(b.target)];
    l.distance = distance_band(distance(self, v.x, v.y));
  }
  return l;
}

Task2Labels own_perception2(const Body& self, const BotField& field, const WorldParams& w) {
  std::vector<double> xy;
  std::vector<int> index;
  field.alive(xy, index);
  Bearing b = bearing_of(self, make_cone(w), xy, index);
  Task2Labels l;
  l.bearing = b.label;
  if (b.target >= 0) {
    l.affiliation = field.targets()[static_cast<std::size_t>(b.target)].team == Team::Enemy
                        ? kAffEnemy
                        : kAffFriend;
  }
  // The imitator's own candidates: the targets in its own view cone (the
  // bearing helper chose among them; the rest are out of sight).
  std::vector<double> seen_xy;
  std::vector<int> seen;
  for (std::size_t i = 0; i < index.size(); ++i) {
    if (!in_view(self, xy[2 * i], xy[2 * i + 1], w)) continue;
    seen_xy.push_back(xy[2 * i]);
    seen_xy.push_back(xy[2 * i + 1]);
    seen.push_back(index[i]);
  }
  l.friend_in_line = friend_in_line(self, field, seen_xy, seen, b.target, w);
  return l;
}

// ------------------------------------------------------------------ Task 3

void Candidates3::clear() {
  enemy_xy.clear();
  vial_xy.clear();
  friend_xy.clear();
  enemy.clear();
  vial.clear();
  friend_.clear();
}

void attend3(const Body& observer, const coil_view_cone& cone, const Candidates3& c,
             double& bearing, double& kind) {
  bearing = COIL_BEARING_NONE;
  kind = kKindNone;
  const std::vector<double>* xy[3] = {&c.enemy_xy, &c.vial_xy, &c.friend_xy};
  const std::vector<int>* index[3] = {&c.enemy, &c.vial, &c.friend_};
  const double kinds[3] = {kKindEnemy, kKindVial, kKindFriend};
  for (int g = 0; g < 3; ++g) {
    if (index[g]->empty()) continue;
    const Bearing b = bearing_of(observer, cone, *xy[g], *index[g]);
    if (b.target < 0) continue;
    bearing = b.label;
    kind = kinds[g];
    return;
  }
}

namespace {

// The candidates of Task 3: present vials and live bots, those `viewer`
// can see when `viewer` is given (the observing imitator), else all.
void candidates3(const Body* viewer, const VialField& vials, const BotField& bots,
                 const WorldParams& w, Candidates3& c) {
  c.clear();
  const auto& vs = vials.vials();
  for (std::size_t i = 0; i < vs.size(); ++i) {
    if (!vs[i].present || (viewer && !in_view(*viewer, vs[i].x, vs[i].y, w))) continue;
    c.vial_xy.push_back(vs[i].x);
    c.vial_xy.push_back(vs[i].y);
    c.vial.push_back(static_cast<int>(i));
  }
  const auto& ts = bots.targets();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (!ts[i].alive() || (viewer && !in_view(*viewer, ts[i].body.x, ts[i].body.y, w))) continue;
    const bool enemy = ts[i].team == Team::Enemy;
    (enemy ? c.enemy_xy : c.friend_xy).push_back(ts[i].body.x);
    (enemy ? c.enemy_xy : c.friend_xy).push_back(ts[i].body.y);
    (enemy ? c.enemy : c.friend_).push_back(static_cast<int>(i));
  }
}

}  // namespace

Task3Labels ExpertObserver::observe3(const Body& imitator, const Body& expert, bool expert_firing,
                                     const VialField& vials, const BotField& bots) {
  Task3Labels l;
  motion_labels(expert, l.rotation, &l.motion);
  l.firing = expert_firing ? 1.0 : 0.0;
  candidates3(&imitator, vials, bots, *w_, c3_);
  attend3(expert, cone_, c3_, l.bearing, l.kind);
  return l;
}

Task3Labels own_perception3(const Body& self, const VialField& vials, const BotField& bots,
                            const WorldParams& w) {
  Candidates3 c;
  candidates3(nullptr, vials, bots, w, c);
  Task3Labels l;
  attend3(self, make_cone(w), c, l.bearing, l.kind);
  return l;
}

}  // namespace arena
