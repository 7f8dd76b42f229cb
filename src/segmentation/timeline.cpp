#include "segmentation/timeline.hpp"

#include <cstring>

namespace coil {

bool Timeline::init(Arena& arena, std::uint32_t capacity, std::uint32_t channel_count) {
  capacity_ = capacity;
  channel_count_ = channel_count;
  count_ = 0;
  next_seq_ = 0;
  start_ = arena.alloc_array<double>(capacity);
  labels_ = arena.alloc_array<Label>(std::size_t(capacity) * channel_count);
  p_event_start_ = arena.alloc_array<std::uint8_t>(capacity);
  last_labels_ = labels_;
  return arena.measuring_only() || (start_ && labels_ && p_event_start_);
}

bool Timeline::append(double start, const Label* labels, bool p_event_start) {
  bool dropped = full();
  if (!dropped) ++count_;
  std::uint32_t s = slot(next_seq_);
  ++next_seq_;
  start_[s] = start;
  last_labels_ = labels_ + std::size_t(s) * channel_count_;
  std::memcpy(last_labels_, labels, channel_count_);
  p_event_start_[s] = p_event_start ? 1 : 0;
  return dropped;
}

}  // namespace coil
