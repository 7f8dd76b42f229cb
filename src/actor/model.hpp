// A shared model (coil_model, docs/ACTORS.md): a read-only snapshot of what
// an instance learned, as much as an act-mode decision reads of it: the
// channels, LTM, the relevance mask, the act settings and each item's
// proposed action.  One block from the host allocator; nothing in it
// changes after build() but the count of live actors, an atomic, so any
// number of threads may read it at once.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "behaviour/act.hpp"
#include "behaviour/candidate_tree.hpp"
#include "behaviour/ltm.hpp"
#include "coil/coil.h"
#include "model/channels.hpp"
#include "support/arena.hpp"

namespace coil {

class Engine;

class Model {
 public:
  // Bytes of the block a model of this engine's learned state takes.
  static std::size_t block_bytes(const Engine& e);
  // Builds the model in `block` (block_bytes() long, kBlockAlign-aligned),
  // remembering the allocator it came from; nullptr if the layout did not
  // fit (a bug).
  static Model* build(void* block, std::size_t bytes, const Engine& e, const coil_allocator& a);
  static constexpr std::size_t kBlockAlign = 64;

  const ChannelSet& channels() const { return channels_; }
  const ActModel& act() const { return act_; }
  std::uint32_t items() const { return ltm_.size(); }
  // The learner's config.seed: coil_actor_query's random stream, as
  // coil_query's.
  std::uint64_t seed() const { return seed_; }
  const coil_allocator& allocator() const { return allocator_; }
  void* block() const { return block_; }
  std::size_t block_size() const { return block_size_; }

  // Actors made from this model and not yet destroyed.
  void attach() const { live_.fetch_add(1, std::memory_order_acq_rel); }
  void detach() const { live_.fetch_sub(1, std::memory_order_acq_rel); }
  std::uint32_t live_actors() const { return live_.load(std::memory_order_acquire); }

 private:
  Model() = default;
  bool carve(Arena& arena, const Engine& e);

  ChannelSet channels_;
  Ltm ltm_;
  CandidateTree tree_;  // a copy of the engine's fitted SVII-A tree, if it has one
  Label* item_actions_ = nullptr;
  // The engine's withheld actions (relevance.hpp), copied.
  std::uint8_t* withheld_ = nullptr;
  std::uint32_t* pair_offset_ = nullptr;
  ActModel act_{};
  std::uint64_t seed_ = 0;
  coil_allocator allocator_{};
  void* block_ = nullptr;
  std::size_t block_size_ = 0;
  mutable std::atomic<std::uint32_t> live_{0};
};

}  // namespace coil
