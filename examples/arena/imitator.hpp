// The imitator: a bot that follows the expert while libcoil watches through
// its sensors, then acts alone on what libcoil learned.  It uses libcoil
// only through the public C API.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "candidate_peer.hpp"
#include "coil/coil.h"
#include "scoring.hpp"
#include "settings.hpp"
#include "world.hpp"

namespace arena {

// One channel as the arena declares it (the paper's channels, §VI).
struct ChannelSpec {
  std::string name;
  int kind = COIL_KIND_ACTION;
  std::vector<double> labels;
  std::vector<std::string> label_names;
  int role = COIL_ROLE_EVENT;
  double rest = 0.0;
  int scale = COIL_SCALE_ORDINAL;
  double weight = 1.0;
};

// Task 1: rotation, motion (actions); bearing (perception, event role).
std::vector<ChannelSpec> task1_channels();
// Task 2: rotation, firing (actions); bearing (segment role), affiliation
// (event role, nominal).
std::vector<ChannelSpec> task2_channels();
// Task 3: rotation, motion, firing (actions); bearing (event role), kind
// (event role, nominal: 0 none, 1 vial, 2 friend, 3 enemy).
std::vector<ChannelSpec> task3_channels();

// One LTM item, as coil_item_get reports it.
struct ItemTrace {
  coil_item_info info{};
  std::vector<double> prototype;
};

class Learner {
 public:
  Learner(const std::vector<ChannelSpec>& channels, const LearnerSettings& settings);
  ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;

  // Observe mode: one tick with every channel's label.
  void observe(double t, const std::vector<double>& values);
  void set_mode(int mode);
  // Act mode: push the imitator's own perception, step, return the decision.
  Choice act(double t, const std::vector<double>& perception, int* outcome = nullptr);
  // Act mode with every channel pushed (the actions too): with
  // handback_below, what the expert does while handed back is learned.
  Choice act_all(double t, const std::vector<double>& values, int* outcome);
  // What the learner would do in a perceptual state (coil_query), with the
  // runner-up of coil_policy_get for the tie rule.  coil_policy_get has a row per
  // perceptual state; past kMaxPolicyRows (many distractors) it is not
  // read, and ties are then not split (ties_checked() is false).
  StateDecision decide(const std::vector<double>& perception);
  bool ties_checked() const { return policy_rows_ok_; }

  std::vector<ItemTrace> items() const;
  coil_stats stats() const;
  std::string describe(const ItemTrace& item) const;
  // States where coil_query and coil_policy_get disagreed (should stay 0).
  int inconsistencies() const { return inconsistencies_; }
  const std::vector<ChannelSpec>& channels() const { return specs_; }

  // Every candidate that arrived in MTM, in order: read after each step of
  // observe() and after set_mode() (which closes the open event), for the
  // SVII-A tree (candidate_peer.hpp).  `missed` counts those MTM had
  // already dropped when read (more made in one step than it holds).
  const std::vector<SymbolicCandidate>& candidates() const { return candidates_; }
  std::uint64_t candidates_missed() const { return candidates_missed_; }
  // The channels (indices into channels()) decisions may use now
  // (coil_experimental_usable_channels): the relevant ones, or the
  // collected ones standing in.
  std::vector<int> usable_channels() const;

  // --record: what the instance observes from now on, written to `path`
  // by libcoil's recorder (docs/FORMAT.md "Recorded demonstrations");
  // record_stop() writes the end line and closes the file.  Both throw
  // on a failure.
  void record_start(const std::string& path);
  void record_stop();

 private:
  void check(coil_status s, const char* what) const;
  void load_policy();
  void gather_candidates();

  coil_t* h_ = nullptr;
  std::vector<ChannelSpec> specs_;
  std::vector<uint32_t> action_idx_, perception_idx_;
  std::vector<double> actions_buf_;
  // The row of coil_policy_get's table holding `perception` (odometer order).
  std::size_t row_of(const std::vector<double>& perception) const;

  bool policy_loaded_ = false;
  bool policy_rows_ok_ = true;
  uint32_t rows_ = 0;
  std::vector<double> p_perception_, p_actions_, p_mi_, p_ru_actions_, p_ru_mi_;
  std::vector<int32_t> p_outcome_;
  std::vector<uint32_t> p_item_, p_ru_item_;
  int inconsistencies_ = 0;
  std::vector<SymbolicCandidate> candidates_;
  std::uint64_t candidates_seen_ = 0, candidates_missed_ = 0;
  std::vector<double> candidate_labels_;
  std::FILE* record_file_ = nullptr;
  std::string record_path_;
};

// The largest policy table Learner::decide reads for the tie rule.
constexpr std::uint64_t kMaxPolicyRows = 1u << 18;

// Moves the observing imitator toward its place behind and to one side of
// the expert, facing the expert's heading, within its speed and turn limits.
void follow(Body& me, const Body& expert, const WorldParams& w, double dt);

// Carries out an act-mode decision for one physics step: rotation -1/1
// turns anticlockwise/clockwise at the full turn rate, motion 1/-1 runs
// forward/backward, firing 1 holds the trigger.  Task 3's actions are
// rotation, motion, firing.
Command execute(const Choice& c, int task, const WorldParams& w);

}  // namespace arena
