#include "api/struct_size.hpp"

#include <cstring>

namespace coil::api {

coil_status check_struct_size(const void* p, std::uint32_t size, std::uint32_t first,
                              std::size_t known, const char* what, const char* type,
                              ErrorText& error, const char* fn) {
  if (size < first)
    return error.set(
        COIL_ERR_STRUCT_SIZE, "{}: {}struct_size is {} (expected sizeof({}), at least {}{})", fn,
        what, size, type, first,
        std::strcmp(type, "coil_config") == 0        ? "; fill it with coil_config_init"
        : std::strcmp(type, "coil_channel_def") == 0 ? "; fill it with coil_channel_def_init"
                                                     : "");
  if (size > COIL_MAX_STRUCT_SIZE)
    return error.set(COIL_ERR_STRUCT_SIZE,
                     "{}: {}struct_size is {}, larger than COIL_MAX_STRUCT_SIZE ({} bytes)", fn,
                     what, size, static_cast<int>(COIL_MAX_STRUCT_SIZE));
  const unsigned char* bytes = static_cast<const unsigned char*>(p);
  for (std::size_t k = known; k < size; ++k)
    if (bytes[k] != 0)
      return error.set(COIL_ERR_STRUCT_SIZE,
                       "{}: {}struct_size is {} but this libcoil knows {} bytes of {}, and the "
                       "unknown tail is not zero at offset {} (a newer version's field this "
                       "library cannot honour: zero it, or link a newer libcoil)",
                       fn, what, size, known, type, k);
  return COIL_OK;
}

}  // namespace coil::api
