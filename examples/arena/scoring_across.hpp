// The paper's key-state scoring (scoring.hpp), once per context of the
// perception channels that are not the paper's -- every combination of
// distractor values (combinations.hpp), the distance bands of --perception
// distance, the clear line of fire of --perception line_of_fire -- and
// the trial's score as the mean over the contexts (docs/ARENA.md, "Scoring
// across distractor values").  With one empty context it is the paper's
// scoring exactly.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "scoring.hpp"

namespace arena {

// A learner's decision for a whole perceptual state (every perception
// channel, in declaration order): coil_query, the peer, a re-selection.
using Decider = std::function<StateDecision(const std::vector<double>& perception)>;

// The values of the channels after the paper's, appended to a key state:
// `visible` when the key state has a target in view, `none` when it has
// none (a distance band cannot be given then).
struct Context {
  std::vector<double> visible, none;
};

// Contexts: for every extra value list (e.g. distance bands; one empty
// list when the channel is off) and every distractor combination, the
// extra values then the combination.  `none_extra` replaces the extra
// values in `none`.
std::vector<Context> make_contexts(const std::vector<std::vector<double>>& extra,
                                   const std::vector<double>& none_extra,
                                   const std::vector<std::vector<double>>& combinations);

struct Mean1 {
  double percent = 0;                                            // mean of 0/25/50/75/100
  std::array<double, 5> bucket{};                                // share at 100, 75, 50, 25, 0
  std::array<double, kTableIPolicies> policy{};                  // share closest to each
  std::array<std::array<double, 4>, kTask1Classes> act_share{};  // class x Act1
  std::array<Act1, kTask1Classes> learned{};                     // per class, the most frequent act
  int best_policy = 0;  // the largest share (ties: O1, O2, NO1, NO2)
  int contexts = 0;
  int ties = 0;                                    // tied states, over every context
  std::array<StateDecision, kTask1Classes> first;  // the decisions in the first context
};
Mean1 score_task1_across(const Decider& decide, const std::vector<Context>& contexts);

// Every field the mean over the contexts (G/S/T/B: the share of contexts in
// each category; credit: per class), ties the sum.  `first` (may be null)
// gets the decisions in the first context, the seven scored classes.
Score2 score_task2_across(const Decider& decide, const std::vector<Context>& contexts,
                          Policy2* first = nullptr);

// The share of contexts in which the decision for `key` fires (a tie
// counts half), `key` being a state with a target in view.
double firing_share(const Decider& decide, const std::vector<double>& key,
                    const std::vector<Context>& contexts);

// Task 3: per class the share of contexts whose decision is optimal, the
// percent the mean; `first` (may be null) the decisions in the first
// context, the ten scored classes.
Score3 score_task3_across(const Decider& decide, const std::vector<Context>& contexts,
                          Policy3* first = nullptr);

}  // namespace arena
