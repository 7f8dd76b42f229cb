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
//
// Cases may carry weights and unknown values (NaN), handled as C4.5 does:
// a split's gain is computed on the cases that know the channel and
// scaled by their share of the weight, its split information counts the
// unknown ones as one more branch, and an unknown case goes down every
// branch with its weight shared in proportion to the known weight there.
// The per-tick tree has neither; the SVII-A tree on symbolic candidates
// (candidate_peer.hpp) has both: a candidate says nothing of a channel
// outside its P-span.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "scoring.hpp"

namespace arena {

class TreeCloner {
 public:
  // What decides a label a split never saw: C4.5's node majority (the
  // peers), or the node's situations as libcoil's SVII-A tree decides it
  // (its oracle in tests/test_library_tree.cpp): each leaf below votes for
  // its class with its confidence, and so do the node's cases that do not
  // know the channel, as one group; most confidence wins, equal to the
  // node's majority stays with it, else the first met (the group, then the
  // leaves in label order).
  enum class Unseen { NodeMajority, Situations };
  void set_unseen(Unseen u) { unseen_ = u; }

  // One case: NaN in `perception` is an unknown value.
  void record(const std::vector<double>& perception, const std::vector<double>& actions,
              double weight = 1.0);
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
    int channel = -1;                               // -1: a leaf
    std::map<double, int> child;                    // label -> node index
    std::map<std::vector<double>, double> counts;   // action vector -> weight here
    std::map<std::vector<double>, double> unknown;  // of them, not knowing `channel`
  };
  struct Row {
    std::size_t at;  // index of the case
    double weight;   // its weight at this node
  };
  int grow(const std::vector<Row>& rows, std::vector<bool>& used);
  // Estimated errors of the subtree at `node` (pruning it where a leaf
  // would do no worse).
  double prune(int node);
  // Unseen::Situations at `node`: the class, and a tie's other class (or
  // nullptr).
  const std::vector<double>* situations(int node, const std::vector<double>** tied) const;
  Unseen unseen_ = Unseen::NodeMajority;

  std::vector<std::vector<double>> x_;
  std::vector<std::vector<double>> y_;
  std::vector<double> w_;
  std::vector<Node> nodes_;
};

// C4.5's pessimistic estimate: the extra errors to add to `errors` observed
// among `n` cases, the upper limit of the binomial at confidence cf (Weka's
// Stats.addErrs).
double pessimistic_extra_errors(double n, double errors, double cf);

}  // namespace arena
