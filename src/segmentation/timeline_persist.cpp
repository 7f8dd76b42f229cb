// Timeline::persist: the records from the oldest held to the newest, each
// at the slot its sequence number gives, so that a loaded timeline
// addresses them as the saved one did (docs/FORMAT.md "SEGM").
#include "model/channels.hpp"
#include "persist/codec.hpp"
#include "segmentation/timeline.hpp"

namespace coil {

namespace {
constexpr double kHuge = 1.7976931348623157e308;  // finite
}  // namespace

template <class Archive>
void Timeline::persist(Archive& ar, const ChannelSet& channels) {
  std::uint32_t count = count_;
  std::uint64_t next = next_seq_;
  ar.u32(count);
  ar.u64(next);
  if (!ar.check(count <= capacity_ && count <= next,
                "the timeline holds {} records (its capacity is {}, its next sequence number {})",
                count, capacity_, next))
    return;
  if constexpr (Archive::kLoading) {
    count_ = count;
    next_seq_ = next;
    last_labels_ = labels_ + std::size_t(slot(next == 0 ? 0 : next - 1)) * channel_count_;
  }
  for (std::uint64_t seq = next - count; seq < next && ar.ok(); ++seq) {
    const std::uint32_t s = slot(seq);
    Label* labels = labels_ + std::size_t(s) * channel_count_;
    ar.real(start_[s], -kHuge, kHuge, "a timeline record's start");
    ar.u8s(labels, channel_count_);
    bool p_start = p_event_start_[s] != 0;
    ar.flag(p_start);
    p_event_start_[s] = p_start ? 1 : 0;
    for (std::uint32_t c = 0; c < channel_count_; ++c)
      if (!ar.check(labels[c] < channels.slot(c).label_count,
                    "timeline record {} holds label {} on channel {}, which has {} labels", seq,
                    labels[c], c, channels.slot(c).label_count))
        return;
  }
}

template void Timeline::persist(persist::Writer&, const ChannelSet&);
template void Timeline::persist(persist::Reader&, const ChannelSet&);

}  // namespace coil
