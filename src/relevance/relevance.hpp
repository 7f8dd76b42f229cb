// Channel relevance: which perception channels carry evidence about what
// the expert does (docs/DESIGN.md "Relevance").
//
// A real bot perceives far more than its task depends on.  Every channel
// that enters a P-span multiplies the subevents, the candidates and the
// chance correlations the mutual-information search can latch onto (with
// 3-label distractors a single-channel category matches a third of the
// firing events by chance, and the search keeps the best of many).  So a
// perception channel takes part in learning only once the demonstration
// shows, beyond chance, that the expert's actions depend on it.
//
// The evidence: for every (action channel a, perception channel c), the
// time each pair of labels (a = x, c = y) was held, and how many runs of
// constant (x, y) there were.  The plug-in mutual information of the
// time-weighted joint, times twice the number of runs, is a G statistic
// (runs, not ticks, are the independent observations, so neither the tick
// rate nor a long hold inflates it).  Against the chi-square distribution
// with (labels seen on a - 1)(labels seen on c - 1) degrees of freedom
// (Wilson-Hilferty), a channel is relevant when its best z-score over the
// action channels clears the quantile of 1 - alpha / (perception channels x
// action channels): a Bonferroni bound on mistaking an independent channel
// for a relevant one.  At most `max_relevant` channels are kept, the
// strongest first.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/channels.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"

namespace coil {

class Relevance {
 public:
  // alpha in [0, 1]: 1 makes every collected channel relevant, constant
  // ones included (no gate, the paper's behaviour); max_relevant >= 1.
  // `defs` size the tables (while the arena measures, `channels` is empty).
  bool init(Arena& arena, const ChannelSet& channels, const coil_channel_def* defs,
            std::uint32_t count, double alpha, std::uint32_t max_relevant);

  // Cells one instance keeps for these channels (the memory and the
  // per-update work are linear in it).
  static std::size_t cells(const coil_channel_def* defs, std::uint32_t count);

  // The labels `held` were in force for `seconds`, and were followed by
  // `next` (a change of some channel).  Called once per change record.
  void observe(const Label* held, double seconds, const Label* next);

  // Recomputes the relevant set from the evidence so far.
  void update();

  // Perception-side mask of the relevant channels: those that clear the
  // test.  Only items over them decide.
  Span relevant() const { return relevant_; }
  // The channels learning collects evidence on: the max_relevant strongest,
  // whether or not they clear the test yet (early in a demonstration no
  // channel does, and what is not collected then is lost).
  Span collected() const { return collected_; }
  // Channels that passed the test but were over max_relevant.
  std::uint32_t capped() const { return capped_; }
  // The channel's last z-score (its strongest action channel).
  double score(std::uint32_t perception_index) const { return score_[perception_index]; }

 private:
  const ChannelSet* channels_ = nullptr;
  std::uint32_t na_ = 0, np_ = 0;
  std::uint32_t max_relevant_ = 0;
  double z_critical_ = 0.0;  // standard-normal quantile of 1 - alpha / (na * np)
  bool admit_all_ = false;   // alpha >= 1
  // Cell (a, c, x, y) at pair_offset_[a * np + c] + x * labels(c) + y.
  std::uint32_t* pair_offset_ = nullptr;
  double* seconds_ = nullptr;
  std::uint64_t* runs_ = nullptr;  // per pair
  double* score_ = nullptr;        // per perception channel
  double* scratch_margin_ = nullptr;
  Span relevant_ = 0, collected_ = 0;
  std::uint32_t capped_ = 0;
};

// The standard normal quantile (Acklam's rational approximation, relative
// error below 1.2e-9), p in (0, 1).
double normal_quantile(double p);

// Wilson-Hilferty z-score of a chi-square statistic g with df degrees of
// freedom (df >= 1).
double chi_square_z(double g, double df);

}  // namespace coil
