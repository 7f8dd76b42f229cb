#include "state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "errors.hpp"

namespace coil_tool {

namespace {

std::string labels_of(const ChannelInfo& c) {
  std::string s;
  for (std::uint32_t l = 0; l < c.labels.size(); ++l) {
    s += (l ? ", " : "") + c.label_text(l);
    if (!c.label_names.empty()) s += fmt::format(" ({})", c.labels[l]);
  }
  return s;
}

}  // namespace

std::vector<double> parse_state(const Model& model, const std::string& text) {
  auto fail = [&](const std::string& why) {
    throw ToolError(kExitUsage, "STATE '" + text + "': " + why);
  };
  std::vector<double> state(model.perceptions.size(), 0.0);
  std::vector<bool> given(model.perceptions.size(), false);
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string part = text.substr(from, comma - from);
    from = comma + 1;
    const std::size_t eq = part.find('=');
    if (eq == std::string::npos || eq == 0)
      fail("'" + part + "' is not CHANNEL=LABEL (e.g. " + model.perception(0).name + "=" +
           model.perception(0).label_text(0) + ")");
    const std::string name = part.substr(0, eq), value = part.substr(eq + 1);
    const ChannelInfo* c = model.find(name);
    if (!c) {
      std::string names;
      for (std::size_t k = 0; k < model.perceptions.size(); ++k)
        names += (k ? ", " : "") + model.perception(k).name;
      fail("the model has no channel '" + name + "' (its perception channels: " + names + ")");
    }
    if (c->is_action())
      fail("'" + name + "' is an action channel; a state gives the perception channels");
    std::size_t k = 0;
    while (model.perceptions[k] != c->index) ++k;
    if (given[k]) fail("'" + name + "' is given twice");
    int label = -1;
    for (std::uint32_t l = 0; l < c->label_names.size(); ++l) {
      if (c->label_names[l] == value) label = static_cast<int>(l);
    }
    if (label < 0 && !value.empty()) {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (*end == '\0' && std::isfinite(v)) label = c->find_label(v);
    }
    if (label < 0) fail("'" + value + "' is not a label of " + name + " (" + labels_of(*c) + ")");
    state[k] = c->labels[static_cast<std::size_t>(label)];
    given[k] = true;
  }
  std::string missing;
  for (std::size_t k = 0; k < given.size(); ++k) {
    if (!given[k]) missing += (missing.empty() ? "" : ", ") + model.perception(k).name;
  }
  if (!missing.empty()) fail("every perception channel needs a label; missing: " + missing);
  return state;
}

std::string state_text(const Model& model, const std::vector<double>& state) {
  std::string s;
  for (std::size_t k = 0; k < state.size(); ++k)
    s += (k ? ", " : "") + assignment_text(model.perception(k), state[k]);
  return s;
}

}  // namespace coil_tool
