// `--set NAME=VALUE`: every coil_config field a command line can hold, by
// its name in include/coil/coil.h (the allocator and log callbacks cannot
// be given as text), and the research knobs of coil/coil_experimental.h by
// theirs.  Enumerations take their names or their numbers.
#pragma once

#include <coil/coil.h>

#include <string>
#include <vector>

namespace coil_tool {

// Applies "NAME=VALUE" to `config` (filled by coil_config_init); throws
// ToolError(kExitUsage) with a sentence on an unknown name or a bad value,
// leaving `config` as it was.
void apply_setting(coil_config& config, const std::string& assignment);
// Every settable name with its value in `config`, "name=value", in
// coil.h's order (the knobs last).
std::vector<std::string> describe_settings(const coil_config& config);
// The names, for --help.
std::string setting_names();

}  // namespace coil_tool
