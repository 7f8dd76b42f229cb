// The paper's SVII-A decision tree, for the states no item matches
// (COIL_NO_MATCH_TREE, docs/DESIGN.md "The SVII-A tree").
//
// Wood & Bryson's best result was not COIL's items but a decision tree on
// "a purely symbolic form of the M-E Candidates that arrived in MTM": 100 %
// on Task 1.  Items decide where they match; where none does, this tree,
// grown on the candidates mid-term memory holds, decides instead.  A case
// is one candidate: on each usable perception channel of its P-span, the
// declared label nearest its P-prototype; its class, the action labels
// nearest its A-prototype on its A-span (rest labels elsewhere: what an
// item over that span would do).  A channel outside the P-span is unknown:
// the candidate does not condition on it.
//
// One A-event, one vote per distinct case.  A closing A-event pairs its
// A-subevents with the subevents of every P-event it overlaps, and a
// channel outside the usable ones (a distractor that changes every second)
// cuts those into more subevents the longer the A-event lasts: a long
// "move forward" would then outvote a short "turn" by the churn of a
// channel the tree never reads.  So among the candidates one A-event
// brought (Mtm::batch_start), a case equal to one already taken (same
// labels on the usable channels, same class) is taken once.
//
// C4.5 on nominal attributes, as Quinlan wrote it (Weka's J48 defaults): a
// multiway split per channel, chosen by gain ratio among the channels whose
// information gain is at least the mean; a split needs two branches with
// two cases' weight each.  Unknown values as C4.5 handles them: gain on the
// cases that know the channel, scaled by their share of the weight; split
// information with the unknown ones as one more branch; an unknown case
// goes down every branch, its weight shared in proportion to the known
// weight there.  Pessimistic subtree-replacement pruning at confidence
// 0.25, done as each subtree is finished.  Majority ties go to the action
// labels declared first (per channel, in order).
//
// A label a split never saw (beyond C4.5, which gives it the node's
// majority) is a situation the demonstration did not show there, and is
// decided by the situations the node holds: each leaf below votes for its
// class with its confidence, and so do the node's cases that do not know
// the channel, as one group; the class of most confidence wins (equal to
// the majority's, the majority).  The majority counts cases, and an action
// the expert repeats in one situation (Task 2's shots: an enemy takes
// eight hits) outnumbers what it does in many; "nothing visible", seen for
// a tick or two, was answered with fire.  docs/DESIGN.md "The SVII-A tree".
//
// Bounded: the tree is grown in storage carved at create for a full MTM of
// N candidates: at most 4N + 1 nodes, 8N + 8 row copies on the growing
// path, and 64 row visits per candidate and usable channel; a split past
// any of them is not made (the node stays a leaf) and counted.  Fitting is
// O(64 N (P + 1)) row visits plus O(N A) to read the cases; the unseen
// labels' votes are counted in that budget, and past it take at most P
// (2 (8N + 8) + 4N + 1) more (the nodes on one path, each its rows twice
// and its subtree).  Decisions walk at most P nodes.  No allocation after
// init.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/space.hpp"
#include "mutual_information/mtm.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"

