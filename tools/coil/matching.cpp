#include "matching.hpp"

#include <algorithm>
#include <cmath>

namespace coil_tool {

namespace {

// One channel as a side's metric space sees it (docs/DESIGN.md "Metrics").
struct Slot {
  std::size_t offset = 0;
  bool nominal = false;
  double weight = 1;
  std::vector<double> positions;  // ordinal: each label's place on [0, 1]
  std::uint32_t rest = 0;
};

std::vector<Slot> side_slots(const ModelSections& m, std::int32_t kind) {
  std::vector<Slot> slots;
  std::size_t offset = 0;
  for (const SchemaChannel& ch : m.channels) {
    if (ch.kind != kind) continue;
    Slot s;
    s.offset = offset;
    s.nominal = ch.scale == COIL_SCALE_NOMINAL;
    s.weight = ch.weight;
    double lo = ch.labels[0], hi = ch.labels[0];
    for (std::size_t l = 0; l < ch.labels.size(); ++l) {
      lo = std::min(lo, ch.labels[l]);
      hi = std::max(hi, ch.labels[l]);
      if (ch.labels[l] == ch.rest) s.rest = static_cast<std::uint32_t>(l);
    }
    // As src/model/channels.cpp: (label - lowest) / range, in halves when
    // the range overflows.
    const double half = hi / 2.0 - lo / 2.0;
    for (double label : ch.labels) {
      double at = 0.0;
      if (ch.labels.size() > 1) {
        const double span = hi - lo;
        at = std::isfinite(span) && span > 0.0 ? (label - lo) / span
             : half > 0.0                      ? (label / 2.0 - lo / 2.0) / half
                                               : 0.0;
        at = std::clamp(at, 0.0, 1.0);
      }
      s.positions.push_back(at);
    }
    offset += s.nominal ? ch.labels.size() : 1;
    slots.push_back(std::move(s));
  }
  return slots;
}

double distance(const std::vector<Slot>& slots, std::uint64_t span, const std::vector<double>& x,
                const std::vector<double>& y) {
  double sum = 0;
  int n = 0;
  for (std::size_t c = 0; c < slots.size(); ++c) {
    if (!((span >> c) & 1)) continue;
    const Slot& s = slots[c];
    double d = 0;
    if (s.nominal) {
      for (std::size_t l = 0; l < s.positions.size(); ++l)
        d += std::fabs(x[s.offset + l] - y[s.offset + l]);
      d *= 0.5;
    } else {
      d = std::fabs(x[s.offset] - y[s.offset]);
    }
    sum += s.weight * d;
    ++n;
  }
  return n == 0 ? 0.0 : sum / n;
}

// The declared label nearest a prototype: ordinal, the nearest position;
// nominal, the largest fraction; ties to the rest label, then the first.
std::uint32_t nearest_label(const Slot& s, const std::vector<double>& x) {
  std::uint32_t best = s.rest;
  if (!s.nominal) {
    double best_d = std::fabs(x[s.offset] - s.positions[best]);
    for (std::uint32_t i = 0; i < s.positions.size(); ++i) {
      const double d = std::fabs(x[s.offset] - s.positions[i]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
  } else {
    double best_f = x[s.offset + best];
    for (std::uint32_t i = 0; i < s.positions.size(); ++i) {
      if (x[s.offset + i] > best_f) {
        best_f = x[s.offset + i];
        best = i;
      }
    }
  }
  return best;
}

int popcount(std::uint64_t x) {
  int n = 0;
  for (; x; x &= x - 1) ++n;
  return n;
}

}  // namespace

Matching match_state(const ModelSections& m, const std::vector<double>& state) {
  const std::vector<Slot> a_slots = side_slots(m, COIL_KIND_ACTION);
  const std::vector<Slot> p_slots = side_slots(m, COIL_KIND_PERCEPTION);
  // The state as P-space coordinates (pure labels).
  std::vector<double> coords;
  std::size_t k = 0;
  for (const SchemaChannel& ch : m.channels) {
    if (ch.kind != COIL_KIND_PERCEPTION) continue;
    const Slot& s = p_slots[k];
    std::size_t label = 0;
    while (label < ch.labels.size() && ch.labels[label] != state[k]) ++label;
    if (s.nominal) {
      for (std::size_t l = 0; l < ch.labels.size(); ++l) coords.push_back(l == label ? 1.0 : 0.0);
    } else {
      coords.push_back(label < s.positions.size() ? s.positions[label] : 0.0);
    }
    ++k;
  }
  // The state's label index per perception channel, and where each
  // (action channel, perception channel) pair's withheld cells start
  // (src/relevance/relevance.cpp's layout: pair by pair, a's labels times
  // c's).
  std::vector<std::uint32_t> labels;
  std::vector<std::size_t> label_count_p, label_count_a;
  for (const SchemaChannel& ch : m.channels) {
    if (ch.kind == COIL_KIND_ACTION) {
      label_count_a.push_back(ch.labels.size());
      continue;
    }
    std::uint32_t label = 0;
    while (label < ch.labels.size() && ch.labels[label] != state[labels.size()]) ++label;
    labels.push_back(label);
    label_count_p.push_back(ch.labels.size());
  }
  std::vector<std::size_t> pair_offset;
  std::size_t cells = 0;
  for (std::size_t la : label_count_a)
    for (std::size_t lc : label_count_p) {
      pair_offset.push_back(cells);
      cells += la * lc;
    }
  const bool has_withheld = m.withheld.size() == cells * (1 + std::size_t(m.strata));
  auto withheld = [&](const std::vector<std::uint32_t>& action) {
    if (!has_withheld) return false;
    const std::int32_t s = m.anchor >= 0 ? std::int32_t(labels[std::size_t(m.anchor)]) : -1;
    for (std::size_t a = 0; a < action.size(); ++a) {
      if (action[a] == a_slots[a].rest) continue;
      for (std::size_t c = 0; c < labels.size(); ++c) {
        if (!((m.relevant >> c) & 1) || labels[c] >= label_count_p[c]) continue;
        const std::size_t cell =
            pair_offset[a * labels.size() + c] + action[a] * label_count_p[c] + labels[c];
        if (m.withheld[cell]) return true;
        if (s >= 0 && std::int32_t(c) != m.anchor && std::uint32_t(s) < m.strata &&
            m.withheld[cells + cell * m.strata + std::size_t(s)])
          return true;
      }
    }
    return false;
  };
  Matching out;
  for (std::size_t i = 0; i < m.items.size(); ++i) {
    const StoredItem& it = m.items[i];
    if ((it.p_span & ~m.relevant) != 0) {
      out.irrelevant.push_back(i);
      continue;
    }
    const double d = distance(p_slots, it.p_span, it.p, coords);
    if (d > it.radius_p) continue;
    MatchedItem mi;
    mi.stored = i;
    mi.distance = d;
    for (std::size_t c = 0; c < a_slots.size(); ++c)
      mi.action.push_back((it.a_span >> c) & 1 ? nearest_label(a_slots[c], it.a) : a_slots[c].rest);
    if (withheld(mi.action)) {
      out.withheld.push_back(i);
      continue;
    }
    out.ranked[it.motivation ? 0 : 1].push_back(std::move(mi));
  }
  const int rule = m.config.conflict_rule;
  for (auto& list : out.ranked) {
    for (MatchedItem& x : list) {
      x.votes = 0;
      for (const MatchedItem& y : list) x.votes += x.action == y.action;
    }
    std::stable_sort(list.begin(), list.end(), [&](const MatchedItem& x, const MatchedItem& y) {
      const StoredItem &a = m.items[x.stored], &b = m.items[y.stored];
      const int sa = popcount(a.p_span), sb = popcount(b.p_span);
      if (rule != COIL_CONFLICT_HIGHEST_MI && sa != sb) return sa > sb;
      if (rule == COIL_CONFLICT_NARROWEST && a.radius_p != b.radius_p)
        return a.radius_p < b.radius_p;
      if (a.mutual_information != b.mutual_information)
        return a.mutual_information > b.mutual_information;
      if (x.votes != y.votes) return x.votes > y.votes;
      if (sa != sb) return sa > sb;
      return x.stored < y.stored;  // the older item
    });
  }
  if (!out.ranked[0].empty()) {
    out.deciding_kind = 0;
    // The best Expectation item whose P-span strictly contains the
    // winner's refines it (src/behaviour/select.cpp).
    const std::uint64_t w = m.items[out.ranked[0][0].stored].p_span;
    for (std::size_t r = 0; m.config.expectation_fallback && r < out.ranked[1].size(); ++r) {
      const std::uint64_t span = m.items[out.ranked[1][r].stored].p_span;
      if ((span & w) != w || span == w) continue;
      out.deciding_kind = 1;
      out.deciding_rank = r;
      out.refined = true;
      break;
    }
  } else if (!out.ranked[1].empty() && m.config.expectation_fallback) {
    out.deciding_kind = 1;
  }
  return out;
}

}  // namespace coil_tool
