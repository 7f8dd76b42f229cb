// Which items of a model match a perceptual state, ranked the way act mode
// ranks them (docs/DESIGN.md step 6; the library's src/behaviour/select.cpp),
// reconstructed from the model file's sections: the public API says which
// item decided a state (coil_query) and the runner-up (coil_policy_get),
// not which others matched.  `coil explain` checks its reconstruction
// against coil_query and says so if they ever differ.
#pragma once

#include <cstdint>
#include <vector>

#include "model_sections.hpp"

namespace coil_tool {

struct MatchedItem {
  std::size_t stored = 0;             // index into ModelSections::items
  double distance = 0;                // of the state from the item's P-prototype
  std::vector<std::uint32_t> action;  // label index per action channel it proposes
  std::uint32_t votes = 0;            // matching items of its kind proposing the same action
};

struct Matching {
  // Per kind (0 Motivation, 1 Expectation): the items whose P-category holds
  // the state, best first by the conflict rule.
  std::vector<MatchedItem> ranked[2];
  // Items left out because their P-span holds a channel not found relevant.
  std::vector<std::size_t> irrelevant;
  // Matching items left out because the expert withholds their action in
  // this state (docs/DESIGN.md "Withheld actions").
  std::vector<std::size_t> withheld;
  // The kind that decided (0 or 1), or -1 when nothing matched (or the
  // Expectation items matched but the fallback is off), and the rank of
  // the item that decided in ranked[deciding_kind].
  int deciding_kind = -1;
  std::size_t deciding_rank = 0;
  // An Expectation item whose P-span strictly contains the Motivation
  // winner's refined it (docs/DESIGN.md step 6): it decided.
  bool refined = false;
};

// `state`: one label value per perception channel, declaration order.
Matching match_state(const ModelSections& model, const std::vector<double>& state);

}  // namespace coil_tool
