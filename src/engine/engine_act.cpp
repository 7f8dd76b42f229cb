// Act mode, queries and the policy table (DESIGN.md steps 6-7).
#include <cstring>

#include "engine/engine.hpp"
#include "support/rng.hpp"

namespace coil {

void Engine::state_coords(const Label* perception, double* out) const {
  const SideSpace& ps = channels_.perceptions();
  std::memset(out, 0, sizeof(double) * ps.dims);
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) ps.set_pure(k, perception[k], out);
}

Engine::Decided Engine::decide(const Label* perception, std::uint64_t* rng, Selection* sel) const {
  const SideSpace& as = channels_.actions();
  Arena::Mark mark = scratch_.mark();
  double* state = scratch_.alloc_array<double>(channels_.perceptions().dims);
  if (state == nullptr) {
    scratch_.release(mark);
    return Decided::no_match;
  }
  state_coords(perception, state);
  const SelectParams params{config_.expectation_fallback != 0, config_.conflict_rule,
                            relevance_.usable()};
  select_action(ltm_, as, channels_.perceptions(), state, params, scratch_, sel);
  scratch_.release(mark);
  if (sel->item >= 0) return Decided::matched;
  switch (config_.no_match_policy) {
    case COIL_NO_MATCH_HOLD:
      if (!has_decision_) return Decided::no_match;
      std::memcpy(sel->actions, act_actions_, as.channel_count);
      return Decided::held;
    case COIL_NO_MATCH_RANDOM: {
      // Never every channel at rest: act mode repeats a decision while the
      // state holds, so an embodied bot that drew rest in a state it never
      // saw would stand there forever (seen in Minetest).  When the draw is
      // all rest, one channel that has another label takes one of those.
      bool moves = false;
      std::uint32_t movable = 0;
      for (std::uint32_t k = 0; k < as.channel_count; ++k) {
        const ChannelSlot& c = as.slots[k];
        sel->actions[k] = static_cast<Label>(random_below(*rng, c.label_count));
        moves = moves || sel->actions[k] != c.rest_index;
        movable += c.label_count > 1;
      }
      if (!moves && movable > 0) {
        std::uint32_t pick = static_cast<std::uint32_t>(random_below(*rng, movable));
        for (std::uint32_t k = 0; k < as.channel_count; ++k) {
          const ChannelSlot& c = as.slots[k];
          if (c.label_count < 2 || pick-- != 0) continue;
          const std::uint32_t other =
              static_cast<std::uint32_t>(random_below(*rng, c.label_count - 1));
          sel->actions[k] = static_cast<Label>(other < c.rest_index ? other : other + 1);
          break;
        }
      }
      return Decided::random;
    }
    default:
      return Decided::no_match;
  }
}

namespace {
std::int32_t outcome_of(int d) {
  static const std::int32_t kOutcome[] = {COIL_OUTCOME_MATCHED, COIL_OUTCOME_NO_MATCH,
                                          COIL_OUTCOME_RANDOM, COIL_OUTCOME_HELD};
  return kOutcome[d];
}
}  // namespace

void Engine::act_tick(coil_decision* decision) {
  const SideSpace& ps = channels_.perceptions();
  Label state[kMaxChannels];
  for (std::uint32_t k = 0; k < ps.channel_count; ++k)
    state[k] = held_[channels_.global_index(COIL_KIND_PERCEPTION, k)];
  ++stats_.decisions;
  if (has_decision_ && std::memcmp(state, act_state_, ps.channel_count) == 0) {
    act_outcome_ = COIL_OUTCOME_REPEATED;
  } else {
    Label actions[kMaxChannels];
    Selection sel;
    sel.actions = actions;
    Decided d = decide(state, &rng_, &sel);
    std::memcpy(act_state_, state, ps.channel_count);
    std::memcpy(act_actions_, actions, channels_.actions().channel_count);
    act_outcome_ = outcome_of(static_cast<int>(d));
    if (sel.item >= 0) {
      Item it = ltm_.at(static_cast<std::uint32_t>(sel.item));
      act_item_id_ = it.id;
      act_item_kind_ = it.motivation ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
      act_mi_ = it.mi;
    } else {
      act_item_id_ = COIL_NO_ITEM;
      act_item_kind_ = COIL_ITEM_NONE;
      act_mi_ = 0.0;
    }
    has_decision_ = true;
  }
  if (decision == nullptr) return;
  const SideSpace& as = channels_.actions();
  decision->outcome = act_outcome_;
  decision->item_id = act_item_id_;
  decision->item_kind = act_item_kind_;
  decision->mutual_information = act_mi_;
  decision->action_count = as.channel_count;
  if (decision->actions)
    for (std::uint32_t k = 0; k < as.channel_count; ++k)
      decision->actions[k] = as.slots[k].labels[act_actions_[k]];
}

void Engine::write_decision(std::int32_t outcome, const Selection& sel, coil_decision* out) const {
  const SideSpace& as = channels_.actions();
  out->outcome = outcome;
  out->item_id = COIL_NO_ITEM;
  out->item_kind = COIL_ITEM_NONE;
  out->mutual_information = 0.0;
  if (sel.item >= 0) {
    Item it = ltm_.at(static_cast<std::uint32_t>(sel.item));
    out->item_id = it.id;
    out->item_kind = it.motivation ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
    out->mutual_information = it.mi;
  }
  out->action_count = as.channel_count;
  if (out->actions == nullptr) return;
  for (std::uint32_t k = 0; k < as.channel_count; ++k)
    out->actions[k] = sel.actions ? as.slots[k].labels[sel.actions[k]]
                                  : as.slots[k].labels[as.slots[k].rest_index];
}

