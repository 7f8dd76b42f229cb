// The command line of coil-arena.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "report.hpp"

namespace arena {

struct Options {
  int task = 0;     // 0: both (1 and 2), 1, 2, 3, kTaskAll (1, 2 and 3)
  int trials = 10;  // per tactic
  std::uint64_t seed = 1;
  std::vector<Tactic> tactics = {Tactic::CW, Tactic::ACW, Tactic::Mix};
  bool json = false;            // JSON on stdout instead of the tables
  std::string json_file;        // JSON to a file, tables on stdout
  std::string svg;              // draw one trial
  std::string dump;             // write that trial's demonstration ticks to FILE
  int svg_trial = 0;            // which trial of the run (0 = the first), for --svg and --dump
  std::string record;           // --record: that trial's demonstration, libcoil's recording format
  int record_trial = 0;         // which trial of the run (0 = the first) --record writes
  bool whatif = false;          // scores under other conflict rules (whatif.hpp)
  bool calibration = false;     // --calibration: COIL's confidence against what was right
  std::string calibration_svg;  // --calibration-svg FILE: the same as a reliability diagram
  bool trace = false;           // items of the failing trials
  bool trace_all = false;       // items of every trial
  int progress = -1;            // -1: when stderr is a terminal
  bool help = false;
  bool list = false;  // --list-params
  ArenaConfig cfg;
  RunInfo info;
};

constexpr int kTaskAll = 4;
// Whether a run with --task `option` (Options::task) runs task 1, 2 or 3.
inline bool runs_task(int option, int task) {
  if (option == kTaskAll) return true;
  if (option == 0) return task == 1 || task == 2;
  return option == task;
}

// false with a sentence on a bad command line.
bool parse_options(int argc, char** argv, Options& o, std::string* error);
void print_help(std::FILE* out);
void print_params(std::FILE* out, const Options& o);

}  // namespace arena
