// An instance the tool works on (loaded from a model file, or made to learn
// from a recording), with its channels read once through the public API.
#pragma once

#include <coil/coil.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace coil_tool {

struct ChannelInfo {
  std::uint32_t index = 0;  // declaration order among all channels
  std::string name;
  std::int32_t kind = COIL_KIND_ACTION;
  std::vector<double> labels;
  std::vector<std::string> label_names;  // empty when declared without names

  // The label's name, or its value when the channel has no names.
  std::string label_text(std::uint32_t label_index) const;
  // The same for a value (which should be one of the labels).
  std::string value_text(double value) const;
  // Index of the label equal to `value`, or -1.
  int find_label(double value) const;
  bool is_action() const { return kind == COIL_KIND_ACTION; }
};

struct InstanceDeleter {
  void operator()(coil_t* coil) const { coil_destroy(coil); }
};
using Instance = std::unique_ptr<coil_t, InstanceDeleter>;

struct Model {
  std::string path;  // where it came from, for messages
  Instance coil;
  std::vector<ChannelInfo> channels;
  std::vector<std::uint32_t> actions;      // channel indices, declaration order
  std::vector<std::uint32_t> perceptions;  // channel indices, declaration order

  const ChannelInfo& perception(std::size_t k) const { return channels[perceptions[k]]; }
  const ChannelInfo& action(std::size_t k) const { return channels[actions[k]]; }
  // Channel by name, or nullptr.
  const ChannelInfo* find(const std::string& name) const;
};

// coil_load_file; a failure throws ToolError "<path>: <the library's sentence>".
Model load_model(const std::string& path);
// Reads the channels of model.coil into the model.
void read_channels(Model& model);

// "bearing=-1" / "affiliation=enemy" for one channel's value.
std::string assignment_text(const ChannelInfo& c, double value);

}  // namespace coil_tool
