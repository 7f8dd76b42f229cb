#include "actor/model.hpp"

#include <cstring>
#include <new>

#include "engine/engine.hpp"

namespace coil {

namespace {

std::size_t round_up(std::size_t n) {
  return (n + Model::kBlockAlign - 1) & ~(Model::kBlockAlign - 1);
}

// The engine's channels as the definitions they were made from (the
// channel set copies them again).
void definitions(const ChannelSet& ch, coil_channel_def* out) {
  for (std::uint32_t g = 0; g < ch.count(); ++g) {
    const Channel& c = ch.at(g);
    const ChannelSlot& s = ch.slot(g);
    coil_channel_def& d = out[g];
    std::memset(&d, 0, sizeof d);
    d.struct_size = sizeof d;
    d.kind = c.kind;
    d.name = c.name;
    d.labels = s.labels;
    d.label_names = c.label_names;
    d.label_count = s.label_count;
    d.role = c.role;
    d.rest = s.labels[s.rest_index];
    d.scale = s.scale == Scale::nominal ? COIL_SCALE_NOMINAL : COIL_SCALE_ORDINAL;
    d.snap = c.snap ? 1 : 0;
    d.weight = s.weight;
  }
}

}  // namespace

bool Model::carve(Arena& arena, const Engine& e) {
  coil_channel_def defs[kMaxChannels];
  definitions(e.channels(), defs);
  bool ok = channels_.init(arena, defs, e.channels().count());
  ok = ltm_.init_copy(arena, e.ltm()) && ok;
  const std::uint32_t na = e.channels().actions().channel_count;
  item_actions_ = arena.alloc_array<Label>(std::size_t(e.ltm().size()) * na + 1);
  if (arena.measuring_only()) return true;
  if (!ok || item_actions_ == nullptr) return false;
  item_actions(ltm_, channels_.actions(), item_actions_);
  const Config& c = e.config();
  act_ =
      ActModel{&ltm_,
               &channels_.actions(),
               &channels_.perceptions(),
               SelectParams{c.expectation_fallback != 0, c.conflict_rule, e.relevant_perceptions()},
               c.no_match_policy,
               item_actions_};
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
