// Long-term memory: the M-E items (DESIGN.md step 5, end), oldest first, in
// a ring that drops its oldest item when full.
#pragma once

#include <cstdint>

#include "model/space.hpp"
#include "support/arena.hpp"

namespace coil {

struct Item {
  std::uint32_t id;
  bool motivation;  // perception started first; else an Expectation
  Span a_span;
  Span p_span;
  const double* a;  // A-prototype
  const double* p;  // P-prototype
  double radius_a;
  double radius_p;
  double mi;
  std::uint32_t support;
  double created_at;
};

class Ltm {
 public:
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims);
  void clear() { head_ = count_ = 0; }

  enum class Added { added, merged, added_evicting_oldest };

  // Files a new item, or merges it into an existing item of the same kind
  // whose A-unit and P-category contain its prototypes (support added, the
  // higher I kept).
  Added add(const SideSpace& a_space, const SideSpace& p_space, const Item& item);

  std::uint32_t size() const { return count_; }
  // i = 0 is the oldest item.
  Item at(std::uint32_t i) const;

 private:
  std::uint32_t slot(std::uint32_t i) const {
    std::uint32_t s = head_ + i;
    return s >= capacity_ ? s - capacity_ : s;
  }

  std::uint32_t capacity_ = 0, a_dims_ = 0, p_dims_ = 0;
  std::uint32_t head_ = 0, count_ = 0, next_id_ = 0;
  Item* items_ = nullptr;  // a and p point into the coordinate arrays
  double* a_ = nullptr;
  double* p_ = nullptr;
};

}  // namespace coil
