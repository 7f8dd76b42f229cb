// The worst-case work of one tick, as a function of the configuration and
// the channel set (docs/DESIGN.md "Bounded cost"), checked at create so
// that no legal configuration can make a tick hang.
#pragma once

#include <cstdint>

#include "coil/coil.h"
#include "support/error.hpp"

namespace coil {

// Elementary steps (a label compared, a coordinate added, a table cell
// counted) that one tick may take at most, and which term dominates.
struct WorkBound {
  double closing;            // the tick that closes an A-event, without the MI search
  double filter;             // one mutual-information search over a full MTM
  const char* dominant_cap;  // the config field whose term is largest
};

WorkBound tick_work_bound(const coil_config& config, const coil_channel_def* defs,
                          std::uint32_t count);

// Past this many steps a configuration is rejected (about a second on a
// 2020s desktop core; the defaults with 63 binary perception channels are
// at 3.9e7, docs/DESIGN.md "Bounded cost").
constexpr double kMaxTickSteps = 1e9;

// COIL_OK, or COIL_ERR_INVALID_ARGUMENT with a sentence naming the cap to
// lower.
coil_status check_work_bound(const coil_config& config, const coil_channel_def* defs,
                             std::uint32_t count, ErrorText& error, const char* fn);

}  // namespace coil
