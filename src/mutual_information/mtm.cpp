#include "mutual_information/mtm.hpp"

#include <cstring>

namespace coil {

bool Mtm::init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims,
               bool zero_fill) {
  ring_.init(capacity);
  a_dims_ = a_dims;
  p_dims_ = p_dims;
  a_span_ = ring_.carve<Span>(arena, 1, zero_fill);
  p_span_ = ring_.carve<Span>(arena, 1, zero_fill);
  a_ = ring_.carve<double>(arena, a_dims ? a_dims : 1, zero_fill);
  p_ = ring_.carve<double>(arena, p_dims ? p_dims : 1, zero_fill);
  flags_ = ring_.carve<std::uint8_t>(arena, 1, zero_fill);
  return arena.measuring_only() || (a_span_ && p_span_ && a_ && p_ && flags_);
}

bool Mtm::push(Span a_span, const double* a, Span p_span, const double* p, bool perception_first,
               bool batch_start) {
  const Ring::Taken taken = ring_.push();
  const std::uint32_t s = taken.slot;
  a_span_[s] = a_span;
  p_span_[s] = p_span;
  std::memcpy(a_ + std::size_t(s) * a_dims_, a, sizeof(double) * a_dims_);
  std::memcpy(p_ + std::size_t(s) * p_dims_, p, sizeof(double) * p_dims_);
  flags_[s] = static_cast<std::uint8_t>((perception_first ? kPerceptionFirst : 0) |
                                        (batch_start ? kBatchStart : 0));
  return taken.evicted;
}

}  // namespace coil
