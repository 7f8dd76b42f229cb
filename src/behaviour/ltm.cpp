#include "behaviour/ltm.hpp"

#include <cstring>

#include "coil/coil.h"

namespace coil {

bool Ltm::init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims) {
  capacity_ = capacity;
  a_dims_ = a_dims;
  p_dims_ = p_dims;
  count_ = 0;
  next_id_ = 1;
  items_ = arena.alloc_array<Item>(capacity);
  order_ = arena.alloc_array<std::uint32_t>(capacity);
  a_ = arena.alloc_array<double>(std::size_t(capacity) * a_dims);
  p_ = arena.alloc_array<double>(std::size_t(capacity) * p_dims);
  return arena.measuring_only() || (items_ && order_ && a_ && p_);
}

bool Ltm::init_copy(Arena& arena, const Ltm& from) {
  const std::uint32_t n = from.count_;
  if (!init(arena, n > 0 ? n : 1, from.a_dims_, from.p_dims_)) return false;
  next_id_ = from.next_id_;
  if (arena.measuring_only()) return true;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Item& it = from.items_[from.order_[i]];
    double* a = a_ + std::size_t(i) * a_dims_;
    double* p = p_ + std::size_t(i) * p_dims_;
    std::memcpy(a, it.a, sizeof(double) * a_dims_);
    std::memcpy(p, it.p, sizeof(double) * p_dims_);
    items_[i] = it;
    items_[i].a = a;
    items_[i].p = p;
    order_[i] = i;
  }
  count_ = n;
  return true;
}

Ltm::Added Ltm::add(const SideSpace& a_space, const SideSpace& p_space, const Item& item) {
  for (std::uint32_t i = 0; i < count_; ++i) {
    Item& e = items_[order_[i]];
    if (e.motivation != item.motivation || e.a_span != item.a_span || e.p_span != item.p_span)
      continue;
    if (a_space.distance(e.a_span, e.a, item.a) > e.radius_a) continue;
    if (p_space.distance(e.p_span, e.p, item.p) > e.radius_p) continue;
    e.support += item.support;
    if (item.mi > e.mi) e.mi = item.mi;
    return Added::merged;
  }
  Added result = Added::added;
  std::uint32_t s;
  if (count_ == capacity_) {
    std::uint32_t least = 0;  // position in order_ of the least valuable item
    for (std::uint32_t i = 1; i < count_; ++i)
      if (value(items_[order_[i]]) < value(items_[order_[least]])) least = i;
    if (!(value(item) > value(items_[order_[least]]))) return Added::refused;
    s = order_[least];
    std::memmove(order_ + least, order_ + least + 1, sizeof(std::uint32_t) * (count_ - least - 1));
    order_[count_ - 1] = s;
    result = Added::added_evicting;
  } else {
    s = count_;
    order_[count_] = s;
    ++count_;
  }
  double* a = a_ + std::size_t(s) * a_dims_;
  double* p = p_ + std::size_t(s) * p_dims_;
  std::memcpy(a, item.a, sizeof(double) * a_dims_);
  std::memcpy(p, item.p, sizeof(double) * p_dims_);
  items_[s] = item;
  items_[s].a = a;
  items_[s].p = p;
  items_[s].id = COIL_NO_ITEM;  // not a candidate id while take_id looks
  items_[s].id = take_id();
  return result;
}

std::uint32_t Ltm::take_id() {
  // Ids count up from 1.  After 2^32 - 1 items the count wraps; an id
  // still held is skipped, so that ids stay unique among the items held.
  for (;;) {
    std::uint32_t id = next_id_++;
    if (next_id_ == 0) next_id_ = 1;
    if (find(id) < 0) return id;
  }
}

std::int32_t Ltm::find(std::uint32_t id) const {
  for (std::uint32_t i = 0; i < count_; ++i)
    if (items_[order_[i]].id == id) return static_cast<std::int32_t>(i);
  return -1;
}

}  // namespace coil
