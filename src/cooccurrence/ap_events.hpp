// Co-occurrence filtering (DESIGN.md step 3, §V-C): when an A-event
// closes, each P-event overlapping it (the current one up to now) pairs
// with it as an AP-event; within an AP-event, the A-subevents and
// P-subevents that overlap in time are its coinciding pairs.
#pragma once

#include <cstdint>

#include "segmentation/segmenter.hpp"
#include "segmentation/subevents.hpp"
#include "segmentation/timeline.hpp"

namespace coil {

// A P-event as records first_seq..last_seq over [start, end).
struct PEventRange {
  std::uint64_t first_seq;
  std::uint64_t last_seq;
  double start;
  double end;
  bool truncated;  // began before the oldest record the timeline still holds
};

// The P-events overlapping `a`, in time order.  Returns how many (at most
// `capacity`; the timeline bounds them).  Without `channels`, P-events
// start where the timeline flagged them (every event-role channel); with
// it, where a perception channel in `event_mask` changes, so that a
// channel that takes no part in learning splits nothing.
std::uint32_t overlapping_p_events(const Timeline& timeline, const ClosedAEvent& a,
                                   PEventRange* out, std::uint32_t capacity,
                                   const ChannelSet* channels = nullptr, Span event_mask = 0);

// One distinct coinciding pair of an AP-event: value indices into its A-
// and P-subevent sets, and whether the perception started first.
struct Triple {
  std::uint32_t a_value;
  std::uint32_t p_value;
  bool perception_first;
};

// Bits of scratch coinciding_pairs() needs for sets of these capacities.
std::size_t coinciding_bitset_words(std::uint32_t a_capacity, std::uint32_t p_capacity);

// The distinct (A-value, P-value, perception-first) of every A-subevent and
// P-subevent that overlap in time, in the order first met: first those of
// the P-occurrences before `p_first_occurrences` (the spans over the
// relevant channels alone, which the engine adds first), then the others,
// so that a cap downstream (max_pairs_per_ap_event) drops the others
// first.
// `bits` holds coinciding_bitset_words() words.  Returns the count (at
// most capacity); *dropped counts the distinct ones that did not fit.
std::uint32_t coinciding_pairs(const SubeventSet& a, const SubeventSet& p, std::uint64_t* bits,
                               Triple* out, std::uint32_t capacity, std::uint64_t* dropped,
                               std::uint32_t p_first_occurrences = UINT32_MAX);

}  // namespace coil
