// libgit2's rule for a struct the caller passes by pointer with a
// struct_size: from the first version's size up to COIL_MAX_STRUCT_SIZE,
// and larger than this library's struct only when the unknown tail is all
// zero.  One helper for every struct of the C boundary.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coil/coil.h"
#include "support/error.hpp"

namespace coil::api {

// COIL_OK, or COIL_ERR_STRUCT_SIZE with a sentence naming the struct
// (`what` is how the sentence names the struct_size field's owner, such as
// "config->" or "channels[2].") and, for a non-zero tail, its first non-zero
// offset.  `p` points at the caller's struct of `size` bytes, of which
// `known` are this library's; the tail is read up to its first non-zero
// byte and no further.
coil_status check_struct_size(const void* p, std::uint32_t size, std::uint32_t first,
                              std::size_t known, const char* what, const char* type,
                              ErrorText& error, const char* fn);

}  // namespace coil::api
