// Act mode, queries and the policy table (DESIGN.md steps 6-7).
#include <cstddef>
#include <cstring>

#include "behaviour/act.hpp"
#include "engine/engine.hpp"

namespace coil {

ActModel Engine::act_model(const Label* item_actions) const {
  return ActModel{&ltm_,
                  &channels_.actions(),
                  &channels_.perceptions(),
                  SelectParams{config_.expectation_fallback != 0, config_.conflict_rule,
                               relevance_.usable(), relevance_.withheld()},
                  config_.no_match_policy,
                  item_actions,
                  config_.handback_below,
                  tree_.ready() ? &Engine::tree_of : nullptr,
                  this};
}

const CandidateTree* Engine::tree_of(const void* engine) {
  return &static_cast<const Engine*>(engine)->tree();
}

template <class Use>
void Engine::with_act_model(Use&& use) const {
  // The per-item actions and the working memory of a decision, from the
  // scratch arena: LTM changes while the instance learns, so they are
  // made afresh for each decision (a shared model makes them once).
  const std::uint32_t n = ltm_.size();
  Arena::Mark mark = scratch_.mark();
  Label* actions =
      scratch_.alloc_array_uninit<Label>(std::size_t(n) * channels_.actions().channel_count);
  double* state = scratch_.alloc_array_uninit<double>(channels_.perceptions().dims);
  std::uint64_t* matched = scratch_.alloc_array_uninit<std::uint64_t>(matched_words(n));
  double* action = scratch_.alloc_array_uninit<double>(channels_.actions().dims);
  double* next = scratch_.alloc_array_uninit<double>(channels_.perceptions().dims);
  if (actions != nullptr && state != nullptr && matched != nullptr && action != nullptr &&
      next != nullptr) {
    item_actions(ltm_, channels_.actions(), actions);
    use(act_model(actions), ActWork{state, matched, action, next});
  }
  scratch_.release(mark);
}

Decided Engine::decide(const Label* perception, std::uint64_t* rng, Selection* sel) const {
  Decided d = Decided::no_match;
  with_act_model([&](const ActModel& m, const ActWork& work) {
    d = coil::decide(m, perception, has_decision_ ? act_actions_ : nullptr, rng, work, sel);
  });
  return d;
}

Engine::ActTick Engine::act_tick(double t, double previous_t, coil_decision* decision) {
  const SideSpace& ps = channels_.perceptions();
  Label state[kMaxChannels];
  for (std::uint32_t k = 0; k < ps.channel_count; ++k)
    state[k] = held_[channels_.global_index(COIL_KIND_PERCEPTION, k)];
  ++stats_.decisions;
  const bool was_handed_back = handing_back();
  const ActState s{act_state_,   act_actions_,    act_item_id_,  act_item_kind_,
                   act_mi_,      act_confidence_, act_expected_, act_surprise_,
                   act_outcome_, has_decision_,   rng_,          act_tree_leaf_};
  const ExpectationCounts counts{&stats_.predictions, &stats_.surprises};
  with_act_model([&](const ActModel& m, const ActWork& work) {
    // Handed back, it decides afresh every tick: what it learns from the
    // host may have made it sure of this state.
    act_step(m, s, state, work, was_handed_back, &counts);
  });
  ActTick what = ActTick::acted;
  if (was_handed_back && !handing_back()) {
    // The instance acts again: what the host was doing ends now, and is
    // filed (handing_back() is already false, so the close is told).  The
    // last tick learned was the step before this one.
    close_open_events(true, t, previous_t);
    what = ActTick::handback_ended;
    // Filing can change what decides (an item forgotten to make room in
    // LTM, the tree grown anew), so the decision is made again on what is
    // learned now: it never names a forgotten item.  Its surprise was
    // judged above, on the state before (the same state now).
    const std::int32_t surprise = act_surprise_;
    with_act_model([&](const ActModel& m, const ActWork& work) {
      act_step(m, s, state, work, true, nullptr);
    });
    act_surprise_ = surprise;
    if (handing_back()) what = ActTick::handback_restarted;  // not sure any more
  }
  if (handing_back()) {
    // The host acts; what it pushed this tick is learned (docs/API.md
    // "Handing back").  A hand-back starts from a fresh segmenter, as
    // observing does after a mode switch.
    if (!was_handed_back || what == ActTick::handback_restarted) ++stats_.handbacks;
    ++stats_.handback_ticks;
    observe_tick(t);
    if (what != ActTick::handback_restarted) what = ActTick::handed_back;
    // The decision was made before this tick was learned, which may have
    // forgotten the item its prediction named: predict again from what
    // LTM holds (the same prediction if nothing changed; found by
    // fuzz_calls: "expects item 3, not an Expectation item in LTM").
    with_act_model(
        [&](const ActModel& m, const ActWork& work) { refresh_expectation(m, s, work); });
  }
  if (decision != nullptr)
    write_last_decision(act_model(nullptr), s, decision);  // reads the action space alone
  return what;
}

void Engine::write_decision(std::int32_t outcome, const Selection& sel, coil_decision* out) const {
  write_selection(act_model(nullptr), outcome, sel, out);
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
  std::uint64_t rng = query_stream(config_.seed, state, ps.channel_count);
  Label actions[kMaxChannels];
  Selection sel;
  sel.actions = actions;
  Decided d = decide(state, &rng, &sel);
  write_decision(outcome_of(d), sel, decision);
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
  // The fields appended to the first layout, where struct_size covers them.
  double* confidence = t->struct_size >= offsetof(coil_policy_table, confidence) + sizeof(double*)
                           ? t->confidence
                           : nullptr;
  std::uint32_t* tree_leaf =
      t->struct_size >= offsetof(coil_policy_table, tree_leaf) + sizeof(std::uint32_t*)
          ? t->tree_leaf
          : nullptr;
  Label state[kMaxChannels] = {0};
  Label best[kMaxChannels], second[kMaxChannels];
  for (std::uint32_t row = 0; row < rows; ++row) {
    std::uint64_t rng = query_stream(config_.seed, state, ps.channel_count);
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
    if (t->outcome) t->outcome[row] = outcome_of(d);
    if (confidence) confidence[row] = sel.confidence;
    if (tree_leaf) tree_leaf[row] = sel.tree_leaf.number;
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
