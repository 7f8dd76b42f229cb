// learn, replay and settings: the subcommands that learn from a recording
// (or show the configuration they would learn with).
#include <fmt/format.h>

#include <cstdio>

#include "agreement.hpp"
#include "commands.hpp"
#include "config_settings.hpp"
#include "demo_reader.hpp"
#include "errors.hpp"
#include "items.hpp"
#include "json_writer.hpp"
#include "learning.hpp"

namespace coil_tool {

namespace {

std::size_t item_count(const Model& m) {
  std::uint32_t n = 0;
  coil_status st = coil_item_count(m.coil.get(), &n);
  if (st != COIL_OK) fail_with(st, m.coil.get(), m.path);
  return n;
}

}  // namespace

int run_learn(const Options& o) {
  const coil_config config = config_from_settings(o.settings);  // bad --set before any reading
  DemoTicks demo = read_demo(o.demo, o.progress());
  const Model model = learn_from(demo, config, o.progress());
  coil_status st = coil_save_file(model.coil.get(), o.output.c_str());
  if (st != COIL_OK) fail_with(st, model.coil.get(), o.output);
  print_stdout(fmt::format("learned {} ticks from {}: {} items; model written to {}\n",
                           demo.times.size(), demo.path, item_count(model), o.output));
  return kExitOk;
}

int run_replay(const Options& o) {
  const coil_config config = config_from_settings(o.settings);
  DemoTicks demo = read_demo(o.demo, o.progress() && !o.json);
  const Model model = learn_from(demo, config, o.progress() && !o.json);
  const Agreement a = measure_agreement(model, demo);
  if (o.json) {
    JsonWriter j;
    j.begin_object();
    j.field("demo", demo.path);
    j.field("ticks", static_cast<std::uint64_t>(demo.times.size()));
    j.field("items", static_cast<std::uint64_t>(item_count(model)));
    agreement_json(j, model, a);
    j.end_object();
    print_stdout(j.text() + "\n");
  } else {
    print_stdout(fmt::format(
        "learned {} ticks from {}: {} items.\nAgreement with the expert, tick by tick: the "
        "imitator's decision for the tick's perceptual state against the expert's actions at "
        "that tick.\n",
        demo.times.size(), demo.path, item_count(model)));
    print_stdout(agreement_table(model, a));
  }
  return kExitOk;
}

int run_settings(const Options& o) {
  const coil_config config = config_from_settings(o.settings);
  std::string text;
  for (const std::string& s : describe_settings(config)) text += s + "\n";
  print_stdout(text);
  return kExitOk;
}

}  // namespace coil_tool
