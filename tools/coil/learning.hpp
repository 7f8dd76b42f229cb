// Learning from a demonstration: a fresh instance of the recording's
// channels, with the default configuration changed by --set, fed every
// tick as coil_recording_replay feeds it (every channel pushed, a step at
// the tick's timestamp, coil_clock_reset where the recording restarted the
// clock), so that the model is the one the recording instance learned.
#pragma once

#include <string>
#include <vector>

#include "demo.hpp"
#include "model.hpp"

namespace coil_tool {

// coil_config_init, then each "NAME=VALUE" in order.
coil_config config_from_settings(const std::vector<std::string>& settings);

// Throws ToolError: kExitUsage when the library refuses the configuration,
// naming it; else the library's sentence prefixed by the recording's path
// and tick.
Model learn_from(DemoTicks& demo, const coil_config& config, bool progress);

}  // namespace coil_tool
