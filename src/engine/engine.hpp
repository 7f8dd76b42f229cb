// The engine: one object per instance that owns the stages of the pipeline
// and wires them together (features -> segmentation -> co-occurrence ->
// recurrence -> mutual information -> behaviour).  It lives at the start of
// the one block of memory the instance allocates; every buffer it uses is
// carved from the rest of that block.
#pragma once

#include <cstddef>
#include <cstdint>

#include "behaviour/act.hpp"
#include "behaviour/candidate_tree.hpp"
#include "behaviour/ltm.hpp"
#include "behaviour/select.hpp"
#include "coil/coil.h"
#include "engine/params.hpp"
#include "model/channels.hpp"
#include "mutual_information/filter.hpp"
#include "mutual_information/mtm.hpp"
#include "recurrence/episode.hpp"
#include "recurrence/stm.hpp"
#include "relevance/relevance.hpp"
#include "segmentation/segmenter.hpp"
#include "segmentation/timeline.hpp"
#include "support/arena.hpp"
#include "support/error.hpp"

namespace coil {

namespace recording {
class Recorder;
}

class Engine {
 public:
  // Bytes of the block an instance with this (validated) configuration
  // needs, everything included.
  static std::size_t block_bytes(const Config& config, const coil_channel_def* defs,
                                 std::uint32_t count);

  // Builds an engine in `block` (block_bytes() long, 64-aligned).
  static Engine* build(void* block, std::size_t bytes, const Config& config,
                       const coil_channel_def* defs, std::uint32_t count);

  const Config& config() const { return config_; }
  const ChannelSet& channels() const { return channels_; }
  ErrorText& error() const { return error_; }
  void* block() const { return block_; }
  std::size_t block_size() const { return block_size_; }

  coil_status push(std::uint32_t channel, double value);
  coil_status step(double timestamp, coil_decision* decision);
  coil_status set_mode(std::int32_t mode);
  // coil_clock_reset: the next step may carry any finite timestamp.
  // COIL_ERR_IO only when the recording's write failed (the clock did
  // restart).
  coil_status reset_clock();
  std::int32_t mode() const { return mode_; }

  coil_status query(const double* perception, std::uint32_t count, coil_decision* decision) const;
  coil_status policy(coil_policy_table* table) const;

  const Ltm& ltm() const { return ltm_; }
  const Mtm& mtm() const { return mtm_; }
  // The SVII-A tree as the candidates and usable channels are now: fitted
  // here, when a decision first needs it after a change (so observing
  // pays nothing for it), under const because what is fitted is derived
  // state, like a cache (an instance belongs to one thread at a time).
  const CandidateTree& tree() const {
    if (tree_stale_ && tree_.ready()) {
      tree_.fit(mtm_, channels_.actions(), channels_.perceptions(), relevance_.usable(),
                config_.mtm_min, scratch_);
      tree_stale_ = false;
    }
    return tree_;
  }
  // After a model file's sections are read: what is derived from them.
  void after_load() { tree_stale_ = true; }
  // The perception channels decisions may depend on (relevance gate; until
  // one clears the bar, the collected ones: Relevance::usable()).
  Span relevant_perceptions() const { return relevance_.usable(); }
  const Relevance& relevance() const { return relevance_; }
  void stats(coil_stats* out) const;

  // Model files (engine_persist.cpp, docs/FORMAT.md): the state of the
  // section with this tag (persist/format.hpp), written to a
  // persist::Writer or read from a persist::Reader into an engine just
  // built from the file's channels and configuration.  Returns false for a
  // tag that holds no engine state.
  template <class Archive>
  bool persist(std::uint32_t tag, Archive& ar);

  // Recording (src/recording/, coil_recording_start): the recorder that
  // observe-mode steps and clock restarts write to, or nullptr.  Attaching
  // one counts the allocation made for it in the stats.
  recording::Recorder* recorder() const { return recorder_; }
  void attach_recorder(recording::Recorder* r) {
    recorder_ = r;
    if (r != nullptr) ++stats_.allocator_calls;
  }

 private:
  Engine() = default;
  bool carve(Arena& arena, const coil_channel_def* defs, std::uint32_t count);
  static std::uint32_t items_per_filter_run(const coil_config& config);
  static std::size_t scratch_bytes(const coil_config& config, std::uint32_t a_dims,
                                   std::uint32_t p_dims, std::uint32_t action_channels,
                                   std::uint32_t perception_channels);

