#include "distractors.hpp"

#include <vector>

namespace arena {

namespace {
// A tag no other sub-stream of a trial uses (experiment.cpp's are 1..9).
constexpr std::uint64_t kDistractorStream = 0x44495354u;  // "DIST"
}  // namespace

std::uint64_t distractor_seed(std::uint64_t trial_seed, int index) {
  return derive_seed(trial_seed, kDistractorStream, static_cast<std::uint64_t>(index));
}

DistractorProcess::DistractorProcess(int labels, double hold_min, double hold_max,
                                     std::uint64_t seed)
    : rng_(seed), labels_(labels), hold_min_(hold_min), hold_max_(hold_max) {
  draw();
}

void DistractorProcess::draw() {
  // Label first, then duration: a fixed order of draws per hold.
  label_ = static_cast<double>(rng_.below(static_cast<std::uint32_t>(labels_)));
  since_ = until_;
  until_ = since_ + rng_.uniform(hold_min_, hold_max_);
}

double DistractorProcess::value_at(double t) {
  while (t >= until_) draw();
  return label_;
}

Distractors::Distractors(const DistractorParams& p, std::uint64_t trial_seed) {
  procs_.reserve(static_cast<std::size_t>(p.count));
  for (int i = 0; i < p.count; ++i) {
    procs_.emplace_back(p.labels, p.hold_min, p.hold_max, distractor_seed(trial_seed, i));
  }
}

void Distractors::sample(double t, std::vector<double>& out) {
  for (DistractorProcess& d : procs_) out.push_back(d.value_at(t));
}

}  // namespace arena
