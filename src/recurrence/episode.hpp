// Episodic memory (the paper's §VII-B; DESIGN.md "Episodic memory"): in
// place of STM's comparisons with the last stm_capacity AP-events, the
// episode keeps every distinct coinciding (A-value, P-value) pair seen so
// far, with the number of AP-events it was seen in.  A pair of a new
// AP-event recurs when the episode already holds it, however long ago it
// was seen; each AP-event is looked up on its own, pair by pair, in a hash
// table ("no pairwise comparisons would be needed").
//
// Values match exactly (the same span and coordinates): the recurrence
// thresholds t_a and t_p must be 0, which coil_create checks.  With
// default subevents (one segment) values are pure labels, so "exactly" is
// "the same labels".  With as many entries as pairs arrive, and an STM that
// holds every AP-event, both find the same recurrences (tests/unit's
// oracle).
//
// A full episode forgets the pair seen in the fewest AP-events, the one
// last seen longest ago among equals (the first stored, among pairs last
// seen in the same AP-event), to make room.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cooccurrence/ap_events.hpp"
#include "model/space.hpp"
#include "segmentation/subevents.hpp"
#include "support/arena.hpp"

namespace coil {

class Episode {
 public:
  // Room for `capacity` distinct pairs (>= 1).
  bool init(Arena& arena, std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims);
  void clear();
  std::uint32_t size() const { return size_; }
  std::uint32_t capacity() const { return capacity_; }
  // The AP-events an entry was seen in (tests, introspection).
  std::uint32_t count_of(Span a_span, const double* a, Span p_span, const double* p) const;

  // Sets recurred[i] to 1 when triple i of X's pairs is already held, else
  // 0 (the perception-first flag is not part of a pair, as in STM).
  void find_recurrences(const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                        std::uint32_t triple_count, std::uint8_t* recurred) const;

  // Counts X's distinct pairs once each: a held pair's count grows, a new
  // one is stored with count 1.  Returns the entries forgotten to make room.
  std::uint32_t push(const SubeventSet& xa, const SubeventSet& xp, const Triple* triples,
                     std::uint32_t triple_count);

  // Bytes init() carves for these sizes (the memory bound).
  static std::size_t bytes(std::uint32_t capacity, std::uint32_t a_dims, std::uint32_t p_dims);

  // Model files: the entries in storage order (docs/FORMAT.md "EPIS").
  template <class Archive>
  void persist(Archive& ar, const SideSpace& a, const SideSpace& p);

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  static std::uint32_t table_size_for(std::uint32_t capacity);
  std::uint64_t hash_of(Span a_span, const double* a, Span p_span, const double* p) const;
  bool equal(std::uint32_t e, Span a_span, const double* a, Span p_span, const double* p) const;
  // The slot of the table that holds this key, or the empty slot where it
  // would go.
  std::uint32_t probe(std::uint64_t hash, Span a_span, const double* a, Span p_span,
                      const double* p) const;
  // Forgets entry e: its table slot is freed (backward-shift deletion) and
  // the last entry moves into its place.
  void forget(std::uint32_t e);
  std::uint32_t victim() const;
  // The table from the entries, after loading; false if two are equal.
  bool rebuild_table();

  std::uint32_t capacity_ = 0, size_ = 0, a_dims_ = 0, p_dims_ = 0, mask_ = 0;
  std::uint64_t sequence_ = 0;  // AP-events pushed
  Span* a_span_ = nullptr;
  Span* p_span_ = nullptr;
  double* a_ = nullptr;
  double* p_ = nullptr;
  std::uint32_t* count_ = nullptr;
  std::uint64_t* seen_ = nullptr;  // the sequence of the AP-event it was last seen in
  std::uint64_t* born_ = nullptr;  // the order it was stored in (ties)
  std::uint64_t stored_ = 0;       // pairs stored so far
  std::uint64_t* hash_ = nullptr;
  std::uint32_t* table_ = nullptr;  // entry index per slot, or kEmpty
};

}  // namespace coil
