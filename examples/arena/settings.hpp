// The learner's parameters: libcoil's coil_config (filled by
// coil_config_init, the library's defaults) and, per channel, the distance
// weight and scale.  `--set name=value` edits them, so tuning never needs a
// recompile.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "coil/coil.h"

namespace arena {

struct ChannelOverride {
  bool has_weight = false;
  double weight = 1.0;
  bool has_scale = false;
  int scale = COIL_SCALE_ORDINAL;
};

struct LearnerSettings {
  coil_config config{};
  std::map<std::string, ChannelOverride> channels;
  std::vector<std::string> applied;  // the --set arguments, in order
};

// coil_config_init into s.config; false (and a sentence) if it fails.
bool init_settings(LearnerSettings& s, std::string* error);
// name is a coil_config field (stm_capacity, mi_threshold, mi_measure ...),
// an experimental knob of coil/coil_experimental.h (kappa, mi_smoothing,
// skip_universal_categories, item_prototype: set through
// coil_config_set_experimental) or CHANNEL.weight / CHANNEL.scale.
// Enumerations take their names (mi_measure=bits|normalised_min,
// mi_smoothing=global|support, conflict_rule=highest_mi|most_specific|narrowest,
// no_match_policy=none|hold|random, item_prototype=seed|centroid|majority) or
// numbers.
bool set_learner_param(LearnerSettings& s, const std::string& name, const std::string& value,
                       std::string* error);
// Every settable coil_config field as "name=value".
std::vector<std::string> describe_config(const coil_config& c);
// The names --set accepts, for --help.
std::vector<std::string> learner_param_names();

}  // namespace arena
