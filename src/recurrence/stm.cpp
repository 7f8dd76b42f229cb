#include "recurrence/stm.hpp"

#include <cstring>

namespace coil {

bool Stm::init(Arena& arena, std::uint32_t capacity, std::uint32_t pair_capacity,
               std::uint32_t a_dims, std::uint32_t p_dims) {
  capacity_ = capacity;
  pair_capacity_ = pair_capacity;
  a_dims_ = a_dims;
  p_dims_ = p_dims;
  head_ = count_ = 0;
  std::size_t cells = std::size_t(capacity) * pair_capacity;
  entries_ = arena.alloc_array<Entry>(capacity);
  a_span_ = arena.alloc_array<Span>(cells);
  a_coords_ = arena.alloc_array<double>(cells * a_dims);
  p_span_ = arena.alloc_array<Span>(cells);
  p_coords_ = arena.alloc_array<double>(cells * p_dims);
  pair_a_ = arena.alloc_array<std::uint16_t>(cells);
  pair_p_ = arena.alloc_array<std::uint16_t>(cells);
  return arena.measuring_only() ||
         (entries_ && a_span_ && a_coords_ && p_span_ && p_coords_ && pair_a_ && pair_p_);
}

std::size_t Stm::scratch_bytes(std::uint32_t subevent_capacity, std::uint32_t pair_capacity) {
  std::size_t s = subevent_capacity;
  return 2 * s * sizeof(std::int32_t)                 // value -> compact index maps
         + 2 * s * sizeof(std::uint32_t)              // compact -> value lists
         + (s * s + 63) / 64 * sizeof(std::uint64_t)  // recurred (a, p) bits
         + 2 * s * pair_capacity                      // match matrices
         + 8 * 64;                                    // alignment slack
}

void Stm::find_recurrences(const SideSpace& a, const SideSpace& p, const RecurrenceParams& params,
                           const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                           std::uint32_t triple_count, Arena& scratch,
                           std::uint8_t* recurred) const {
  std::memset(recurred, 0, triple_count);
  if (count_ == 0 || triple_count == 0) return;
  Arena::Mark mark = scratch.mark();
  // Only the values that appear in X's pairs need comparing.
  // Written before read (only `rec` below relies on being zero-filled).
  std::int32_t* a_index = scratch.alloc_array_uninit<std::int32_t>(xa.value_count());
  std::int32_t* p_index = scratch.alloc_array_uninit<std::int32_t>(xp.value_count());
  std::uint32_t* a_used = scratch.alloc_array_uninit<std::uint32_t>(xa.value_count());
  std::uint32_t* p_used = scratch.alloc_array_uninit<std::uint32_t>(xp.value_count());
  for (std::uint32_t v = 0; v < xa.value_count(); ++v) a_index[v] = -1;
  for (std::uint32_t v = 0; v < xp.value_count(); ++v) p_index[v] = -1;
  std::uint32_t na = 0, np = 0;
  for (std::uint32_t i = 0; i < triple_count; ++i) {
    if (a_index[triples[i].a_value] < 0) {
      a_index[triples[i].a_value] = static_cast<std::int32_t>(na);
      a_used[na++] = triples[i].a_value;
    }
    if (p_index[triples[i].p_value] < 0) {
      p_index[triples[i].p_value] = static_cast<std::int32_t>(np);
      p_used[np++] = triples[i].p_value;
    }
  }
  std::size_t rec_words = (std::size_t(na) * np + 63) / 64;
  std::uint64_t* rec = scratch.alloc_array<std::uint64_t>(rec_words);  // zero: bits are or-ed in
  // Row i: entry y's values 0..y.a_values-1 (or p_values), written for each
  // entry before its pairs read them.
  std::uint8_t* match_a =
      scratch.alloc_array_uninit<std::uint8_t>(std::size_t(na) * pair_capacity_);
  std::uint8_t* match_p =
      scratch.alloc_array_uninit<std::uint8_t>(std::size_t(np) * pair_capacity_);

  for (std::uint32_t e = 0; e < count_; ++e) {
    std::uint32_t s = slot(e);
    const Entry& y = entries_[s];
    for (std::uint32_t i = 0; i < na; ++i) {
      Span span = xa.span(a_used[i]);
      const double* x = xa.coords(a_used[i]);
      for (std::uint32_t j = 0; j < y.a_values; ++j) {
        std::size_t c = cell(s, j);
        match_a[i * pair_capacity_ + j] =
            a_span_[c] == span && a.distance(span, x, a_coords_ + c * a_dims_) <= params.t_a;
      }
    }
    for (std::uint32_t i = 0; i < np; ++i) {
      Span span = xp.span(p_used[i]);
      const double* x = xp.coords(p_used[i]);
      for (std::uint32_t j = 0; j < y.p_values; ++j) {
        std::size_t c = cell(s, j);
        match_p[i * pair_capacity_ + j] =
            p_span_[c] == span && p.distance(span, x, p_coords_ + c * p_dims_) <= params.t_p;
      }
    }
    for (std::uint32_t q = 0; q < y.pairs; ++q) {
      std::uint32_t ya = pair_a_[cell(s, q)], yp = pair_p_[cell(s, q)];
      for (std::uint32_t i = 0; i < na; ++i) {
        if (!match_a[i * pair_capacity_ + ya]) continue;
        for (std::uint32_t j = 0; j < np; ++j) {
          if (!match_p[j * pair_capacity_ + yp]) continue;
          std::size_t bit = std::size_t(i) * np + j;
          rec[bit / 64] |= std::uint64_t(1) << (bit % 64);
        }
      }
    }
  }
  for (std::uint32_t t = 0; t < triple_count; ++t) {
    std::size_t bit = std::size_t(a_index[triples[t].a_value]) * np +
                      static_cast<std::size_t>(p_index[triples[t].p_value]);
    recurred[t] = (rec[bit / 64] >> (bit % 64)) & 1;
  }
  scratch.release(mark);
}

bool Stm::push(const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
               std::uint32_t triple_count, std::uint64_t* dropped) {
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
  Entry& y = entries_[s];
  y = Entry{0, 0, 0};
  for (std::uint32_t t = 0; t < triple_count; ++t) {
    // Find or store the A- and P-values of this pair in the entry.
    std::uint32_t ia = 0, ip = 0;
    Span as = xa.span(triples[t].a_value), ps = xp.span(triples[t].p_value);
    const double* ac = xa.coords(triples[t].a_value);
    const double* pc = xp.coords(triples[t].p_value);
    for (; ia < y.a_values; ++ia) {
      std::size_t c = cell(s, ia);
      if (a_span_[c] == as &&
          std::memcmp(a_coords_ + c * a_dims_, ac, a_dims_ * sizeof(double)) == 0)
        break;
    }
    for (; ip < y.p_values; ++ip) {
      std::size_t c = cell(s, ip);
      if (p_span_[c] == ps &&
          std::memcmp(p_coords_ + c * p_dims_, pc, p_dims_ * sizeof(double)) == 0)
        break;
    }
    bool known_pair = false;
    if (ia < y.a_values && ip < y.p_values)
      for (std::uint32_t q = 0; q < y.pairs && !known_pair; ++q)
        known_pair = pair_a_[cell(s, q)] == ia && pair_p_[cell(s, q)] == ip;
    if (known_pair) continue;  // the same pair with the other flag
    if (y.pairs == pair_capacity_ || (ia == y.a_values && ia == pair_capacity_) ||
        (ip == y.p_values && ip == pair_capacity_)) {
      ++*dropped;
      continue;
    }
    if (ia == y.a_values) {
      std::size_t c = cell(s, ia);
      a_span_[c] = as;
      std::memcpy(a_coords_ + c * a_dims_, ac, a_dims_ * sizeof(double));
      ++y.a_values;
    }
    if (ip == y.p_values) {
      std::size_t c = cell(s, ip);
      p_span_[c] = ps;
      std::memcpy(p_coords_ + c * p_dims_, pc, p_dims_ * sizeof(double));
      ++y.p_values;
    }
    pair_a_[cell(s, y.pairs)] = static_cast<std::uint16_t>(ia);
    pair_p_[cell(s, y.pairs)] = static_cast<std::uint16_t>(ip);
    ++y.pairs;
  }
  return evicted;
}

}  // namespace coil
