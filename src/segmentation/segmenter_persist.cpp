// Segmenter::persist: the open A-event (docs/FORMAT.md "SEGM"), after the
// timeline it points into.
#include "persist/codec.hpp"
#include "segmentation/segmenter.hpp"

namespace coil {

template <class Archive>
void Segmenter::persist(Archive& ar) {
  ar.flag(a_open_);
  ar.real(a_start_, -1.7976931348623157e308, 1.7976931348623157e308, "the open A-event's start");
  ar.u64(a_first_seq_);
  if (a_open_)
    ar.check(!timeline_->empty() && timeline_->holds(a_first_seq_),
             "the open A-event starts at timeline record {}, which the timeline does not hold",
             a_first_seq_);
}

template void Segmenter::persist(persist::Writer&);
template void Segmenter::persist(persist::Reader&);

}  // namespace coil