namespace coil {

class CandidateTree {
 public:
  // The caps, per candidate of capacity (the tests lower them to reach the
  // paths that drop a split).
  struct Limits {
    std::uint32_t nodes_per_case;  // nodes: this x capacity + 1
    std::uint32_t rows_per_case;   // row copies: this x capacity + 8
    std::uint32_t work_per_case;   // row visits per case and usable channel
  };
  static constexpr Limits kLimits{4, 8, 64};  // the documented ones
  // Storage for the fitted tree of a full MTM of `capacity` candidates
  // over `perceptions` perception and `actions` action channels (measuring
  // arenas only count); what growing it needs besides is carved by fit()
  // from a scratch arena (fit_scratch_bytes()).
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t perceptions, std::uint32_t actions,
            Limits limits);
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t perceptions,
            std::uint32_t actions) {
    return init(arena, capacity, perceptions, actions, kLimits);
  }
  bool ready() const { return capacity_ > 0; }

  // Grows and prunes the tree on the candidates `mtm` holds, over the
  // perception channels in `usable` (side indices).  The engine calls it
  // when a decision first needs the tree after a change (Engine::tree()).
  // With fewer than `min_candidates` candidates over a usable channel the
  // tree stays empty and decides nothing (the engine passes mtm_min, the
  // evidence the MI filter waits for too).  The cases and the growing
  // path's rows are carved from `scratch` and released before it returns
  // (at least fit_scratch_bytes(); with less, the tree stays empty).
  void fit(const Mtm& mtm, const SideSpace& actions, const SideSpace& perceptions, Span usable,
           std::uint32_t min_candidates, Arena& scratch);
  // The scratch one fit takes, for the init() arguments.
  static std::size_t fit_scratch_bytes(std::uint32_t capacity, std::uint32_t perceptions,
                                       Limits limits = kLimits);

  // The leaf a decision came from, and its evidence: the weight of its
  // cases (C4.5's: a case that does not know a split's channel shares its
  // weight among the branches), and of those whose class is its decision.
  // `number` is the leaf's node + 1 (coil_decision.tree_leaf); 0, with no
  // evidence, when the tree did not decide.
  struct Leaf {
    std::uint32_t number = 0;
    double cases = 0.0, agreeing = 0.0;
  };
  // The majority action labels of the leaf `perception` (one label index
  // per perception channel) leads to, into `actions`, and that leaf into
  // `leaf` (may be nullptr); false when the tree has no case.  A label a
  // split never saw stops at that split: its node is the leaf, deciding
  // by its situations (above), its evidence the node's cases and those of
  // them in the class decided.
  bool decide(const Label* perception, Label* actions, Leaf* leaf = nullptr) const;

  // How sure a decision by `leaf` is, in [0, 1]: C4.5's own estimate of a
  // leaf's accuracy, 1 - the upper limit (at kConfidence) of its error rate
  // given the cases that disagree (docs/API.md "Confidence").  A leaf of
  // one case is 0.25; of twenty that agree, 0.93.
  static double confidence(const Leaf& leaf);

  std::uint32_t cases() const { return cases_; }
  std::uint32_t nodes() const { return nodes_; }
  std::uint32_t leaves() const;
  // Candidates the last fit took once for their A-event (equal cases).
  std::uint32_t duplicates() const { return duplicates_; }
  // Splits not made for want of room or work at the last fit.
  std::uint32_t splits_dropped() const { return splits_dropped_; }

  // The worst-case steps of one fit (docs/DESIGN.md "Bounded cost").
  static double fit_steps(double capacity, double perceptions, double actions);

  // A read-only copy of `other`'s fitted tree into `arena` (a shared
  // model, actor/model.cpp): only what decide() reads.
  bool copy_of(Arena& arena, const CandidateTree& other);

  static constexpr std::uint8_t kUnknown = 0xFF;
  static constexpr std::uint8_t kLeaf = 0xFF;
  static constexpr double kConfidence = 0.25;    // C4.5's pruning confidence
  static constexpr double kMinBranchWeight = 2;  // C4.5's minimum cases per branch

 private:
  struct Row {
    std::uint32_t at;  // the case
    double weight;     // its weight at this node
  };
  struct Split {
    double gain, ratio;
    bool valid;
  };
  // Grows the node for rows_[begin, end) and returns its estimated errors
  // (pruned as it finishes).
  double grow(std::uint32_t begin, std::uint32_t end);
  // Class weights of the rows rows_[order[0..n)] into hist_ (the classes
  // touched listed in touched_, *touched of them): the total weight, the
  // entropy and the majority class.  untally() clears them again.
  double tally(const std::uint32_t* order, std::uint32_t n, double* entropy, std::uint32_t* best,
               std::uint32_t* touched);
  void untally(std::uint32_t touched);
  // True when the A-event `batch` brought a case equal to (labels, klass)
  // already; else notes the case about to be taken (cases_) and false.
  bool taken_before(const std::uint8_t* labels, std::uint32_t klass, std::uint32_t batch);
  // Class a before class b: more weight, or on a tie the action labels
  // declared first.
  bool better_class(std::uint32_t a, double wa, std::uint32_t b, double wb) const;
  Split evaluate(std::uint32_t begin, std::uint32_t end, std::uint32_t channel, double n);
  // Once `node`'s subtree has grown (and stayed): what it decides for a
  // label its split never saw, into its class and agreeing weight.
  void decide_unseen(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                     std::uint32_t channel);

  std::uint32_t capacity_ = 0, np_ = 0, na_ = 0;
  // The growing arrays, from the scratch arena for one fit (nullptr
  // outside it); false when it is too small.
  bool carve_growth(Arena& scratch);
  // The fitted tree's arrays: `nodes` nodes, `children` child slots, the
  // classes' action labels.
  bool carve_nodes(Arena& arena, std::uint32_t nodes, std::uint32_t children,
                   std::size_t class_labels);
  // fit() once the growing arrays are carved.
  void grow_from(const Mtm& mtm, const SideSpace& actions, const SideSpace& perceptions,
                 std::uint32_t min_candidates);

  std::uint32_t cases_ = 0, classes_ = 0, nodes_ = 0, children_ = 0;
  std::uint32_t max_nodes_ = 0, max_rows_ = 0, work_per_case_ = 64;
  std::uint64_t work_ = 0, max_work_ = 0;
  std::uint32_t splits_dropped_ = 0;
  Span usable_ = 0;
  Span used_ = 0;  // channels split on along the growing path

  // The cases (from scratch): labels (np_ per case, kUnknown outside the
  // P-span) and class; the classes' action labels (na_ each, kept).
  std::uint8_t* case_labels_ = nullptr;
  std::uint32_t* case_class_ = nullptr;
  Label* class_actions_ = nullptr;
  std::uint32_t* class_table_ = nullptr;  // open addressing over action vectors, class + 1
  std::uint32_t class_mask_ = 0;
  // The cases the current A-event brought: open addressing over (labels,
  // class), a case index, valid where case_batch_ holds the current batch.
  std::uint32_t* case_table_ = nullptr;
  std::uint32_t* case_batch_ = nullptr;
  // Candidates not taken as cases at the last fit: equal to one their
  // A-event brought already.
  std::uint32_t duplicates_ = 0;
  // The tree: per node its channel (kLeaf), first child slot and count,
  // and majority class; per child slot its label and node.
  std::uint8_t* node_channel_ = nullptr;
  std::uint32_t* node_first_ = nullptr;
  std::uint16_t* node_count_ = nullptr;
  std::uint32_t* node_class_ = nullptr;
  double* node_cases_ = nullptr;     // the node's case weight
  double* node_agreeing_ = nullptr;  // of it, its majority class's
  std::uint8_t* child_label_ = nullptr;
  std::uint32_t* child_node_ = nullptr;
  // Growing (from scratch): the row pool, and working arrays.
  Row* rows_ = nullptr;
  double* hist_ = nullptr;                  // per class
  std::uint32_t* touched_ = nullptr;        // classes touched by a tally
  std::uint32_t* order_ = nullptr;          // max_rows_ row indices
  std::uint32_t* label_rows_ = nullptr;     // per label: row count, then fill position
  std::uint8_t* labels_touched_ = nullptr;  // the labels a pass met (256)
  Split* splits_ = nullptr;                 // per perception channel, one node's
};

}  // namespace coil
