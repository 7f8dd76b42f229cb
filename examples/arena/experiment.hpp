// One trial of each task: the demonstration (expert plays, imitator follows
// and libcoil observes), the scoring of what was learned (COIL and the
// peer), and the acting phase (imitator alone, beside the expert alone in
// the same fresh world).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "calibration.hpp"
#include "channel_layout.hpp"
#include "expert.hpp"
#include "features.hpp"
#include "imitator.hpp"
#include "scoring.hpp"
#include "scoring_across.hpp"
#include "settings.hpp"
#include "task2.hpp"
#include "whatif.hpp"
#include "world.hpp"

namespace arena {

struct ArenaConfig {
  WorldParams world;
  NoiseModel noise;
  FeatureParams features;
  LearnerSettings learner;
  ChannelOptions channels;  // --perception, --distractors
  bool whatif = false;      // compute the --whatif re-selections
};

// What the SVG draws.
struct Paths {
  std::vector<Vec2> expert, imitator;  // while observing, one point per sensor tick
  std::vector<Vec2> acting;            // the imitator alone
  std::vector<Vec2> expert_acting;     // the expert alone in the acting world
  std::vector<Vec2> targets_start;     // vials, or bots at the start of the demonstration
  std::vector<int> target_team;        // 0 vial, 1 friend, 2 enemy
  std::vector<Vec2> act_targets_start;
  std::vector<int> act_target_team;
  std::vector<Vec2> shots_hit;  // where the expert's hits landed (Task 2)
  // The demonstration as libcoil heard it: one row per sensor tick, the
  // timestamp then every channel's label in declaration order.
  std::vector<std::string> channels;
  std::vector<std::vector<double>> ticks;
};

// With the learner's handback_below set (docs/ARENA.md "Confidence and
// handing back"): the imitator acts, and the task's expert takes over
// while it hands back (the acting figures are then the pair's).  The share
// of acting ticks handed back, in the first and the last third of the
// acting phase, the items made while acting (from what the instance
// observed while handed back), and COIL's % correct scored again after
// acting, as after the demonstration.
struct Handback {
  bool on = false;
  double share = 0, first_third = 0, last_third = 0;
  std::uint64_t items_made = 0;
  double right_after = 0;
};

// Counts the hand-backs of an acting phase, tick by tick; the thirds are
// of the ticks it ran (Task 2's ends when every enemy is down).
class HandbackCounter {
 public:
  void tick(bool back) { backs_.push_back(back ? 1 : 0); }
  Handback finish(std::uint64_t items_made) const;

 private:
  std::vector<unsigned char> backs_;
};

struct TrialCommon {
  Tactic tactic = Tactic::CW;
  int index = 0;
  std::uint64_t seed = 0;
  double demo_seconds = 0;          // how long the demonstration lasted
  std::vector<std::string> items;   // LTM after observing, described
  std::vector<std::string> policy;  // one line per scored state
  coil_stats stats{};
  int inconsistencies = 0;
  std::size_t peer_states = 0;
  std::size_t tree_leaves = 0;      // the tree peer's, after pruning
  std::vector<int> tree_channels;   // perception channels it splits on
  std::vector<std::string> usable;  // the channels COIL's decisions could use at the end
  // The SVII-A tree on the candidates (candidate_peer.hpp): its cases, its
  // leaves, and the candidates MTM had dropped before they could be read
  // (should stay 0).
  std::size_t cand_cases = 0, cand_leaves = 0;
  std::uint64_t cand_missed = 0;
  // States where the arena's re-selection by libcoil's own rule disagreed
  // with coil_query (whatif.hpp; should stay 0).
  int whatif_mismatches = 0;
  // What the scores are means over (scoring_across.hpp): the contexts (1
  // without distractors or extra perception), whether the distractor
  // combinations were a sample, and whether libcoil's ties could be split.
  int contexts = 1;
  bool sampled = false;
  bool ties_checked = true;
  int actions = 2;  // action channels (Task 3: 3), for naming the perception channels
  Handback handback;
  // COIL's scored decisions in the first context: confidence and whether
  // each was right (calibration.hpp).
  std::vector<CalibrationPoint> calibration;
  Paths paths;
};

struct Trial1 {
  TrialCommon c;
  Mean1 coil, peer, tree, cand;
  std::array<Mean1, kRules> whatif{};
  int demo_vials = 0;           // expert, during the demonstration
  double expert_per_min = 0;    // vials per minute, expert alone, acting world
  double imitator_per_min = 0;  // the imitator alone (with hand-backs: the pair), same world
};

struct Trial2 {
  TrialCommon c;
  Score2 coil, peer, tree, cand;
  std::array<Score2, kRules> whatif{};
  ShownClasses<7> shown;  // the classes the demonstration showed
  Tally demo;             // the expert during the demonstration
  Tally expert_act, imitator_act;
  double act_seconds_expert = 0, act_seconds_imitator = 0;
  // --perception line_of_fire: the share of contexts in which the decision
  // for (enemy ahead, friend in the line of fire) fires, COIL and peer; and
  // the same trial acted by a learner without the channel (same
  // demonstration, same acting world), to see whether friend hits drop.
  double line_fire_coil = 0, line_fire_peer = 0, line_fire_tree = 0, line_fire_cand = 0;
  Tally imitator_act_without_line;
};

// Task 3: vials, friends and enemies in one world.  Acting alone: vials
// picked up, enemies down and friend hits in 60 s, imitator and expert in
// the same fresh world.
struct Trial3 {
  TrialCommon c;
  Score3 coil, peer, tree, cand;
  ShownClasses<kTask3Classes> shown;  // the classes the demonstration showed
  int demo_vials = 0;                 // expert, during the demonstration
  Tally demo;                         // the expert's shots during the demonstration
  int expert_vials = 0, imitator_vials = 0;
  Tally expert_act, imitator_act;
};

Trial1 run_trial1(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths, const std::string* record_to = nullptr);
Trial2 run_trial2(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths, const std::string* record_to = nullptr);

Trial3 run_trial3(const ArenaConfig& cfg, Tactic tactic, int index, std::uint64_t seed,
                  bool record_paths, const std::string* record_to = nullptr);

// The seed of trial `index` of `tactic` in `task`, from the run's --seed.
std::uint64_t trial_seed(std::uint64_t base, int task, Tactic tactic, int index);

}  // namespace arena
