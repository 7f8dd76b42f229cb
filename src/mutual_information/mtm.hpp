// Mid-term memory: the M-E candidates, oldest first, in a ring that drops
// its oldest candidate when full (DESIGN.md step 5).
#pragma once

#include <cstdint>

#include "model/space.hpp"
#include "support/arena.hpp"
#include "support/ring.hpp"

namespace coil {

// A candidate as the filter sees it (pointers into MTM storage).
struct CandidateRef {
  Span a_span;
  Span p_span;
  const double* a;  // A-prototype coordinates (A-space dims)
  const double* p;  // P-prototype coordinates (P-space dims)
  bool perception_first;
  bool absorbed;
};

class Mtm {
 public:
  // Carves storage for `capacity` candidates (measuring arenas only count),
  // zero-filled unless `zero_fill` is false (a scratch copy that push()
  // fills before anything reads it).
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims,
            bool zero_fill = true);

  // Appends a candidate, evicting the oldest when full.  Returns true when
  // one was evicted.
  // `batch_start` marks the first candidate a closing A-event brought.
  bool push(Span a_span, const double* a, Span p_span, const double* p, bool perception_first,
            bool batch_start);
  // Whether candidate i is the first its A-event brought (the SVII-A tree
  // counts an A-event's equal cases once).  After eviction the oldest
  // candidates may be the rest of a batch whose first is gone.
  bool batch_start(std::uint32_t i) const { return (flags_[ring_.slot(i)] & kBatchStart) != 0; }

  std::uint32_t size() const { return ring_.size(); }
  std::uint32_t capacity() const { return ring_.capacity(); }
  std::uint32_t a_dims() const { return a_dims_; }
  std::uint32_t p_dims() const { return p_dims_; }

  // i = 0 is the oldest candidate.  Inline: the filter and the engine's
  // relevance view call it once per candidate per run.
  CandidateRef at(std::uint32_t i) const {
    const std::uint32_t s = ring_.slot(i);
    return CandidateRef{a_span_[s],
                        p_span_[s],
                        a_ + std::size_t(s) * a_dims_,
                        p_ + std::size_t(s) * p_dims_,
                        (flags_[s] & kPerceptionFirst) != 0,
                        (flags_[s] & kAbsorbed) != 0};
  }
  void mark_absorbed(std::uint32_t i) { flags_[ring_.slot(i)] |= kAbsorbed; }

  void clear() { ring_.clear(); }

  // Model files: this state written to a persist::Writer or read from a
  // persist::Reader, which checks it (mtm_persist.cpp, docs/FORMAT.md).
  template <class Archive>
  void persist(Archive& ar, const SideSpace& a, const SideSpace& p);
  // The batch marks, in their own optional section (MTMB) so that older
  // readers load the rest; MTM_ loads each candidate as its own batch (a
  // file from before the marks).
  template <class Archive>
  void persist_batches(Archive& ar);

 private:
  static constexpr std::uint8_t kPerceptionFirst = 1;
  static constexpr std::uint8_t kAbsorbed = 2;
  static constexpr std::uint8_t kBatchStart = 4;
  Ring ring_;  // every array below has one entry (or dims values) per slot
  std::uint32_t a_dims_ = 0, p_dims_ = 0;
  Span* a_span_ = nullptr;
  Span* p_span_ = nullptr;
  double* a_ = nullptr;
  double* p_ = nullptr;
  std::uint8_t* flags_ = nullptr;  // bit 0 perception first, bit 1 absorbed, bit 2 batch start
};

}  // namespace coil
