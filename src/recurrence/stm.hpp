// Short-term memory and recurrence filtering (DESIGN.md step 4, §V-D).
//
// STM is a FIFO of AP-events.  Each entry keeps what later arrivals compare
// against: its distinct coinciding (A-value, P-value) pairs.  A coinciding
// pair (a, p) of a new AP-event X recurs when some entry Y holds a pair
// (a', p') with matching spans, d_a(a, a') <= t_a and d_p(p, p') <= t_p.
#pragma once

#include <cstdint>

#include "cooccurrence/ap_events.hpp"
#include "model/space.hpp"
#include "segmentation/subevents.hpp"
#include "support/arena.hpp"
#include "support/ring.hpp"

namespace coil {

struct RecurrenceParams {
  double t_a;
  double t_p;
};

class Stm {
 public:
  // `pair_capacity` bounds the distinct pairs (and values) one entry keeps.
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t pair_capacity, std::uint32_t a_dims,
            std::uint32_t p_dims);
  void clear() { ring_.clear(); }
  std::uint32_t size() const { return ring_.size(); }

  // Sets recurred[i] to 1 when triple i of X recurs with an entry, else 0.
  void find_recurrences(const SideSpace& a, const SideSpace& p, const RecurrenceParams& params,
                        const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                        std::uint32_t triple_count, Arena& scratch, std::uint8_t* recurred) const;

  // Queues X, dropping the oldest entry when full (returns true then).
  // *dropped counts X's pairs that did not fit in one entry.
  bool push(const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
            std::uint32_t triple_count, std::uint64_t* dropped);

  // Scratch bytes find_recurrences() takes at most, for X's sets of at most
  // `subevent_capacity` values.
  static std::size_t scratch_bytes(std::uint32_t subevent_capacity, std::uint32_t pair_capacity);

  // Model files: this state written to a persist::Writer or read from a
  // persist::Reader, which checks it (stm_persist.cpp, docs/FORMAT.md).
  template <class Archive>
  void persist(Archive& ar, const SideSpace& a, const SideSpace& p);

 private:
  struct Entry {
    std::uint32_t a_values, p_values, pairs;
  };
  // One side's distinct values of every entry: per cell, a span and dims
  // coordinates.
  struct Values {
    std::uint32_t dims = 0;
    Span* span = nullptr;
    double* coords = nullptr;
    const double* at(std::size_t cell) const { return coords + cell * dims; }
  };
  std::size_t cell(std::uint32_t entry_slot, std::uint32_t i) const {
    return std::size_t(entry_slot) * pair_capacity_ + i;
  }
  // X's used values (compact indices 0..count-1) ordered by span, and
  // their spans in that order.
  struct BySpan {
    std::uint32_t* order;
    Span* spans;
    std::uint32_t count;
  };
  // Which of X's values match each value j of one entry: compact indices
  // list[start[j] .. start[j + 1]).
  struct Matches {
    std::uint32_t* start;
    std::uint16_t* list;
  };
  static void order_by_span(const SubeventSet& x, const std::uint32_t* used, std::uint32_t count,
                            BySpan& out);
  // X's values used[i] (of by_span.count) matching each of the `stored`
  // values of the entry in slot s: same span, distance <= threshold.
  void match_values(const SideSpace& space, double threshold, const SubeventSet& x,
                    const std::uint32_t* used, const BySpan& by_span, const Values& values,
                    std::uint32_t s, std::uint32_t stored, Matches& out) const;
  // The index of value v of x among the `stored` values of slot s, or stored.
  std::uint32_t find_value(const Values& values, std::uint32_t s, std::uint32_t stored,
                           const SubeventSet& x, std::uint32_t v) const;
  void store_value(Values& values, std::uint32_t s, std::uint32_t i, const SubeventSet& x,
                   std::uint32_t v);

  // Entries by slot; each slot has pair_capacity_ cells in the arrays
  // below (a value's span and coordinates, a pair's two value indices).
  Ring ring_;
  std::uint32_t pair_capacity_ = 0;
  Entry* entries_ = nullptr;
  Values a_, p_;
  std::uint16_t* pair_a_ = nullptr;
  std::uint16_t* pair_p_ = nullptr;
};

}  // namespace coil
