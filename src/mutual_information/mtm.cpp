#include "mutual_information/mtm.hpp"

#include <cstring>

namespace coil {

namespace {
constexpr std::uint8_t kPerceptionFirst = 1;
constexpr std::uint8_t kAbsorbed = 2;
}  // namespace

bool Mtm::init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims) {
  capacity_ = capacity;
  a_dims_ = a_dims;
  p_dims_ = p_dims;
  head_ = count_ = 0;
  a_span_ = arena.alloc_array<Span>(capacity);
  p_span_ = arena.alloc_array<Span>(capacity);
  a_ = arena.alloc_array<double>(std::size_t(capacity) * (a_dims ? a_dims : 1));
  p_ = arena.alloc_array<double>(std::size_t(capacity) * (p_dims ? p_dims : 1));
  flags_ = arena.alloc_array<std::uint8_t>(capacity);
  return arena.measuring_only() || (a_span_ && p_span_ && a_ && p_ && flags_);
}

bool Mtm::push(Span a_span, const double* a, Span p_span, const double* p, bool perception_first) {
  bool evicted = false;
  std::uint32_t s;
  if (count_ == capacity_) {
    s = head_;
    head_ = slot(1);
    evicted = true;
  } else {
    s = slot(count_);
    ++count_;
  }
  a_span_[s] = a_span;
  p_span_[s] = p_span;
  std::memcpy(a_ + std::size_t(s) * a_dims_, a, sizeof(double) * a_dims_);
  std::memcpy(p_ + std::size_t(s) * p_dims_, p, sizeof(double) * p_dims_);
  flags_[s] = perception_first ? kPerceptionFirst : 0;
  return evicted;
}

CandidateRef Mtm::at(std::uint32_t i) const {
  std::uint32_t s = slot(i);
  return CandidateRef{a_span_[s],
                      p_span_[s],
                      a_ + std::size_t(s) * a_dims_,
                      p_ + std::size_t(s) * p_dims_,
                      (flags_[s] & kPerceptionFirst) != 0,
                      (flags_[s] & kAbsorbed) != 0};
}

void Mtm::mark_absorbed(std::uint32_t i) { flags_[slot(i)] |= kAbsorbed; }

}  // namespace coil
