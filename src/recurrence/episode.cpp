#include "recurrence/episode.hpp"

#include <cstring>

namespace coil {

namespace {

// splitmix64's finaliser: every input bit reaches every output bit.
std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A coordinate's bits, with -0 as +0 (they compare equal).
std::uint64_t bits_of(double v) {
  const double w = v == 0.0 ? 0.0 : v;
  std::uint64_t b;
  std::memcpy(&b, &w, sizeof b);
  return b;
}

}  // namespace

std::uint32_t Episode::table_size_for(std::uint32_t capacity) {
  // A power of two at least twice the entries: probes stay short.
  std::uint32_t n = 2;
  while (n < 2 * std::uint64_t(capacity)) n *= 2;
  return n;
}

std::size_t Episode::bytes(std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims) {
  const std::size_t c = capacity;
  return c * (2 * sizeof(Span) + (std::size_t(a_dims) + p_dims) * sizeof(double) +
              sizeof(std::uint32_t) + 3 * sizeof(std::uint64_t)) +
         std::size_t(table_size_for(capacity)) * sizeof(std::uint32_t) + 10 * 64;
}

bool Episode::init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims,
                   std::uint32_t p_dims) {
  capacity_ = capacity;
  a_dims_ = a_dims;
  p_dims_ = p_dims;
  const std::uint32_t table = table_size_for(capacity);
  mask_ = table - 1;
  a_span_ = arena.alloc_array<Span>(capacity);
  p_span_ = arena.alloc_array<Span>(capacity);
  a_ = arena.alloc_array<double>(std::size_t(capacity) * a_dims);
  p_ = arena.alloc_array<double>(std::size_t(capacity) * p_dims);
  count_ = arena.alloc_array<std::uint32_t>(capacity);
  seen_ = arena.alloc_array<std::uint64_t>(capacity);
  born_ = arena.alloc_array<std::uint64_t>(capacity);
  hash_ = arena.alloc_array<std::uint64_t>(capacity);
  table_ = arena.alloc_array<std::uint32_t>(table);
  const bool ok = a_span_ && p_span_ && a_ && p_ && count_ && seen_ && born_ && hash_ && table_;
  if (ok) clear();
  return arena.measuring_only() || ok;
}

void Episode::clear() {
  size_ = 0;
  sequence_ = 0;
  stored_ = 0;
  for (std::uint32_t i = 0; i <= mask_; ++i) table_[i] = kEmpty;
}

std::uint64_t Episode::hash_of(Span a_span, const double* a, Span p_span, const double* p) const {
  std::uint64_t h = mix(a_span ^ 0x9E3779B97F4A7C15ull);
  h = mix(h ^ p_span);
  for (std::uint32_t k = 0; k < a_dims_; ++k) h = mix(h ^ bits_of(a[k]));
  for (std::uint32_t k = 0; k < p_dims_; ++k) h = mix(h ^ bits_of(p[k]));
  return h;
}

bool Episode::equal(std::uint32_t e, Span a_span, const double* a, Span p_span,
                    const double* p) const {
  if (a_span_[e] != a_span || p_span_[e] != p_span) return false;
  const double* ea = a_ + std::size_t(e) * a_dims_;
  const double* ep = p_ + std::size_t(e) * p_dims_;
  for (std::uint32_t k = 0; k < a_dims_; ++k)
    if (!(ea[k] == a[k])) return false;
  for (std::uint32_t k = 0; k < p_dims_; ++k)
    if (!(ep[k] == p[k])) return false;
  return true;
}

std::uint32_t Episode::probe(std::uint64_t hash, Span a_span, const double* a, Span p_span,
                             const double* p) const {
  // Linear probing; the table is never more than half full, so an empty
  // slot ends every probe.
  std::uint32_t i = static_cast<std::uint32_t>(hash) & mask_;
  while (table_[i] != kEmpty) {
    const std::uint32_t e = table_[i];
    if (hash_[e] == hash && equal(e, a_span, a, p_span, p)) return i;
    i = (i + 1) & mask_;
  }
  return i;
}

std::uint32_t Episode::count_of(Span a_span, const double* a, Span p_span, const double* p) const {
  const std::uint32_t slot = probe(hash_of(a_span, a, p_span, p), a_span, a, p_span, p);
  return table_[slot] == kEmpty ? 0 : count_[table_[slot]];
}

void Episode::find_recurrences(const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                               std::uint32_t triple_count, std::uint8_t* recurred) const {
  for (std::uint32_t i = 0; i < triple_count; ++i) {
    const Triple& t = triples[i];
    const Span as = xa.span(t.a_value), ps = xp.span(t.p_value);
    const double* a = xa.coords(t.a_value);
    const double* p = xp.coords(t.p_value);
    recurred[i] = table_[probe(hash_of(as, a, ps, p), as, a, ps, p)] != kEmpty ? 1 : 0;
  }
}

