#include "policy.hpp"

#include <fmt/format.h>

#include "errors.hpp"
#include "text_table.hpp"

namespace coil_tool {

const char* outcome_name(std::int32_t outcome) {
  switch (outcome) {
    case COIL_OUTCOME_NONE:
      return "none";
    case COIL_OUTCOME_MATCHED:
      return "matched";
    case COIL_OUTCOME_REPEATED:
      return "repeated";
    case COIL_OUTCOME_NO_MATCH:
      return "no_match";
    case COIL_OUTCOME_RANDOM:
      return "random";
    case COIL_OUTCOME_HELD:
      return "held";
    case COIL_OUTCOME_HANDED_BACK:
      return "handed_back";
    case COIL_OUTCOME_TREE:
      return "tree";
  }
  return "unknown";
}

std::vector<PolicyRow> compute_policy(const Model& model) {
  coil_policy_table t{};
  t.struct_size = sizeof t;
  coil_status st = coil_policy_get(model.coil.get(), &t);  // a size query
  if (st != COIL_ERR_BUFFER_TOO_SMALL && st != COIL_OK) fail_with(st, model.coil.get(), model.path);
  const std::size_t n = t.row_count, np = model.perceptions.size(), na = model.actions.size();
  std::vector<double> perception(n * np), actions(n * na), mi(n), runner_actions(n * na),
      runner_mi(n);
  std::vector<std::int32_t> outcome(n);
  std::vector<std::uint32_t> item(n), runner_item(n);
  t.row_capacity = t.row_count;
  t.perception = perception.data();
  t.actions = actions.data();
  t.outcome = outcome.data();
  t.item_id = item.data();
  t.mutual_information = mi.data();
  t.runner_up_actions = runner_actions.data();
  t.runner_up_item_id = runner_item.data();
  t.runner_up_mutual_information = runner_mi.data();
  std::vector<double> confidence(n);
  t.confidence = confidence.data();
  st = coil_policy_get(model.coil.get(), &t);
  if (st != COIL_OK) fail_with(st, model.coil.get(), model.path);
  std::vector<PolicyRow> rows(n);
  for (std::size_t r = 0; r < n; ++r) {
    PolicyRow& row = rows[r];
    row.perception.assign(perception.begin() + r * np, perception.begin() + (r + 1) * np);
    row.actions.assign(actions.begin() + r * na, actions.begin() + (r + 1) * na);
    row.outcome = outcome[r];
    row.item_id = item[r];
    row.mutual_information = mi[r];
    row.confidence = confidence[r];
    row.runner_up_actions.assign(runner_actions.begin() + r * na,
                                 runner_actions.begin() + (r + 1) * na);
    row.runner_up_item_id = runner_item[r];
    row.runner_up_mutual_information = runner_mi[r];
  }
  return rows;
}

std::string policy_table(const Model& model, const std::vector<PolicyRow>& rows) {
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head;
  for (std::size_t k = 0; k < model.perceptions.size(); ++k)
    head.push_back(model.perception(k).name);
  head.emplace_back("->");
  for (std::size_t k = 0; k < model.actions.size(); ++k) head.push_back(model.action(k).name);
  for (const char* h : {"outcome", "item", "I", "confidence", "runner-up"}) head.emplace_back(h);
  cells.push_back(head);
  for (const PolicyRow& r : rows) {
    std::vector<std::string> line;
    for (std::size_t k = 0; k < r.perception.size(); ++k)
      line.push_back(model.perception(k).value_text(r.perception[k]));
    line.emplace_back("->");
    for (std::size_t k = 0; k < r.actions.size(); ++k)
      line.push_back(model.action(k).value_text(r.actions[k]));
    line.emplace_back(outcome_name(r.outcome));
    line.push_back(r.item_id ? std::to_string(r.item_id) : "-");
    line.push_back(r.item_id ? fmt::format("{:.2f}", r.mutual_information) : "-");
    line.push_back(r.item_id ? fmt::format("{:.2f}", r.confidence) : "-");
    std::string runner = "-";
    if (r.runner_up_item_id) {
      runner =
          fmt::format("item {} (I={:.2f}):", r.runner_up_item_id, r.runner_up_mutual_information);
      for (std::size_t k = 0; k < r.runner_up_actions.size(); ++k)
        runner += " " + assignment_text(model.action(k), r.runner_up_actions[k]);
    }
    line.push_back(runner);
    cells.push_back(line);
  }
  return text_table(cells);
}

void channels_json(JsonWriter& j, const Model& model) {
  j.key("channels").begin_array();
  for (const ChannelInfo& c : model.channels) {
    j.begin_object();
    j.field("name", c.name);
    j.field("kind", c.is_action() ? "action" : "perception");
    j.key("labels").begin_array();
    for (double l : c.labels) j.value(l);
    j.end_array();
    j.key("label_names");
    if (c.label_names.empty()) {
      j.null();
    } else {
      j.begin_array();
      for (const std::string& n : c.label_names) j.value(n);
      j.end_array();
    }
    j.end_object();
  }
  j.end_array();
}

namespace {

void assignments(JsonWriter& j, const std::string& key, const Model& model,
                 const std::vector<std::uint32_t>& which, const std::vector<double>& values) {
  j.key(key).begin_object();
  for (std::size_t k = 0; k < values.size(); ++k) j.field(model.channels[which[k]].name, values[k]);
  j.end_object();
}

}  // namespace

void policy_json(JsonWriter& j, const Model& model, const std::vector<PolicyRow>& rows) {
  j.key("perception").begin_array();
  for (std::uint32_t i : model.perceptions) j.value(model.channels[i].name);
  j.end_array();
  j.key("actions").begin_array();
  for (std::uint32_t i : model.actions) j.value(model.channels[i].name);
  j.end_array();
  j.key("rows").begin_array();
  for (const PolicyRow& r : rows) {
    j.begin_object();
    assignments(j, "state", model, model.perceptions, r.perception);
    assignments(j, "actions", model, model.actions, r.actions);
    j.field("outcome", outcome_name(r.outcome));
    j.field("item", r.item_id);
    j.field("mutual_information", r.mutual_information);
    j.field("confidence", r.confidence);
    j.key("runner_up").begin_object();
    j.field("item", r.runner_up_item_id);
    j.field("mutual_information", r.runner_up_mutual_information);
    assignments(j, "actions", model, model.actions, r.runner_up_actions);
    j.end_object();
    j.end_object();
  }
  j.end_array();
}

}  // namespace coil_tool
