#include "actor/model.hpp"

#include <cstring>
#include <new>

#include "engine/engine.hpp"
#include "recording/writer.hpp"

namespace coil {

namespace {

std::size_t round_up(std::size_t n) {
  return (n + Model::kBlockAlign - 1) & ~(Model::kBlockAlign - 1);
}

// The engine's channels as the definitions they were made from (the
// channel set copies them again).
void definitions(const ChannelSet& ch, coil_channel_def* out) {
  for (std::uint32_t g = 0; g < ch.count(); ++g) out[g] = recording::channel_def(ch, g);
}

}  // namespace

bool Model::carve(Arena& arena, const Engine& e) {
  coil_channel_def defs[kMaxChannels];
  definitions(e.channels(), defs);
  bool ok = channels_.init(arena, defs, e.channels().count());
  ok = ltm_.init_copy(arena, e.ltm()) && ok;
  const std::uint32_t na = e.channels().actions().channel_count;
  item_actions_ = arena.alloc_array<Label>(std::size_t(e.ltm().size()) * na + 1);
  const bool has_tree = e.tree().ready();
  if (has_tree) ok = tree_.copy_of(arena, e.tree()) && ok;
  WithheldTable withheld = e.relevance().withheld();
  const std::size_t pairs = std::size_t(na) * withheld.np;
  if (withheld.cells) {
    withheld_ = arena.alloc_array_uninit<std::uint8_t>(withheld.size());
    pair_offset_ = arena.alloc_array_uninit<std::uint32_t>(pairs + 1);  // never 0 long
  }
  if (arena.measuring_only()) return true;
  if (!ok || item_actions_ == nullptr) return false;
  if (withheld.cells) {
    if (withheld_ == nullptr || pair_offset_ == nullptr) return false;
    std::memcpy(withheld_, withheld.cells, withheld.size());
    std::memcpy(pair_offset_, withheld.pair_offset, pairs * sizeof(std::uint32_t));
    withheld.cells = withheld_;
    withheld.pair_offset = pair_offset_;
  }
  item_actions(ltm_, channels_.actions(), item_actions_);
  const Config& c = e.config();
  act_ = ActModel{&ltm_,
                  &channels_.actions(),
                  &channels_.perceptions(),
                  SelectParams{c.expectation_fallback != 0, c.conflict_rule,
                               e.relevant_perceptions(), withheld},
                  c.no_match_policy,
                  item_actions_,
                  c.handback_below,
                  has_tree ? &fitted_tree : nullptr,
                  &tree_};
  seed_ = c.seed;
  return true;
}

std::size_t Model::block_bytes(const Engine& e) {
  Model probe;
  Arena measure = Arena::measuring();
  probe.carve(measure, e);
  return round_up(sizeof(Model)) + round_up(measure.used());
}

Model* Model::build(void* block, std::size_t bytes, const Engine& e, const coil_allocator& a) {
  Model* m = new (block) Model();
  m->allocator_ = a;
  m->block_ = block;
  m->block_size_ = bytes;
  const std::size_t head = round_up(sizeof(Model));
  Arena arena(static_cast<unsigned char*>(block) + head, bytes - head);
  if (!m->carve(arena, e) || arena.exhausted()) {
    m->~Model();
    return nullptr;
  }
  return m;
}

}  // namespace coil
