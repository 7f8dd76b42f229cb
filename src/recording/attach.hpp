// A recorder's life on an instance: carved from the instance's allocator
// by coil_recording_start, freed by coil_recording_stop or coil_destroy.
#pragma once

#include "coil/coil.h"
#include "engine/engine.hpp"
#include "support/error.hpp"

namespace coil::recording {

// Allocates a recorder, writes the header and attaches it; on failure
// nothing is left attached or allocated.
coil_status attach(Engine& e, coil_write_fn write, void* user, const char* fn);

// Writes the end line (or reports an earlier failure), then frees.
coil_status stop(Engine& e, const char* fn);

// Frees a running recorder without writing (coil_destroy); none is fine.
void release(Engine& e);

}  // namespace coil::recording
