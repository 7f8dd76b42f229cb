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
// The evidence is the expert's *onsets*: each change of an action channel
// a into a label x, with the label y that perception channel c held then.
// If a did not depend on c, the onsets into x would fall on c's labels in
// proportion to the time c spent at each while a was not x (the time x
// could have started).  The likelihood-ratio statistic of the observed
// counts against those shares is chi-square with (labels seen - 1) degrees
// of freedom per x.  Onsets are events, so neither the tick rate nor how
// long anything is held changes the count; and a rare action (a trigger
// pulled for a tenth of a second) weighs as much as a long one.  Onsets
// that cluster inside one run of c (a burst of shots at one target) are
// not independent: each x's statistic is divided by their dispersion, the
// Pearson statistic of the counts k in c's runs against each label's own
// rate, sum (k - rate_y l)^2 / (onsets), l a run's open time (at least 1:
// a Poisson stream of onsets has dispersion 1, a bursty one more).
//
// A marginal test misses a channel whose effect depends on another: in the
// paper's Task 2 the expert turns toward an enemy and away from a friend,
// so bearing alone says little, while bearing given affiliation says
// nearly everything.  So the strongest relevant channel becomes the
// *anchor*, and every other channel is also tested within each of the
// anchor's labels (the strata's statistics and degrees of freedom summed).
// The anchor has at most kAnchorLabels labels (the stratified tables are
// that many times the marginal ones); it changes only when another
// channel's marginal score beats it by kAnchorHysteresis, and its tables
// then start afresh.
//
// A channel's score is the larger of its two Wilson-Hilferty z-scores over
// the action channels.  It is relevant when the score clears the quantile
// of 1 - alpha / (2 x perception channels x action channels): a Bonferroni
// bound on mistaking an independent channel for a relevant one.  The
// relevant channels and the kTrialChannels strongest others are collected,
// at most `max_relevant`.
//
// The same tables say where the expert *withholds* an action: a label x of
// action channel a that the expert neither starts nor keeps while channel c
// holds y, though it starts x elsewhere (Task 2: the trigger is never
// pulled with a friend in the line of fire).  An item proposing x does not
// decide in such a state (DESIGN.md "Withheld actions"): holding back is the
// rest label, which never becomes an item, so without this nothing keeps a
// firing item from matching there.
#pragma once

#include <cstddef>
#include <cstdint>

#include "model/channels.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"

namespace coil {

// Where the demonstration shows the expert withholding an action, as of the
// last Relevance::update(): a flat copy that a decision reads, whether it
// belongs to an instance (pointing into its Relevance) or to a shared model
// (pointing into the model's block).  Empty (cells == nullptr): nothing is
// withheld.
struct WithheldTable {
  const std::uint8_t* cells = nullptr;  // marginal cells, then anchored ones
  const std::uint32_t* pair_offset = nullptr;
  std::size_t marginal_cells = 0;
  std::uint32_t np = 0, strata = 0;
  std::int32_t anchor = -1;

  // Bytes of `cells`: one per marginal and anchored cell.
  std::size_t size() const { return marginal_cells * (1 + std::size_t(strata)); }

  // Label x of action channel a while perception channel c (of lc labels)
  // holds y, the anchor holding s (-1: no anchor): withheld marginally, or
  // within the anchor's label.
  bool withholds(std::uint32_t a, std::uint32_t x, std::uint32_t c, std::uint32_t lc,
                 std::uint32_t y, std::int32_t s) const {
    const std::size_t cell = pair_offset[a * np + c] + std::size_t(x) * lc + y;
    if (cells[cell] != 0) return true;
    return s >= 0 && anchor >= 0 && c != std::uint32_t(anchor) && std::uint32_t(s) < strata &&
           cells[marginal_cells + cell * strata + std::uint32_t(s)] != 0;
  }
};

class Relevance {
 public:
  // alpha in [0, 1]: 1 makes every collected channel relevant, constant
  // ones included (no gate, the paper's behaviour); max_relevant >= 1.
  // `defs` size the tables (while the arena measures, `channels` is empty).
  bool init(Arena& arena, const ChannelSet& channels, const coil_channel_def* defs,
            std::uint32_t count, double alpha, std::uint32_t max_relevant);

  // Cells one instance keeps for these channels, the anchored tables
  // included (the memory and the per-update work are linear in it).
  static std::size_t cells(const coil_channel_def* defs, std::uint32_t count);

  // The labels `held` were in force for `seconds`, and were followed by
  // `next` (a change of some channel), `tick` the last tick's length.
  // Called once per change record.
  void observe(const Label* held, double seconds, const Label* next, double tick);

  // Recomputes the relevant set from the evidence so far, called at each
  // closing A-event.  A recomputation visits every cell; with large label
  // counts (millions of cells) it runs only once enough calls have paid for
  // it at kUpdateCellsPerCall each, so its cost per A-event stays bounded
  // on average whatever the channels (small tables: every call).
  void update();

  // Perception-side mask of the relevant channels: those that clear the
  // test.  Only items over them decide.
  Span relevant() const { return relevant_; }
  // What learning and act mode use: the relevant channels, or, until one
  // clears the bar, the collected ones standing in (DESIGN.md "Relevance").
  Span usable() const { return relevant_ != 0 ? relevant_ : collected_; }
  // The channels learning collects candidates on: the relevant ones and the
  // kTrialChannels strongest others (early in a demonstration no channel is
  // relevant, and what is not collected then is lost), max_relevant in all.
  Span collected() const { return collected_; }
  // Channels that passed the test but were over max_relevant.
  std::uint32_t capped() const { return capped_; }
  // The channel's last z-score: its strongest action channel, the larger
  // of the marginal and the anchored test (-infinity: no evidence yet).
  double score(std::uint32_t perception_index) const { return score_[perception_index]; }
  // Its marginal test alone.
  double marginal_score(std::uint32_t perception_index) const {
    return marginal_[perception_index];
  }
  // The anchor's perception index, or -1 while no channel is relevant.
  std::int32_t anchor() const { return anchor_; }

