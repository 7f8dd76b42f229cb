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

std::size_t select_scratch_bytes(std::uint32_t ltm_capacity, std::uint32_t action_channels) {
  return std::size_t(ltm_capacity) * (2 * sizeof(std::uint32_t) + action_channels) + 3 * 64;
}

namespace {

struct Ranked {
  const Ltm* ltm;
  const std::uint32_t* index;  // LTM index of each matching item
  const std::uint32_t* votes;
  int rule;

  // True when matching item x ranks above matching item y.
  bool above(std::uint32_t x, std::uint32_t y) const {
    Item a = ltm->at(index[x]), b = ltm->at(index[y]);
    int sa = span_size(a.p_span), sb = span_size(b.p_span);
    if (rule != COIL_CONFLICT_HIGHEST_MI && sa != sb) return sa > sb;
    if (rule == COIL_CONFLICT_NARROWEST && a.radius_p != b.radius_p) return a.radius_p < b.radius_p;
    if (a.mi != b.mi) return a.mi > b.mi;
    if (votes[x] != votes[y]) return votes[x] > votes[y];
    if (sa != sb) return sa > sb;
    return index[x] < index[y];  // the older item
  }
};

}  // namespace

void select_action(const Ltm& ltm, const SideSpace& a_space, const SideSpace& p_space,
                   const double* state, const SelectParams& params, Arena& scratch,
                   Selection* out) {
  const std::uint32_t na = a_space.channel_count;
  out->item = out->runner_up = -1;
  for (std::uint32_t k = 0; k < na; ++k) {
    out->actions[k] = static_cast<Label>(a_space.slots[k].rest_index);
    if (out->runner_up_actions) out->runner_up_actions[k] = out->actions[k];
  }
  Arena::Mark mark = scratch.mark();
  std::uint32_t* index = scratch.alloc_array<std::uint32_t>(ltm.size());
  std::uint32_t* votes = scratch.alloc_array<std::uint32_t>(ltm.size());
  Label* actions = scratch.alloc_array<Label>(std::size_t(ltm.size()) * na);
  // Gathers into index/actions[from..] the items of one kind whose
  // P-category holds the state (and, when `within` is not 0, whose span
  // strictly contains `within`); returns the new count.
  auto gather = [&](bool motivation, Span within, std::uint32_t from) {
    std::uint32_t m = from;
    for (std::uint32_t i = 0; i < ltm.size(); ++i) {
      Item it = ltm.at(i);
      if (it.motivation != motivation) continue;
      if ((it.p_span & ~params.relevant) != 0) continue;
      if (within != 0 && ((it.p_span & within) != within || it.p_span == within)) continue;
      if (p_space.distance(it.p_span, it.p, state) > it.radius_p) continue;
      index[m] = i;
      item_action(a_space, it, actions + std::size_t(m) * na);
      ++m;
    }
    return m;
  };
  auto action_of = [&](std::uint32_t x) { return actions + std::size_t(x) * na; };
  // Votes among [from, to): how many of them propose the same action.
  auto count_votes = [&](std::uint32_t from, std::uint32_t to) {
    for (std::uint32_t x = from; x < to; ++x) {
      votes[x] = 0;
      for (std::uint32_t y = from; y < to; ++y)
        votes[x] += std::memcmp(action_of(x), action_of(y), na) == 0;
    }
  };
  Ranked rank{&ltm, index, votes, params.conflict_rule};
  auto best_of = [&](std::uint32_t from, std::uint32_t to) {
    std::uint32_t best = from;
    for (std::uint32_t x = from + 1; x < to; ++x)
      if (rank.above(x, best)) best = x;
    return best;
  };

  std::uint32_t m = gather(true, 0, 0);
  std::uint32_t best = 0;
  if (m > 0) {
    count_votes(0, m);
    best = best_of(0, m);
    // An Expectation item whose span strictly contains the winner's refines
    // it: the expert was seen doing its action in a narrower situation than
    // the one the winner generalises over (an enemy to the side: {enemy} ->
    // fire matches, but the expert was turning toward it and holding fire,
    // learned as an Expectation because the turn had begun before the enemy
    // came into view).  DESIGN.md "Generating behaviour".
    if (params.expectation_fallback) {
      std::uint32_t e = gather(false, ltm.at(index[best]).p_span, m);
      if (e > m) {
        count_votes(m, e);
        best = best_of(m, e);
        m = e;
      }
    }
  } else if (params.expectation_fallback) {
    m = gather(false, 0, 0);
    if (m > 0) {
      count_votes(0, m);
      best = best_of(0, m);
    }
  }
  if (m > 0) {
    const Label* best_action = action_of(best);
    std::int32_t second = -1;
    for (std::uint32_t x = 0; x < m; ++x) {
      if (std::memcmp(action_of(x), best_action, na) == 0) continue;
      if (second < 0 || rank.above(x, static_cast<std::uint32_t>(second)))
        second = static_cast<std::int32_t>(x);
    }
    out->item = static_cast<std::int32_t>(index[best]);
    std::memcpy(out->actions, best_action, na);
    if (second >= 0) {
      out->runner_up = static_cast<std::int32_t>(index[second]);
      if (out->runner_up_actions) std::memcpy(out->runner_up_actions, action_of(second), na);
    }
  }
  scratch.release(mark);
}

}  // namespace coil
