// `coil explain MODEL STATE`: the decision for one perceptual state, the
// items that matched it, and why the winner won.
#pragma once

#include <string>

#include "model.hpp"

namespace coil_tool {

// The explanation, as text (docs/TOOL.md shows an example).
std::string explain_state(const Model& model, const std::string& state_text);

// A sentence saying how rule COIL_CONFLICT_* ranks matching items.
std::string conflict_rule_sentence(int rule);
// "narrowest", ...
const char* conflict_rule_name(int rule);

}  // namespace coil_tool
