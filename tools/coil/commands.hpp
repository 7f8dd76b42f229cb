// The subcommands, one function each; main.cpp parses the command line
// into these options and calls them.  Each returns an exit code or throws
// ToolError.
#pragma once

#include <string>
#include <vector>

namespace coil_tool {

struct Options {
  std::string model;                  // MODEL (or the -o of learn)
  std::string demo;                   // DEMO
  std::string state;                  // STATE of explain
  std::string output;                 // -o
  std::vector<std::string> settings;  // --set NAME=VALUE, in order
  bool json = false;
  bool no_progress = false;  // --no-progress
  bool progress() const { return !no_progress; }
};

int run_policy(const Options& o);
int run_items(const Options& o);
int run_explain(const Options& o);
int run_report(const Options& o);
int run_learn(const Options& o);
int run_replay(const Options& o);
int run_settings(const Options& o);

// Writes `text` to standard output; throws ToolError(kExitIo) if it fails
// (a closed pipe, a full disk).
void print_stdout(const std::string& text);
// Writes `text` to `path` whole (a temporary renamed over it); throws
// ToolError(kExitIo) naming the path.
void write_file(const std::string& path, const std::string& text);

}  // namespace coil_tool
