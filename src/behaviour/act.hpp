// One act-mode decision (DESIGN.md step 6, act mode): the one
// implementation an act-mode instance (engine/engine_act.cpp) and an actor
// of a shared model (actor/actor.cpp) both run.  The learned state it reads
// (ActModel) is never written; what a bot owns (ActState) and the working
// memory of one decision (ActWork) are passed in by whoever holds them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "behaviour/candidate_tree.hpp"
#include "behaviour/ltm.hpp"
#include "behaviour/select.hpp"
#include "coil/coil.h"
#include "model/space.hpp"

namespace coil {

// What a decision reads of the learned state.
struct ActModel {
  const Ltm* ltm;
  const SideSpace* actions;
  const SideSpace* perceptions;
  SelectParams select;
  std::int32_t no_match_policy;  // COIL_NO_MATCH_*
  const Label* item_actions;     // item_actions() of ltm
  double handback_below;         // coil_config.handback_below: 0 always acts
  // COIL_NO_MATCH_TREE's tree, or nullptr: asked for only when no item
  // matches, so that an instance fits it then and not for every decision
  // (Engine::tree()); a shared model gives its copy.
  const CandidateTree* (*tree_of)(const void* owner);
  const void* tree_owner;
  const CandidateTree* tree() const { return tree_of != nullptr ? tree_of(tree_owner) : nullptr; }
};

// ActModel::tree_of for a tree already fitted (owner is the tree).
inline const CandidateTree* fitted_tree(const void* owner) {
  return static_cast<const CandidateTree*>(owner);
}

// Working memory of one decision, owned by the caller.
struct ActWork {
  double* state;           // perceptions->dims coordinates
  std::uint64_t* matched;  // matched_words(ltm->size()) words
  double* action;          // actions->dims coordinates (expectations)
  double* next;            // perceptions->dims coordinates (expectations)
};

// Bytes of ActWork for these many coordinates and LTM items.
inline std::size_t act_work_bytes(std::uint32_t a_dims, std::uint32_t p_dims, std::uint32_t items) {
  return (std::size_t(a_dims) + 2 * std::size_t(p_dims)) * sizeof(double) +
         matched_words(items) * sizeof(std::uint64_t);
}

// One bot's act state, wherever it is held: references to the holder's
// fields, so an instance keeps its own layout (and model file section).
struct ActState {
  Label* state;    // perception labels of the last decision
  Label* actions;  // its action labels
  std::uint32_t& item_id;
  std::int32_t& item_kind;
  double& mi;
  double& confidence;
  std::uint32_t& expected_item_id;  // the best prediction of the last decision's outcome
  std::int32_t& surprise;           // the last decision's state was not predicted
  std::int32_t& outcome;
  bool& has_decision;
  std::uint64_t& rng;  // the COIL_NO_MATCH_RANDOM stream
  // The SVII-A tree's leaf that made the last decision (Selection's), kept
  // while the decision repeats.
  CandidateTree::Leaf& tree_leaf;
};

enum class Decided { matched, no_match, random, held, tree };

// COIL_OUTCOME_* of a decision.
std::int32_t outcome_of(Decided d);

// The decision for a perceptual state (one label per perception channel).
// `held` is the last decision's actions (COIL_NO_MATCH_HOLD), or nullptr
// when there is none; `rng` is drawn from for COIL_NO_MATCH_RANDOM.
Decided decide(const ActModel& m, const Label* perception, const Label* held, std::uint64_t* rng,
               const ActWork& work, Selection* sel);

// Expectations (docs/API.md "Expectations"): the Expectation items whose
// A-category holds `actions` (labels) and whose P-category does not hold
// `state`: what the expert was seen to perceive after doing this.  `made`:
// there is one; `met`: `next` (labels, may be nullptr) is in one's
// P-category; `best`: the LTM index of the one of most evidence (support x
// I; the older on a tie), or -1.
struct Prediction {
  bool made = false, met = false;
  std::int32_t best = -1;
};
Prediction predict(const ActModel& m, const Label* state, const Label* actions, const Label* next,
                   const ActWork& work);

// Counters of predictions checked and surprises, or nullptr (an actor).
struct ExpectationCounts {
  std::uint64_t* predictions;
  std::uint64_t* surprises;
};

// An act-mode tick: the state unchanged since the last decision repeats it
// (COIL_OUTCOME_REPEATED, or COIL_OUTCOME_HANDED_BACK again if it was
// handed back); otherwise, or when `redecide`, a new decision is made and
// kept in `s`, handed back when its confidence is under m.handback_below.
void act_step(const ActModel& m, const ActState& s, const Label* perception, const ActWork& work,
              bool redecide = false, const ExpectationCounts* counts = nullptr);

// The last decision's prediction made again from what LTM holds now: a
// hand-back tick decides and then learns, and what it learns may forget or
// merge the Expectation item the prediction named.
void refresh_expectation(const ActModel& m, const ActState& s, const ActWork& work);

// The last decision of `s` into the caller's decision (labels, not indices).
void write_last_decision(const ActModel& m, const ActState& s, coil_decision* out);

// A selection into the caller's decision, with this outcome.
void write_selection(const ActModel& m, std::int32_t outcome, const Selection& sel,
                     coil_decision* out);

// The random stream of a query: drawn from the seed and the state, so it
// repeats and leaves the bot's own stream alone.
std::uint64_t query_stream(std::uint64_t seed, const Label* perception, std::uint32_t count);

}  // namespace coil
