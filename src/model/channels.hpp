// The declared channels: names, labels, kinds and the two metric spaces
// they make (DESIGN.md "Vocabulary" and "Metrics").  Validated once in
// coil_create and copied into the instance's arena.
#pragma once

#include <cstdint>

#include "coil/coil.h"
#include "model/space.hpp"
#include "support/arena.hpp"
#include "support/error.hpp"

namespace coil {

constexpr std::uint32_t kMaxChannels = COIL_MAX_CHANNELS;
constexpr std::uint32_t kMaxLabels = COIL_MAX_LABELS;

struct Channel {
  const char* name = nullptr;
  const char* const* label_names = nullptr;  // label_count names, or nullptr
  std::int32_t kind = COIL_KIND_ACTION;
  std::int32_t role = COIL_ROLE_EVENT;  // perception only
  bool snap = false;
  std::uint32_t side_index = 0;  // index among the channels of its kind
};

class ChannelSet {
 public:
  // Checks every definition; on failure returns the status and says why in
  // `error` (naming the function `fn`, the channel and the field).
  static coil_status validate(const coil_channel_def* defs, std::uint32_t count, ErrorText& error,
                              const char* fn);

  // Copies the (validated) definitions into `arena`.
  bool init(Arena& arena, const coil_channel_def* defs, std::uint32_t count);

  std::uint32_t count() const { return count_; }
  const Channel& at(std::uint32_t i) const { return channels_[i]; }
  const SideSpace& actions() const { return action_space_; }
  const SideSpace& perceptions() const { return perception_space_; }
  const SideSpace& side(std::int32_t kind) const {
    return kind == COIL_KIND_ACTION ? action_space_ : perception_space_;
  }
  const ChannelSlot& slot(std::uint32_t i) const {
    return side(channels_[i].kind).slots[channels_[i].side_index];
  }
  // Global index of the k-th channel of a kind.
  std::uint32_t global_index(std::int32_t kind, std::uint32_t k) const {
    return kind == COIL_KIND_ACTION ? action_globals_[k] : perception_globals_[k];
  }
  // Mask over the perception side of the channels with the event role.
  Span event_role_mask() const { return event_role_mask_; }

  // The label index for `value` on channel i: exact match, or the nearest
  // label when the channel snaps.  Returns false if the value is rejected.
  bool label_index(std::uint32_t i, double value, std::uint32_t* out) const;

  std::int32_t find(const char* name) const;

  // Label k's name on channel i, or nullptr when the channel has none.
  const char* label_name(std::uint32_t i, std::uint32_t k) const {
    return channels_[i].label_names ? channels_[i].label_names[k] : nullptr;
  }

 private:
  std::uint32_t count_ = 0;
  Channel* channels_ = nullptr;
  ChannelSlot* action_slots_ = nullptr;
  ChannelSlot* perception_slots_ = nullptr;
  std::uint32_t* action_globals_ = nullptr;
  std::uint32_t* perception_globals_ = nullptr;
  SideSpace action_space_;
  SideSpace perception_space_;
  Span event_role_mask_ = 0;
};

}  // namespace coil
