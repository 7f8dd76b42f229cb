// Stm::persist: the entries oldest first, each with only the values and
// pairs it holds (docs/FORMAT.md "STM_").  A loaded ring starts at slot 0.
#include "persist/codec.hpp"
#include "recurrence/stm.hpp"

namespace coil {

template <class Archive>
void Stm::persist(Archive& ar, const SideSpace& a, const SideSpace& p) {
  // Coordinates are label positions or fractions on [0, 1] (rounding may
  // pass the ends a little).
  constexpr double kLo = -1.0, kHi = 2.0;
  std::uint32_t n = ring_.size();
  ar.u32(n);
  if (!ar.check(n <= ring_.capacity(), "STM holds {} entries, more than its capacity {}", n,
                ring_.capacity()))
    return;
  if constexpr (Archive::kLoading) {
    ring_.clear();
    for (std::uint32_t i = 0; i < n; ++i) ring_.push();
  }
  auto values = [&](Values& v, std::uint32_t s, std::uint32_t count, const SideSpace& side) {
    for (std::uint32_t i = 0; i < count && ar.ok(); ++i) {
      const std::size_t c = cell(s, i);
      ar.u64(v.span[c]);
      ar.reals(v.coords + c * v.dims, v.dims, kLo, kHi, "an STM coordinate");
      ar.check((v.span[c] & ~side.full_span()) == 0, "an STM value's span {:#x} names no channel",
               v.span[c]);
    }
  };
  for (std::uint32_t e = 0; e < n && ar.ok(); ++e) {
    const std::uint32_t s = ring_.slot(e);
    Entry& y = entries_[s];
    ar.u32(y.a_values);
    ar.u32(y.p_values);
    ar.u32(y.pairs);
    if (!ar.check(y.a_values <= pair_capacity_ && y.p_values <= pair_capacity_ &&
                      y.pairs <= pair_capacity_,
                  "STM entry {} holds {} A-values, {} P-values and {} pairs (at most {} each)", e,
                  y.a_values, y.p_values, y.pairs, pair_capacity_))
      return;
    values(a_, s, y.a_values, a);
    values(p_, s, y.p_values, p);
    for (std::uint32_t q = 0; q < y.pairs && ar.ok(); ++q) {
      std::uint32_t ia = pair_a_[cell(s, q)], ip = pair_p_[cell(s, q)];
      ar.u32(ia);
      ar.u32(ip);
      if (!ar.check(ia < y.a_values && ip < y.p_values,
                    "STM entry {}'s pair {} is ({}, {}) but it holds {} A- and {} P-values", e, q,
                    ia, ip, y.a_values, y.p_values))
        return;
      pair_a_[cell(s, q)] = static_cast<std::uint16_t>(ia);
      pair_p_[cell(s, q)] = static_cast<std::uint16_t>(ip);
    }
  }
}

template void Stm::persist(persist::Writer&, const SideSpace&, const SideSpace&);
template void Stm::persist(persist::Reader&, const SideSpace&, const SideSpace&);

}  // namespace coil
