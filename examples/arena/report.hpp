// The tables in the paper's layout (Tables II and III), ours beside the
// paper's, with the peer as a row of its own, and the item traces.
#pragma once

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "experiment.hpp"

namespace arena {

struct RunInfo {
  std::string command;  // the command line, for the record
  std::uint64_t seed = 1;
  int trials_per_tactic = 10;
  std::vector<Tactic> tactics;
  std::vector<std::string> learner_set;  // --set arguments
  std::vector<std::string> world_set;    // --world arguments
  std::vector<std::string> noise_set;    // --noise arguments (diagnosis only)
  ChannelOptions channels;               // --distractors, --perception
};

// Summaries shared by the text and JSON reports.
// With distractors (or extra perception) a trial counts in each column by
// the share of its contexts there (scoring_across.hpp): counts are then
// fractional.
struct Hist1 {
  double count[5] = {0, 0, 0, 0, 0};  // 100, 75, 50, 25, 0
  int trials = 0;
  double mean = 0;                  // % correct
  double policy[4] = {0, 0, 0, 0};  // closest Table I policy
  void add(const Mean1& s);
  void finish();
};
struct Sum2 {
  double g = 0, s = 0, t = 0, b = 0;
  double mean = 0;
  int trials = 0;
  void add(const Score2& x);
  void finish();
};

// Task 3: per class the share of trials whose decision is optimal (a
// trial's tie counts half, its contexts by their share), the mean over the
// classes.
struct Sum3 {
  std::array<double, kTask3Classes> credit{};
  double mean = 0;
  double full = 0;  // trials with every class right (a share per trial with contexts)
  int trials = 0;
  void add(const Score3& x);
  void finish();
};

// One summary (Hist1, Sum2 or Sum3) for each of the three learners, fed
// trial by trial so that the sums run in the order the tables list them.
template <class Sum>
struct LearnerSums {
  Sum coil, peer, tree, cand;
  template <class Trial>
  void add(const Trial& t) {
    coil.add(t.coil);
    peer.add(t.peer);
    tree.add(t.tree);
    cand.add(t.cand);
  }
  void finish() {
    coil.finish();
    peer.finish();
    tree.finish();
    cand.finish();
  }
};

void print_task1(std::FILE* out, const RunInfo& info, const std::vector<Trial1>& trials);
void print_task2(std::FILE* out, const RunInfo& info, const std::vector<Trial2>& trials);
// TABLE T3 (no paper column: the paper had no Task 3).
void print_task3(std::FILE* out, const RunInfo& info, const std::vector<Trial3>& trials);
// Items and policy of each trial (all, or only those that failed: < 100 %
// in Task 1, not Good in Task 2).
void print_traces1(std::FILE* out, const std::vector<Trial1>& trials, bool all);
void print_traces2(std::FILE* out, const std::vector<Trial2>& trials, bool all);
// Task 3: all, or those below 100 %.
void print_traces3(std::FILE* out, const std::vector<Trial3>& trials, bool all);

// --whatif: the scores under other conflict rules, re-selected on the
// arena's side from the learned items (whatif.hpp).
void print_whatif(std::FILE* out, const std::vector<Trial1>* t1, const std::vector<Trial2>* t2);

// A number with at most two decimals and no trailing zeros ("7.5", "21").
std::string num(double v);

}  // namespace arena