std::uint32_t Episode::victim() const {
  // The fewest AP-events, then the longest ago, then the first stored;
  // never one this AP-event has counted unless every entry is one of those.
  std::uint32_t best = 0;
  auto key_less = [&](std::uint32_t x, std::uint32_t y) {
    const bool nx = seen_[x] == sequence_, ny = seen_[y] == sequence_;
    if (nx != ny) return !nx;
    if (count_[x] != count_[y]) return count_[x] < count_[y];
    if (seen_[x] != seen_[y]) return seen_[x] < seen_[y];
    return born_[x] < born_[y];
  };
  for (std::uint32_t e = 1; e < size_; ++e)
    if (key_less(e, best)) best = e;
  return best;
}

void Episode::forget(std::uint32_t e) {
  // Its slot, then backward-shift deletion: each later entry of the probe
  // run moves back unless its home lies cyclically in (hole, slot].
  std::uint32_t hole = static_cast<std::uint32_t>(hash_[e]) & mask_;
  while (table_[hole] != e) hole = (hole + 1) & mask_;
  table_[hole] = kEmpty;
  for (std::uint32_t j = (hole + 1) & mask_; table_[j] != kEmpty; j = (j + 1) & mask_) {
    const std::uint32_t home = static_cast<std::uint32_t>(hash_[table_[j]]) & mask_;
    const bool stays = hole <= j ? (home > hole && home <= j) : (home > hole || home <= j);
    if (stays) continue;
    table_[hole] = table_[j];
    table_[j] = kEmpty;
    hole = j;
  }
  // The last entry fills the gap.
  const std::uint32_t last = size_ - 1;
  if (e != last) {
    std::uint32_t slot = static_cast<std::uint32_t>(hash_[last]) & mask_;
    while (table_[slot] != last) slot = (slot + 1) & mask_;
    table_[slot] = e;
    a_span_[e] = a_span_[last];
    p_span_[e] = p_span_[last];
    std::memcpy(a_ + std::size_t(e) * a_dims_, a_ + std::size_t(last) * a_dims_,
                sizeof(double) * a_dims_);
    std::memcpy(p_ + std::size_t(e) * p_dims_, p_ + std::size_t(last) * p_dims_,
                sizeof(double) * p_dims_);
    count_[e] = count_[last];
    seen_[e] = seen_[last];
    born_[e] = born_[last];
    hash_[e] = hash_[last];
  }
  --size_;
}

std::uint32_t Episode::push(const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                            std::uint32_t triple_count) {
  ++sequence_;
  std::uint32_t forgotten = 0;
  for (std::uint32_t i = 0; i < triple_count; ++i) {
    const Triple& t = triples[i];
    const Span as = xa.span(t.a_value), ps = xp.span(t.p_value);
    const double* a = xa.coords(t.a_value);
    const double* p = xp.coords(t.p_value);
    const std::uint64_t h = hash_of(as, a, ps, p);
    std::uint32_t slot = probe(h, as, a, ps, p);
    if (table_[slot] != kEmpty) {
      const std::uint32_t e = table_[slot];
      if (seen_[e] != sequence_) {  // once per AP-event (the other flag is the same pair)
        if (count_[e] != 0xFFFFFFFFu) ++count_[e];
        seen_[e] = sequence_;
      }
      continue;
    }
    if (size_ == capacity_) {
      forget(victim());
      ++forgotten;
      slot = probe(h, as, a, ps, p);
    }
    const std::uint32_t e = size_++;
    a_span_[e] = as;
    p_span_[e] = ps;
    std::memcpy(a_ + std::size_t(e) * a_dims_, a, sizeof(double) * a_dims_);
    std::memcpy(p_ + std::size_t(e) * p_dims_, p, sizeof(double) * p_dims_);
    count_[e] = 1;
    seen_[e] = sequence_;
    born_[e] = stored_++;
    hash_[e] = h;
    table_[slot] = e;
  }
  return forgotten;
}

bool Episode::rebuild_table() {
  for (std::uint32_t i = 0; i <= mask_; ++i) table_[i] = kEmpty;
  for (std::uint32_t e = 0; e < size_; ++e) {
    const double* a = a_ + std::size_t(e) * a_dims_;
    const double* p = p_ + std::size_t(e) * p_dims_;
    hash_[e] = hash_of(a_span_[e], a, p_span_[e], p);
    const std::uint32_t slot = probe(hash_[e], a_span_[e], a, p_span_[e], p);
    if (table_[slot] != kEmpty) return false;  // the same pair twice
    table_[slot] = e;
  }
  return true;
}

}  // namespace coil
