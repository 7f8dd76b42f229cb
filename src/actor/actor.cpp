#include "actor/actor.hpp"

#include <cmath>
#include <cstring>
#include <new>

namespace coil {

namespace {
std::size_t round_up(std::size_t n) { return (n + 7) & ~std::size_t(7); }
}  // namespace

bool Actor::carve(Arena& arena, const Model& m) {
  const std::uint32_t np = m.channels().perceptions().channel_count;
  const std::uint32_t na = m.channels().actions().channel_count;
  perception_ = arena.alloc_array<Label>(np);
  state_ = arena.alloc_array<Label>(np);
  actions_ = arena.alloc_array<Label>(na);
  work_.state = arena.alloc_array<double>(m.channels().perceptions().dims);
  work_.matched = arena.alloc_array<std::uint64_t>(matched_words(m.items()));
  work_.action = arena.alloc_array<double>(m.channels().actions().dims);
  work_.next = arena.alloc_array<double>(m.channels().perceptions().dims);
  return arena.measuring_only() ||
         (perception_ && state_ && actions_ && work_.state && work_.matched && work_.action &&
          work_.next && !arena.exhausted());
}

std::size_t Actor::block_bytes(const Model& m) {
  Actor probe;
  Arena measure = Arena::measuring();
  probe.carve(measure, m);
  return round_up(sizeof(Actor)) + round_up(measure.used());
}

Actor* Actor::build(void* block, std::size_t bytes, const Model& m, std::uint64_t seed,
                    const coil_allocator& a) {
  Actor* actor = new (block) Actor();
  const std::size_t head = round_up(sizeof(Actor));
  Arena arena(static_cast<unsigned char*>(block) + head, bytes - head);
  if (!actor->carve(arena, m)) {
    actor->~Actor();
    return nullptr;
  }
  actor->model_ = &m;
  actor->allocator_ = a;
  actor->block_size_ = bytes;
  actor->rng_ = seed;
  // Before its first push a channel holds its rest label, as an instance's.
  const SideSpace& ps = m.channels().perceptions();
  for (std::uint32_t k = 0; k < ps.channel_count; ++k)
    actor->perception_[k] = static_cast<Label>(ps.slots[k].rest_index);
  return actor;
}

coil_status Actor::push(std::uint32_t channel, double value, ErrorText& err) {
  const ChannelSet& ch = model_->channels();
  constexpr const char* fn = "coil_actor_channel_push";
  if (channel >= ch.count())
    return err.set(COIL_ERR_UNKNOWN_CHANNEL,
                   "{}: channel is {} but the model declares only {} channels (0..{})", fn, channel,
                   ch.count(), ch.count() - 1);
  const Channel& c = ch.at(channel);
  if (c.kind != COIL_KIND_PERCEPTION)
    return err.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: channel {} (\"{}\") is an action channel; an actor takes perceptions "
                   "only (its actions are the decision)",
                   fn, channel, c.name);
  if (!std::isfinite(value))
    return err.set(COIL_ERR_BAD_VALUE, "{}: value for channel {} (\"{}\") is {}", fn, channel,
                   c.name, value);
  std::uint32_t index = 0;
  if (!ch.label_index(channel, value, &index))
    return err.set(COIL_ERR_BAD_VALUE,
                   "{}: value {} is not a declared label of channel {} (\"{}\"), which does not "
                   "snap",
                   fn, value, channel, c.name);
  perception_[c.side_index] = static_cast<Label>(index);
  return COIL_OK;
}

coil_status Actor::step(double t, coil_decision* out, ErrorText& err) {
  constexpr const char* fn = "coil_actor_step";
  if (!std::isfinite(t))
    return err.set(COIL_ERR_TIMESTAMP, "{}: timestamp is {} (must be finite)", fn, t);
  if (has_time_ && !(t > last_t_))
    return err.set(COIL_ERR_TIMESTAMP,
                   "{}: timestamp {} does not increase (the previous step was at {}; "
                   "coil_actor_clock_reset restarts the clock)",
                   fn, t, last_t_);
  has_time_ = true;
  last_t_ = t;
  const ActState s = state();
  act_step(model_->act(), s, perception_, work_);
  if (out != nullptr) write_last_decision(model_->act(), s, out);
  return COIL_OK;
}

coil_status Actor::query(const double* perception, std::uint32_t count, coil_decision* out,
                         ErrorText& err) {
  constexpr const char* fn = "coil_actor_query";
  const ChannelSet& ch = model_->channels();
  const SideSpace& ps = ch.perceptions();
  if (count != ps.channel_count)
    return err.set(COIL_ERR_WRONG_LENGTH,
                   "{}: perception_count is {} but the model declares {} perception channels", fn,
                   count, ps.channel_count);
  Label state[kMaxChannels];
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) {
    const std::uint32_t g = ch.global_index(COIL_KIND_PERCEPTION, k);
    std::uint32_t index = 0;
    if (!ch.label_index(g, perception[k], &index))
      return err.set(COIL_ERR_BAD_VALUE,
                     "{}: perception[{}] is {}, not a declared label of channel {} (\"{}\"), "
                     "which does not snap",
                     fn, k, perception[k], g, ch.at(g).name);
    state[k] = static_cast<Label>(index);
  }
  // As coil_query: a random action drawn from the learner's seed and the
  // state, and the actor's own stream and last decision left alone.
  std::uint64_t rng = query_stream(model_->seed(), state, ps.channel_count);
  Label actions[kMaxChannels];
  Selection sel;
  sel.actions = actions;
  const Decided d =
      decide(model_->act(), state, has_decision_ ? actions_ : nullptr, &rng, work_, &sel);
  write_selection(model_->act(), outcome_of(d), sel, out);
  return COIL_OK;
}

}  // namespace coil
