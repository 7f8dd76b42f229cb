#include "segmentation/subevents.hpp"

#include <cstring>

namespace coil {

bool SubeventSet::init(Arena& scratch, std::uint32_t capacity, std::uint32_t dims) {
  capacity_ = capacity;
  dims_ = dims;
  values_ = occurrences_ = 0;
  // Written by add() before anything reads them, so not zero-filled (the
  // fill was a twentieth of a closing tick with 16 perception channels).
  spans_ = scratch.alloc_array_uninit<Span>(capacity);
  coords_ = scratch.alloc_array_uninit<double>(std::size_t(capacity) * dims);
  occ_ = scratch.alloc_array_uninit<Occurrence>(capacity);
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

bool same_labels(const ChannelSet& channels, std::int32_t kind, Span mask, const Label* x,
                 const Label* y) {
  for (Span m = mask; m != 0; m &= m - 1) {
    std::uint32_t g = channels.global_index(kind, static_cast<std::uint32_t>(__builtin_ctzll(m)));
    if (x[g] != y[g]) return false;
  }
  return true;
}

std::uint64_t add_saturating(std::uint64_t x, std::uint64_t y) {
  return x > UINT64_MAX - y ? UINT64_MAX : x + y;
}

// The channels of run [i, i + len) that may be spanned: the allowed ones,
// and on the A-side only those that leave their rest label in the run.
Span run_channels(const ChannelSet& channels, std::int32_t kind, const Segment* segments,
                  std::uint32_t i, std::uint32_t len, const SubeventLimits& limits) {
  const SideSpace& side = channels.side(kind);
  Span allowed = limits.allowed & side.full_span();
  if (!limits.active_spans_only) return allowed;
  Span active = 0;
  for (Span m = allowed; m != 0; m &= m - 1) {
    const std::uint32_t k = static_cast<std::uint32_t>(__builtin_ctzll(m));
    const std::uint32_t g = channels.global_index(kind, k);
    for (std::uint32_t j = i; j < i + len; ++j)
      if (segments[j].labels[g] != side.slots[k].rest_index) {
        active |= Span(1) << k;
        break;
      }
  }
  return active;
}

// The value of run [i, i + len) on the channels of `mask`: time-weighted
// mean position (ordinal) or label fractions (nominal).
void run_value(const ChannelSet& channels, std::int32_t kind, const Segment* segments,
               std::uint32_t i, std::uint32_t len, Span mask, double* coords) {
  const SideSpace& side = channels.side(kind);
  double total = 0.0;
  for (std::uint32_t j = i; j < i + len; ++j) total += segments[j].end - segments[j].start;
  const bool by_count = !(total > 0.0);  // a zero-length run: weigh segments alike
  std::memset(coords, 0, sizeof(double) * side.dims);
  for (Span m = mask; m != 0; m &= m - 1) {
    const std::uint32_t k = static_cast<std::uint32_t>(__builtin_ctzll(m));
    const ChannelSlot& c = side.slots[k];
    const std::uint32_t g = channels.global_index(kind, k);
    const Label first = segments[i].labels[g];
    bool pure = true;
    for (std::uint32_t j = i + 1; j < i + len && pure; ++j) pure = segments[j].labels[g] == first;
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
        coords[c.offset] += w * c.positions[l];
      else
        coords[c.offset + l] += w;
    }
  }
}

template <class F>
void for_each_run(const Segment* segments, std::uint32_t segment_count,
                  const SubeventLimits& limits, F&& f) {
  for (std::uint32_t i = 0; i < segment_count; ++i)
    for (std::uint32_t len = 1; len <= limits.max_segments && i + len <= segment_count; ++len) {
      const double start = segments[i].start;
      const double end = segments[i + len - 1].end;
      // A relative tolerance, so that k ticks of dt summed in floating
      // point still count as k * dt.
      const double length = end - start - 0.5 * limits.tick_seconds;
      if (limits.min_seconds > 0.0 && length < limits.min_seconds * (1.0 - 1e-9)) continue;
      if (!(end > limits.window_start && start < limits.window_end)) continue;
      f(i, len, start, end);
    }
}

}  // namespace

std::uint64_t binomial(std::uint32_t n, std::uint32_t k) {
  if (k > n) return 0;
  if (k > n - k) k = n - k;
  std::uint64_t r = 1;
  for (std::uint32_t i = 1; i <= k; ++i) {
    // Exact: r becomes C(n - k + i, i).  Saturates a little early near
    // 2^64, where "too many" is all a caller needs to know.
    if (r > UINT64_MAX / (n - k + i)) return UINT64_MAX;
    r = r * (n - k + i) / i;
  }
  return r;
}

std::uint64_t spans_up_to(std::uint32_t n, std::uint32_t max_span) {
  std::uint64_t total = 0;
  for (std::uint32_t j = 1; j <= max_span && j <= n; ++j)
    total = add_saturating(total, binomial(n, j));
  return total;
}

