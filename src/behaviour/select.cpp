#include "behaviour/select.hpp"

#include <cstring>

#include "coil/coil.h"

namespace coil {

void item_action(const SideSpace& a_space, const Item& item, Label* out) {
  for (std::uint32_t k = 0; k < a_space.channel_count; ++k) {
    bool spanned = (item.a_span >> k) & 1;
    out[k] = static_cast<Label>(spanned ? a_space.nearest_label(k, item.a)
                                        : a_space.slots[k].rest_index);
  }
}

double item_evidence(const Item& item) {
  const double i = item.mi < 0.0 ? 0.0 : item.mi > 1.0 ? 1.0 : item.mi;
  return double(item.support) * i;
}

void item_actions(const Ltm& ltm, const SideSpace& a_space, Label* out) {
  for (std::uint32_t i = 0; i < ltm.size(); ++i)
    item_action(a_space, ltm.at(i), out + std::size_t(i) * a_space.channel_count);
}

std::size_t select_scratch_bytes(std::uint32_t ltm_capacity, std::uint32_t action_channels) {
  // Kept at the bound of the first version (which also held two index
  // arrays), so an instance's block is as large as it was.
  return std::size_t(ltm_capacity) * (2 * sizeof(std::uint32_t) + action_channels) + 3 * 64;
}

namespace {

// The matching items of one pass: a bitset over LTM positions.
struct Matched {
  const std::uint64_t* bits;
  std::uint32_t size;  // LTM items

  bool has(std::uint32_t i) const { return (bits[i >> 6] >> (i & 63)) & 1; }
  // The first matching position at or after i, or size.
  std::uint32_t next(std::uint32_t i) const {
    while (i < size && !has(i)) ++i;
    return i;
  }
};

struct Ranked {
  const Ltm* ltm;
  const Label* actions;  // item_actions() rows
  std::uint32_t na;
  Matched matched;
  int rule;

  const Label* action(std::uint32_t i) const { return actions + std::size_t(i) * na; }
  bool same_action(std::uint32_t x, std::uint32_t y) const {
    return std::memcmp(action(x), action(y), na) == 0;
  }
  // The matching items proposing x's action (x among them).  Counted only
  // when a comparison gets this far, which is rare.
  std::uint32_t votes(std::uint32_t x) const {
    std::uint32_t n = 0;
    for (std::uint32_t y = matched.next(0); y < matched.size; y = matched.next(y + 1))
      n += same_action(x, y);
    return n;
  }

