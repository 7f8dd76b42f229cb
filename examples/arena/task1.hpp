// Task 1: four health vials near the corners of the cavern, each the same
// distance from its two nearest walls, re-spawning a fixed time after a bot
// picks it up.
#pragma once

#include <utility>
#include <vector>

#include "world.hpp"

namespace arena {

struct Vial {
  double x = 0.0, y = 0.0;
  bool present = true;
  double respawn_at = 0.0;
};

class VialField {
 public:
  explicit VialField(const WorldParams& w);
  // Re-spawns what is due, then lets `picker` pick up every present vial
  // within reach; returns how many it picked.
  int update(double now, const Body& picker);
  const std::vector<Vial>& vials() const { return vials_; }
  // Replaces the vials (scripted states in the tests).
  void set_vials(std::vector<Vial> v) { vials_ = std::move(v); }
  // (x, y) pairs of the present vials and their indices into vials().
  void present(std::vector<double>& xy, std::vector<int>& index) const;

 private:
  const WorldParams* w_;
  std::vector<Vial> vials_;
};

}  // namespace arena
