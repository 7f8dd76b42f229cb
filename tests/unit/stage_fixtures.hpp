// Shared helpers of the stage tests (test_metrics, test_segmentation,
// test_cooccurrence, test_recurrence, test_behaviour, test_scripted_demo):
// aligned memory with an arena over it, channel sets built from short
// specifications, a driver that feeds ticks to the Segmenter, and small
// builders of subevent sets.
//
// Include this header last (it includes CMocka, whose macros clash with
// the C++ library).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "behaviour/ltm.hpp"
#include "behaviour/select.hpp"
#include "coil/coil.h"
#include "cooccurrence/ap_events.hpp"
#include "model/channels.hpp"
#include "model/space.hpp"
#include "recurrence/stm.hpp"
#include "segmentation/segmenter.hpp"
#include "segmentation/subevents.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"
#include "support/error.hpp"

// CMocka's header declares C functions without extern "C".
extern "C" {
#include "cmocka_all.h"
}

namespace fx {

using coil::Label;
using coil::Span;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-12;

inline bool near(double x, double y, double eps = kEps) { return std::fabs(x - y) <= eps; }

// Label indices of the paper's three-class channels {-1, 0, 1} (rotation:
// anticlockwise, none, clockwise; motion: other, none, forward).
constexpr Label kNeg = 0, kRest = 1, kPos = 2;
// Label indices of the Task 1 bearing channel {-1, 0, 1, 100}.
constexpr Label kBAcw = 0, kBAhead = 1, kBCw = 2, kBNone = 3;

// ------------------------------------------------------------- memory

// A zero-filled, 64-aligned block and an arena over it.
class Memory {
 public:
  explicit Memory(std::size_t bytes) : lines_((bytes + 63) / 64 + 1) {
    arena_ = coil::Arena(lines_.data(), lines_.size() * sizeof(Line));
  }
  Memory(const Memory&) = delete;
  Memory& operator=(const Memory&) = delete;
  coil::Arena& arena() { return arena_; }

 private:
  struct alignas(64) Line {
    unsigned char bytes[64];
  };
  std::vector<Line> lines_;
  coil::Arena arena_;
};

// ------------------------------------------------------------- channels

struct ChannelSpec {
  std::string name;
  std::int32_t kind;
  std::vector<double> labels;
  double rest;  // action: rest label; perception: the initial value
  std::int32_t role;
  std::int32_t scale;
  double weight;
};

inline ChannelSpec action(const char* name, std::vector<double> labels, double rest,
                          double weight = 1.0, std::int32_t scale = COIL_SCALE_ORDINAL) {
  return ChannelSpec{name,  COIL_KIND_ACTION, std::move(labels), rest, COIL_ROLE_EVENT, scale,
                     weight};
}

inline ChannelSpec perception(const char* name, std::vector<double> labels, double initial,
                              std::int32_t role = COIL_ROLE_EVENT,
                              std::int32_t scale = COIL_SCALE_ORDINAL, double weight = 1.0) {
  return ChannelSpec{name, COIL_KIND_PERCEPTION, std::move(labels), initial, role, scale, weight};
}

// A validated ChannelSet built from specifications (global channel index =
// position in the list).
class Channels {
 public:
  explicit Channels(std::vector<ChannelSpec> specs) : specs_(std::move(specs)), mem_(1 << 16) {
    for (const ChannelSpec& s : specs_) {
      coil_channel_def d;
      std::memset(&d, 0, sizeof d);
      d.struct_size = sizeof d;
      d.kind = s.kind;
      d.name = s.name.c_str();
      d.labels = s.labels.data();
      d.label_names = nullptr;
      d.label_count = static_cast<std::uint32_t>(s.labels.size());
      d.role = s.role;
      d.rest = s.rest;
      d.scale = s.scale;
      d.snap = 0;
      d.weight = s.weight;
      defs_.push_back(d);
    }
    coil::ErrorText error;
    const std::uint32_t n = static_cast<std::uint32_t>(defs_.size());
    if (coil::ChannelSet::validate(defs_.data(), n, error, "stage_fixtures") != COIL_OK) {
      std::fprintf(stderr, "stage_fixtures: bad channel set: %s\n", error.c_str());
      std::abort();
    }
    if (!set_.init(mem_.arena(), defs_.data(), n) || mem_.arena().exhausted()) std::abort();
  }
  Channels(const Channels&) = delete;
  Channels& operator=(const Channels&) = delete;

