// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), the checksum of a
// model file (docs/FORMAT.md "Checksum").  Self-contained: tables built
// at compile time, eight bytes at a time (slicing by 8).
#pragma once

#include <cstddef>
#include <cstdint>

namespace coil::persist {

// The running CRC: start with crc32c_begin(), feed bytes, end with
// crc32c_end().  crc32c("123456789") is 0xE3069283.
constexpr std::uint32_t crc32c_begin() { return 0xFFFFFFFFu; }
std::uint32_t crc32c_update(std::uint32_t state, const void* data, std::size_t size);
constexpr std::uint32_t crc32c_end(std::uint32_t state) { return state ^ 0xFFFFFFFFu; }

inline std::uint32_t crc32c(const void* data, std::size_t size) {
  return crc32c_end(crc32c_update(crc32c_begin(), data, size));
}

}  // namespace coil::persist
