// The SVII-A tree: the paper's decision tree on "a purely symbolic form of
// the M-E Candidates that arrived in MTM" (Wood & Bryson, SVII-A), which
// scored 100 % on Task 1 and Good in every Task 2 trial there.  Its cases
// are libcoil's candidates (Learner::candidates(), read through the
// experimental interface): the perception channels of the P-span, each at
// its nearest label, and the action vector of the A-span (rest labels
// elsewhere) as the class.  A channel outside the P-span is unknown: the
// candidate does not condition on it, so C4.5 sends it down every branch
// of a split there (tree_peer.hpp).  Every candidate is a case, of either
// kind, as the paper says ("the M-E Candidates that arrived in MTM"):
// Motivation candidates alone lose the states where the expert was already
// doing what the new perception asks (Task 1's search turn continues when
// the vial appears on that side, so those candidates are Expectation
// ones); docs/ARENA.md has both figures.  Grown and pruned as the per-tick
// tree is; an action map comes out of it the same way (a state is decided
// by the leaf its labels lead to).
#pragma once

#include <cstddef>
#include <vector>

#include "scoring.hpp"
#include "tree_peer.hpp"

namespace arena {

// One M-E candidate in the order of the learner's perception and action
// channels: a perception channel outside the P-span is NaN (unknown), an
// action channel outside the A-span its rest label (what an item over that
// span would do there).
struct SymbolicCandidate {
  bool motivation = true;  // the perception started first
  std::vector<double> perception;
  std::vector<double> actions;
};

class CandidateTree {
 public:
  // Grows (and prunes) the tree on the candidates; `unseen` as
  // TreeCloner's (the peer row: C4.5's node majority).
  void fit(const std::vector<SymbolicCandidate>& candidates,
           TreeCloner::Unseen unseen = TreeCloner::Unseen::NodeMajority);
  StateDecision decide(const std::vector<double>& perception) const {
    return tree_.decide(perception);
  }
  std::size_t cases() const { return cases_; }
  std::size_t leaves() const { return tree_.leaves(); }
  std::vector<int> split_channels() const { return tree_.split_channels(); }

 private:
  TreeCloner tree_;
  std::size_t cases_ = 0;
};

}  // namespace arena
