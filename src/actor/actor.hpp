// An actor (coil_actor, docs/ACTORS.md): one bot acting from a shared
// Model.  It holds what is the bot's alone: the perception labels pushed
// since its last step, its clock, its last decision, its random stream and
// the working memory of one decision.  One small block from the host
// allocator; push and step allocate nothing.
#pragma once

#include <cstddef>
#include <cstdint>

#include "actor/model.hpp"
#include "behaviour/act.hpp"
#include "coil/coil.h"
#include "support/error.hpp"

namespace coil {

class Actor {
 public:
  // Bytes of an actor's block for this model: the header, 2P + A labels
  // and ActWork (8 a_dims + 16 p_dims + 8 ceil(items / 64)), each 8-aligned.
  static std::size_t block_bytes(const Model& m);
  static constexpr std::size_t kBlockAlign = 16;
  // Builds the actor in `block` (block_bytes() long, kBlockAlign-aligned).
  static Actor* build(void* block, std::size_t bytes, const Model& m, std::uint64_t seed,
                      const coil_allocator& a);

  const Model& model() const { return *model_; }
  const coil_allocator& allocator() const { return allocator_; }
  void* block() { return this; }
  std::size_t block_size() const { return block_size_; }

  // The C entry points' work once the arguments are known to be there;
  // each says what was wrong in `err`.
  coil_status push(std::uint32_t channel, double value, ErrorText& err);
  coil_status step(double timestamp, coil_decision* out, ErrorText& err);
  void reset_clock() { has_time_ = false; }
  coil_status query(const double* perception, std::uint32_t count, coil_decision* out,
                    ErrorText& err);

 private:
  Actor() = default;
  bool carve(Arena& arena, const Model& m);
  ActState state() {
    return ActState{state_,       actions_,  item_id_, item_kind_,    mi_,  confidence_,
                    expected_id_, surprise_, outcome_, has_decision_, rng_, tree_leaf_};
  }

  const Model* model_ = nullptr;
  coil_allocator allocator_{};
  std::size_t block_size_ = 0;
  Label* perception_ = nullptr;  // pushed since the last step, by perception index
  Label* state_ = nullptr;       // the last decision's perception labels
  Label* actions_ = nullptr;     // its action labels
  ActWork work_{};
  double last_t_ = 0.0;
  std::uint64_t rng_ = 0;
  double mi_ = 0.0;
  double confidence_ = 0.0;
  CandidateTree::Leaf tree_leaf_;  // the SVII-A tree's leaf that decided
  std::uint32_t expected_id_ = COIL_NO_ITEM;
  std::int32_t surprise_ = 0;
  std::uint32_t item_id_ = COIL_NO_ITEM;
  std::int32_t item_kind_ = COIL_ITEM_NONE;
  std::int32_t outcome_ = COIL_OUTCOME_NONE;
  bool has_decision_ = false;
  bool has_time_ = false;
};

}  // namespace coil
