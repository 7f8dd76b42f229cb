// Event segmentation (DESIGN.md step 2, §V-B of the paper).
//
// An A-event is a maximal run of ticks in which at least one action channel
// is off its rest label; it also closes (is "cut") when it reaches the
// configured maximum length, or when the timeline would have to drop its
// first record.  P-events tile the timeline: a change of any perception
// channel with the event role starts one.  Segments need no state here:
// they are the runs of equal labels read back from the timeline.
#pragma once

#include <cstdint>

#include "model/channels.hpp"
#include "segmentation/timeline.hpp"

namespace coil {

// A closed A-event: records first_seq..last_seq of the timeline, over
// [start, end).
struct ClosedAEvent {
  std::uint64_t first_seq;
  std::uint64_t last_seq;
  double start;
  double end;
  bool cut;  // closed by length or a full timeline, not by the action ending
};

class Segmenter {
 public:
  void configure(const ChannelSet* channels, Timeline* timeline, double max_a_event_seconds) {
    channels_ = channels;
    timeline_ = timeline;
    max_seconds_ = max_a_event_seconds;
  }
  void reset();

  // First half of a tick at time t with `labels` (one per channel): says
  // whether the open A-event closes here.  The caller processes the closed
  // event while the timeline still holds it, then calls advance().
  bool closes(double t, const Label* labels, ClosedAEvent* closed) const;

  // Second half: records the tick and opens an A-event if one starts.
  // Returns true when a P-event started; *dropped tells whether the
  // timeline dropped a record.
  bool advance(double t, const Label* labels, bool closed_now, bool* dropped);

  bool a_open() const { return a_open_; }
  double a_start() const { return a_start_; }

  bool active(const Label* labels) const;

  // Model files: this state written to a persist::Writer or read from a
  // persist::Reader, which checks it (segmenter_persist.cpp, docs/FORMAT.md).
  template <class Archive>
  void persist(Archive& ar);

 private:
  bool changed(const Label* labels) const;
  bool event_role_changed(const Label* labels) const;

  const ChannelSet* channels_ = nullptr;
  Timeline* timeline_ = nullptr;
  double max_seconds_ = 0.0;
  bool a_open_ = false;
  double a_start_ = 0.0;
  std::uint64_t a_first_seq_ = 0;
};

}  // namespace coil
