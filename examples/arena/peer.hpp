// The peer: plain behaviour cloning on the same demonstration.  Per sensor
// tick it counts the expert's action vector (the action channels' labels,
// as the learner heard them) in the perceptual state of that tick; its
// policy is the most frequent action per state -- what a per-tick decision
// tree amounts to when the states are discrete.  A state never seen has no
// decision; two actions with the same count are a tie (half each).
#pragma once

#include <map>
#include <vector>

#include "scoring.hpp"

namespace arena {

class Cloner {
 public:
  void record(const std::vector<double>& perception, const std::vector<double>& actions);
  StateDecision decide(const std::vector<double>& perception) const;
  std::size_t states() const { return counts_.size(); }

 private:
  std::map<std::vector<double>, std::map<std::vector<double>, long>> counts_;
};

}  // namespace arena
