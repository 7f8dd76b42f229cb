#include "timeline.hpp"

#include <cmath>
#include <set>

#include "errors.hpp"
#include "matching.hpp"

namespace coil_tool {

namespace {

struct AEvent {
  std::size_t first = 0, last = 0;  // ticks [first, last) off rest
  double start = 0, end = 0;
  bool cut = false;
};

double tick_end(const DemoTicks& d, std::size_t k) {
  if (k + 1 < d.times.size()) return d.times[k + 1];
  const double dt = d.times.size() >= 2 ? d.times[k] - d.times[k - 1] : 0.1;
  return d.times[k] + (dt > 0 ? dt : 0.1);
}

std::vector<AEvent> a_events(const Model& model, const ModelSections& sections,
                             const DemoTicks& demo) {
  std::vector<double> rest;
  for (std::uint32_t i : model.actions) rest.push_back(sections.channels[i].rest);
  const double limit = sections.config.max_a_event_seconds;
  std::vector<AEvent> out;
  bool open = false;
  AEvent e;
  for (std::size_t k = 0; k < demo.times.size(); ++k) {
    bool active = false;
    for (std::size_t a = 0; a < model.actions.size(); ++a)
      active = active || demo.values[k][model.actions[a]] != rest[a];
    if (open && (!active || (limit > 0 && demo.times[k] - e.start >= limit))) {
      e.last = k;
      e.end = demo.times[k];
      e.cut = active;
      out.push_back(e);
      open = false;
    }
    if (active && !open) {
      open = true;
      e = AEvent{};
      e.first = k;
      e.start = demo.times[k];
    }
  }
  if (open) {
    e.last = demo.times.size();
    e.end = tick_end(demo, demo.times.size() - 1);
    out.push_back(e);
  }
  return out;
}

}  // namespace

void check_same_channels(const Model& model, const DemoTicks& demo) {
  bool same = demo.channels.size() == model.channels.size();
  for (std::size_t i = 0; same && i < model.channels.size(); ++i)
    same = demo.channels[i].name == model.channels[i].name;
  if (!same) {
    std::string m, d;
    for (const ChannelInfo& c : model.channels) m += (m.empty() ? "" : ", ") + c.name;
    for (const DemoChannel& c : demo.channels) d += (d.empty() ? "" : ", ") + c.name;
    throw ToolError(kExitUsage,
                    demo.path + ": its channels (" + d + ") are not the model's (" + m + ")");
  }
}

void timeline_json(JsonWriter& j, const Model& model, const ModelSections& sections,
                   const DemoTicks& demo) {
  check_same_channels(model, demo);
  j.key("timeline").begin_object();
  const std::size_t n = demo.times.size();
  j.field("ticks", static_cast<std::uint64_t>(n));
  j.field("start", n ? demo.times.front() : 0.0);
  j.field("end", n ? tick_end(demo, n - 1) : 0.0);
  j.field("note",
          "Channels as lanes over time, one colour per label. The A-events are derived by the coil "
          "tool from the recorded ticks (an action channel off its rest label; cut at "
          "max_a_event_seconds). libcoil does not record which A-event fed which item, so each "
          "A-event lists the items made at the step that closed it (their created_at is that "
          "step's time; later merges into an item are not shown) and the items it is consistent "
          "with: their P-category holds a state of the event and they propose the action the "
          "expert took in it.");
  j.key("lanes").begin_array();
  for (const ChannelInfo& c : model.channels) {
    j.begin_object();
    j.field("channel", c.name);
    // The rest (or initial) label: drawn neutral, so activity stands out.
    j.field("rest",
            static_cast<std::int64_t>(std::max(0, c.find_label(sections.channels[c.index].rest))));
    j.key("runs").begin_array();
    std::size_t from = 0;
    for (std::size_t k = 1; k <= n; ++k) {
      if (k < n && demo.values[k][c.index] == demo.values[from][c.index]) continue;
      j.begin_array();
      j.value(demo.times[from]);
      j.value(k < n ? demo.times[k] : tick_end(demo, n - 1));
      j.value(static_cast<std::int64_t>(std::max(0, c.find_label(demo.values[from][c.index]))));
      j.end_array();
      from = k;
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("a_events").begin_array();
  for (const AEvent& e : a_events(model, sections, demo)) {
    j.begin_object();
    j.field("start", e.start);
    j.field("end", e.end);
    j.key("cut").boolean(e.cut);
    j.key("made").begin_array();
    for (const StoredItem& it : sections.items) {
      if (std::fabs(it.created_at - e.end) <= 1e-9 * std::max(1.0, std::fabs(e.end)))
        j.value(it.id);
    }
    j.end_array();
    // Consistent items: by perceptual state seen in the event, once each.
    std::set<std::uint32_t> consistent;
    std::set<std::vector<double>> seen;
    for (std::size_t k = e.first; k < e.last; ++k) {
      std::vector<double> state, action;
      for (std::uint32_t p : model.perceptions) state.push_back(demo.values[k][p]);
      for (std::uint32_t a : model.actions) action.push_back(demo.values[k][a]);
      std::vector<double> key = state;
      key.insert(key.end(), action.begin(), action.end());
      if (!seen.insert(key).second) continue;
      const Matching m = match_state(sections, state);
      for (const auto& list : m.ranked) {
        for (const MatchedItem& mi : list) {
          bool same = true;
          for (std::size_t a = 0; a < action.size(); ++a)
            same = same && model.action(a).labels[mi.action[a]] == action[a];
          if (same) consistent.insert(sections.items[mi.stored].id);
        }
      }
    }
    j.key("consistent").begin_array();
    for (std::uint32_t id : consistent) j.value(id);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace coil_tool
