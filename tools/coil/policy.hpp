// The policy: the decision for every combination of perception labels
// (coil_policy_get), as a table for people or JSON for programs.  The
// report embeds the same JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "json_writer.hpp"
#include "model.hpp"

namespace coil_tool {

struct PolicyRow {
  std::vector<double> perception;  // one label per perception channel
  std::vector<double> actions;     // one label per action channel
  std::int32_t outcome = 0;
  std::uint32_t item_id = 0;
  double mutual_information = 0;
  double confidence = 0;  // coil_policy_table.confidence
  std::vector<double> runner_up_actions;
  std::uint32_t runner_up_item_id = 0;
  double runner_up_mutual_information = 0;
};

// Throws ToolError (naming model.path) if the library refuses, e.g. a
// policy of more than COIL_MAX_POLICY_ROWS rows.
std::vector<PolicyRow> compute_policy(const Model& model);

// "matched", "no_match", ...
const char* outcome_name(std::int32_t outcome);

// The table: one line per row, perception columns, action columns, outcome,
// item and I.
std::string policy_table(const Model& model, const std::vector<PolicyRow>& rows);
// {"perception": [...], "actions": [...], "rows": [...]} as docs/TOOL.md describes.
void policy_json(JsonWriter& j, const Model& model, const std::vector<PolicyRow>& rows);
// The channels, as the JSON outputs share them.
void channels_json(JsonWriter& j, const Model& model);

}  // namespace coil_tool
