// Reads a recorded demonstration (docs/FORMAT.md "Recorded demonstrations")
// through the library's reader, whole, into memory.
#pragma once

#include <string>

#include "demo.hpp"

namespace coil_tool {

// Throws ToolError "<path>: <the library's sentence>" on a file that cannot
// be read (kExitIo) or is not a good recording (kExitBadFile).  progress:
// a progress bar on stderr (when it is a terminal).
DemoTicks read_demo(const std::string& path, bool progress);

}  // namespace coil_tool
