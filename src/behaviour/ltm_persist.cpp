// Ltm::persist: the id counter and the items oldest first (docs/FORMAT.md
// "LTM_").  A loaded LTM keeps item i in slot i.
#include "behaviour/ltm.hpp"
#include "coil/coil.h"
#include "persist/codec.hpp"

namespace coil {

template <class Archive>
void Ltm::persist(Archive& ar, const SideSpace& a, const SideSpace& p) {
  // Coordinates are label positions or fractions on [0, 1] (rounding may
  // pass the ends a little).
  constexpr double kLo = -1.0, kHi = 2.0;
  constexpr double kHuge = 1.7976931348623157e308;  // finite
  std::uint32_t n = count_;
  ar.u32(n);
  ar.u32(next_id_);
  if (!ar.check(n <= capacity_ && next_id_ != COIL_NO_ITEM,
                "LTM holds {} items (its capacity is {}) and its next id is {}", n, capacity_,
                next_id_))
    return;
  if constexpr (Archive::kLoading) {
    count_ = n;
    for (std::uint32_t i = 0; i < n; ++i) {
      order_[i] = i;
      items_[i].a = a_ + std::size_t(i) * a_dims_;
      items_[i].p = p_ + std::size_t(i) * p_dims_;
    }
  }
  for (std::uint32_t i = 0; i < n && ar.ok(); ++i) {
    Item& it = items_[order_[i]];
    ar.u32(it.id);
    ar.flag(it.motivation);
    ar.u64(it.a_span);
    ar.u64(it.p_span);
    ar.real(it.radius_a, -kHuge, kHuge, "an item's A-radius");
    ar.real(it.radius_p, -kHuge, kHuge, "an item's P-radius");
    ar.real(it.mi, -kHuge, kHuge, "an item's I");
    ar.u32(it.support);
    ar.real(it.created_at, -kHuge, kHuge, "an item's created_at");
    ar.reals(const_cast<double*>(it.a), a_dims_, kLo, kHi, "an item's coordinate");
    ar.reals(const_cast<double*>(it.p), p_dims_, kLo, kHi, "an item's coordinate");
    ar.check(it.id != COIL_NO_ITEM && (it.a_span & ~a.full_span()) == 0 &&
                 (it.p_span & ~p.full_span()) == 0,
             "LTM item {} has id {} and spans {:#x}/{:#x} (id 0, or a span names a channel not "
             "declared)",
             i, it.id, it.a_span, it.p_span);
  }
}

template void Ltm::persist(persist::Writer&, const SideSpace&, const SideSpace&);
template void Ltm::persist(persist::Reader&, const SideSpace&, const SideSpace&);

}  // namespace coil
