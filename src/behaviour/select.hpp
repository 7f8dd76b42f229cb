// Generating behaviour (DESIGN.md step 6, §V-F): the items whose
// P-category contains the perceptual state propose actions; the best one by
// the conflict rule wins, and its A-prototype's nearest declared labels are
// the action (eq. 5-6).
#pragma once

#include <cstdint>

#include "behaviour/ltm.hpp"
#include "model/space.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"

namespace coil {

struct SelectParams {
  bool expectation_fallback;
  int conflict_rule;  // COIL_CONFLICT_*
  // Items whose P-span holds a channel outside this mask take no part: the
  // demonstration has not shown that the expert's actions depend on it.
  Span relevant = ~Span(0);
};

struct Selection {
  std::int32_t item = -1;              // LTM index of the winner, or -1
  std::int32_t runner_up = -1;         // best matching item proposing another action
  Label* actions = nullptr;            // caller's: one label per action channel
  Label* runner_up_actions = nullptr;  // caller's, may be nullptr
};

// The action an item proposes: for each action channel in its A-span the
// label nearest its A-prototype, the rest label elsewhere.
void item_action(const SideSpace& a_space, const Item& item, Label* out);

// Chooses for a state given as P-space coordinates over every perception
// channel (pure labels).  Scratch bytes: select_scratch_bytes().
void select_action(const Ltm& ltm, const SideSpace& a_space, const SideSpace& p_space,
                   const double* state, const SelectParams& params, Arena& scratch, Selection* out);

std::size_t select_scratch_bytes(std::uint32_t ltm_capacity, std::uint32_t action_channels);

}  // namespace coil
