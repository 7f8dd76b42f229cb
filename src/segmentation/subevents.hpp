// Subevents (DESIGN.md "Vocabulary"): every contiguous run of one or more
// segments of an event, restricted to a non-empty subset (span) of the
// event's channels, valued by the time-weighted mean label (ordinal) or
// label fractions (nominal) of each spanned channel.
//
// A SubeventSet keeps the distinct values of one event and every
// occurrence (value, interval); it lives in the per-step scratch arena.
#pragma once

#include <cstdint>

#include "model/channels.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"

namespace coil {

// A maximal run of ticks over which the side's channels keep their labels.
struct Segment {
  double start;
  double end;
  const Label* labels;  // one per channel (global index), from the timeline
};

struct Occurrence {
  std::uint32_t value;  // index into the set's distinct values
  double start;
  double end;
};

class SubeventSet {
 public:
  bool init(Arena& scratch, std::uint32_t capacity, std::uint32_t dims);
  void clear() { values_ = occurrences_ = 0; }

  std::uint32_t value_count() const { return values_; }
  std::uint32_t occurrence_count() const { return occurrences_; }
  std::uint32_t capacity() const { return capacity_; }
  Span span(std::uint32_t v) const { return spans_[v]; }
  const double* coords(std::uint32_t v) const { return coords_ + std::size_t(v) * dims_; }
  const Occurrence& occurrence(std::uint32_t i) const { return occ_[i]; }
  std::uint32_t dims() const { return dims_; }

  // Adds an occurrence of (span, coords) over [start, end); equal values
  // share one index.  Returns false (and adds nothing) when full.
  bool add(Span span, const double* coords, double start, double end);

 private:
  std::uint32_t capacity_ = 0, dims_ = 0, values_ = 0, occurrences_ = 0;
  Span* spans_ = nullptr;
  double* coords_ = nullptr;
  Occurrence* occ_ = nullptr;
};

struct SubeventLimits {
  std::uint32_t max_segments;  // longest run of segments
  std::uint32_t max_span;      // most channels in one span
  bool active_spans_only;      // A-side: every spanned channel leaves rest
  // Runs shorter than min_seconds make no subevent.  A run sampled on k
  // ticks of tick_seconds lasted between (k - 1) and (k + 1) ticks; it is
  // kept when its measured length less half a tick reaches min_seconds, so
  // that a one-tick blip at a slow rate does not pass for a held action.
  double min_seconds = 0.0;
  double tick_seconds = 0.0;
  Span allowed = ~Span(0);  // channels a span may hold (the relevant ones)
  // When not 0, only spans holding at least one of these channels are made
  // (the spans over channels collected on trial, enumerated after those
  // over the relevant channels alone: DESIGN.md "Fair caps").
  Span required = 0;
  // Only runs that overlap [window_start, window_end) make subevents: a
  // P-subevent outside the A-event can never coincide with an A-subevent.
  double window_start = -1e300;
  double window_end = 1e300;
  // Occurrences this call may add at most (an A-event's P-events share the
  // set's capacity equally, so that the work of one closing tick is bounded
  // by max_subevents_per_event however many P-events it overlaps).
  std::uint32_t max_occurrences = UINT32_MAX;
};

// What enumerate_subevents() made and dropped.  Caps drop whole span sizes
// (every span of k channels, from every run), largest first, so what is
// dropped never depends on the order or index of the channels.
struct SubeventCount {
  std::uint64_t dropped = 0;       // occurrences over the set's capacity
  std::uint32_t largest_span = 0;  // the largest span size kept
};

// Reads the segments of one side over records first..last of `timeline`,
// clipped to [start, end): runs of equal labels on that side's channels in
// `mask` (a change of a channel outside it splits nothing).  Returns the
// number written (at most `capacity`).
std::uint32_t read_segments(const Timeline& timeline, const ChannelSet& channels, std::int32_t kind,
                            std::uint64_t first, std::uint64_t last, double start, double end,
                            Segment* out, std::uint32_t capacity, Span mask = ~Span(0));

// Enumerates the subevents of one event from its segments into `out`: for
// every run of at most max_segments segments that lasts min_seconds and
// overlaps the window, every span of at most max_span channels among the
// allowed (and, on the A-side, active) ones.  Spans are enumerated as
// combinations of each size, never as subsets of the whole side, so the
// work is bounded by what is kept.  `scratch_coords` and
// `scratch_restricted` hold side.dims doubles each.
SubeventCount enumerate_subevents(const ChannelSet& channels, std::int32_t kind,
                                  const Segment* segments, std::uint32_t segment_count,
                                  const SubeventLimits& limits, double* scratch_coords,
                                  double* scratch_restricted, SubeventSet& out);

// C(n, k), saturating at UINT64_MAX.
std::uint64_t binomial(std::uint32_t n, std::uint32_t k);

// Spans of 1..max_span channels among n: the most subevents one run makes.
std::uint64_t spans_up_to(std::uint32_t n, std::uint32_t max_span);

}  // namespace coil
