// A demonstration as the tool uses it: the recording's channel schema and
// every tick (timestamp, one label per channel in schema order), read whole
// from a recording file by demo_reader.cpp.
#pragma once

#include <coil/coil.h>

#include <cstdint>
#include <string>
#include <vector>

namespace coil_tool {

// One channel of the recording's header, owning its strings and labels.
struct DemoChannel {
  coil_channel_def def{};  // its pointers are filled in by DemoTicks::defs()
  std::string name;
  std::vector<double> labels;
  std::vector<std::string> label_names;  // empty when declared without names
  std::vector<const char*> label_name_ptrs;
};

struct DemoTicks {
  std::string path;
  std::vector<DemoChannel> channels;
  std::vector<double> times;                // one per tick
  std::vector<std::vector<double>> values;  // per tick, one label per channel
  // Tick indices before which the recording restarted the clock.
  std::vector<std::size_t> clock_resets;

  // The channel definitions for coil_create, pointing into `channels`
  // (valid while this object lives and is not changed).
  std::vector<coil_channel_def> defs();
};

}  // namespace coil_tool
