// The coil command: the command line (CLI11), then one subcommand
// (commands.hpp).  Exit codes: errors.hpp, `coil --help`, docs/TOOL.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>

#include "commands.hpp"
#include "config_settings.hpp"
#include "errors.hpp"

namespace {

const char* const kFooter =
    "Exit codes:\n"
    "  0  done\n"
    "  1  the library failed otherwise (out of memory, an internal error)\n"
    "  2  a bad command line: an option, a --set NAME=VALUE, a STATE, or a setting the\n"
    "     library refuses\n"
    "  3  a file could not be opened, read or written\n"
    "  4  a file is not a model or a recording, or is a truncated, corrupted or newer one\n"
    "     (or a recording's tick the learner refuses)\n"
    "Errors are one line on stderr, starting with the file they are about.\n"
    "docs/TOOL.md describes every subcommand and its output.";

void add_settings(CLI::App* sub, coil_tool::Options& o) {
  sub->add_option("--set", o.settings,
                  "NAME=VALUE: a coil_config field (repeatable; coil settings lists them)")
      ->type_size(1)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void add_progress(CLI::App* sub, coil_tool::Options& o) {
  sub->add_flag("--no-progress", o.no_progress,
                "no progress bar (there is one on stderr only when it is a terminal)");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace coil_tool;
  Options o;
  CLI::App app{
      "coil: learn from recorded demonstrations, and look inside what libcoil learned.\n"
      "MODEL is a model file (coil_save_file, coil learn), DEMO a recording (coil-arena "
      "--record, coil_recording_start)."};
  app.name("coil");
  app.footer(kFooter);
  app.require_subcommand(1, 1);
  app.set_version_flag("--version",
                       std::string("coil (libcoil ") + coil_version_get_string() + ")");
  std::function<int(const Options&)> run;

  CLI::App* policy = app.add_subcommand(
      "policy", "the decision for every combination of perception labels (coil_policy_get)");
  policy->add_option("MODEL", o.model, "model file")->required();
  policy->add_flag("--json", o.json, "JSON instead of a table");
  policy->callback([&] { run = run_policy; });

  CLI::App* items = app.add_subcommand(
      "items", "the items of long-term memory: kind, spans, prototypes, radii, I, support");
  items->add_option("MODEL", o.model, "model file")->required();
  items->add_flag("--json", o.json, "JSON instead of a table");
  items->callback([&] { run = run_items; });

  CLI::App* explain = app.add_subcommand(
      "explain", "which items match a perceptual state, and why the one that decides wins");
  explain->add_option("MODEL", o.model, "model file")->required();
  explain
      ->add_option("STATE", o.state,
                   "every perception channel's label, by value or name: bearing=0,"
                   "affiliation=enemy")
      ->required();
  explain->callback([&] { run = run_explain; });

  CLI::App* learn = app.add_subcommand(
      "learn",
      "learn from a recording with the default configuration (changed by --set) and "
      "save the model");
  learn->add_option("DEMO", o.demo, "recording")->required();
  learn->add_option("-o,--output", o.output, "the model file to write")->required();
  add_settings(learn, o);
  add_progress(learn, o);
  learn->callback([&] { run = run_learn; });

  CLI::App* replay = app.add_subcommand(
      "replay",
      "learn from a recording, then act on its states: agreement with the expert per "
      "perceptual state and overall");
  replay->add_option("DEMO", o.demo, "recording")->required();
  replay->add_flag("--json", o.json, "JSON instead of a table (and no progress bar)");
  add_settings(replay, o);
  add_progress(replay, o);
  replay->callback([&] { run = run_replay; });

  CLI::App* report =
      app.add_subcommand("report",
                         "one self-contained HTML page: the policy grid, the items and, given a "
                         "recording, its timeline");
  report->add_option("MODEL", o.model, "model file")->required();
  report->add_option("DEMO", o.demo, "recording (optional): draws the demonstration");
  report->add_option("-o,--output", o.output, "the HTML file to write")->required();
  add_progress(report, o);
  report->callback([&] { run = run_report; });

  CLI::App* settings = app.add_subcommand(
      "settings", "the configuration learn and replay would use: the defaults, changed by --set");
  add_settings(settings, o);
  settings->footer("Names: " + setting_names());
  settings->callback([&] { run = run_settings; });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version, or the error
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    return run(o);
  } catch (const ToolError& e) {
    std::fprintf(stderr, "coil: %s\n", e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "coil: out of memory\n");
    return kExitFailed;
  }
}
