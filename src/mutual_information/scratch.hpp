// The filter's scratch: the index type of its arrays, and the carver that
// takes them from the step's scratch Arena.
//
// Every array of a run is indexed by candidate, group or class, and holds
// counts of candidates, so one index type I serves them all: 16-bit while
// N <= kSmall (the default MTM holds 384 candidates), 32-bit above.
// Bought: a quarter of the scratch (67,776 bytes against 90,048 at N = 384,
// so of coil_memory_estimate); no CPU time difference above the noise
// (32-bit / 16-bit 0.97-1.07 on bench_mi).  docs/MI_FILTER.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "support/arena.hpp"

namespace coil {
namespace mi {

// The index type's "none": a level or seed that does not exist.  N stays
// below it, so every count and index fits.
template <class I>
constexpr std::uint32_t kNoneOf = std::numeric_limits<I>::max();
constexpr std::uint32_t kSmall = 0xFFFEu;  // the largest N with 16-bit indices

template <class I>
I narrow(std::uint32_t v) {
  return static_cast<I>(v);
}

// Takes arrays from an arena, counting them (each may need a full alignment
// padding when the real arena starts anywhere) and remembering whether any
// could not be had.
struct Carver {
  explicit Carver(Arena& a) : arena(a) {}
  Arena& arena;
  std::size_t arrays = 0;
  bool ok = true;

  // `count` Ts, not initialised unless `zero`.
  template <class T>
  T* take(std::size_t count, bool zero = false) {
    ++arrays;
    T* p = zero ? arena.alloc_array<T>(count) : arena.alloc_array_uninit<T>(count);
    if (p == nullptr) ok = false;
    return p;
  }
};

}  // namespace mi
}  // namespace coil
