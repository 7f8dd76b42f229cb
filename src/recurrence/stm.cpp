#include "recurrence/stm.hpp"

#include <algorithm>
#include <cstring>

namespace coil {

bool Stm::init(Arena& arena, std::uint32_t capacity, std::uint32_t pair_capacity,
               std::uint32_t a_dims, std::uint32_t p_dims) {
  ring_.init(capacity);
  pair_capacity_ = pair_capacity;
  const std::size_t cells = pair_capacity;  // per slot
  auto carve_values = [this, &arena, cells](Values& v, std::uint32_t dims) {
    v.dims = dims;
    v.span = ring_.carve<Span>(arena, cells);
    v.coords = ring_.carve<double>(arena, cells * dims);
    return v.span != nullptr && v.coords != nullptr;
  };
  entries_ = ring_.carve<Entry>(arena);
  const bool a_ok = carve_values(a_, a_dims);
  const bool p_ok = carve_values(p_, p_dims);
  pair_a_ = ring_.carve<std::uint16_t>(arena, cells);
  pair_p_ = ring_.carve<std::uint16_t>(arena, cells);
  return arena.measuring_only() || (entries_ && a_ok && p_ok && pair_a_ && pair_p_);
}

std::size_t Stm::scratch_bytes(std::uint32_t subevent_capacity, std::uint32_t pair_capacity) {
  std::size_t s = subevent_capacity;
  return 2 * s * sizeof(std::int32_t)                       // value -> compact index maps
         + 2 * s * sizeof(std::uint32_t)                    // compact -> value lists
         + (s * s + 63) / 64 * sizeof(std::uint64_t)        // recurred (a, p) bits
         + 2 * s * (sizeof(std::uint32_t) + sizeof(Span))   // X's values by span
         + 2 * (pair_capacity + 1) * sizeof(std::uint32_t)  // match list starts
         + 2 * s * pair_capacity * sizeof(std::uint16_t)    // match lists
         + 10 * 64;                                         // alignment slack
}

void Stm::order_by_span(const SubeventSet& x, const std::uint32_t* used, std::uint32_t count,
                        BySpan& out) {
  for (std::uint32_t i = 0; i < count; ++i) out.order[i] = i;
  std::sort(out.order, out.order + count, [&](std::uint32_t l, std::uint32_t r) {
    const Span sl = x.span(used[l]), sr = x.span(used[r]);
    return sl != sr ? sl < sr : l < r;
  });
  for (std::uint32_t k = 0; k < count; ++k) out.spans[k] = x.span(used[out.order[k]]);
  out.count = count;
}

void Stm::match_values(const SideSpace& space, double threshold, const SubeventSet& x,
                       const std::uint32_t* used, const BySpan& by_span, const Values& values,
                       std::uint32_t s, std::uint32_t stored, Matches& out) const {
  // Different spans never match, so entry value j is compared only with X's
  // values of its span: a binary search in X's values ordered by span, then a
  // distance per value of that span (the dense count x stored comparisons
  // were most of a closing tick with 16 perception channels).
  std::uint32_t n = 0;
  for (std::uint32_t j = 0; j < stored; ++j) {
    out.start[j] = n;
    const std::size_t c = cell(s, j);
    const Span span = values.span[c];
    const Span* first = std::lower_bound(by_span.spans, by_span.spans + by_span.count, span);
    for (const Span* k = first; k != by_span.spans + by_span.count && *k == span; ++k) {
      const std::uint32_t i = by_span.order[k - by_span.spans];
      if (space.distance(span, x.coords(used[i]), values.at(c)) <= threshold)
        out.list[n++] = static_cast<std::uint16_t>(i);
    }
  }
  out.start[stored] = n;
}

std::uint32_t Stm::find_value(const Values& values, std::uint32_t s, std::uint32_t stored,
                              const SubeventSet& x, std::uint32_t v) const {
  const Span span = x.span(v);
  const double* coords = x.coords(v);
  std::uint32_t i = 0;
  for (; i < stored; ++i) {
    const std::size_t c = cell(s, i);
    if (values.span[c] == span &&
        std::memcmp(values.at(c), coords, values.dims * sizeof(double)) == 0)
      break;
  }
  return i;
}

void Stm::store_value(Values& values, std::uint32_t s, std::uint32_t i, const SubeventSet& x,
                      std::uint32_t v) {
  const std::size_t c = cell(s, i);
  values.span[c] = x.span(v);
  std::memcpy(values.coords + c * values.dims, x.coords(v), values.dims * sizeof(double));
}

void Stm::find_recurrences(const SideSpace& a, const SideSpace& p, const RecurrenceParams& params,
                           const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                           std::uint32_t triple_count, Arena& scratch,
                           std::uint8_t* recurred) const {
  std::memset(recurred, 0, triple_count);
  if (ring_.size() == 0 || triple_count == 0) return;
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
  BySpan a_by_span{scratch.alloc_array_uninit<std::uint32_t>(na),
                   scratch.alloc_array_uninit<Span>(na), 0};
  BySpan p_by_span{scratch.alloc_array_uninit<std::uint32_t>(np),
                   scratch.alloc_array_uninit<Span>(np), 0};
  order_by_span(xa, a_used, na, a_by_span);
  order_by_span(xp, p_used, np, p_by_span);
  // An entry's matches, rewritten for each entry before its pairs read them:
  // X's values (compact indices) matching entry value j are
  // list[start[j] .. start[j + 1]).
  Matches match_a{scratch.alloc_array_uninit<std::uint32_t>(pair_capacity_ + 1),
                  scratch.alloc_array_uninit<std::uint16_t>(std::size_t(na) * pair_capacity_)};
  Matches match_p{scratch.alloc_array_uninit<std::uint32_t>(pair_capacity_ + 1),
                  scratch.alloc_array_uninit<std::uint16_t>(std::size_t(np) * pair_capacity_)};

  for (std::uint32_t e = 0; e < ring_.size(); ++e) {
    const std::uint32_t s = ring_.slot(e);
    const Entry& y = entries_[s];
    match_values(a, params.t_a, xa, a_used, a_by_span, a_, s, y.a_values, match_a);
    match_values(p, params.t_p, xp, p_used, p_by_span, p_, s, y.p_values, match_p);
    for (std::uint32_t q = 0; q < y.pairs; ++q) {
      const std::uint32_t ya = pair_a_[cell(s, q)], yp = pair_p_[cell(s, q)];
      for (std::uint32_t k = match_a.start[ya]; k < match_a.start[ya + 1]; ++k) {
        const std::size_t row = std::size_t(match_a.list[k]) * np;
        for (std::uint32_t m = match_p.start[yp]; m < match_p.start[yp + 1]; ++m) {
          const std::size_t bit = row + match_p.list[m];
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
  const Ring::Taken taken = ring_.push();
  const std::uint32_t s = taken.slot;
  Entry& y = entries_[s];
  y = Entry{0, 0, 0};
  for (std::uint32_t t = 0; t < triple_count; ++t) {
    // Find or store the A- and P-values of this pair in the entry.
    const std::uint32_t ia = find_value(a_, s, y.a_values, xa, triples[t].a_value);
    const std::uint32_t ip = find_value(p_, s, y.p_values, xp, triples[t].p_value);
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
    if (ia == y.a_values) store_value(a_, s, y.a_values++, xa, triples[t].a_value);
    if (ip == y.p_values) store_value(p_, s, y.p_values++, xp, triples[t].p_value);
    pair_a_[cell(s, y.pairs)] = static_cast<std::uint16_t>(ia);
    pair_p_[cell(s, y.pairs)] = static_cast<std::uint16_t>(ip);
    ++y.pairs;
  }
  return taken.evicted;
}

}  // namespace coil
