// COIL_NO_MATCH_TREE against an independent implementation: libcoil's
// SVII-A tree (src/behaviour/candidate_tree.cpp, fixed storage, label
// indices) and the arena's (candidate_peer.hpp over tree_peer.hpp, maps of
// label values), fitted on the same candidates, decide every state the same
// way.  For Tasks 1, 2 and 3, with and without distractors, after the
// default demonstrations and after 20 s ones: a trial's
// demonstration is recorded, replayed into an instance with
// no_match_policy = tree, and the arena's tree is grown on that instance's
// MTM (coil_experimental_candidate_get) restricted to its usable channels
// (coil_experimental_usable_channels), each A-event's equal cases once
// (coil_experimental_candidate.batch_start); then every perceptual state whose
// decision coil_query says the tree made (COIL_OUTCOME_TREE) must carry the
// arena tree's action, or one of its tied actions.  The arena's tree decides
// a label a split never saw as libcoil's does (by the votes of the node's
// situations, TreeCloner::Unseen::Situations), which its `cand` row does not.
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#define COIL_EXPERIMENTAL_API
#include "candidate_peer.hpp"
#include "check.hpp"
#include "coil/coil_experimental.h"
#include "experiment.hpp"
#include "imitator.hpp"
#include "settings.hpp"

using namespace arena;

namespace {

struct Instance {
  coil_t* h = nullptr;
  ~Instance() { coil_destroy(h); }
};

// The states and decisions compared, over all runs.
int compared = 0, by_tree = 0;

void check_against_arena(const ArenaConfig& cfg, const std::string& path,
                         const std::vector<ChannelSpec>& layout) {
  coil_recording_reader* reader = nullptr;
  CHECK(coil_recording_reader_open_file(path.c_str(), nullptr, &reader) == COIL_OK);
  if (reader == nullptr) return;
  uint32_t n = 0;
  CHECK(coil_recording_reader_channel_count(reader, &n) == COIL_OK && n == layout.size());
  std::vector<coil_channel_def> defs(n);
  for (uint32_t i = 0; i < n; ++i) {
    coil_channel_def_init(&defs[i], sizeof defs[i]);
    CHECK(coil_recording_reader_get_channel(reader, i, &defs[i]) == COIL_OK);
  }
  coil_config config = cfg.learner.config;
  config.no_match_policy = COIL_NO_MATCH_TREE;
  Instance fresh;
  CHECK(coil_create(&config, defs.data(), n, &fresh.h) == COIL_OK);
  CHECK(coil_recording_replay(fresh.h, reader) == COIL_OK);
  coil_recording_reader_close(reader);
  std::remove(path.c_str());
  CHECK(coil_mode_set(fresh.h, COIL_MODE_ACT) == COIL_OK);

  std::vector<uint32_t> perception, action;
  for (uint32_t g = 0; g < n; ++g)
    (layout[g].kind == COIL_KIND_ACTION ? action : perception).push_back(g);
  uint64_t usable = 0;
  CHECK(coil_experimental_usable_channels(fresh.h, &usable) == COIL_OK);

  // The arena's tree on MTM's candidates, over the usable channels.
  uint32_t held = 0;
  CHECK(coil_experimental_candidate_count(fresh.h, &held) == COIL_OK);
  std::vector<SymbolicCandidate> cands;
  std::vector<double> labels(n);
  // The cases of the current A-event, as (perception, actions) with NaN
  // written as a value no label has.
  std::set<std::pair<std::vector<double>, std::vector<double>>> this_event;
  auto key_of = [](std::vector<double> v) {
    for (double& x : v)
      if (std::isnan(x)) x = -1e300;
    return v;
  };
  uint32_t informative = 0;  // candidates over a usable channel (before the per-event merge)
  for (uint32_t i = 0; i < held; ++i) {
    coil_experimental_candidate c{};
    c.struct_size = sizeof c;
    c.labels = labels.data();
    c.label_capacity = n;
    CHECK(coil_experimental_candidate_get(fresh.h, i, &c) == COIL_OK);
    if (i == 0 || c.batch_start) this_event.clear();
    if ((c.p_span & usable) == 0) continue;  // no case (candidate_tree.hpp)
    ++informative;
    SymbolicCandidate s;
    for (uint32_t g : perception)
      s.perception.push_back((usable >> g) & 1 ? labels[g] : std::nan(""));
    for (uint32_t g : action)
      s.actions.push_back(std::isnan(labels[g]) ? layout[g].rest : labels[g]);
    if (!this_event.insert({key_of(s.perception), s.actions}).second) continue;
    cands.push_back(std::move(s));
  }
  CandidateTree oracle;
  oracle.fit(cands, TreeCloner::Unseen::Situations);

  // Every state, the odometer over the perception channels' labels.
  std::vector<std::size_t> at(perception.size(), 0);
  std::vector<double> state(perception.size()), actions(action.size());
  for (;;) {
    for (std::size_t k = 0; k < perception.size(); ++k)
      state[k] = layout[perception[k]].labels[at[k]];
    coil_decision d{};
    d.struct_size = sizeof d;
    d.actions = actions.data();
    d.actions_capacity = static_cast<uint32_t>(actions.size());
    CHECK(coil_query(fresh.h, state.data(), static_cast<uint32_t>(state.size()), &d) == COIL_OK);
    ++compared;
    if (d.outcome == COIL_OUTCOME_TREE) {
      ++by_tree;
      const StateDecision want = oracle.decide(state);
      CHECK(want.best.decided);
      const bool same =
          want.best.actions == actions || (want.tie && want.runner_up.actions == actions);
      if (!same) {
        std::fprintf(stderr, "%s: state", path.c_str());
        for (double v : state) std::fprintf(stderr, " %g", v);
        std::fprintf(stderr, ": libcoil's tree");
        for (double v : actions) std::fprintf(stderr, " %g", v);
        std::fprintf(stderr, ", the arena's");
        for (double v : want.best.actions) std::fprintf(stderr, " %g", v);
        std::fprintf(stderr, "\n");
      }
      CHECK(same);
    } else {
      // No tree: no candidate, or fewer than mtm_min (the tree waits for
      // them, as the MI filter does).
      CHECK(d.outcome == COIL_OUTCOME_MATCHED || informative < config.mtm_min);
    }
    // Odometer: the last channel fastest; done when the first wraps.
    bool done = true;
    for (std::size_t k = perception.size(); k-- > 0;) {
      if (++at[k] < layout[perception[k]].labels.size()) {
        done = false;
        break;
      }
      at[k] = 0;
    }
    if (done) break;
  }
}

}  // namespace

