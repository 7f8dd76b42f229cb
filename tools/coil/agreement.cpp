#include "agreement.hpp"

#include <fmt/format.h>

#include "errors.hpp"
#include "policy.hpp"
#include "text_table.hpp"

namespace coil_tool {

namespace {

std::string actions_text(const Model& model, const std::vector<double>& actions) {
  std::string s;
  for (std::size_t k = 0; k < actions.size(); ++k)
    s += (k ? " " : "") + assignment_text(model.action(k), actions[k]);
  return s;
}

std::string percent(std::uint64_t part, std::uint64_t whole) {
  return whole ? fmt::format("{:.1f}%",
                             100.0 * static_cast<double>(part) / static_cast<double>(whole))
               : "-";
}

// The key that orders states as coil_policy_get orders its rows: label
// indices, the last perception channel fastest.
std::vector<int> order_key(const Model& model, const std::vector<double>& state) {
  std::vector<int> key;
  for (std::size_t k = 0; k < state.size(); ++k)
    key.push_back(model.perception(k).find_label(state[k]));
  return key;
}

}  // namespace

Agreement measure_agreement(const Model& model, const DemoTicks& demo) {
  const coil_t* coil = model.coil.get();
  std::map<std::vector<int>, StateAgreement> by_state;
  std::map<std::vector<int>, std::map<std::vector<double>, std::uint64_t>> expert_actions;
  Agreement out;
  for (std::size_t t = 0; t < demo.times.size(); ++t) {
    std::vector<double> state, expert;
    for (std::uint32_t p : model.perceptions) state.push_back(demo.values[t][p]);
    for (std::uint32_t a : model.actions) expert.push_back(demo.values[t][a]);
    const std::vector<int> key = order_key(model, state);
    auto it = by_state.find(key);
    if (it == by_state.end()) {
      StateAgreement s;
      s.state = state;
      s.imitator.assign(model.actions.size(), 0.0);
      coil_decision d{};
      d.struct_size = sizeof d;
      d.actions = s.imitator.data();
      d.actions_capacity = static_cast<std::uint32_t>(s.imitator.size());
      coil_status st = coil_query(coil, state.data(), static_cast<std::uint32_t>(state.size()), &d);
      if (st != COIL_OK) fail_with(st, coil, demo.path);
      s.outcome = d.outcome;
      s.item_id = d.item_id;
      it = by_state.emplace(key, std::move(s)).first;
    }
    StateAgreement& s = it->second;
    ++s.ticks;
    ++out.ticks;
    if (expert == s.imitator) {
      ++s.agreed;
      ++out.agreed;
    }
    ++expert_actions[key][expert];
  }
  for (auto& [key, s] : by_state) {
    for (const auto& [action, n] : expert_actions[key]) {
      if (n > s.expert_ticks) {
        s.expert_ticks = n;
        s.expert = action;
      }
    }
    out.states.push_back(s);
  }
  return out;
}

std::string agreement_table(const Model& model, const Agreement& a) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head;
  for (std::size_t k = 0; k < model.perceptions.size(); ++k)
    head.push_back(model.perception(k).name);
  for (const char* h : {"ticks", "agree", "agreement", "imitator decides", "expert mostly does"})
    head.emplace_back(h);
  cells.push_back(head);
  for (const StateAgreement& s : a.states) {
    std::vector<std::string> line;
    for (std::size_t k = 0; k < s.state.size(); ++k)
      line.push_back(model.perception(k).value_text(s.state[k]));
    line.push_back(std::to_string(s.ticks));
    line.push_back(std::to_string(s.agreed));
    line.push_back(percent(s.agreed, s.ticks));
    line.push_back(actions_text(model, s.imitator) + " (" + outcome_name(s.outcome) +
                   (s.item_id ? ", item " + std::to_string(s.item_id) : std::string()) + ")");
    line.push_back(actions_text(model, s.expert) + " (" + percent(s.expert_ticks, s.ticks) + ")");
    cells.push_back(line);
  }
  std::vector<std::string> total = {"overall"};
  for (std::size_t k = 1; k < model.perceptions.size(); ++k) total.emplace_back("");
  total.push_back(std::to_string(a.ticks));
  total.push_back(std::to_string(a.agreed));
  total.push_back(percent(a.agreed, a.ticks));
  cells.push_back(total);
  return text_table(cells);
}

void agreement_json(JsonWriter& j, const Model& model, const Agreement& a) {
  auto assignments = [&](const std::string& key, const std::vector<std::uint32_t>& which,
                         const std::vector<double>& values) {
    j.key(key).begin_object();
    for (std::size_t k = 0; k < values.size(); ++k)
      j.field(model.channels[which[k]].name, values[k]);
    j.end_object();
  };
  j.key("agreement").begin_object();
  j.field("ticks", a.ticks);
  j.field("agreed", a.agreed);
  j.field("share", a.ticks ? static_cast<double>(a.agreed) / static_cast<double>(a.ticks) : 0.0);
  j.key("states").begin_array();
  for (const StateAgreement& s : a.states) {
    j.begin_object();
    assignments("state", model.perceptions, s.state);
    j.field("ticks", s.ticks);
    j.field("agreed", s.agreed);
    j.field("share", s.ticks ? static_cast<double>(s.agreed) / static_cast<double>(s.ticks) : 0.0);
    assignments("imitator", model.actions, s.imitator);
    j.field("outcome", outcome_name(s.outcome));
    j.field("item", s.item_id);
    assignments("expert_mostly", model.actions, s.expert);
    j.field("expert_mostly_ticks", s.expert_ticks);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace coil_tool
