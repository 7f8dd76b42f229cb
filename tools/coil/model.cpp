#include "model.hpp"

#include <fmt/format.h>

#include "errors.hpp"

namespace coil_tool {

std::string ChannelInfo::label_text(std::uint32_t label_index) const {
  if (label_index < label_names.size()) return label_names[label_index];
  if (label_index < labels.size()) return fmt::format("{}", labels[label_index]);
  return "?";
}

std::string ChannelInfo::value_text(double value) const {
  const int i = find_label(value);
  if (i >= 0) return label_text(static_cast<std::uint32_t>(i));
  return fmt::format("{}", value);
}

int ChannelInfo::find_label(double value) const {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == value) return static_cast<int>(i);
  }
  return -1;
}

const ChannelInfo* Model::find(const std::string& name) const {
  for (const ChannelInfo& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

Model load_model(const std::string& path) {
  Model m;
  m.path = path;
  coil_t* raw = nullptr;
  coil_status st = coil_load_file(path.c_str(), nullptr, &raw);
  if (st != COIL_OK)
    fail_with(st, nullptr, path, exit_code_for(st) == kExitUsage ? kExitBadFile : -1);
  m.coil.reset(raw);
  read_channels(m);
  return m;
}

void read_channels(Model& m) {
  coil_t* coil = m.coil.get();
  uint32_t count = 0;
  coil_status st = coil_channel_count(coil, &count);
  if (st != COIL_OK) fail_with(st, coil, m.path);
  m.channels.clear();
  m.actions.clear();
  m.perceptions.clear();
  for (uint32_t i = 0; i < count; ++i) {
    ChannelInfo c;
    c.index = i;
    const char* name = nullptr;
    uint32_t labels = 0;
    if ((st = coil_channel_get_name(coil, i, &name)) != COIL_OK ||
        (st = coil_channel_get_kind(coil, i, &c.kind)) != COIL_OK ||
        (st = coil_channel_get_label_count(coil, i, &labels)) != COIL_OK)
      fail_with(st, coil, m.path);
    c.name = name;
    c.labels.resize(labels);
    uint32_t got = 0;
    if ((st = coil_channel_get_labels(coil, i, c.labels.data(), labels, &got)) != COIL_OK)
      fail_with(st, coil, m.path);
    for (uint32_t l = 0; l < labels; ++l) {
      const char* label_name = nullptr;
      if ((st = coil_channel_get_label_name(coil, i, l, &label_name)) != COIL_OK)
        fail_with(st, coil, m.path);
      if (!label_name) break;  // declared without names
      c.label_names.emplace_back(label_name);
    }
    (c.is_action() ? m.actions : m.perceptions).push_back(i);
    m.channels.push_back(std::move(c));
  }
}

std::string assignment_text(const ChannelInfo& c, double value) {
  return c.name + "=" + c.value_text(value);
}

}  // namespace coil_tool