int main() {
  for (int run = 0; run < 4; ++run) {
    const int distractors = run % 2 == 0 ? 0 : 2;
    ArenaConfig cfg;
    std::string error;
    CHECK(init_settings(cfg.learner, &error));
    cfg.channels.distractors.count = distractors;
    if (run >= 2) {  // short demonstrations: more states no item matches
      cfg.world.demo_seconds = 20;
      cfg.world.task2_cap = 20;
      cfg.world.task3_seconds = 20;
    }
    cfg.learner.config.mtm_capacity = 1024;  // every candidate of a trial stays
    for (int i = 0; i < 3; ++i) {
      const Tactic tactic = i == 0 ? Tactic::CW : i == 1 ? Tactic::ACW : Tactic::Mix;
      const std::string p1 = "arena_test_library_tree_1.rec", p2 = "arena_test_library_tree_2.rec",
                        p3 = "arena_test_library_tree_3.rec";
      const std::uint64_t base = 11 + std::uint64_t(run);
      run_trial1(cfg, tactic, i, trial_seed(base, 1, tactic, i), false, &p1);
      check_against_arena(cfg, p1, task1_layout(cfg.channels));
      run_trial2(cfg, tactic, i, trial_seed(base, 2, tactic, i), false, &p2);
      check_against_arena(cfg, p2, task2_layout(cfg.channels));
      run_trial3(cfg, tactic, i, trial_seed(base, 3, tactic, i), false, &p3);
      check_against_arena(cfg, p3, task3_layout(cfg.channels));
    }
  }
  std::printf("states compared %d, decided by the tree %d\n", compared, by_tree);
  CHECK(by_tree > 20);
  return checks_exit_status("arena_test_library_tree");
}
