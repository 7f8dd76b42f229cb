// Evidence for the engine, not part of the paper's protocol: the policy
// re-selected on the arena's side from the LTM items (coil_item_get) under
// other conflict rules, so that a run can show what a change to libcoil's
// action selection would buy before anyone makes it.  `--whatif` prints it.
//
// An item matches a state when the state's distance to its P-prototype is
// at most radius_p (DESIGN.md's metric; a nominal channel's prototype is
// taken to be its most frequent label, which is exact for the event-role
// channels whose P-subevents are pure).  Motivation items first, then
// Expectation items when the fallback is on, as libcoil does.
#pragma once

#include <vector>

#include "imitator.hpp"
#include "scoring.hpp"

namespace arena {

enum class Rule {
  HighestMI = 0,            // libcoil's default: highest I (reproduces coil_query)
  NarrowestCategory = 1,    // smallest P-radius first, then highest I
  MostSupport = 2,          // most candidates behind the item first, then highest I
  WidestSpanNarrowest = 3,  // widest P-span, then smallest P-radius, then highest I
  SimplestAction = 4,       // fewest channels in the A-span, then as WidestSpanNarrowest
  NarrowestBySupport = 5,   // widest P-span, smallest P-radius, then most support, then I
};
constexpr int kRules = 6;
const char* rule_name(Rule r);

StateDecision reselect(const std::vector<ItemTrace>& items, const std::vector<ChannelSpec>& specs,
                       const std::vector<double>& perception, Rule rule, bool fallback,
                       int conflict_rule);

}  // namespace arena
