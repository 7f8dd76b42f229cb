#include "cooccurrence/ap_events.hpp"

#include <cstring>

namespace coil {

std::uint32_t overlapping_p_events(const Timeline& timeline, const ClosedAEvent& a,
                                   PEventRange* out, std::uint32_t capacity,
                                   const ChannelSet* channels, Span event_mask) {
  // Record seq starts a P-event: the first record after a reset always; a
  // later one when an event channel changes there.
  auto starts = [&](std::uint64_t seq) {
    if (channels == nullptr || seq == timeline.first_seq()) return timeline.p_event_start(seq);
    const Label* now = timeline.labels(seq);
    const Label* before = timeline.labels(seq - 1);
    for (Span m = event_mask; m != 0; m &= m - 1) {
      std::uint32_t g = channels->global_index(COIL_KIND_PERCEPTION,
                                               static_cast<std::uint32_t>(__builtin_ctzll(m)));
      if (now[g] != before[g]) return true;
    }
    return false;
  };
  // The P-event the A-event started in began at the latest P-event start at
  // or before the A-event's first record.
  std::uint64_t seq = a.first_seq;
  while (!starts(seq) && seq > timeline.first_seq()) --seq;
  bool truncated = !starts(seq);
  std::uint32_t n = 0;
  std::uint64_t begin = seq;
  for (std::uint64_t s = seq + 1; s <= a.last_seq + 1; ++s) {
    bool boundary = s == a.last_seq + 1 || starts(s);
    if (!boundary) continue;
    if (n == capacity) break;
    double end = s == a.last_seq + 1 ? a.end : timeline.start(s);
    out[n] = PEventRange{begin, s - 1, timeline.start(begin), end, truncated && n == 0};
    ++n;
    begin = s;
  }
  return n;
}

std::size_t coinciding_bitset_words(std::uint32_t a_capacity, std::uint32_t p_capacity) {
  return (std::size_t(a_capacity) * p_capacity * 2 + 63) / 64;
}

std::uint32_t coinciding_pairs(const SubeventSet& a, const SubeventSet& p, std::uint64_t* bits,
                               Triple* out, std::uint32_t capacity, std::uint64_t* dropped,
                               std::uint32_t p_first_occurrences) {
  std::size_t words = (std::size_t(a.value_count()) * p.value_count() * 2 + 63) / 64;
  std::memset(bits, 0, words * sizeof(std::uint64_t));
  std::uint32_t n = 0;
  const std::uint32_t count = p.occurrence_count();
  const std::uint32_t split = p_first_occurrences < count ? p_first_occurrences : count;
  // The P-occurrences before `split`, then the rest: each pair of
  // occurrences is visited once.
  const std::uint32_t from[2] = {0, split}, to[2] = {split, count};
  for (int part = 0; part < 2; ++part)
    for (std::uint32_t i = 0; i < a.occurrence_count(); ++i) {
      const Occurrence& x = a.occurrence(i);
      for (std::uint32_t j = from[part]; j < to[part]; ++j) {
        const Occurrence& y = p.occurrence(j);
        if (!(x.start < y.end && y.start < x.end)) continue;
        bool p_first = y.start <= x.start;
        std::size_t bit =
            (std::size_t(x.value) * p.value_count() + y.value) * 2 + (p_first ? 1 : 0);
        std::uint64_t mask = std::uint64_t(1) << (bit % 64);
        if (bits[bit / 64] & mask) continue;
        bits[bit / 64] |= mask;
        if (n == capacity) {
          ++*dropped;
          continue;
        }
        out[n++] = Triple{x.value, y.value, p_first};
      }
    }
  return n;
}

}  // namespace coil
