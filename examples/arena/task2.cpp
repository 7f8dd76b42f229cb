#include "task2.hpp"

#include <cmath>
#include <vector>

namespace arena {

BotField::BotField(const WorldParams& w, std::uint64_t seed, Vec2 keep_clear) : w_(&w), rng_(seed) {
  const int n = w.friends + w.enemies;
  const double margin = 1.0;
  for (int i = 0; i < n; ++i) {
    Target t;
    t.team = i < w.enemies ? Team::Enemy : Team::Friend;
    t.health = w.hits_to_down;
    for (int attempt = 0; attempt < 1000; ++attempt) {
      t.body.x = rng_.uniform(margin, w.width - margin);
      t.body.y = rng_.uniform(margin, w.height - margin);
      bool ok = std::hypot(t.body.x - keep_clear.x, t.body.y - keep_clear.y) >= 3.0;
      for (const Target& o : targets_) {
        if (std::hypot(t.body.x - o.body.x, t.body.y - o.body.y) < 1.5) ok = false;
      }
      if (ok) break;
    }
    t.body.heading = wrap(rng_.uniform(-kPi, kPi));
    targets_.push_back(t);
  }
}

void BotField::step(double dt) {
  if (w_->target_speed <= 0.0) return;
  const double margin = 1.0;
  for (Target& t : targets_) {
    if (!t.alive()) continue;
    // A slow random walk of the heading; turn back from the walls.
    double turn = rng_.normal(0.0, deg(60));
    double nx = t.body.x + w_->target_speed * std::cos(t.body.heading) * 0.5;
    double ny = t.body.y + w_->target_speed * std::sin(t.body.heading) * 0.5;
    if (nx < margin || nx > w_->width - margin || ny < margin || ny > w_->height - margin) {
      double to_centre = std::atan2(w_->height / 2 - t.body.y, w_->width / 2 - t.body.x);
      turn = wrap(to_centre - t.body.heading) / 0.5;
    }
    Command c;
    c.turn = turn;
    c.speed = w_->target_speed;
    t.body.step(c, dt, *w_);
  }
}

ShotResult BotField::shoot(const Body& shooter, double spread_angle) {
  const double dir = shooter.heading + spread_angle;
  const double ux = std::cos(dir), uy = std::sin(dir);
  ShotResult r;
  double best = 0.0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Target& t = targets_[i];
    if (!t.alive()) continue;
    double dx = t.body.x - shooter.x, dy = t.body.y - shooter.y;
    double along = dx * ux + dy * uy;
    if (along <= 0.0) continue;
    double across = std::fabs(dx * uy - dy * ux);
    if (across > w_->bot_radius) continue;
    if (w_->view_range > 0.0 && along > w_->view_range) continue;
    if (r.target < 0 || along < best) {
      r.target = static_cast<int>(i);
      best = along;
    }
  }
  if (r.target >= 0) {
    Target& t = targets_[static_cast<std::size_t>(r.target)];
    t.health -= 1;
    r.downed = !t.alive();
  }
  return r;
}

int BotField::enemies_alive() const {
  int n = 0;
  for (const Target& t : targets_) n += (t.team == Team::Enemy && t.alive()) ? 1 : 0;
  return n;
}

void BotField::alive(std::vector<double>& xy, std::vector<int>& index) const {
  xy.clear();
  index.clear();
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if (!targets_[i].alive()) continue;
    xy.push_back(targets_[i].body.x);
    xy.push_back(targets_[i].body.y);
    index.push_back(static_cast<int>(i));
  }
}

void Tally::add(const ShotResult& r, const BotField& f) {
  ++shots;
  if (r.target < 0) return;
  const Target& t = f.targets()[static_cast<std::size_t>(r.target)];
  if (t.team == Team::Enemy) {
    ++enemy_hits;
    enemies_down += r.downed ? 1 : 0;
  } else {
    ++friend_hits;
    friends_down += r.downed ? 1 : 0;
  }
}

}  // namespace arena