  // Learning (engine_learn.cpp).
  void observe_tick(double t);
  void close_a_event(const ClosedAEvent& a);
  // MTM or the usable channels may have changed (a closing A-event).
  void tree_is_stale() { tree_stale_ = true; }
  void filter_candidates(double now);
  void log(std::int32_t level, const char* text) const;
  // Logs `text` at warning level the first time `cause` happens.
  enum Cause : std::uint32_t {
    kSubeventsDropped = 1,
    kPairsDropped = 2,
    kRelevantCapped = 4,
    kItemsEvicted = 8
  };
  void warn_once(Cause cause, const char* text);
  // Closes the open A-event at `end` (when that is a finite time after the
  // last tick learned, `learned`) and files what it yields, when steps
  // were feeding the learner (`learning`: observe mode, or handed back);
  // the segmenter starts afresh either way.  A mode switch or a clock
  // reset ends it with the last tick, taken to be as long as the one
  // before it (close_at_last_tick); the end of a hand-back, at the tick the
  // instance acts again.
  void close_open_events(bool learning, double end, double learned);
  void close_at_last_tick(bool learning) {
    close_open_events(learning, last_t_ + last_dt_, last_t_);
  }
  const double* representative_a(const CandidateRef& seed, const NewItem& item, double* out) const;

  // Acting (engine_act.cpp, over behaviour/act.hpp, which actors share).
  ActModel act_model(const Label* item_actions) const;
  static const CandidateTree* tree_of(const void* engine);  // ActModel::tree_of: tree(), fitted
  // Calls use(ActModel, ActWork) with both carved from the scratch arena.
  template <class Use>
  void with_act_model(Use&& use) const;
  Decided decide(const Label* perception_labels, std::uint64_t* rng, Selection* sel) const;
  // What an act-mode tick did, for the recorder: acted, learned a tick
  // handed back, acted again after a hand-back (its events closed), or
  // closed a hand-back and, less sure on what it filed, handed back again
  // (its events closed, then this tick learned).
  enum class ActTick { acted, handed_back, handback_ended, handback_restarted };
  // `previous_t`: the step before this one.
  ActTick act_tick(double t, double previous_t, coil_decision* decision);
  // Act mode, the last decision handed back: the instance observes what
  // the host pushes (config_.handback_below).
  bool handing_back() const {
    return mode_ == COIL_MODE_ACT && has_decision_ && act_outcome_ == COIL_OUTCOME_HANDED_BACK;
  }
  // Whether steps feed the learner: observe mode, or handed back.
  bool observing() const { return mode_ == COIL_MODE_OBSERVE || handing_back(); }
  void write_decision(std::int32_t outcome, const Selection& sel, coil_decision* out) const;

  Config config_{};
  ChannelSet channels_;
  Timeline timeline_;
  Segmenter segmenter_;
  Stm stm_;          // COIL_RECURRENCE_STM (a token one otherwise)
  Episode episode_;  // COIL_RECURRENCE_EPISODIC (a token one otherwise)
  Mtm mtm_;
  Ltm ltm_;
  // The SVII-A tree on MTM's candidates (COIL_NO_MATCH_TREE; otherwise
  // carved empty), refitted by tree() after a closing A-event (when MTM
  // and the usable channels may have changed) or a load.
  mutable CandidateTree tree_;
  mutable bool tree_stale_ = true;
  Relevance relevance_;
  mutable Arena scratch_;
  mutable ErrorText error_;

  Label* held_ = nullptr;         // the tick being built, one label per channel
  Label* act_state_ = nullptr;    // perception labels of the last decision
  Label* act_actions_ = nullptr;  // its action labels
  std::uint32_t act_item_id_ = COIL_NO_ITEM;
  std::int32_t act_item_kind_ = COIL_ITEM_NONE;
  double act_mi_ = 0.0;
  double act_confidence_ = 0.0;
  std::uint32_t act_expected_ = COIL_NO_ITEM;  // the last decision's prediction
  std::int32_t act_surprise_ = 0;
  CandidateTree::Leaf act_tree_leaf_;  // the SVII-A tree's leaf that decided
  std::int32_t act_outcome_ = COIL_OUTCOME_NONE;
  bool has_decision_ = false;

  std::int32_t mode_ = COIL_MODE_OBSERVE;
  bool has_time_ = false;
  double last_t_ = 0.0;
  double last_dt_ = 0.0;
  bool candidates_arrived_ = false;
  std::uint32_t warned_ = 0;  // Cause bits already logged
  std::uint64_t rng_ = 0;
  recording::Recorder* recorder_ = nullptr;

  coil_stats stats_{};
  void* block_ = nullptr;
  std::size_t block_size_ = 0;
  std::size_t main_used_ = 0;
};

}  // namespace coil
