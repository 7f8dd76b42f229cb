// Task 2: sixteen unarmed bots, eight friends and eight enemies, wandering
// slowly through the cavern.  A bot hit hits_to_down times disappears.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "rng.hpp"
#include "world.hpp"

namespace arena {

enum class Team { Friend = 1, Enemy = 2 };

struct Target {
  Body body;
  Team team = Team::Friend;
  int health = 0;
  bool alive() const { return health > 0; }
};

struct ShotResult {
  int target = -1;  // index hit, or -1
  bool downed = false;
};

class BotField {
 public:
  // Places the bots at random (seeded), clear of `keep_clear` by 3 m.
  BotField(const WorldParams& w, std::uint64_t seed, Vec2 keep_clear);
  // Advances the wandering by dt.
  void step(double dt);
  // A shot from shooter along its heading plus `spread_angle`: hits the
  // nearest live bot whose disc the ray crosses.
  ShotResult shoot(const Body& shooter, double spread_angle);
  const std::vector<Target>& targets() const { return targets_; }
  // Replaces the bots (scripted states in the tests).
  void set_targets(std::vector<Target> t) { targets_ = std::move(t); }
  int enemies_alive() const;
  // (x, y) pairs of the live bots and their indices into targets().
  void alive(std::vector<double>& xy, std::vector<int>& index) const;

 private:
  const WorldParams* w_;
  Rng rng_;
  std::vector<Target> targets_;
};

// Counts of what one shooter did to the bots.
struct Tally {
  int shots = 0;
  int enemy_hits = 0;
  int friend_hits = 0;
  int enemies_down = 0;
  int friends_down = 0;
  // Of the friend hits, those the acting loop classed by what the shooter
  // perceived as it fired (its own bearing helper): attending an enemy
  // ahead with a friend in the line of fire, nearer (what the expert's
  // rule holds fire for), and attending a friend.
  int friend_hits_in_line = 0;
  int friend_hits_attending_friend = 0;
  void add(const ShotResult& r, const BotField& f);
};

}  // namespace arena