  const coil::ChannelSet& set() const { return set_; }
  const coil::SideSpace& a() const { return set_.actions(); }
  const coil::SideSpace& p() const { return set_.perceptions(); }
  std::uint32_t count() const { return set_.count(); }
  const coil_channel_def* defs() const { return defs_.data(); }

  // The label index of `value` on global channel `channel`.
  Label index(std::uint32_t channel, double value) const {
    std::uint32_t out = 0;
    if (!set_.label_index(channel, value, &out)) std::abort();
    return static_cast<Label>(out);
  }
  // Every channel at its rest (action) or initial (perception) label.
  std::vector<Label> rest_labels() const {
    std::vector<Label> l(count());
    for (std::uint32_t i = 0; i < count(); ++i) l[i] = static_cast<Label>(set_.slot(i).rest_index);
    return l;
  }

 private:
  std::vector<ChannelSpec> specs_;
  std::vector<coil_channel_def> defs_;
  Memory mem_;
  coil::ChannelSet set_;
};

// The paper's Task 1 channels: 0 rotation and 1 motion (action, labels
// -1/0/1, rest 0), 2 bearing (perception, event role, -1/0/1/100, starting
// at 100 = nothing visible).
inline std::vector<ChannelSpec> task1_specs() {
  return {action("rotation", {-1, 0, 1}, 0), action("motion", {-1, 0, 1}, 0),
          perception("bearing", {-1, 0, 1, 100}, 100)};
}

// Task 2 style: 0 rotation (action), 1 firing (action, 0/1, rest 0),
// 2 bearing (perception, *segment* role), 3 affiliation (perception,
// *event* role, nominal 0 none / 1 friend / 2 enemy, starting at none).
inline std::vector<ChannelSpec> task2_specs() {
  return {action("rotation", {-1, 0, 1}, 0), action("firing", {0, 1}, 0),
          perception("bearing", {-1, 0, 1, 100}, 100, COIL_ROLE_SEGMENT),
          perception("affiliation", {0, 1, 2}, 0, COIL_ROLE_EVENT, COIL_SCALE_NOMINAL)};
}

// Span bits over one side.
constexpr Span bit(unsigned k) { return Span(1) << k; }

// A value on one side: `dims` coordinates, zero outside what is set.
class Value {
 public:
  explicit Value(const coil::SideSpace& side) : side_(&side), x_(side.dims, 0.0) {}
  // Channel k (side index) held purely at label index l.
  Value& pure(std::uint32_t k, Label l) {
    side_->set_pure(k, l, x_.data());
    return *this;
  }
  // Ordinal channel k with mean position m on [0, 1] (the coordinate
  // itself: 0 the lowest label, 1 the highest).
  Value& mean(std::uint32_t k, double m) {
    x_[side_->slots[k].offset] = m;
    return *this;
  }
  // Ordinal channel k with mean m in label units, stored as its position
  // (m - lowest) / (highest - lowest).
  Value& label_mean(std::uint32_t k, double m) {
    const coil::ChannelSlot& s = side_->slots[k];
    x_[s.offset] = (m - s.lowest) / (2.0 * s.half_range);
    return *this;
  }
  // Nominal channel k with the given label fractions.
  Value& fractions(std::uint32_t k, std::vector<double> f) {
    const coil::ChannelSlot& s = side_->slots[k];
    for (std::uint32_t i = 0; i < s.dims; ++i) x_[s.offset + i] = i < f.size() ? f[i] : 0.0;
    return *this;
  }
  const double* data() const { return x_.data(); }
  double* data() { return x_.data(); }

 private:
  const coil::SideSpace* side_;
  std::vector<double> x_;
};

// ------------------------------------------------------------- segmenter

// Feeds ticks to a Segmenter over its own Timeline, the way the engine does
// (closes(), then advance()), recording what closes.
class SegDriver {
 public:
  SegDriver(const Channels& ch, std::uint32_t timeline_capacity, double max_a_event_seconds)
      : ch_(ch),
        mem_(std::size_t(timeline_capacity) * (ch.count() + 16) + 4096),
        held_(ch.rest_labels()) {
    if (!timeline_.init(mem_.arena(), timeline_capacity, ch.count())) std::abort();
    seg_.configure(&ch.set(), &timeline_, max_a_event_seconds);
    seg_.reset();
  }

  void set(std::uint32_t channel, Label l) { held_[channel] = l; }
  void set_value(std::uint32_t channel, double v) { held_[channel] = ch_.index(channel, v); }

