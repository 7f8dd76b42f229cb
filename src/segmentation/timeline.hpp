// The timeline: a ring of change records, one per tick on which any channel
// changed (or an A-event was cut).  Record k holds its labels during
// [start_k, start_{k+1}).  Events are read back from it when an A-event
// closes (DESIGN.md step 2).  Records are addressed by a sequence number
// that never repeats, so a stale address is detectable.
#pragma once

#include <cstdint>

#include "support/arena.hpp"

namespace coil {

class ChannelSet;

using Label = std::uint8_t;  // index of a declared label (at most 255)

class Timeline {
 public:
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t channel_count);
  void clear() { count_ = 0; }

  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == capacity_; }
  std::uint64_t first_seq() const { return next_seq_ - count_; }
  std::uint64_t last_seq() const { return next_seq_ - 1; }
  bool holds(std::uint64_t seq) const {
    return count_ > 0 && seq >= first_seq() && seq < next_seq_;
  }

  double start(std::uint64_t seq) const { return start_[slot(seq)]; }
  const Label* labels(std::uint64_t seq) const {
    return labels_ + std::size_t(slot(seq)) * channel_count_;
  }
  // The newest record's labels (when not empty) without a division: every
  // tick compares the held labels with them.
  const Label* last_labels() const { return last_labels_; }
  bool p_event_start(std::uint64_t seq) const { return p_event_start_[slot(seq)] != 0; }

  // Appends a record; returns true when the oldest had to be dropped.
  bool append(double start, const Label* labels, bool p_event_start);

  // Model files: this state written to a persist::Writer or read from a
  // persist::Reader, which checks it (timeline_persist.cpp, docs/FORMAT.md).
  template <class Archive>
  void persist(Archive& ar, const ChannelSet& channels);

 private:
  std::uint32_t slot(std::uint64_t seq) const {
    return static_cast<std::uint32_t>(seq % capacity_);
  }

  std::uint32_t capacity_ = 0, channel_count_ = 0, count_ = 0;
  std::uint64_t next_seq_ = 0;
  double* start_ = nullptr;
  Label* labels_ = nullptr;
  Label* last_labels_ = nullptr;  // labels(last_seq()), kept by append and persist
  std::uint8_t* p_event_start_ = nullptr;
};

}  // namespace coil
