// A small deterministic random generator (SplitMix64): the same seed gives
// the same stream on every platform.
#pragma once

#include <cstdint>

namespace coil {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A uniform integer in [0, bound), bound > 0.
inline std::uint32_t random_below(std::uint64_t& state, std::uint32_t bound) {
  return static_cast<std::uint32_t>(splitmix64(state) % bound);
}

}  // namespace coil
