// `coil replay`: after learning from a demonstration, the imitator's
// decision for each tick's perceptual state (coil_query: what act mode
// decides on entering that state) against the expert's actions at that
// tick, per perceptual state and overall.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "demo.hpp"
#include "json_writer.hpp"
#include "model.hpp"

namespace coil_tool {

struct StateAgreement {
  std::vector<double> state;     // one label per perception channel
  std::vector<double> imitator;  // the decision's action labels
  std::int32_t outcome = 0;
  std::uint32_t item_id = 0;
  std::uint64_t ticks = 0;         // ticks the expert spent in the state
  std::uint64_t agreed = 0;        // of which the expert did what the imitator decides
  std::vector<double> expert;      // the expert's most frequent action there
  std::uint64_t expert_ticks = 0;  // ticks of that action
};

struct Agreement {
  std::vector<StateAgreement> states;  // the states the demonstration visits, odometer order
  std::uint64_t ticks = 0, agreed = 0;
};

Agreement measure_agreement(const Model& model, const DemoTicks& demo);
std::string agreement_table(const Model& model, const Agreement& a);
void agreement_json(JsonWriter& j, const Model& model, const Agreement& a);

}  // namespace coil_tool
