#include "engine/engine.hpp"

#include <cmath>
#include <cstring>
#include <new>

#include "cooccurrence/ap_events.hpp"
#include "recording/writer.hpp"
#include "segmentation/subevents.hpp"

namespace coil {

namespace {
constexpr std::size_t kAlign = 64;
std::size_t round_up(std::size_t n) { return (n + kAlign - 1) & ~(kAlign - 1); }
}  // namespace

std::uint32_t Engine::items_per_filter_run(const coil_config& c) {
  // One run can make no more items than LTM keeps (or seeds it has).
  return c.ltm_capacity < c.mtm_capacity ? c.ltm_capacity : c.mtm_capacity;
}

std::size_t Engine::scratch_bytes(const coil_config& c, std::uint32_t a_dims, std::uint32_t p_dims,
                                  std::uint32_t action_channels,
                                  std::uint32_t perception_channels) {
  const std::size_t r = c.timeline_capacity, s = c.max_subevents_per_event;
  const std::size_t dims = a_dims > p_dims ? a_dims : p_dims;
  const std::size_t slack = 32 * kAlign;
  // Closing an A-event: segments, P-events, two subevent sets, coinciding
  // pairs and the recurrence test.
  std::size_t close =
      2 * r * sizeof(Segment) + r * sizeof(PEventRange) +
      s * (sizeof(Span) + a_dims * sizeof(double) + sizeof(Occurrence)) +
      s * (sizeof(Span) + p_dims * sizeof(double) + sizeof(Occurrence)) +
      4 * dims * sizeof(double) +
      coinciding_bitset_words(static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s)) *
          sizeof(std::uint64_t) +
      s * (sizeof(Triple) + 1) +
      Stm::scratch_bytes(static_cast<std::uint32_t>(s), c.max_pairs_per_ap_event);
  // The mutual-information filter and the items it makes.
  // The view of MTM's candidates over relevant channels that it runs on.
  Arena view = Arena::measuring();
  Mtm probe;
  probe.init(view, c.mtm_capacity, a_dims, p_dims);
  std::size_t filter = mi_filter_scratch_bytes(c.mtm_capacity) + a_dims * sizeof(double) +
                       std::size_t(items_per_filter_run(c)) * sizeof(NewItem) + view.used() +
                       std::size_t(c.mtm_capacity) * sizeof(std::uint32_t);
  // A decision (act mode, query, policy rows), and within it the SVII-A
  // tree's refit when it is the first to need the tree (Engine::tree()).
  std::size_t act = select_scratch_bytes(c.ltm_capacity, action_channels) +
                    4 * dims * sizeof(double) + 4 * std::size_t(kMaxChannels);
  if (c.no_match_policy == COIL_NO_MATCH_TREE)
    act += CandidateTree::fit_scratch_bytes(c.mtm_capacity, perception_channels) + 16 * kAlign;
  std::size_t most = close > filter ? close : filter;
  if (act > most) most = act;
  return most + slack;
}

bool Engine::carve(Arena& arena, const coil_channel_def* defs, std::uint32_t count) {
  bool ok = channels_.init(arena, defs, count);
  // While measuring, the channel set holds no spaces yet: size from defs.
  std::uint32_t a_dims = 0, p_dims = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t d = defs[i].scale == COIL_SCALE_NOMINAL ? defs[i].label_count : 1;
    (defs[i].kind == COIL_KIND_ACTION ? a_dims : p_dims) += d;
  }
  ok = timeline_.init(arena, config_.timeline_capacity, count) && ok;
  // One recurrence memory takes the room; the other is a token one of a
  // single entry.
  const bool episodic = config_.recurrence == COIL_RECURRENCE_EPISODIC;
  ok = stm_.init(arena, episodic ? 1 : config_.stm_capacity,
                 episodic ? 1 : config_.max_pairs_per_ap_event, a_dims, p_dims) &&
       ok;
  ok = episode_.init(arena, episodic ? static_cast<std::uint32_t>(episode_pairs(config_)) : 1,
                     a_dims, p_dims) &&
       ok;
  ok = mtm_.init(arena, config_.mtm_capacity, a_dims, p_dims) && ok;
  ok = ltm_.init(arena, config_.ltm_capacity, a_dims, p_dims) && ok;
  if (config_.no_match_policy == COIL_NO_MATCH_TREE) {
    std::uint32_t actions = 0;
    for (std::uint32_t i = 0; i < count; ++i) actions += defs[i].kind == COIL_KIND_ACTION;
    ok = tree_.init(arena, config_.mtm_capacity, count - actions, actions) && ok;
  }
  ok = relevance_.init(arena, channels_, defs, count, config_.relevance_alpha,
                       config_.max_relevant_channels) &&
       ok;
  held_ = arena.alloc_array<Label>(count);
  act_state_ = arena.alloc_array<Label>(count);
  act_actions_ = arena.alloc_array<Label>(count);
  return ok && (arena.measuring_only() || (held_ && act_state_ && act_actions_));
}

