// Episode::persist: the entries in storage order, each with its span and
// coordinates on both sides, its count and the AP-event it was last seen
// in (docs/FORMAT.md "EPIS").  The hash table is rebuilt on loading.
#include "persist/codec.hpp"
#include "recurrence/episode.hpp"

namespace coil {

template <class Archive>
void Episode::persist(Archive& ar, const SideSpace& a, const SideSpace& p) {
  // Coordinates are label positions or fractions on [0, 1] (rounding may
  // pass the ends a little), as in STM.
  constexpr double kLo = -1.0, kHi = 2.0;
  std::uint32_t n = size_;
  ar.u32(n);
  ar.u64(sequence_);
  ar.u64(stored_);
  if (!ar.check(n <= capacity_, "the episode holds {} pairs, more than its capacity {}", n,
                capacity_))
    return;
  size_ = n;
  for (std::uint32_t e = 0; e < n && ar.ok(); ++e) {
    ar.u64(a_span_[e]);
    ar.reals(a_ + std::size_t(e) * a_dims_, a_dims_, kLo, kHi, "an episode's A-coordinate");
    ar.u64(p_span_[e]);
    ar.reals(p_ + std::size_t(e) * p_dims_, p_dims_, kLo, kHi, "an episode's P-coordinate");
    ar.u32(count_[e]);
    ar.u64(seen_[e]);
    ar.u64(born_[e]);
    ar.check(a_span_[e] != 0 && (a_span_[e] & ~a.full_span()) == 0 && p_span_[e] != 0 &&
                 (p_span_[e] & ~p.full_span()) == 0,
             "episode pair {} has spans {:#x} and {:#x}, which name no channel or another", e,
             a_span_[e], p_span_[e]);
    ar.check(count_[e] >= 1 && seen_[e] >= 1 && seen_[e] <= sequence_ && born_[e] < stored_,
             "episode pair {} was seen in {} AP-events, last in number {} of {}, and stored as "
             "number {} of {}",
             e, count_[e], seen_[e], sequence_, born_[e], stored_);
  }
  if constexpr (Archive::kLoading) {
    if (!ar.ok()) {
      clear();
      return;
    }
    if (!ar.check(rebuild_table(), "the episode holds the same pair twice")) clear();
  }
}

template void Episode::persist(persist::Writer&, const SideSpace&, const SideSpace&);
template void Episode::persist(persist::Reader&, const SideSpace&, const SideSpace&);

}  // namespace coil
