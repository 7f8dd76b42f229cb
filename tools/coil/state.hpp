// A perceptual state on the command line: "bearing=0,affiliation=enemy",
// each perception channel once, by name, with a label's value or name.
#pragma once

#include <string>
#include <vector>

#include "model.hpp"

namespace coil_tool {

// One label per perception channel, in declaration order.  Throws
// ToolError(kExitUsage) with a sentence naming what is wrong.
std::vector<double> parse_state(const Model& model, const std::string& text);

// "bearing=0, affiliation=enemy"
std::string state_text(const Model& model, const std::vector<double>& state);

}  // namespace coil_tool
