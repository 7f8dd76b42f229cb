#include "behaviour/act.hpp"

#include <cstddef>
#include <cstring>

#include "support/rng.hpp"

namespace coil {

std::int32_t outcome_of(Decided d) {
  switch (d) {
    case Decided::matched:
      return COIL_OUTCOME_MATCHED;
    case Decided::random:
      return COIL_OUTCOME_RANDOM;
    case Decided::held:
      return COIL_OUTCOME_HELD;
    case Decided::tree:
      return COIL_OUTCOME_TREE;
    default:
      return COIL_OUTCOME_NO_MATCH;
  }
}

Decided decide(const ActModel& m, const Label* perception, const Label* held, std::uint64_t* rng,
               const ActWork& work, Selection* sel) {
  const SideSpace& as = *m.actions;
  const SideSpace& ps = *m.perceptions;
  std::memset(work.state, 0, sizeof(double) * ps.dims);
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) ps.set_pure(k, perception[k], work.state);
  select_action(*m.ltm, as, ps, work.state, perception, m.select, m.item_actions, work.matched,
                sel);
  if (sel->item >= 0) return Decided::matched;
  switch (m.no_match_policy) {
    case COIL_NO_MATCH_TREE:
      // The SVII-A tree on the candidates decides (candidate_tree.hpp),
      // as sure as its leaf's cases say.  It does not do what the expert is
      // seen withholding in this state, any more than an item may: such a
      // channel stays at rest (DESIGN.md "Withheld actions").
      if (const CandidateTree* tree = m.tree();
          tree != nullptr && tree->decide(perception, sel->actions, &sel->tree_leaf)) {
        sel->confidence = CandidateTree::confidence(sel->tree_leaf);
        const std::uint64_t held_back =
            withheld_channels(m.select.withheld, as, ps, m.select.relevant & ps.full_span(),
                              perception, sel->actions);
        for (std::uint32_t k = 0; k < as.channel_count; ++k) {
          if ((held_back >> k) & 1u) sel->actions[k] = static_cast<Label>(as.slots[k].rest_index);
        }
        return Decided::tree;
      }
      return Decided::no_match;
    case COIL_NO_MATCH_HOLD:
      if (held == nullptr) return Decided::no_match;
      std::memcpy(sel->actions, held, as.channel_count);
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

Prediction predict(const ActModel& m, const Label* state, const Label* actions, const Label* next,
                   const ActWork& work) {
  const SideSpace& as = *m.actions;
  const SideSpace& ps = *m.perceptions;
  std::memset(work.action, 0, sizeof(double) * as.dims);
  for (std::uint32_t k = 0; k < as.channel_count; ++k) as.set_pure(k, actions[k], work.action);
  std::memset(work.state, 0, sizeof(double) * ps.dims);
  for (std::uint32_t k = 0; k < ps.channel_count; ++k) ps.set_pure(k, state[k], work.state);
  if (next != nullptr) {
    std::memset(work.next, 0, sizeof(double) * ps.dims);
    for (std::uint32_t k = 0; k < ps.channel_count; ++k) ps.set_pure(k, next[k], work.next);
  }
  Prediction out;
  double best_value = -1.0;
  const Ltm& ltm = *m.ltm;
  for (std::uint32_t i = 0; i < ltm.size(); ++i) {
    const Item it = ltm.at(i);
    if (it.motivation) continue;
    if (as.distance(it.a_span, it.a, work.action) > it.radius_a) continue;
    // Already perceived: no prediction of a change.
    if (ps.distance(it.p_span, it.p, work.state) <= it.radius_p) continue;
    out.made = true;
    if (next != nullptr && ps.distance(it.p_span, it.p, work.next) <= it.radius_p) out.met = true;
    const double v = Ltm::value(it);
    if (v > best_value) {
      best_value = v;
      out.best = static_cast<std::int32_t>(i);
    }
  }
  return out;
}

void act_step(const ActModel& m, const ActState& s, const Label* perception, const ActWork& work,
              bool redecide, const ExpectationCounts* counts) {
  const std::uint32_t np = m.perceptions->channel_count;
  const bool same_state = s.has_decision && std::memcmp(perception, s.state, np) == 0;
  if (!redecide && same_state) {
    if (s.outcome != COIL_OUTCOME_HANDED_BACK) s.outcome = COIL_OUTCOME_REPEATED;
    return;
  }
  // The last decision's prediction, checked against the new state: a
  // surprise when it predicted something and this is none of it.
  s.surprise = 0;
  if (s.has_decision && !same_state) {
    const Prediction last = predict(m, s.state, s.actions, perception, work);
    if (last.made) {
      s.surprise = last.met ? 0 : 1;
      if (counts != nullptr) {
        ++*counts->predictions;
        *counts->surprises += static_cast<std::uint64_t>(s.surprise);
      }
    }
  }
  Label actions[COIL_MAX_CHANNELS];
  Selection sel;
  sel.actions = actions;
  Decided d = decide(m, perception, s.has_decision ? s.actions : nullptr, &s.rng, work, &sel);
  std::memcpy(s.state, perception, np);
  std::memcpy(s.actions, actions, m.actions->channel_count);
  s.outcome = outcome_of(d);
  s.confidence = sel.confidence;
  s.tree_leaf = sel.tree_leaf;
  // Not sure enough: the host acts (docs/API.md "Handing back").  A
  // no-match decision has confidence 0, so it is always handed back.
  if (m.handback_below > 0.0 && sel.confidence < m.handback_below)
    s.outcome = COIL_OUTCOME_HANDED_BACK;
  // What this decision's action is expected to lead to.
  const Prediction next = predict(m, perception, actions, nullptr, work);
  s.expected_item_id = next.best >= 0 ? m.ltm->at(static_cast<std::uint32_t>(next.best)).id
                                      : static_cast<std::uint32_t>(COIL_NO_ITEM);
  if (sel.item >= 0) {
    Item it = m.ltm->at(static_cast<std::uint32_t>(sel.item));
    s.item_id = it.id;
    s.item_kind = it.motivation ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
    s.mi = it.mi;
  } else {
    s.item_id = COIL_NO_ITEM;
    s.item_kind = COIL_ITEM_NONE;
    s.mi = 0.0;
  }
  s.has_decision = true;
}

void refresh_expectation(const ActModel& m, const ActState& s, const ActWork& work) {
  if (!s.has_decision) return;
  const Prediction next = predict(m, s.state, s.actions, nullptr, work);
  s.expected_item_id = next.best >= 0 ? m.ltm->at(static_cast<std::uint32_t>(next.best)).id
                                      : static_cast<std::uint32_t>(COIL_NO_ITEM);
}

namespace {

// The tree's leaf into a decision whose struct_size covers the fields.
void write_tree_leaf(const CandidateTree::Leaf& leaf, coil_decision* out) {
  if (out->struct_size < offsetof(coil_decision, tree_leaf) + sizeof(std::uint32_t)) return;
  out->tree_leaf_cases = leaf.cases;
  out->tree_leaf_agreeing = leaf.agreeing;
  out->tree_leaf = leaf.number;
}

}  // namespace

void write_last_decision(const ActModel& m, const ActState& s, coil_decision* out) {
  const SideSpace& as = *m.actions;
  out->outcome = s.outcome;
  out->item_id = s.item_id;
  out->item_kind = s.item_kind;
  out->mutual_information = s.mi;
  if (out->struct_size >= offsetof(coil_decision, confidence) + sizeof(double))
    out->confidence = s.confidence;
  if (out->struct_size >= offsetof(coil_decision, surprise) + sizeof(std::int32_t)) {
    out->expected_item_id = s.expected_item_id;
    out->surprise = s.surprise;
  }
  write_tree_leaf(s.tree_leaf, out);
  out->action_count = as.channel_count;
  if (out->actions)
    for (std::uint32_t k = 0; k < as.channel_count; ++k)
      out->actions[k] = as.slots[k].labels[s.actions[k]];
}

void write_selection(const ActModel& m, std::int32_t outcome, const Selection& sel,
                     coil_decision* out) {
  const SideSpace& as = *m.actions;
  out->outcome = outcome;
  out->item_id = COIL_NO_ITEM;
  out->item_kind = COIL_ITEM_NONE;
  out->mutual_information = 0.0;
  if (sel.item >= 0) {
    Item it = m.ltm->at(static_cast<std::uint32_t>(sel.item));
    out->item_id = it.id;
    out->item_kind = it.motivation ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
    out->mutual_information = it.mi;
  }
  if (out->struct_size >= offsetof(coil_decision, confidence) + sizeof(double))
    out->confidence = sel.confidence;  // 0 when no item decided (select_action)
  if (out->struct_size >= offsetof(coil_decision, surprise) + sizeof(std::int32_t)) {
    out->expected_item_id = COIL_NO_ITEM;  // a query has no consequence to predict
    out->surprise = 0;
  }
  write_tree_leaf(sel.tree_leaf, out);
  out->action_count = as.channel_count;
  if (out->actions == nullptr) return;
  for (std::uint32_t k = 0; k < as.channel_count; ++k)
    out->actions[k] = sel.actions ? as.slots[k].labels[sel.actions[k]]
                                  : as.slots[k].labels[as.slots[k].rest_index];
}

std::uint64_t query_stream(std::uint64_t seed, const Label* perception, std::uint32_t count) {
  std::uint64_t rng = seed;
  for (std::uint32_t k = 0; k < count; ++k) rng = splitmix64(rng) ^ perception[k];
  return rng;
}

}  // namespace coil
