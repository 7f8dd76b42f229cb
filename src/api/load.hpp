// The three loads of a model file (src/api/persist_api.cpp), with the name
// of the C function that reports in `err`: coil_load* make an instance
// with them, coil_model_load* (src/api/actor_api.cpp) a shared model from
// that instance, so there is one reader of the format.
#pragma once

#include <cstdint>

#include "coil/coil.h"
#include "support/error.hpp"

namespace coil::api {

coil_status load_buffer(const void* data, std::uint64_t size, const coil_load_options* options,
                        coil_t** out, ErrorText& err, const char* fn);
coil_status load_file(const char* path, const coil_load_options* options, coil_t** out,
                      ErrorText& err, const char* fn);
coil_status load_stream(coil_read_fn read, void* user, const coil_load_options* options,
                        coil_t** out, ErrorText& err, const char* fn);

}  // namespace coil::api
