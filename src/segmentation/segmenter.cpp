#include "segmentation/segmenter.hpp"

#include <cstring>

namespace coil {

void Segmenter::reset() {
  a_open_ = false;
  a_start_ = 0.0;
  a_first_seq_ = 0;
  timeline_->clear();
}

bool Segmenter::active(const Label* labels) const {
  const SideSpace& a = channels_->actions();
  for (std::uint32_t k = 0; k < a.channel_count; ++k) {
    std::uint32_t g = channels_->global_index(COIL_KIND_ACTION, k);
    if (labels[g] != a.slots[k].rest_index) return true;
  }
  return false;
}

bool Segmenter::changed(const Label* labels) const {
  // Most ticks change nothing and a bot has a handful of channels: compare
  // eight at a time, without a call to memcmp.
  const Label* last = timeline_->last_labels();
  const std::uint32_t n = channels_->count();
  std::uint32_t k = 0;
  for (; k + 8 <= n; k += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, labels + k, 8);
    std::memcpy(&y, last + k, 8);
    if (x != y) return true;
  }
  for (; k < n; ++k)
    if (labels[k] != last[k]) return true;
  return false;
}

bool Segmenter::event_role_changed(const Label* labels) const {
  const Label* last = timeline_->last_labels();
  for (Span m = channels_->event_role_mask(); m != 0; m &= m - 1) {
    std::uint32_t g = channels_->global_index(COIL_KIND_PERCEPTION, __builtin_ctzll(m));
    if (labels[g] != last[g]) return true;
  }
  return false;
}

bool Segmenter::closes(double t, const Label* labels, ClosedAEvent* closed) const {
  if (!a_open_ || timeline_->empty()) return false;
  bool ends = !active(labels);
  bool too_long = max_seconds_ > 0.0 && t - a_start_ >= max_seconds_;
  // Appending would drop the A-event's first record: cut it now.
  bool no_room = changed(labels) && timeline_->full() && timeline_->first_seq() >= a_first_seq_;
  if (!ends && !too_long && !no_room) return false;
  *closed = ClosedAEvent{a_first_seq_, timeline_->last_seq(), a_start_, t, !ends};
  return true;
}

bool Segmenter::advance(double t, const Label* labels, bool closed_now, bool* dropped) {
  *dropped = false;
  bool now_active = active(labels);
  if (closed_now) a_open_ = false;
  bool p_start = false;
  if (timeline_->empty()) {
    p_start = true;
    *dropped = timeline_->append(t, labels, true);
  } else {
    bool reopen = closed_now && now_active;  // a cut event goes on in a new one
    if (changed(labels) || reopen) {
      p_start = event_role_changed(labels);
      *dropped = timeline_->append(t, labels, p_start);
    }
  }
  if (now_active && !a_open_) {
    a_open_ = true;
    a_start_ = t;
    a_first_seq_ = timeline_->last_seq();
  }
  return p_start;
}

}  // namespace coil
