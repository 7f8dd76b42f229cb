// Generating behaviour (DESIGN.md step 6, §V-F): the items whose
// P-category contains the perceptual state propose actions; the best one by
// the conflict rule wins, and its A-prototype's nearest declared labels are
// the action (eq. 5-6).
#pragma once

#include <cstddef>
#include <cstdint>

#include "behaviour/candidate_tree.hpp"
#include "behaviour/ltm.hpp"
#include "model/space.hpp"
#include "relevance/relevance.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"

namespace coil {

struct SelectParams {
  bool expectation_fallback;
  int conflict_rule;  // COIL_CONFLICT_*
  // Items whose P-span holds a channel outside this mask take no part: the
  // demonstration has not shown that the expert's actions depend on it.
  Span relevant = ~Span(0);
  // Where the expert withholds an action (relevance.hpp): an item proposing
  // it there does not match (DESIGN.md "Withheld actions").  Empty: none.
  WithheldTable withheld{};
};

struct Selection {
  std::int32_t item = -1;              // LTM index of the winner, or -1
  std::int32_t runner_up = -1;         // best matching item proposing another action
  double confidence = 0.0;             // evidence_confidence() of the choice; 0 with no item
  Label* actions = nullptr;            // caller's: one label per action channel
  Label* runner_up_actions = nullptr;  // caller's, may be nullptr
  CandidateTree::Leaf tree_leaf;       // when the SVII-A tree decided (act.cpp)
};

// An item's evidence in a confidence: its support times its I (clamped to
// 0..1, the normalised measure's range; the bit measures can exceed it).
double item_evidence(const Item& item);

// A decision's confidence (docs/API.md "Confidence"): the
// Krichevsky-Trofimov estimate of "the proposed action is the one the
// evidence supports", (agreeing + 1/2) / (all + 1), with `agreeing` the
// evidence of the matching items that propose the chosen action and `all`
// that of every matching item: half a unit of evidence for and half against
// before any is seen.  0 when nothing matched (no decision from an item).
inline double evidence_confidence(double agreeing, double all) {
  return all > 0.0 ? (agreeing + 0.5) / (all + 1.0) : 0.0;
}

// The action an item proposes: for each action channel in its A-span the
// label nearest its A-prototype, the rest label elsewhere.
void item_action(const SideSpace& a_space, const Item& item, Label* out);

// item_action of every LTM item, in LTM order: ltm.size() rows of
// a_space.channel_count labels.  It depends on the items alone, so a
// read-only model computes it once (src/actor/model.cpp).
void item_actions(const Ltm& ltm, const SideSpace& a_space, Label* out);

// The action channels whose label in `action` (one per action channel) the
// expert withholds in the state `perception`, at the label of a channel in
// `consulted`, marginally or within the anchor's label: a bit per action
// channel (DESIGN.md "Withheld actions"); 0 when the table is empty or
// `perception` is nullptr.
std::uint64_t withheld_channels(const WithheldTable& table, const SideSpace& a_space,
                                const SideSpace& p_space, Span consulted, const Label* perception,
                                const Label* action);

// Words of the bitset of matching items select_action takes for an LTM of
// `items` items.
inline std::size_t matched_words(std::uint32_t items) { return (std::size_t(items) + 63) / 64; }

// Chooses for a state given as P-space coordinates over every perception
// channel (pure labels), `perception` the same state as labels (nullptr:
// nothing is withheld).  `actions` is item_actions() of `ltm`; `matched`
// holds matched_words(ltm.size()) words of working memory.  Allocates
// nothing and writes nothing else, so a model shared by many actors is
// only read.
void select_action(const Ltm& ltm, const SideSpace& a_space, const SideSpace& p_space,
                   const double* state, const Label* perception, const SelectParams& params,
                   const Label* actions, std::uint64_t* matched, Selection* out);

// The same with the per-item actions and the bitset carved from `scratch`
// and released again (for a caller holding an arena, such as tests/unit);
// out->item is -1 if the arena is too small.
void select_action(const Ltm& ltm, const SideSpace& a_space, const SideSpace& p_space,
                   const double* state, const Label* perception, const SelectParams& params,
                   Arena& scratch, Selection* out);

// Bytes of the scratch arena a decision of an instance takes for the
// per-item actions and the bitset (with alignment slack); an upper bound.
std::size_t select_scratch_bytes(std::uint32_t ltm_capacity, std::uint32_t action_channels);

}  // namespace coil
