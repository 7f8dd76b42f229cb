// The demonstration's timeline for the report: each channel's runs of one
// label, and the A-events (DESIGN.md: maximal runs in which an action
// channel is off its rest label, cut at max_a_event_seconds), derived here
// from the ticks, with the items each can honestly be tied to.  The library
// does not say which A-event fed which item: the report shows the items
// made at the step that closed an event (their created_at), and the items
// whose P-category holds a state of the event and whose action is the one
// the expert took there.
#pragma once

#include "demo.hpp"
#include "json_writer.hpp"
#include "model.hpp"
#include "model_sections.hpp"

namespace coil_tool {

// The "timeline" object of the report's data (docs/TOOL.md).  Throws
// ToolError(kExitUsage) if the demonstration's channels are not the model's.
void timeline_json(JsonWriter& j, const Model& model, const ModelSections& sections,
                   const DemoTicks& demo);

// Checks that the demonstration has the model's channels, by name and in
// order; throws ToolError(kExitUsage) naming the first difference.
void check_same_channels(const Model& model, const DemoTicks& demo);

}  // namespace coil_tool
