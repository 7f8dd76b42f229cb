// A stable counting sort of small integer keys, in O(items + keys): the
// filter lists classes by bucket, groups by AP-bucket and seeds by class
// with it, where a comparison sort would cost a log factor for nothing.
#pragma once

#include <cstdint>

#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

// Lists items 0..count-1 by their key key[i] < keys (stable): out gets the
// items, start[k] the first of key k (keys + 1 entries, the last = count).
template <class I>
void counting_sort(const I* key, std::uint32_t count, std::uint32_t keys, I* start, I* out) {
  for (std::uint32_t k = 0; k <= keys; ++k) start[k] = 0;
  for (std::uint32_t i = 0; i < count; ++i) start[key[i] + 1] = narrow<I>(start[key[i] + 1] + 1u);
  for (std::uint32_t k = 0; k < keys; ++k) start[k + 1] = narrow<I>(start[k + 1] + start[k]);
  for (std::uint32_t i = 0; i < count; ++i) {
    out[start[key[i]]] = narrow<I>(i);
    start[key[i]] = narrow<I>(start[key[i]] + 1u);
  }
  // start[k] now holds the end of key k: shift back.
  for (std::uint32_t k = keys; k-- > 1;) start[k] = start[k - 1];
  if (keys > 0) start[0] = 0;
}

}  // namespace mi
}  // namespace coil