std::size_t Engine::block_bytes(const Config& config, const coil_channel_def* defs,
                                std::uint32_t count) {
  Engine probe;
  probe.config_ = config;
  Arena measure = Arena::measuring();
  probe.carve(measure, defs, count);
  std::uint32_t a_dims = 0, p_dims = 0, actions = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t d = defs[i].scale == COIL_SCALE_NOMINAL ? defs[i].label_count : 1;
    bool action = defs[i].kind == COIL_KIND_ACTION;
    (action ? a_dims : p_dims) += d;
    actions += action;
  }
  return round_up(sizeof(Engine)) + round_up(measure.used()) +
         round_up(scratch_bytes(config, a_dims, p_dims, actions, count - actions));
}

Engine* Engine::build(void* block, std::size_t bytes, const Config& config,
                      const coil_channel_def* defs, std::uint32_t count) {
  Engine* e = new (block) Engine();
  e->config_ = config;
  e->block_ = block;
  e->block_size_ = bytes;
  unsigned char* base = static_cast<unsigned char*>(block) + round_up(sizeof(Engine));
  Arena measure = Arena::measuring();
  {
    Engine probe;
    probe.config_ = config;
    probe.carve(measure, defs, count);
  }
  std::size_t main_bytes = round_up(measure.used());
  Arena main(base, main_bytes);
  if (!e->carve(main, defs, count) || main.exhausted()) {
    e->~Engine();
    return nullptr;
  }
  e->main_used_ = main.used();
  std::size_t rest = bytes - round_up(sizeof(Engine)) - main_bytes;
  e->scratch_ = Arena(base + main_bytes, rest);
  e->segmenter_.configure(&e->channels_, &e->timeline_, config.max_a_event_seconds);
  e->segmenter_.reset();
  for (std::uint32_t i = 0; i < count; ++i) {
    const ChannelSlot& s = e->channels_.slot(i);
    e->held_[i] = static_cast<Label>(s.rest_index);
  }
  e->rng_ = config.seed;
  e->stats_.struct_size = sizeof(coil_stats);
  e->stats_.allocator_calls = 1;
  return e;
}

coil_status Engine::push(std::uint32_t channel, double value) {
  if (channel >= channels_.count())
    return error_.set(COIL_ERR_UNKNOWN_CHANNEL,
                      "coil_channel_push: channel is {} but only {} channels are declared (0..{})",
                      channel, channels_.count(), channels_.count() - 1);
  if (!std::isfinite(value))
    return error_.set(COIL_ERR_BAD_VALUE, "coil_channel_push: value for channel {} (\"{}\") is {}",
                      channel, channels_.at(channel).name, value);
  std::uint32_t index = 0;
  if (!channels_.label_index(channel, value, &index))
    return error_.set(COIL_ERR_BAD_VALUE,
                      "coil_channel_push: value {} is not a declared label of channel {} (\"{}\"), "
                      "which does not snap",
                      value, channel, channels_.at(channel).name);
  held_[channel] = static_cast<Label>(index);
  return COIL_OK;
}

