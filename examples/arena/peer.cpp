#include "peer.hpp"

#include <map>
#include <vector>

namespace arena {

void Cloner::record(const std::vector<double>& perception, const std::vector<double>& actions) {
  ++counts_[perception][actions];
}

StateDecision Cloner::decide(const std::vector<double>& perception) const {
  StateDecision d;
  auto it = counts_.find(perception);
  if (it == counts_.end()) return d;
  // std::map iterates in a fixed order, so ties resolve the same way every
  // run: the first (smallest) action vector is the decision.
  const std::vector<double>* best = nullptr;
  const std::vector<double>* second = nullptr;
  long best_n = -1, second_n = -1;
  for (const auto& [action, n] : it->second) {
    if (n > best_n) {
      second = best;
      second_n = best_n;
      best = &action;
      best_n = n;
    } else if (n > second_n) {
      second = &action;
      second_n = n;
    }
  }
  d.best.decided = true;
  d.best.actions = *best;
  if (second && second_n == best_n) {
    d.tie = true;
    d.runner_up.decided = true;
    d.runner_up.actions = *second;
  }
  return d;
}

}  // namespace arena
