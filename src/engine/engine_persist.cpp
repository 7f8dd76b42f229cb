// Engine::persist: which component holds each section's state, and the
// engine's own (docs/FORMAT.md "LRNR").  The channels and the
// configuration (SCHM, CONF) are written by persist/model.cpp from the
// public accessors and read back by building a new engine from them.
#include "engine/engine.hpp"
#include "persist/codec.hpp"
#include "persist/format.hpp"

namespace coil {

template <class Archive>
bool Engine::persist(std::uint32_t tag, Archive& ar) {
  constexpr double kHuge = 1.7976931348623157e308;  // finite
  const SideSpace& as = channels_.actions();
  const SideSpace& ps = channels_.perceptions();
  switch (tag) {
    case persist::kLearner: {
      ar.i32(mode_);
      ar.flag(has_time_);
      ar.real(last_t_, -kHuge, kHuge, "the last step's timestamp");
      ar.real(last_dt_, -kHuge, kHuge, "the last tick's length");
      ar.flag(candidates_arrived_);
      ar.u32(warned_);
      ar.u64(rng_);
      ar.flag(has_decision_);
      ar.u32(act_item_id_);
      ar.i32(act_item_kind_);
      ar.real(act_mi_, -kHuge, kHuge, "the last decision's I");
      ar.i32(act_outcome_);
      ar.check((mode_ == COIL_MODE_OBSERVE || mode_ == COIL_MODE_ACT) &&
                   act_item_kind_ >= COIL_ITEM_NONE && act_item_kind_ <= COIL_ITEM_EXPECTATION &&
                   act_outcome_ >= COIL_OUTCOME_NONE && act_outcome_ <= COIL_OUTCOME_TREE,
               "the mode is {}, the last decision's item kind {} and outcome {}", mode_,
               act_item_kind_, act_outcome_);
      ar.u8s(held_, channels_.count());
      ar.u8s(act_state_, ps.channel_count);
      ar.u8s(act_actions_, as.channel_count);
      for (std::uint32_t g = 0; g < channels_.count() && ar.ok(); ++g)
        ar.check(held_[g] < channels_.slot(g).label_count,
                 "channel {} holds label {} but has {} labels", g, held_[g],
                 channels_.slot(g).label_count);
      for (std::uint32_t k = 0; k < ps.channel_count && ar.ok(); ++k)
        ar.check(act_state_[k] < ps.slots[k].label_count,
                 "the last decision's state has label {} on perception channel {} ({} labels)",
                 act_state_[k], k, ps.slots[k].label_count);
      for (std::uint32_t k = 0; k < as.channel_count && ar.ok(); ++k)
        ar.check(act_actions_[k] < as.slots[k].label_count,
                 "the last decision has label {} on action channel {} ({} labels)", act_actions_[k],
                 k, as.slots[k].label_count);
      // The counters; the arena's and the allocator's belong to the
      // instance that holds them, not to what it learned.
      std::uint64_t* counters[] = {&stats_.ticks,
                                   &stats_.a_events,
                                   &stats_.a_events_cut,
                                   &stats_.p_events,
                                   &stats_.ap_events,
                                   &stats_.stm_evicted,
                                   &stats_.candidates,
                                   &stats_.candidates_evicted,
                                   &stats_.mi_runs,
                                   &stats_.items,
                                   &stats_.items_merged,
                                   &stats_.items_evicted,
                                   &stats_.timeline_evicted,
                                   &stats_.subevents_dropped,
                                   &stats_.pairs_dropped,
                                   &stats_.decisions,
                                   &stats_.relevant_channels,
                                   &stats_.relevant_capped,
                                   &stats_.span_sizes_dropped,
                                   &stats_.clock_resets};
      for (std::uint64_t* c : counters) ar.u64(*c);
      return true;
    }
    case persist::kSegments:
      timeline_.persist(ar, channels_);
      if (ar.ok()) segmenter_.persist(ar);
      return true;
    case persist::kStm:
      stm_.persist(ar, as, ps);
      return true;
    case persist::kMtm:
      mtm_.persist(ar, as, ps);
      return true;
    case persist::kLtm:
      ltm_.persist(ar, as, ps);
      return true;
    case persist::kRelevance:
      relevance_.persist(ar);
      return true;
    case persist::kWithheld:
      relevance_.persist_withheld(ar);
      return true;
    case persist::kEpisode:
      episode_.persist(ar, as, ps);
      return true;
    case persist::kMtmBatches:
      mtm_.persist_batches(ar);
      return true;
    case persist::kTreeDecision: {
      // The leaf numbers a node of a tree of at most 4 x mtm_capacity + 1
      // (the tree is refitted after a load, from the same candidates).
      CandidateTree::Leaf& l = act_tree_leaf_;
      ar.u32(l.number);
      ar.real(l.cases, 0.0, double(config_.mtm_capacity), "the last tree leaf's cases");
      ar.real(l.agreeing, 0.0, l.cases, "the last tree leaf's agreeing cases");
      ar.check(l.number <= 4 * std::uint64_t(config_.mtm_capacity) + 1 &&
                   (l.number != 0 || (l.cases == 0.0 && l.agreeing == 0.0)),
               "the last decision's tree leaf is {} with {} cases", l.number, l.cases);
      return true;
    }
    case persist::kLearnerAppended:
      ar.real(act_confidence_, 0.0, 1.0, "the last decision's confidence");
      ar.u32(act_expected_);
      ar.i32(act_surprise_);
      ar.check(act_surprise_ == 0 || act_surprise_ == 1, "the last decision's surprise is {}",
               act_surprise_);
      ar.u64(stats_.handbacks);
      ar.u64(stats_.handback_ticks);
      ar.u64(stats_.predictions);
      ar.u64(stats_.surprises);
      return true;
    default:
      return false;
  }
}

template bool Engine::persist(std::uint32_t, persist::Writer&);
template bool Engine::persist(std::uint32_t, persist::Reader&);

}  // namespace coil
