// The validated parameters of one instance (coil_config, DESIGN.md
// "Parameters").
#pragma once

#include "coil/coil.h"
#include "support/error.hpp"

namespace coil {

// Fills `out` with the defaults, then copies the fields that `in`'s
// struct_size covers (in may be nullptr), and checks every value.
coil_status read_config(const coil_config* in, coil_config* out, ErrorText& error,
                        const char* function);

void default_config(coil_config* out);

}  // namespace coil
