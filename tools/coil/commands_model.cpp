// policy, items, explain and report: the subcommands that read a model.
#include <cstdio>

#include "commands.hpp"
#include "demo_reader.hpp"
#include "errors.hpp"
#include "explain.hpp"
#include "items.hpp"
#include "json_writer.hpp"
#include "model.hpp"
#include "policy.hpp"
#include "report.hpp"

namespace coil_tool {

int run_policy(const Options& o) {
  const Model model = load_model(o.model);
  const std::vector<PolicyRow> rows = compute_policy(model);
  if (o.json) {
    JsonWriter j;
    j.begin_object();
    j.field("model", model.path);
    channels_json(j, model);
    policy_json(j, model, rows);
    j.end_object();
    print_stdout(j.text() + "\n");
  } else {
    print_stdout(policy_table(model, rows));
  }
  return kExitOk;
}

int run_items(const Options& o) {
  const Model model = load_model(o.model);
  const std::vector<ItemRow> items = read_items(model);
  if (o.json) {
    JsonWriter j;
    j.begin_object();
    j.field("model", model.path);
    channels_json(j, model);
    items_json(j, model, items);
    j.end_object();
    print_stdout(j.text() + "\n");
  } else if (items.empty()) {
    print_stdout("no items: the model learned nothing\n");
  } else {
    print_stdout(items_table(model, items));
  }
  return kExitOk;
}

int run_explain(const Options& o) {
  const Model model = load_model(o.model);
  print_stdout(explain_state(model, o.state));
  return kExitOk;
}

int run_report(const Options& o) {
  const Model model = load_model(o.model);
  DemoTicks demo;
  if (!o.demo.empty()) demo = read_demo(o.demo, o.progress());
  write_file(o.output, report_html(model, o.demo.empty() ? nullptr : &demo));
  return kExitOk;
}

}  // namespace coil_tool
