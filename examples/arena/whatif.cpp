#include "whatif.hpp"

#include <cmath>
#include <vector>

namespace arena {

const char* rule_name(Rule r) {
  switch (r) {
    case Rule::HighestMI:
      return "libcoil's own rule";
    case Rule::NarrowestCategory:
      return "narrowest P-category first";
    case Rule::MostSupport:
      return "most support first";
    case Rule::WidestSpanNarrowest:
      return "widest span, then narrowest";
    case Rule::SimplestAction:
      return "simplest action, then as above";
    case Rule::NarrowestBySupport:
      return "widest, narrowest, then support";
  }
  return "?";
}

namespace {

double p_distance(const ItemTrace& it, const std::vector<ChannelSpec>& specs,
                  const std::vector<double>& perception) {
  double sum = 0.0;
  int n = 0;
  std::size_t p = 0;
  for (std::size_t c = 0; c < specs.size(); ++c) {
    if (specs[c].kind != COIL_KIND_PERCEPTION) continue;
    const double s = perception[p++];
    if (!(it.info.p_span >> c & 1u)) continue;
    const double m = it.prototype[c];
    const double d = specs[c].scale == COIL_SCALE_NOMINAL ? (s == m ? 0.0 : 1.0) : std::fabs(s - m);
    sum += specs[c].weight * d;
    ++n;
  }
  return n == 0 ? 0.0 : sum / n;
}

std::vector<double> action_of(const ItemTrace& it, const std::vector<ChannelSpec>& specs) {
  std::vector<double> out;
  for (std::size_t c = 0; c < specs.size(); ++c) {
    const ChannelSpec& s = specs[c];
    if (s.kind != COIL_KIND_ACTION) continue;
    if (!(it.info.a_span >> c & 1u)) {
      out.push_back(s.rest);
      continue;
    }
    // The declared label nearest the prototype's mean; ties go to the rest.
    double best = s.rest, best_d = std::fabs(it.prototype[c] - s.rest);
    for (double l : s.labels) {
      double d = std::fabs(it.prototype[c] - l);
      if (d < best_d - 1e-12) {
        best = l;
        best_d = d;
      }
    }
    out.push_back(best);
  }
  return out;
}

int span_size(std::uint64_t s) {
  int n = 0;
  for (; s; s &= s - 1) ++n;
  return n;
}

bool above(const ItemTrace& a, const ItemTrace& b, Rule rule, int conflict) {
  if (rule == Rule::HighestMI && conflict != COIL_CONFLICT_HIGHEST_MI) {
    int sa = span_size(a.info.p_span), sb = span_size(b.info.p_span);
    if (sa != sb) return sa > sb;
    if (conflict == COIL_CONFLICT_NARROWEST && a.info.radius_p != b.info.radius_p) {
      return a.info.radius_p < b.info.radius_p;
    }
  }
  if (rule == Rule::SimplestAction) {
    int aa = span_size(a.info.a_span), ab = span_size(b.info.a_span);
    if (aa != ab) return aa < ab;
  }
  if (rule == Rule::WidestSpanNarrowest || rule == Rule::SimplestAction ||
      rule == Rule::NarrowestBySupport) {
    int sa = span_size(a.info.p_span), sb = span_size(b.info.p_span);
    if (sa != sb) return sa > sb;
    if (a.info.radius_p != b.info.radius_p) return a.info.radius_p < b.info.radius_p;
  }
  if (rule == Rule::NarrowestCategory && a.info.radius_p != b.info.radius_p) {
    return a.info.radius_p < b.info.radius_p;
  }
  if ((rule == Rule::MostSupport || rule == Rule::NarrowestBySupport) &&
      a.info.support != b.info.support) {
    return a.info.support > b.info.support;
  }
  if (a.info.mutual_information != b.info.mutual_information) {
    return a.info.mutual_information > b.info.mutual_information;
  }
  int sa = span_size(a.info.p_span), sb = span_size(b.info.p_span);
  if (sa != sb) return sa > sb;
  return a.info.id < b.info.id;
}

}  // namespace

StateDecision reselect(const std::vector<ItemTrace>& items, const std::vector<ChannelSpec>& specs,
                       const std::vector<double>& perception, Rule rule, bool fallback,
                       int conflict_rule) {
  StateDecision d;
  for (int pass = 0; pass < 2; ++pass) {
    const int kind = pass == 0 ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
    if (pass == 1 && !fallback) break;
    const ItemTrace* best = nullptr;
    for (const ItemTrace& it : items) {
      if (it.info.kind != kind) continue;
      if (p_distance(it, specs, perception) > it.info.radius_p + 1e-12) continue;
      if (!best || above(it, *best, rule, conflict_rule)) best = &it;
    }
    if (!best) continue;
    d.best.decided = true;
    d.best.actions = action_of(*best, specs);
    // The runner-up: the best matching item proposing another action; a tie
    // when it ranks equal on the rule's keys and on I.
    const ItemTrace* second = nullptr;
    for (const ItemTrace& it : items) {
      if (it.info.kind != kind) continue;
      if (p_distance(it, specs, perception) > it.info.radius_p + 1e-12) continue;
      if (action_of(it, specs) == d.best.actions) continue;
      if (!second || above(it, *second, rule, conflict_rule)) second = &it;
    }
    if (second &&
        std::fabs(second->info.mutual_information - best->info.mutual_information) <=
            1e-9 * std::fmax(1.0, std::fabs(best->info.mutual_information)) &&
        (rule == Rule::HighestMI ||
         ((rule == Rule::NarrowestCategory || rule == Rule::WidestSpanNarrowest ||
           rule == Rule::SimplestAction) &&
          second->info.radius_p == best->info.radius_p) ||
         ((rule == Rule::MostSupport || rule == Rule::NarrowestBySupport) &&
          second->info.support == best->info.support &&
          (rule == Rule::MostSupport || second->info.radius_p == best->info.radius_p)))) {
      d.tie = true;
      d.runner_up.decided = true;
      d.runner_up.actions = action_of(*second, specs);
    }
    break;
  }
  return d;
}

}  // namespace arena
