// Long-term memory: the M-E items (DESIGN.md step 5, end), oldest first.
// When full it keeps the items of most value: a new item takes the place
// of the item with the least support x I (the oldest of equals), or is
// refused when it is worth no more than that one.  Forgetting by age would
// let a stream of chance items push out a well-supported one.
#pragma once

#include <cstdint>

#include "model/space.hpp"
#include "support/arena.hpp"

namespace coil {

struct Item {
  std::uint32_t id;  // from 1 (0 is COIL_NO_ITEM), unique among the items held
  bool motivation;   // perception started first; else an Expectation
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
  void clear() { count_ = 0; }
  // A copy of `from` (its items oldest first, their ids and the next id)
  // with room for its items alone: a shared model's read-only LTM.
  bool init_copy(Arena& arena, const Ltm& from);

  enum class Added { added, merged, added_evicting, refused };

  // What an item is worth when LTM must choose what to keep.
  static double value(const Item& item) { return double(item.support) * item.mi; }

  // Files a new item, or merges it into an existing item of the same kind
  // whose A-unit and P-category contain its prototypes (support added, the
  // higher I kept).
  Added add(const SideSpace& a_space, const SideSpace& p_space, const Item& item);

  std::uint32_t size() const { return count_; }
  // i = 0 is the oldest item.
  Item at(std::uint32_t i) const { return items_[order_[i]]; }
  // The position of the item with this id, or -1.
  std::int32_t find(std::uint32_t id) const;

  // Model files: this state written to a persist::Writer or read from a
  // persist::Reader, which checks it (ltm_persist.cpp, docs/FORMAT.md).
  template <class Archive>
  void persist(Archive& ar, const SideSpace& a, const SideSpace& p);

 private:
  std::uint32_t take_id();

  std::uint32_t capacity_ = 0, a_dims_ = 0, p_dims_ = 0;
  std::uint32_t count_ = 0, next_id_ = 0;
  std::uint32_t* order_ = nullptr;  // slots, oldest item first
  Item* items_ = nullptr;           // a and p point into the coordinate arrays
  double* a_ = nullptr;
  double* p_ = nullptr;
};

}  // namespace coil
