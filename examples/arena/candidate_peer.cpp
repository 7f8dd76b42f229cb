#include "candidate_peer.hpp"

namespace arena {

void CandidateTree::fit(const std::vector<SymbolicCandidate>& candidates,
                        TreeCloner::Unseen unseen) {
  tree_ = TreeCloner();
  tree_.set_unseen(unseen);
  cases_ = 0;
  for (const SymbolicCandidate& c : candidates) {
    tree_.record(c.perception, c.actions);
    ++cases_;
  }
  tree_.fit();
}

}  // namespace arena
