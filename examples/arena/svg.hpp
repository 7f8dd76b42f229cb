// --svg FILE: one trial drawn to scale.  Left: the demonstration (the
// cavern, the vials or the bots where they started, the expert's path, the
// imitator's path while it followed and observed).  Right: the acting
// phase in its fresh world (the imitator alone, and the expert alone in
// the same world for comparison).
#pragma once

#include <string>

#include "experiment.hpp"

namespace arena {

// title: one line under the drawing (the trial's scores).  false if the
// file cannot be written.
bool write_svg(const std::string& file, const WorldParams& w, const Paths& p, int task,
               const std::string& title);

// --dump FILE: the demonstration's ticks as text, one line per tick, with
// a header naming the channels.  false if the file cannot be written.
bool write_dump(const std::string& file, const Paths& p, const std::string& title);

}  // namespace arena
