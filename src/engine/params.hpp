// The validated parameters of one instance (coil_config, DESIGN.md
// "Parameters"), with the research knobs of coil_experimental.h unpacked
// from the config's private storage.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coil/coil.h"
#include "coil/coil_experimental.h"  // the library is built with COIL_EXPERIMENTAL_API
#include "support/error.hpp"

namespace coil {

// What the engine reads: the stable fields, and the experimental knobs by
// name (the engine never reads coil_config::experimental itself).
struct Config : coil_config {
  double kappa = 1.0;
  std::int32_t mi_smoothing = COIL_SMOOTHING_GLOBAL;
  std::int32_t skip_universal_categories = 1;
  std::int32_t item_prototype = COIL_PROTOTYPE_SEED;
  std::int32_t recurrence = COIL_RECURRENCE_STM;
};

// The recurrence knob of a config that read_config has not unpacked
// (bounds.cpp reads the public struct).
inline std::int32_t recurrence_of(const coil_config& c) {
  return static_cast<std::int32_t>(c.experimental[COIL_EXPERIMENTAL_RECURRENCE - 1000]);
}

// The pairs an episode holds: the room STM would take.
inline std::uint64_t episode_pairs(const coil_config& c) {
  return std::uint64_t(c.stm_capacity) * c.max_pairs_per_ap_event;
}

// The most pairs an episode holds (COIL_RECURRENCE_EPISODIC): 2^24, 16.7
// million, a few GB at most.
constexpr std::uint64_t kMaxEpisodePairs = std::uint64_t(1) << 24;

// The struct_size of the first version of coil_config (1.0.0): every field
// up to its last, log_user (232 bytes on LP64).
constexpr std::uint32_t kConfigV1Size =
    static_cast<std::uint32_t>(offsetof(coil_config, log_user) + sizeof(void*));

// Fills `out` with the defaults, then copies the fields that `in`'s
// struct_size covers (in may be nullptr), and checks every value.
coil_status read_config(const coil_config* in, Config* out, ErrorText& error, const char* function);

// The defaults, as coil_config_init writes them.
void default_config(coil_config* out);

// coil_config_set_experimental / coil_config_get_experimental on a config
// whose struct_size is already checked.
coil_status set_experimental(coil_config* config, std::int32_t knob, double value, ErrorText& error,
                             const char* function);
coil_status get_experimental(const coil_config& config, std::int32_t knob, double* out,
                             ErrorText& error, const char* function);

}  // namespace coil
