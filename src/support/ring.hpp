// A ring of slots: the index arithmetic of a FIFO that drops its oldest
// entry when full, for the memories that keep their newest entries (STM,
// MTM).
//
// Only the arithmetic lives here: which slot holds the i-th oldest entry,
// and which slot a new entry takes.  The owner keeps its entries in arrays
// of capacity() slots, carved from the instance's Arena (carve() below), so
// an entry may be split over several arrays or hold a number of values
// fixed at create.  Nothing here allocates after create or throws.
#pragma once

#include <cstddef>
#include <cstdint>

#include "support/arena.hpp"

namespace coil {

class Ring {
 public:
  // Empties the ring and sets its capacity; arrays carved before keep
  // their size, so carve() after this.
  void init(std::uint32_t capacity) {
    capacity_ = capacity;
    head_ = count_ = 0;
  }

  // An array of `per_slot` Ts for every slot (nullptr while the arena
  // measures, or when it is exhausted), zero-filled unless `zero_fill` is
  // false: for a ring whose slots are written before they are read (a
  // scratch copy filled by push()).
  template <class T>
  T* carve(Arena& arena, std::size_t per_slot = 1, bool zero_fill = true) const {
    const std::size_t count = std::size_t(capacity_) * per_slot;
    return zero_fill ? arena.alloc_array<T>(count) : arena.alloc_array_uninit<T>(count);
  }

  std::uint32_t capacity() const { return capacity_; }
  std::uint32_t size() const { return count_; }
  void clear() { head_ = count_ = 0; }

  // The slot of the i-th oldest entry (i = 0 is the oldest), i < capacity().
  std::uint32_t slot(std::uint32_t i) const {
    const std::uint32_t to_end = capacity_ - head_;
    return i < to_end ? head_ + i : i - to_end;
  }

  // Takes the slot of a new entry, the newest.  When the ring is full that
  // is the oldest entry's slot, which the new one replaces.
  struct Taken {
    std::uint32_t slot;
    bool evicted;  // the oldest entry was dropped to make room
  };
  // Needs capacity() >= 1.
  Taken push() {
    if (count_ < capacity_) {
      const std::uint32_t s = slot(count_);
      ++count_;
      return Taken{s, false};
    }
    const std::uint32_t s = head_;
    head_ = slot(1);
    return Taken{s, true};
  }

 private:
  std::uint32_t capacity_ = 0;
  std::uint32_t head_ = 0;  // the oldest entry's slot
  std::uint32_t count_ = 0;
};

}  // namespace coil
