// A memo of mi_score: the search meets the same table (n11, n1x, nx1) again
// and again (at other seeds, other radii), and mi_score is pure, so a
// small direct-mapped memo of it saves the logarithms of tables met before.
//
// Bought (switched off / on, instructions in mi_filter_run): 0.98-1.39x on
// bench_mi's MTMs (CPU time 1.00-1.58x), 1.13x on the arena's;
// docs/MI_FILTER.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "mutual_information/mi_score.hpp"
#include "mutual_information/prototype_hash.hpp"
#include "mutual_information/scratch.hpp"

namespace coil {
namespace mi {

class ScoreMemo {
 public:
  void carve(Carver& carve) { slots_ = carve.take<Slot>(kMaxSlots); }

  // Empty, sized for a run over n candidates in `groups` groups; the memo
  // is off when the key cannot pack n.
  void reset(std::uint32_t n, std::uint32_t groups) {
    size_ = 0;
    if (n >= kPackLimit) return;
    // Room for the tables a run is likely to meet, cleared.
    size_ = 16;
    while (size_ < kMaxSlots && size_ < 4 * std::size_t(groups)) size_ <<= 1;
    std::memset(slots_, 0, size_ * sizeof(Slot));
  }

  // mi_score(n11, n1x, nx1, n, params), through the memo.
  double score(std::uint32_t n11, std::uint32_t n1x, std::uint32_t nx1, std::uint32_t n,
               const MiParams& params) {
    // Not positively associated: mi_score's answer, without a call.
    if (std::uint64_t(n11) * n <= std::uint64_t(n1x) * nx1)
      return -std::numeric_limits<double>::infinity();
    if (size_ == 0) return mi_score(n11, n1x, nx1, n, params);
    const std::uint64_t key =
        std::uint64_t(n11) | std::uint64_t(n1x) << 21 | std::uint64_t(nx1) << 42;
    Slot& slot = slots_[std::size_t(finish(key)) & (size_ - 1)];
    if (slot.key == key) return slot.score;
    slot = Slot{key, mi_score(n11, n1x, nx1, n, params)};
    return slot.score;
  }

 private:
  // Keyed by (n11, n1x, nx1) packed in 63 bits, so only while N < 2^21.
  // Key 0 marks an empty slot, since only tables with n11 > 0 go in.
  struct Slot {
    std::uint64_t key;
    double score;
  };
  static constexpr std::size_t kMaxSlots = 512;
  static constexpr std::uint32_t kPackLimit = 1u << 21;

  std::size_t size_ = 0;
  Slot* slots_ = nullptr;
};

}  // namespace mi
}  // namespace coil
