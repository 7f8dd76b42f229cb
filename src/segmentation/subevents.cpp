#include "segmentation/subevents.hpp"

#include <cstring>

namespace coil {

bool SubeventSet::init(Arena& scratch, std::uint32_t capacity, std::uint32_t dims) {
  capacity_ = capacity;
  dims_ = dims;
  values_ = occurrences_ = 0;
  spans_ = scratch.alloc_array<Span>(capacity);
  coords_ = scratch.alloc_array<double>(std::size_t(capacity) * dims);
  occ_ = scratch.alloc_array<Occurrence>(capacity);
  return scratch.measuring_only() || (spans_ && coords_ && occ_);
}

bool SubeventSet::add(Span span, const double* coords, double start, double end) {
  if (occurrences_ == capacity_) return false;
  std::uint32_t v = 0;
  for (; v < values_; ++v) {
    if (spans_[v] != span) continue;
    const double* c = this->coords(v);
    std::uint32_t d = 0;
    while (d < dims_ && c[d] == coords[d]) ++d;
    if (d == dims_) break;
  }
  if (v == values_) {
    spans_[v] = span;
    std::memcpy(coords_ + std::size_t(v) * dims_, coords, sizeof(double) * dims_);
    ++values_;
  }
  occ_[occurrences_++] = Occurrence{v, start, end};
  return true;
}

namespace {

bool same_side_labels(const ChannelSet& channels, std::int32_t kind, const Label* x,
                      const Label* y) {
  const SideSpace& side = channels.side(kind);
  for (std::uint32_t k = 0; k < side.channel_count; ++k) {
    std::uint32_t g = channels.global_index(kind, k);
    if (x[g] != y[g]) return false;
  }
  return true;
}

}  // namespace

std::uint32_t read_segments(const Timeline& timeline, const ChannelSet& channels, std::int32_t kind,
                            std::uint64_t first, std::uint64_t last, double start, double end,
                            Segment* out, std::uint32_t capacity) {
  std::uint32_t n = 0;
  for (std::uint64_t seq = first; seq <= last; ++seq) {
    double s = timeline.start(seq);
    double e = seq == last ? end : timeline.start(seq + 1);
    if (s < start) s = start;
    if (e > end) e = end;
    const Label* labels = timeline.labels(seq);
    if (n > 0 && same_side_labels(channels, kind, out[n - 1].labels, labels)) {
      out[n - 1].end = e;
      continue;
    }
    if (n == capacity) break;
    out[n++] = Segment{s, e, labels};
  }
  return n;
}

std::uint64_t enumerate_subevents(const ChannelSet& channels, std::int32_t kind,
                                  const Segment* segments, std::uint32_t segment_count,
                                  const SubeventLimits& limits, double* coords, double* restricted,
                                  SubeventSet& out) {
  const SideSpace& side = channels.side(kind);
  std::uint64_t dropped = 0;
  for (std::uint32_t i = 0; i < segment_count; ++i) {
    for (std::uint32_t len = 1; len <= limits.max_segments && i + len <= segment_count; ++len) {
      const double start = segments[i].start;
      const double end = segments[i + len - 1].end;
      if (end - start < limits.min_seconds) continue;
      double total = 0.0;
      for (std::uint32_t j = i; j < i + len; ++j) total += segments[j].end - segments[j].start;
      bool by_count = !(total > 0.0);  // a zero-length run: weigh segments alike
      std::memset(coords, 0, sizeof(double) * side.dims);
      Span active = 0;
      for (std::uint32_t k = 0; k < side.channel_count; ++k) {
        const ChannelSlot& c = side.slots[k];
        const std::uint32_t g = channels.global_index(kind, k);
        const Label first = segments[i].labels[g];
        bool pure = true;
        for (std::uint32_t j = i; j < i + len; ++j) {
          Label l = segments[j].labels[g];
          if (l != c.rest_index) active |= Span(1) << k;
          if (l != first) pure = false;
        }
        // A channel held at one label gets that label exactly, so that pure
        // values compare equal whatever the durations (t_a = 0 matches).
        if (pure) {
          side.set_pure(k, first, coords);
          continue;
        }
        for (std::uint32_t j = i; j < i + len; ++j) {
          double w = by_count ? 1.0 / len : (segments[j].end - segments[j].start) / total;
          Label l = segments[j].labels[g];
          if (c.scale == Scale::ordinal)
            coords[c.offset] += w * c.labels[l];
          else
            coords[c.offset + l] += w;
        }
      }
      Span allowed = limits.active_spans_only ? active : side.full_span();
      // Every non-empty subset of the allowed channels, up to max_span.
      for (Span span = allowed; span != 0; span = (span - 1) & allowed) {
        if (static_cast<std::uint32_t>(span_size(span)) > limits.max_span) continue;
        std::memset(restricted, 0, sizeof(double) * side.dims);
        for (Span s = span; s != 0; s &= s - 1) {
          const ChannelSlot& c = side.slots[__builtin_ctzll(s)];
          std::memcpy(restricted + c.offset, coords + c.offset, sizeof(double) * c.dims);
        }
        if (!out.add(span, restricted, start, end)) ++dropped;
      }
    }
  }
  return dropped;
}

}  // namespace coil
