#include "persist/crc32c.hpp"

#include <array>

namespace coil::persist {

namespace {

// Slicing by 8: table k holds the CRC of a byte followed by k zero bytes,
// so eight bytes are folded in with eight look-ups.
using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables make_tables() {
  Tables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    t[0][i] = c;
  }
  for (std::size_t k = 1; k < 8; ++k)
    for (std::size_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  return t;
}

constexpr Tables kTables = make_tables();

}  // namespace

std::uint32_t crc32c_update(std::uint32_t state, const void* data, std::size_t size) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  const auto& t = kTables;
  for (; size >= 8; size -= 8, p += 8) {
    const std::uint32_t lo = state ^ (std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 |
                                      std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24);
    state = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^
            t[3][p[4]] ^ t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
  }
  for (; size > 0; --size, ++p) state = t[0][(state ^ *p) & 0xFFu] ^ (state >> 8);
  return state;
}

}  // namespace coil::persist
