// Irrelevant perception channels (--distractors K): each is a label that
// changes on its own, driven by a random process independent of the
// expert, the world and every other distractor.  They test whether the
// learner (and the peer) can ignore what has nothing to do with the task.
#pragma once

#include <cstdint>
#include <vector>

#include "coil/coil.h"
#include "rng.hpp"

namespace arena {

struct DistractorParams {
  int count = 0;               // K channels, named distractor0 .. distractorK-1
  int labels = 3;              // labels 0 .. labels-1, nominal scale
  int role = COIL_ROLE_EVENT;  // libcoil's default role
  double hold_min = 0.5;       // s: each label is held for a uniform duration
  double hold_max = 3.0;       //    in [hold_min, hold_max], then drawn again
};

// One distractor: holds a uniform-random label for a uniform-random
// duration, then draws again (possibly the same label).  Sampled at
// non-decreasing times; the draws depend only on the seed, never on how
// often it is sampled.
class DistractorProcess {
 public:
  DistractorProcess(int labels, double hold_min, double hold_max, std::uint64_t seed);
  double value_at(double t);
  // When the label in force at the last value_at() was drawn, and until when
  // it holds (for tests).
  double held_since() const { return since_; }
  double held_until() const { return until_; }

 private:
  void draw();
  Rng rng_;
  int labels_;
  double hold_min_, hold_max_;
  double since_ = 0.0, until_ = 0.0;
  double label_ = 0.0;
};

// The K distractors of one trial, each seeded from the trial seed and its
// own index.
class Distractors {
 public:
  Distractors(const DistractorParams& p, std::uint64_t trial_seed);
  // Appends every distractor's label at time t to out.
  void sample(double t, std::vector<double>& out);
  int count() const { return static_cast<int>(procs_.size()); }

 private:
  std::vector<DistractorProcess> procs_;
};

// The seed of distractor `index` of the trial with seed `trial_seed`.
std::uint64_t distractor_seed(std::uint64_t trial_seed, int index);

}  // namespace arena
