// Finding equal prototypes by hashing: the hashes of a (flag, span) and of
// the raw bits of coordinates, and the open-addressing table (linear
// probing, power-of-two size) that grouping.cpp looks them up in.
//
// Equality here is equality of bits, never of values: distances are
// computed from the bits, so two prototypes with the same bits have the
// same distance to everything.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "model/space.hpp"

namespace coil {
namespace mi {

// A 64-bit finaliser (MurmurHash3's fmix64, halved).
inline std::uint64_t finish(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  return h ^ (h >> 33);
}

inline std::uint64_t hash_key(bool flag, Span span) {
  return span * 0x9E3779B97F4A7C15ull + (flag ? 0x632BE59BD9B4E019ull : 0);
}

// Hashes the raw bits of the coordinates (rotated, so that the sign and
// exponent take part in the multiplications).
inline std::uint64_t hash_bits(std::uint64_t h, const double* x, std::uint32_t dims) {
  for (std::uint32_t i = 0; i < dims; ++i) {
    std::uint64_t b;
    std::memcpy(&b, x + i, sizeof b);
    h = (h ^ ((b >> 20) | (b << 44))) * 0xBF58476D1CE4E5B9ull;
  }
  return h;
}

inline bool same_bits(const double* x, const double* y, std::uint32_t dims) {
  return std::memcmp(x, y, sizeof(double) * dims) == 0;
}

// The table size for up to n entries: a power of two >= 2n, so probes stay
// short and the table never fills.
inline std::size_t table_size_for(std::uint32_t n) {
  std::size_t size = 1;
  while (size < 2 * std::size_t(n)) size <<= 1;
  return size;
}

// The entry of `table` (size mask + 1, slots hold entry + 1, 0 = empty)
// whose key hashes to `hash` and for which same(entry) holds; when there is
// none, the entry make() returns (a new one) is filed.
template <class Same, class Make>
std::uint32_t find_or_add(std::uint32_t* table, std::size_t mask, std::uint64_t hash, Same same,
                          Make make) {
  std::size_t slot = std::size_t(finish(hash)) & mask;
  for (;;) {
    const std::uint32_t e = table[slot];
    if (e == 0) break;
    if (same(e - 1)) return e - 1;
    slot = (slot + 1) & mask;
  }
  const std::uint32_t entry = make();
  table[slot] = entry + 1;
  return entry;
}

}  // namespace mi
}  // namespace coil