  // Withheld actions as of the last update() (or load): empty with
  // relevance_alpha >= 1 (the paper's behaviour).
  WithheldTable withheld() const;
  // An action withheld where the expert does it at most this share of the
  // time it does it elsewhere, besides starting it less often than chance
  // (DESIGN.md "Withheld actions": 8 cost Task 2 half a point, 50 kept
  // firing in nearly every line-of-fire state).
  static constexpr double kWithheldOccupancy = 20.0;

  static constexpr std::uint32_t kAnchorLabels = 16;
  static constexpr double kUpdateCellsPerCall = 8192.0;
  // Channels collected on trial, beyond the relevant ones: learning gathers
  // their candidates so that a channel that proves relevant late finds
  // them, but every collected channel splits P-segments and widens the
  // spans, so only the strongest two (with 6 distractors in Task 2, all six
  // collected cost 4 points of mean correct against two).
  static constexpr std::uint32_t kTrialChannels = 2;
  static constexpr double kAnchorHysteresis = 1.0;

  // Model files: this state written to a persist::Writer or read from a
  // persist::Reader, which checks it (relevance_persist.cpp, docs/FORMAT.md).
  template <class Archive>
  void persist(Archive& ar);
  // The withheld actions of the last update() (docs/FORMAT.md "WHLD").
  template <class Archive>
  void persist_withheld(Archive& ar);

 private:
  // Picks the anchor from the marginal scores; a new anchor's tables start
  // empty.
  void choose_anchor();
  // Recomputes withheld_ from the tables (update(), and a load).
  void update_withheld();
  std::size_t withheld_size() const { return cells_ * (1 + std::size_t(strata_)); }
  // Marks in `out` (laid out as the tables) the labels of action channel a
  // withheld at each label of c, from one table or one stratum of it.
  void mark_withheld(std::uint32_t a, std::uint32_t pair, std::uint32_t la, std::uint32_t lc,
                     const double* seconds, const double* onsets, std::size_t row,
                     std::size_t column, std::uint8_t* out) const;
  // The onset statistic of one (a, c) table, or of one of its strata: the
  // cell (x, y) of the time and onset tables at x * row + y * column.
  // Adds the degrees of freedom to *df.
  double onset_g(std::uint32_t pair, std::uint32_t la, std::uint32_t lc, const double* seconds,
                 const double* onsets, std::size_t row, std::size_t column, double* df) const;

  const ChannelSet* channels_ = nullptr;
  std::uint32_t na_ = 0, np_ = 0;
  std::uint32_t max_relevant_ = 0;
  double z_critical_ = 0.0;  // standard-normal quantile of 1 - alpha / (2 na np)
  double log_alpha_ = 0.0;   // log(alpha / (2 na np)): the withheld test's bar
  bool admit_all_ = false;   // alpha >= 1
  // Cell (a, c, x, y) at pair_offset_[a * np + c] + x * labels(c) + y: the
  // seconds a = x and c = y were held, and the onsets into x at c = y.
  std::uint32_t* pair_offset_ = nullptr;
  std::size_t cells_ = 0;
  double* seconds_ = nullptr;
  double* onsets_ = nullptr;
  // For the dispersion of the onset counts across c's runs: per (a, c, x)
  // at (a * np + c) * la_max_ + x, the onsets into x and the open time (a
  // not x) in the current run of c; per cell (a, c, x, y), sums over c's
  // finished runs at label y of k, l, k^2, k l and l^2.
  struct OpenRun {
    double k = 0.0, l = 0.0;
  };
  struct RunSums {
    double k = 0.0, l = 0.0, kk = 0.0, kl = 0.0, ll = 0.0;
  };
  // Pearson dispersion of the onsets into x across c's runs, each label at
  // its own rate: sum over runs (k - rate_y l)^2 / (onsets into x), at
  // least 1 (a Poisson stream has 1, a bursty one more), 1 if undefined.
  double dispersion(std::uint32_t pair, std::uint32_t x, std::uint32_t lc) const;
  std::uint32_t la_max_ = 0;
  OpenRun* open_runs_ = nullptr;
  RunSums* run_sums_ = nullptr;
  Label* run_label_ = nullptr;  // per pair: c's label in the current run
  // The anchored tables: cell (a, c, x, y, s) at strata_ * cell + s.
  std::uint32_t strata_ = 0;  // min(kAnchorLabels, most labels of a perception channel)
  double* anchored_seconds_ = nullptr;
  double* anchored_onsets_ = nullptr;
  std::int32_t anchor_ = -1;
  double* score_ = nullptr;           // per perception channel: the larger test
  double* marginal_ = nullptr;        // per perception channel: the marginal test
  double* scratch_ = nullptr;         // 6 kMaxLabels + 2 doubles (onset_g, mark_withheld)
  std::uint8_t* withheld_ = nullptr;  // withheld_size() bytes, 0 or 1
  double update_credit_ = 0.0;        // cells' worth of recomputation paid for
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
