// The tree peer: behaviour cloning as a user would run it, a decision tree
// grown on the demonstration's ticks (the perceptual state of each tick,
// the expert's action vector as its class) and pruned.  Unlike the
// majority-vote peer (peer.hpp), it generalises: a state never seen is
// decided by the branch its relevant channels lead to, so irrelevant
// channels it never split on cost it nothing.
//
// C4.5 on nominal attributes, as Quinlan wrote it and Weka's J48 runs it
// by default: a multiway split per perception channel, chosen by gain
// ratio among the channels whose information gain is at least the mean
// (which keeps many-labelled channels from winning on split information
// alone); no split leaves fewer than two branches with two ticks each;
// then pessimistic (subtree-replacement) pruning at confidence 0.25.  A
// label a split never saw is decided by that node's majority.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "scoring.hpp"

namespace arena {

class TreeCloner {
 public:
  void record(const std::vector<double>& perception, const std::vector<double>& actions);
  // Grows and (unless told not to, for the tests) prunes the tree on
  // everything recorded; call before decide.
  void fit(bool prune_tree = true);
  StateDecision decide(const std::vector<double>& perception) const;
  std::size_t leaves() const;
  // The channels some split tests (perception indices).
  std::vector<int> split_channels() const;

  // C4.5's defaults.
  static constexpr double kConfidence = 0.25;
  static constexpr long kMinTicksPerBranch = 2;

 private:
  struct Node {
    int channel = -1;                            // -1: a leaf
    std::map<double, int> child;                 // label -> node index
    std::map<std::vector<double>, long> counts;  // action vector -> ticks here
  };
  int grow(const std::vector<std::size_t>& rows, std::vector<bool>& used);
  // Estimated errors of the subtree at `node` (pruning it where a leaf
  // would do no worse).
  double prune(int node);

  std::vector<std::vector<double>> x_;
  std::vector<std::vector<double>> y_;
  std::vector<Node> nodes_;
};

// C4.5's pessimistic estimate: the extra errors to add to `errors` observed
// among `n` cases, the upper limit of the binomial at confidence cf (Weka's
// Stats.addErrs).
double pessimistic_extra_errors(double n, double errors, double cf);

}  // namespace arena