  // True when matching item x ranks above matching item y (LTM positions).
  bool above(std::uint32_t x, std::uint32_t y) const {
    Item a = ltm->at(x), b = ltm->at(y);
    int sa = span_size(a.p_span), sb = span_size(b.p_span);
    if (rule != COIL_CONFLICT_HIGHEST_MI && sa != sb) return sa > sb;
    if (rule == COIL_CONFLICT_NARROWEST && a.radius_p != b.radius_p) return a.radius_p < b.radius_p;
    if (a.mi != b.mi) return a.mi > b.mi;
    const std::uint32_t vx = votes(x), vy = votes(y);
    if (vx != vy) return vx > vy;
    if (sa != sb) return sa > sb;
    return x < y;  // the older item
  }
};

}  // namespace

std::uint64_t withheld_channels(const WithheldTable& table, const SideSpace& a_space,
                                const SideSpace& p_space, Span consulted, const Label* perception,
                                const Label* action) {
  if (table.cells == nullptr || perception == nullptr) return 0;
  const std::int32_t anchor_label = table.anchor >= 0 ? std::int32_t(perception[table.anchor]) : -1;
  std::uint64_t out = 0;
  for (std::uint32_t a = 0; a < a_space.channel_count; ++a) {
    if (action[a] == a_space.slots[a].rest_index) continue;
    for (Span u = consulted; u != 0; u &= u - 1) {
      const std::uint32_t c = static_cast<std::uint32_t>(__builtin_ctzll(u));
      if (table.withholds(a, action[a], c, p_space.slots[c].label_count, perception[c],
                          anchor_label)) {
        out |= std::uint64_t(1) << a;
        break;
      }
    }
  }
  return out;
}

void select_action(const Ltm& ltm, const SideSpace& a_space, const SideSpace& p_space,
                   const double* state, const Label* perception, const SelectParams& params,
                   const Label* actions, std::uint64_t* matched, Selection* out) {
  const std::uint32_t na = a_space.channel_count;
  const std::uint32_t n = ltm.size();
  out->item = out->runner_up = -1;
  out->confidence = 0.0;
  for (std::uint32_t k = 0; k < na; ++k) {
    out->actions[k] = static_cast<Label>(a_space.slots[k].rest_index);
    if (out->runner_up_actions) out->runner_up_actions[k] = out->actions[k];
  }
  // True when the expert withholds item i's action in this state: some
  // action channel it moves is withheld at the label of a channel decisions
  // use, marginally or within the anchor's label.
  const Span consulted = params.relevant & p_space.full_span();
  auto withheld = [&](std::uint32_t i) {
    return withheld_channels(params.withheld, a_space, p_space, consulted, perception,
                             actions + std::size_t(i) * na) != 0;
  };
  // Marks the items of one kind whose P-category holds the state (and,
  // when `within` is not 0, whose P-span strictly contains it) and whose
  // action is not withheld there; true if any.
  auto gather = [&](bool motivation, Span within) {
    std::memset(matched, 0, matched_words(n) * sizeof(std::uint64_t));
    bool any = false;
    for (std::uint32_t i = 0; i < n; ++i) {
      Item it = ltm.at(i);
      if (it.motivation != motivation) continue;
      if ((it.p_span & ~params.relevant) != 0) continue;
      if (within != 0 && ((it.p_span & within) != within || it.p_span == within)) continue;
      if (p_space.distance(it.p_span, it.p, state) > it.radius_p) continue;
      if (withheld(i)) continue;
      matched[i >> 6] |= std::uint64_t(1) << (i & 63);
      any = true;
    }
    return any;
  };
  const Ranked rank{&ltm, actions, na, Matched{matched, n}, params.conflict_rule};
  const Matched& m = rank.matched;
  // The same scans, in LTM order, as over a list of the matching items.
  auto best_of = [&]() {
    std::uint32_t best = m.next(0);
    for (std::uint32_t x = m.next(best + 1); x < n; x = m.next(x + 1))
      if (rank.above(x, best)) best = x;
    return best;
  };
  auto runner_up_of = [&](std::uint32_t best) {
    std::int32_t second = -1;
    for (std::uint32_t x = m.next(0); x < n; x = m.next(x + 1)) {
      if (rank.same_action(x, best)) continue;
      if (second < 0 || rank.above(x, static_cast<std::uint32_t>(second)))
        second = static_cast<std::int32_t>(x);
    }
    return second;
  };

  // The evidence for and against the choice among the items of the pass
  // that made it (and the Motivation winner a refinement overrode).
  auto confidence_of = [&](std::uint32_t chosen, std::int32_t overridden) {
    double agreeing = 0.0, all = 0.0;
    for (std::uint32_t x = m.next(0); x < n; x = m.next(x + 1)) {
      const double w = item_evidence(ltm.at(x));
      all += w;
      if (rank.same_action(x, chosen)) agreeing += w;
    }
    if (overridden >= 0) {
      const double w = item_evidence(ltm.at(static_cast<std::uint32_t>(overridden)));
      all += w;
      if (rank.same_action(static_cast<std::uint32_t>(overridden), chosen)) agreeing += w;
    }
    return evidence_confidence(agreeing, all);
  };

  std::int32_t best = -1, second = -1;
  double confidence = 0.0;
  if (gather(true, 0)) {
    std::uint32_t winner = best_of();
    second = runner_up_of(winner);
    best = static_cast<std::int32_t>(winner);
    confidence = confidence_of(winner, -1);
    // An Expectation item whose span strictly contains the winner's refines
    // it: the expert was seen doing its action in a narrower situation than
    // the one the winner generalises over (an enemy to the side: {enemy} ->
    // fire matches, but the expert was turning toward it and holding fire,
    // learned as an Expectation because the turn had begun before the enemy
    // came into view).  DESIGN.md "Generating behaviour".
    if (params.expectation_fallback && gather(false, ltm.at(winner).p_span)) {
      const std::uint32_t refined = best_of();
      second = runner_up_of(refined);
      // The refined winner is the runner-up when no refiner proposes
      // another action.
      if (second < 0 && !rank.same_action(winner, refined))
        second = static_cast<std::int32_t>(winner);
      best = static_cast<std::int32_t>(refined);
      confidence = confidence_of(refined, static_cast<std::int32_t>(winner));
    }
  } else if (params.expectation_fallback && gather(false, 0)) {
    const std::uint32_t winner = best_of();
    second = runner_up_of(winner);
    best = static_cast<std::int32_t>(winner);
    confidence = confidence_of(winner, -1);
  }
  if (best < 0) return;
  out->item = best;
  out->confidence = confidence;
  std::memcpy(out->actions, rank.action(static_cast<std::uint32_t>(best)), na);
  if (second >= 0) {
    out->runner_up = second;
    if (out->runner_up_actions)
      std::memcpy(out->runner_up_actions, rank.action(static_cast<std::uint32_t>(second)), na);
  }
}

void select_action(const Ltm& ltm, const SideSpace& a_space, const SideSpace& p_space,
                   const double* state, const Label* perception, const SelectParams& params,
                   Arena& scratch, Selection* out) {
  const Arena::Mark mark = scratch.mark();
  Label* actions =
      scratch.alloc_array_uninit<Label>(std::size_t(ltm.size()) * a_space.channel_count);
  std::uint64_t* matched = scratch.alloc_array_uninit<std::uint64_t>(matched_words(ltm.size()));
  out->item = out->runner_up = -1;
  if (actions != nullptr && matched != nullptr) {
    item_actions(ltm, a_space, actions);
    select_action(ltm, a_space, p_space, state, perception, params, actions, matched, out);
  }
  scratch.release(mark);
}

}  // namespace coil
