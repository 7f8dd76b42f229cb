#include "mutual_information/mtm.hpp"

#include <cstring>

namespace coil {

namespace {
constexpr std::uint8_t kPerceptionFirst = 1;
constexpr std::uint8_t kAbsorbed = 2;
}  // namespace

bool Mtm::init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims) {
  ring_.init(capacity);
  a_dims_ = a_dims;
  p_dims_ = p_dims;
  a_span_ = ring_.carve<Span>(arena);
  p_span_ = ring_.carve<Span>(arena);
  a_ = ring_.carve<double>(arena, a_dims ? a_dims : 1);
  p_ = ring_.carve<double>(arena, p_dims ? p_dims : 1);
  flags_ = ring_.carve<std::uint8_t>(arena);
  return arena.measuring_only() || (a_span_ && p_span_ && a_ && p_ && flags_);
}

bool Mtm::push(Span a_span, const double* a, Span p_span, const double* p, bool perception_first) {
  const Ring::Taken taken = ring_.push();
  const std::uint32_t s = taken.slot;
  a_span_[s] = a_span;
  p_span_[s] = p_span;
  std::memcpy(a_ + std::size_t(s) * a_dims_, a, sizeof(double) * a_dims_);
  std::memcpy(p_ + std::size_t(s) * p_dims_, p, sizeof(double) * p_dims_);
  flags_[s] = perception_first ? kPerceptionFirst : 0;
  return taken.evicted;
}

CandidateRef Mtm::at(std::uint32_t i) const {
  const std::uint32_t s = ring_.slot(i);
  return CandidateRef{a_span_[s],
                      p_span_[s],
                      a_ + std::size_t(s) * a_dims_,
                      p_ + std::size_t(s) * p_dims_,
                      (flags_[s] & kPerceptionFirst) != 0,
                      (flags_[s] & kAbsorbed) != 0};
}

void Mtm::mark_absorbed(std::uint32_t i) { flags_[ring_.slot(i)] |= kAbsorbed; }

}  // namespace coil