coil_status Engine::step(double t, coil_decision* decision) {
  if (!std::isfinite(t))
    return error_.set(COIL_ERR_TIMESTAMP, "coil_step: timestamp is {} (must be finite)", t);
  if (has_time_ && !(t > last_t_))
    return error_.set(COIL_ERR_TIMESTAMP,
                      "coil_step: timestamp {} does not increase (the previous step was at {}; "
                      "coil_clock_reset restarts the clock)",
                      t, last_t_);
  const double previous_t = last_t_;
  if (has_time_) last_dt_ = t - last_t_;
  has_time_ = true;
  last_t_ = t;
  ++stats_.ticks;
  if (mode_ == COIL_MODE_OBSERVE) {
    observe_tick(t);
    if (decision) write_decision(COIL_OUTCOME_NONE, Selection{}, decision);
    if (recorder_ != nullptr)
      return recorder_->tick(t, held_, channels_, error_, "coil_step",
                             "the tick was learned, but ");
  } else {
    const ActTick what = act_tick(t, previous_t, decision);
    // A recording holds what the instance learns: a tick handed back is
    // written as an observed one, and the hand-back's end (its events
    // closed) as a reset line, so a replay learns what the hand-back did.
    if (recorder_ != nullptr && what == ActTick::handed_back)
      return recorder_->tick(t, held_, channels_, error_, "coil_step",
                             "the tick was learned, but ");
    if (recorder_ != nullptr && what == ActTick::handback_ended)
      return recorder_->reset(error_, "coil_step", "the decision was made, but ");
    if (recorder_ != nullptr && what == ActTick::handback_restarted) {
      if (coil_status s = recorder_->reset(error_, "coil_step", "the decision was made, but "))
        return s;
      return recorder_->tick(t, held_, channels_, error_, "coil_step",
                             "the tick was learned, but ");
    }
  }
  return COIL_OK;
}

coil_status Engine::set_mode(std::int32_t mode) {
  if (mode != COIL_MODE_OBSERVE && mode != COIL_MODE_ACT)
    return error_.set(COIL_ERR_INVALID_ARGUMENT,
                      "coil_mode_set: mode is {} (expected COIL_MODE_OBSERVE or COIL_MODE_ACT)",
                      mode);
  if (mode == mode_) return COIL_OK;
  const bool was_observing = observing();  // observe mode, or handed back
  close_at_last_tick(was_observing);
  has_decision_ = false;
  mode_ = mode;
  has_time_ = false;  // a mode switch restarts the clock
  ++stats_.clock_resets;
  // A recording holds what observing learns: leaving observe mode (or a
  // hand-back) closes the open events and restarts the clock, as a reset
  // line does.
  if (was_observing && recorder_ != nullptr)
    return recorder_->reset(error_, "coil_mode_set", "the mode was set, but ");
  return COIL_OK;
}

coil_status Engine::reset_clock() {
  const bool was_observing = observing();  // observe mode, or handed back
  close_at_last_tick(was_observing);
  has_time_ = false;
  ++stats_.clock_resets;
  if (was_observing && recorder_ != nullptr)
    return recorder_->reset(error_, "coil_clock_reset", "the clock was reset, but ");
  return COIL_OK;
}

void Engine::close_open_events(bool learning, double end, double learned) {
  if (learning && segmenter_.a_open() && has_time_) {
    // When the end is no finite time after the last tick learned (a step
    // at DBL_MAX, a first tick of unknown length, t + dt == t), the event
    // has no length to read and is dropped.
    ClosedAEvent closed{0, 0, 0, 0, false};
    Label none[kMaxChannels];
    std::memcpy(none, held_, channels_.count());
    for (std::uint32_t k = 0; k < channels_.actions().channel_count; ++k)
      none[channels_.global_index(COIL_KIND_ACTION, k)] =
          static_cast<Label>(channels_.actions().slots[k].rest_index);
    if (std::isfinite(end) && end > learned && segmenter_.closes(end, none, &closed)) {
      candidates_arrived_ = false;
      close_a_event(closed);
      tree_is_stale();
      filter_candidates(learned);
    }
  }
  segmenter_.reset();
}

void Engine::stats(coil_stats* out) const {
  coil_stats s = stats_;
  s.arena_bytes = block_size_;
  std::size_t fixed = round_up(sizeof(Engine)) + main_used_;
  s.arena_bytes_in_use = fixed + scratch_.used();
  s.arena_high_water = fixed + scratch_.high_water();
  std::uint32_t n = out->struct_size < sizeof(coil_stats) ? out->struct_size : sizeof(coil_stats);
  s.struct_size = out->struct_size;
  std::memcpy(out, &s, n);
}

}  // namespace coil