  // One tick at time t with the held labels; returns whether an A-event
  // closed here.  `on_close` runs while the timeline still holds it.
  bool tick(double t) {
    coil::ClosedAEvent c{0, 0, 0, 0, false};
    bool closes = seg_.closes(t, held_.data(), &c);
    if (closes) {
      closed.push_back(c);
      if (on_close) on_close(c);
    }
    bool dropped = false;
    if (seg_.advance(t, held_.data(), closes, &dropped)) {
      ++p_events;
      p_event_times.push_back(t);
    }
    if (dropped) ++records_dropped;
    return closes;
  }

  const coil::Timeline& timeline() const { return timeline_; }
  const coil::Segmenter& segmenter() const { return seg_; }

  std::vector<coil::ClosedAEvent> closed;
  std::vector<double> p_event_times;
  unsigned p_events = 0;
  unsigned records_dropped = 0;
  std::function<void(const coil::ClosedAEvent&)> on_close;

 private:
  const Channels& ch_;
  Memory mem_;
  coil::Timeline timeline_;
  coil::Segmenter seg_;
  std::vector<Label> held_;
};

// ------------------------------------------------------------- subevents

// A SubeventSet with its own scratch memory.
class Subevents {
 public:
  Subevents(std::uint32_t capacity, std::uint32_t dims)
      : mem_(std::size_t(capacity) * (dims * 8 + 64) + 4096) {
    if (!set_.init(mem_.arena(), capacity, dims)) std::abort();
  }
  coil::SubeventSet& set() { return set_; }
  const coil::SubeventSet& set() const { return set_; }

  // Adds one occurrence; returns its value index.
  std::uint32_t add(Span span, const Value& v, double start, double end) {
    if (!set_.add(span, v.data(), start, end)) std::abort();
    return set_.occurrence(set_.occurrence_count() - 1).value;
  }

  // Index of the occurrence with this span over [start, end), or -1.
  int find(Span span, double start, double end) const {
    for (std::uint32_t i = 0; i < set_.occurrence_count(); ++i) {
      const coil::Occurrence& o = set_.occurrence(i);
      if (set_.span(o.value) == span && o.start == start && o.end == end)
        return static_cast<int>(i);
    }
    return -1;
  }
  // How many occurrences have this span.
  unsigned count_span(Span span) const {
    unsigned n = 0;
    for (std::uint32_t i = 0; i < set_.occurrence_count(); ++i)
      n += set_.span(set_.occurrence(i).value) == span;
    return n;
  }

 private:
  Memory mem_;
  coil::SubeventSet set_;
};

// The segments of one side over records first..last, clipped to
// [start, end) (read_segments with room for `capacity`).
inline std::vector<coil::Segment> read(const coil::Timeline& tl, const Channels& ch,
                                       std::int32_t kind, std::uint64_t first, std::uint64_t last,
                                       double start, double end, std::uint32_t capacity = 64) {
  std::vector<coil::Segment> out(capacity);
  std::uint32_t n =
      coil::read_segments(tl, ch.set(), kind, first, last, start, end, out.data(), capacity);
  out.resize(n);
  return out;
}

// Every subevent of `segs` into `out`; returns what was dropped and the
// largest span size kept.
inline coil::SubeventCount enumerate_count(const Channels& ch, std::int32_t kind,
                                           const std::vector<coil::Segment>& segs,
                                           const coil::SubeventLimits& limits, Subevents& out) {
  const coil::SideSpace& side = ch.set().side(kind);
  std::vector<double> a(side.dims + 1), b(side.dims + 1);
  return coil::enumerate_subevents(ch.set(), kind, segs.data(),
                                   static_cast<std::uint32_t>(segs.size()), limits, a.data(),
                                   b.data(), out.set());
}

// Every subevent of `segs` into `out`; returns how many did not fit.
inline std::uint64_t enumerate(const Channels& ch, std::int32_t kind,
                               const std::vector<coil::Segment>& segs,
                               const coil::SubeventLimits& limits, Subevents& out) {
  return enumerate_count(ch, kind, segs, limits, out).dropped;
}

// A segment by hand: [start, end) with one label per channel (global
// index); the labels must outlive the segment.
inline coil::Segment segment(double start, double end, const std::vector<Label>& labels) {
  return coil::Segment{start, end, labels.data()};
}

}  // namespace fx
