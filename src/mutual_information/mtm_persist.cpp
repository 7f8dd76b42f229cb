// Mtm::persist: the candidates oldest first (docs/FORMAT.md "MTM_").  A
// loaded ring starts at slot 0.
#include "mutual_information/mtm.hpp"
#include "persist/codec.hpp"

namespace coil {

template <class Archive>
void Mtm::persist(Archive& ar, const SideSpace& a, const SideSpace& p) {
  // Coordinates are label positions or fractions on [0, 1] (rounding may
  // pass the ends a little).
  constexpr double kLo = -1.0, kHi = 2.0;
  std::uint32_t n = ring_.size();
  ar.u32(n);
  if (!ar.check(n <= ring_.capacity(), "MTM holds {} candidates, more than its capacity {}", n,
                ring_.capacity()))
    return;
  if constexpr (Archive::kLoading) {
    ring_.clear();
    for (std::uint32_t i = 0; i < n; ++i) ring_.push();
  }
  for (std::uint32_t i = 0; i < n && ar.ok(); ++i) {
    const std::uint32_t s = ring_.slot(i);
    ar.u64(a_span_[s]);
    ar.u64(p_span_[s]);
    ar.reals(a_ + std::size_t(s) * a_dims_, a_dims_, kLo, kHi, "an MTM coordinate");
    ar.reals(p_ + std::size_t(s) * p_dims_, p_dims_, kLo, kHi, "an MTM coordinate");
    // MTM_ holds bits 0 and 1 (the first layout); the batch mark is MTMB's.
    std::uint8_t flags = flags_[s] & (kPerceptionFirst | kAbsorbed);
    ar.u8(flags);
    ar.check((a_span_[s] & ~a.full_span()) == 0 && (p_span_[s] & ~p.full_span()) == 0 && flags <= 3,
             "MTM candidate {} has spans {:#x}/{:#x} and flags {} (a span names a channel not "
             "declared, or a flag is unknown)",
             i, a_span_[s], p_span_[s], flags);
    if constexpr (Archive::kLoading) flags_[s] = static_cast<std::uint8_t>(flags | kBatchStart);
  }
}

template <class Archive>
void Mtm::persist_batches(Archive& ar) {
  std::uint32_t n = ring_.size();
  ar.u32(n);
  if (!ar.check(n == ring_.size(), "MTMB marks {} candidates, but MTM holds {}", n, ring_.size()))
    return;
  for (std::uint32_t i = 0; i < n && ar.ok(); ++i) {
    const std::uint32_t s = ring_.slot(i);
    std::uint8_t start = (flags_[s] & kBatchStart) != 0 ? 1 : 0;
    ar.u8(start);
    ar.check(start <= 1, "MTMB's mark of candidate {} is {}, not 0 or 1", i, start);
    if constexpr (Archive::kLoading)
      flags_[s] = static_cast<std::uint8_t>((flags_[s] & ~kBatchStart) | (start ? kBatchStart : 0));
  }
}

template void Mtm::persist(persist::Writer&, const SideSpace&, const SideSpace&);
template void Mtm::persist(persist::Reader&, const SideSpace&, const SideSpace&);
template void Mtm::persist_batches(persist::Writer&);
template void Mtm::persist_batches(persist::Reader&);

}  // namespace coil