std::uint32_t read_segments(const Timeline& timeline, const ChannelSet& channels, std::int32_t kind,
                            std::uint64_t first, std::uint64_t last, double start, double end,
                            Segment* out, std::uint32_t capacity, Span mask) {
  mask &= channels.side(kind).full_span();
  std::uint32_t n = 0;
  for (std::uint64_t seq = first; seq <= last; ++seq) {
    double s = timeline.start(seq);
    double e = seq == last ? end : timeline.start(seq + 1);
    if (s < start) s = start;
    if (e > end) e = end;
    const Label* labels = timeline.labels(seq);
    if (n > 0 && same_labels(channels, kind, mask, out[n - 1].labels, labels)) {
      out[n - 1].end = e;
      continue;
    }
    if (n == capacity) break;
    out[n++] = Segment{s, e, labels};
  }
  return n;
}

SubeventCount enumerate_subevents(const ChannelSet& channels, std::int32_t kind,
                                  const Segment* segments, std::uint32_t segment_count,
                                  const SubeventLimits& limits, double* coords, double* restricted,
                                  SubeventSet& out) {
  const SideSpace& side = channels.side(kind);
  SubeventCount result;
  // Pass 1: how many occurrences each span size would make over all runs.
  std::uint64_t per_size[kMaxChannels + 1] = {0};
  const std::uint32_t max_span = limits.max_span < kMaxChannels ? limits.max_span : kMaxChannels;
  for_each_run(
      segments, segment_count, limits, [&](std::uint32_t i, std::uint32_t len, double, double) {
        const Span mask = run_channels(channels, kind, segments, i, len, limits);
        const std::uint32_t k = static_cast<std::uint32_t>(span_size(mask));
        // Spans of j holding at least one of r required channels:
        // C(k, j) - C(k - r, j).  No requirement: r = k, and
        // C(0, j) = 0.
        const std::uint32_t r = limits.required != 0
                                    ? static_cast<std::uint32_t>(span_size(mask & limits.required))
                                    : k;
        for (std::uint32_t j = 1; j <= max_span && j <= k; ++j)
          per_size[j] = add_saturating(per_size[j], binomial(k, j) - binomial(k - r, j));
      });
  // Keep span sizes 1, 2, ... while all of each fits; drop the rest whole.
  std::uint64_t room = out.capacity() - out.occurrence_count();
  if (room > limits.max_occurrences) room = limits.max_occurrences;
  std::uint64_t used = 0;
  std::uint32_t keep = 0;
  while (keep < max_span && per_size[keep + 1] <= room - used) {
    used += per_size[keep + 1];
    ++keep;
  }
  for (std::uint32_t j = keep + 1; j <= max_span; ++j)
    result.dropped = add_saturating(result.dropped, per_size[j]);
  result.largest_span = keep;
  if (keep == 0) return result;

  // Pass 2: the kept sizes, as combinations of the run's channels.
  for_each_run(segments, segment_count, limits,
               [&](std::uint32_t i, std::uint32_t len, double start, double end) {
                 const Span mask = run_channels(channels, kind, segments, i, len, limits);
                 if (mask == 0) return;
                 std::uint32_t member[kMaxChannels];
                 std::uint32_t k = 0;
                 for (Span m = mask; m != 0; m &= m - 1)
                   member[k++] = static_cast<std::uint32_t>(__builtin_ctzll(m));
                 run_value(channels, kind, segments, i, len, mask, coords);
                 std::uint32_t pick[kMaxChannels];
                 for (std::uint32_t j = 1; j <= keep && j <= k; ++j) {
                   for (std::uint32_t q = 0; q < j; ++q) pick[q] = q;
                   for (;;) {
                     Span span = 0;
                     for (std::uint32_t q = 0; q < j; ++q) span |= Span(1) << member[pick[q]];
                     if (limits.required == 0 || (span & limits.required) != 0) {
                       std::memset(restricted, 0, sizeof(double) * side.dims);
                       for (std::uint32_t q = 0; q < j; ++q) {
                         const ChannelSlot& c = side.slots[member[pick[q]]];
                         std::memcpy(restricted + c.offset, coords + c.offset,
                                     sizeof(double) * c.dims);
                       }
                       if (!out.add(span, restricted, start, end))
                         ++result.dropped;  // sized above: never
                     }
                     // Next j-combination of 0..k-1 in lexicographic order.
                     std::int32_t q = static_cast<std::int32_t>(j) - 1;
                     while (q >= 0 && pick[q] == k - j + static_cast<std::uint32_t>(q)) --q;
                     if (q < 0) break;
                     ++pick[q];
                     for (std::uint32_t r = static_cast<std::uint32_t>(q) + 1; r < j; ++r)
                       pick[r] = pick[r - 1] + 1;
                   }
                 }
               });
  return result;
}

}  // namespace coil