coil_status Engine::query(const double* perception, std::uint32_t count,
                          coil_decision* decision) const {
  const SideSpace& ps = channels_.perceptions();
  if (count != ps.channel_count)
    return error_.set(COIL_ERR_WRONG_LENGTH,
                      "coil_query: perception_count is {} but {} perception channels are "
                      "declared",
                      count, ps.channel_count);
  Label state[kMaxChannels];
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) {
    std::uint32_t g = channels_.global_index(COIL_KIND_PERCEPTION, k);
    std::uint32_t index = 0;
    if (!channels_.label_index(g, perception[k], &index))
      return error_.set(COIL_ERR_BAD_VALUE,
                        "coil_query: perception[{}] is {}, not a declared label of channel {} "
                        "(\"{}\"), which does not snap",
                        k, perception[k], g, channels_.at(g).name);
    state[k] = static_cast<Label>(index);
  }
  // A random action drawn from the seed and the state: repeatable, and the
  // instance's own generator is left alone.
  std::uint64_t rng = config_.seed;
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) rng = splitmix64(rng) ^ state[k];
  Label actions[kMaxChannels];
  Selection sel;
  sel.actions = actions;
  Decided d = decide(state, &rng, &sel);
  write_decision(outcome_of(static_cast<int>(d)), sel, decision);
  return COIL_OK;
}

coil_status Engine::policy(coil_policy_table* t) const {
  const SideSpace& ps = channels_.perceptions();
  const SideSpace& as = channels_.actions();
  // The row count first, before anything is computed or written: a product
  // of at most 64 label counts of at most 255, taken while it stays within
  // the cap (so it cannot overflow).
  std::uint64_t rows = 1;
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) {
    rows *= ps.slots[k].label_count;
    if (rows > COIL_MAX_POLICY_ROWS)
      return error_.set(COIL_ERR_OUT_OF_RANGE,
                        "coil_policy_get: the {} perception channels' label counts multiply to "
                        "more than COIL_MAX_POLICY_ROWS ({}) rows; ask coil_query for the states "
                        "you need",
                        ps.channel_count, static_cast<int>(COIL_MAX_POLICY_ROWS));
  }
  t->row_count = static_cast<std::uint32_t>(rows);
  t->perception_count = ps.channel_count;
  t->action_count = as.channel_count;
  if (t->row_capacity < rows)
    return error_.set(COIL_ERR_BUFFER_TOO_SMALL,
                      "coil_policy_get: table->row_capacity is {} but the policy has {} rows",
                      t->row_capacity, rows);
  Label state[kMaxChannels] = {0};
  Label best[kMaxChannels], second[kMaxChannels];
  for (std::uint32_t row = 0; row < rows; ++row) {
    std::uint64_t rng = config_.seed;
    for (std::uint32_t k = 0; k < ps.channel_count; ++k) rng = splitmix64(rng) ^ state[k];
    Selection sel;
    sel.actions = best;
    sel.runner_up_actions = second;
    Decided d = decide(state, &rng, &sel);
    std::size_t pr = std::size_t(row) * ps.channel_count, ar = std::size_t(row) * as.channel_count;
    for (std::uint32_t k = 0; k < ps.channel_count; ++k)
      if (t->perception) t->perception[pr + k] = ps.slots[k].labels[state[k]];
    for (std::uint32_t k = 0; k < as.channel_count; ++k) {
      if (t->actions) t->actions[ar + k] = as.slots[k].labels[best[k]];
      if (t->runner_up_actions)
        t->runner_up_actions[ar + k] =
            as.slots[k].labels[sel.runner_up >= 0 ? second[k] : as.slots[k].rest_index];
    }
    if (t->outcome) t->outcome[row] = outcome_of(static_cast<int>(d));
    Item it{};
    if (t->item_id)
      t->item_id[row] = sel.item >= 0 ? ltm_.at(std::uint32_t(sel.item)).id
                                      : static_cast<std::uint32_t>(COIL_NO_ITEM);
    if (t->mutual_information)
      t->mutual_information[row] = sel.item >= 0 ? ltm_.at(std::uint32_t(sel.item)).mi : 0.0;
    if (sel.runner_up >= 0) it = ltm_.at(static_cast<std::uint32_t>(sel.runner_up));
    if (t->runner_up_item_id)
      t->runner_up_item_id[row] =
          sel.runner_up >= 0 ? it.id : static_cast<std::uint32_t>(COIL_NO_ITEM);
    if (t->runner_up_mutual_information)
      t->runner_up_mutual_information[row] = sel.runner_up >= 0 ? it.mi : 0.0;
    // Odometer: the last perception channel varies fastest.
    for (std::uint32_t k = ps.channel_count; k-- > 0;) {
      if (++state[k] < ps.slots[k].label_count) break;
      state[k] = 0;
    }
  }
  return COIL_OK;
}

}  // namespace coil
