// Which channels a trial declares: the paper's (imitator.hpp), then the
// richer perception of --perception, then the --distractors, always in that
// order; and the perception vector of a tick in the same order.
#pragma once

#include <string>
#include <vector>

#include "distractors.hpp"
#include "features.hpp"
#include "imitator.hpp"

namespace arena {

// coil_create takes at most 64 channels (coil.h).
constexpr int kMaxCoilChannels = 64;

struct PerceptionOptions {
  bool distance = false;      // Task 1: "distance", the attended vial's band
  bool line_of_fire = false;  // Task 2: "friend_in_line", 0/1
};

struct ChannelOptions {
  DistractorParams distractors;
  PerceptionOptions perception;
};

std::vector<ChannelSpec> task1_layout(const ChannelOptions& o);
std::vector<ChannelSpec> task2_layout(const ChannelOptions& o);
// Task 3: its channels then the distractors (--perception is not Task 3's).
std::vector<ChannelSpec> task3_layout(const ChannelOptions& o);

// The most distractors `task` (1, 2 or 3) can take besides its other channels.
int max_distractors(int task, const PerceptionOptions& p);

// Every perception channel's label, in declaration order: the key channels,
// the --perception ones that are on, then the distractors' labels.
std::vector<double> perception1(const Task1Labels& l, const PerceptionOptions& p,
                                const std::vector<double>& distractors);
std::vector<double> perception2(const Task2Labels& l, const PerceptionOptions& p,
                                const std::vector<double>& distractors);
std::vector<double> perception3(const Task3Labels& l, const std::vector<double>& distractors);

// Every channel's label (actions first, as declared).
std::vector<double> channels1(const Task1Labels& l, const PerceptionOptions& p,
                              const std::vector<double>& distractors);
std::vector<double> channels2(const Task2Labels& l, const PerceptionOptions& p,
                              const std::vector<double>& distractors);
std::vector<double> channels3(const Task3Labels& l, const std::vector<double>& distractors);

// "distractor0", "distractor1" ...
std::string distractor_name(int i);

}  // namespace arena
