// The metric spaces of DESIGN.md "Metrics": A-space over the action
// channels, P-space over the perception channels.
//
// A subevent's value on one side is a flat vector of coordinates with a
// fixed slot per channel of that side: one coordinate (the time-weighted
// mean label) for an ordinal channel, one per label (the fraction of time on
// that label) for a nominal channel.  Slots of channels outside the span are
// zero.  A span is a bit mask over the side's channels (bit i: the side's
// i-th channel), so a side holds at most 64 channels.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>

namespace coil {

enum class Scale : std::uint8_t { ordinal = 0, nominal = 1 };

using Span = std::uint64_t;

inline int span_size(Span s) { return __builtin_popcountll(s); }

// One channel as a metric space sees it.
struct ChannelSlot {
  std::uint32_t offset = 0;  // first coordinate of the channel's slot
  std::uint32_t dims = 0;    // 1 (ordinal) or label_count (nominal)
  Scale scale = Scale::ordinal;
  double weight = 1.0;  // distance weight w_c
  std::uint32_t label_count = 0;
  const double* labels = nullptr;  // the declared labels
  std::uint32_t rest_index = 0;    // index of the rest (or initial) label
  // Ordinal: each label's position on [0, 1], (label - lowest) / range, so
  // that distances do not depend on the labels' units (metres or -1/0/1)
  // and no label, however large, makes one infinite.
  const double* positions = nullptr;
  double lowest = 0.0;      // the lowest label
  double half_range = 0.0;  // (highest - lowest) / 2, finite for any labels

  // A position on [0, 1] back on the labels' scale.
  double label_at(double position) const { return 2.0 * (lowest / 2.0 + position * half_range); }
};

// A-space or P-space.
struct SideSpace {
  std::uint32_t channel_count = 0;
  std::uint32_t dims = 0;  // total coordinates of one value
  const ChannelSlot* slots = nullptr;

  Span full_span() const {
    return channel_count >= 64 ? ~Span(0) : ((Span(1) << channel_count) - 1);
  }

  // d(x, y) = (1/|C|) sum_{c in C} w_c delta_c(x, y), both over span `span`.
  double distance(Span span, const double* x, const double* y) const {
    double sum = 0.0;
    int n = 0;
    for (Span s = span; s != 0; s &= s - 1) {
      const ChannelSlot& c = slots[__builtin_ctzll(s)];
      sum += c.weight * channel_distance(c, x, y);
      ++n;
    }
    return n == 0 ? 0.0 : sum / n;
  }

  static double channel_distance(const ChannelSlot& c, const double* x, const double* y) {
    if (c.scale == Scale::ordinal) return std::fabs(x[c.offset] - y[c.offset]);
    Eigen::Map<const Eigen::ArrayXd> fx(x + c.offset, c.dims);
    Eigen::Map<const Eigen::ArrayXd> fy(y + c.offset, c.dims);
    return 0.5 * (fx - fy).abs().sum();
  }

  // Distance between two values that may have different spans: +inf unless
  // the spans agree (DESIGN.md: different spans never match).
  double distance_or_inf(Span sx, const double* x, Span sy, const double* y) const {
    if (sx != sy) return std::numeric_limits<double>::infinity();
    return distance(sx, x, y);
  }

  // The largest distance from value x (over `span`) to any perceptual or
  // action state made of pure declared labels: a sphere around x of at
  // least this radius holds every state of the span.
  double farthest_pure_distance(Span span, const double* x) const {
    double sum = 0.0;
    int n = 0;
    for (Span s = span; s != 0; s &= s - 1) {
      const ChannelSlot& c = slots[__builtin_ctzll(s)];
      double far = 0.0;
      for (std::uint32_t l = 0; l < c.label_count; ++l) {
        // Ordinal: |label - mean|; nominal: TV(one-hot l, f) = 1 - f_l.
        double d = c.scale == Scale::ordinal ? std::fabs(c.positions[l] - x[c.offset])
                                             : 1.0 - x[c.offset + l];
        if (d > far) far = d;
      }
      sum += c.weight * far;
      ++n;
    }
    return n == 0 ? 0.0 : sum / n;
  }

  // Index of the declared label of channel `c` nearest to value `x`:
  // ordinal, the label nearest the mean; nominal, the largest fraction.
  // Ties go to the rest label, then to the first declared label.
  std::uint32_t nearest_label(std::uint32_t c, const double* x) const {
    const ChannelSlot& s = slots[c];
    std::uint32_t best = s.rest_index;
    if (s.scale == Scale::ordinal) {
      double mean = x[s.offset];
      double best_d = std::fabs(mean - s.positions[best]);
      for (std::uint32_t i = 0; i < s.label_count; ++i) {
        double d = std::fabs(mean - s.positions[i]);
        if (d < best_d) {
          best_d = d;
          best = i;
        }
      }
    } else {
      double best_f = x[s.offset + best];
      for (std::uint32_t i = 0; i < s.label_count; ++i) {
        double f = x[s.offset + i];
        if (f > best_f) {
          best_f = f;
          best = i;
        }
      }
    }
    return best;
  }

  // Writes the coordinates of channel c held purely at label `label_index`.
  void set_pure(std::uint32_t c, std::uint32_t label_index, double* x) const {
    const ChannelSlot& s = slots[c];
    if (s.scale == Scale::ordinal) {
      x[s.offset] = s.positions[label_index];
    } else {
      for (std::uint32_t i = 0; i < s.dims; ++i) x[s.offset + i] = 0.0;
      x[s.offset + label_index] = 1.0;
    }
  }

  // The channel's summary as the public API reports it: the mean label
  // (ordinal) or the most frequent label (nominal).
  double summary(std::uint32_t c, const double* x) const {
    const ChannelSlot& s = slots[c];
    if (s.scale == Scale::ordinal) return s.label_at(x[s.offset]);
    return s.labels[nearest_label(c, x)];
  }
};

}  // namespace coil
