#include "engine/bounds.hpp"

#include <algorithm>

#include "behaviour/candidate_tree.hpp"
#include "engine/params.hpp"
#include "relevance/relevance.hpp"

namespace coil {

WorkBound tick_work_bound(const coil_config& c, const coil_channel_def* defs, std::uint32_t count) {
  double action_dims = 0, perception_dims = 0, channels = count, most_labels = 1;
  double action_channels = 0, perception_channels = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const double d = defs[i].scale == COIL_SCALE_NOMINAL ? defs[i].label_count : 1;
    if (defs[i].kind == COIL_KIND_ACTION) {
      action_dims += d;
      ++action_channels;
    } else {
      perception_dims += d;
      ++perception_channels;
    }
    most_labels = std::max(most_labels, double(defs[i].label_count));
  }
  const double r = c.timeline_capacity;        // records, and so P-events and segments
  const double s = c.max_subevents_per_event;  // subevent occurrences of one side
  const double q = c.max_pairs_per_ap_event;   // pairs an STM entry keeps
  const double stm = c.stm_capacity;
  const double n = c.mtm_capacity;
  const double span = std::min<double>(c.max_span_channels,
                                       std::max(action_channels, double(c.max_relevant_channels)));
  const double distance = span * most_labels;  // one distance between two values
  const double dims = std::max(action_dims, perception_dims);

  struct Term {
    double steps;
    const char* cap;
  };
  // Closing an A-event (engine_learn.cpp), term by term:
  const Term terms[] = {
      // the relevance tables, once per A-event
      {double(Relevance::cells(defs, count)), "max_relevant_channels (or fewer labels)"},
      // segments of every P-event read from the timeline, twice (for the
      // spans over the relevant channels alone, then for those holding a
      // channel collected on trial)
      {2 * r * r * channels, "timeline_capacity"},
      // runs of up to max_segments_per_subevent segments, valued channel by
      // channel, on both sides (the P-side twice)
      {2 * r * double(c.max_segments_per_subevent) * double(c.max_segments_per_subevent) *
           channels,
       "max_segments_per_subevent"},
      // every subevent written and compared for equality with the others
      {2 * s * s * dims / 8 + 2 * s * dims, "max_subevents_per_event"},
      // coinciding pairs (the relevant channels' first)
      {2 * s * s, "max_subevents_per_event"},
      // recurrence against every STM entry: values compared, then pairs;
      // or each pair looked up in the episode, and one forgotten for it
      // (a scan of the episode) when it is full
      {recurrence_of(c) == COIL_RECURRENCE_EPISODIC ? s * (dims + stm * q)
                                                    : stm * (2 * s * q * distance + q * s * s),
       "stm_capacity"},
      // candidates into MTM
      {s * s * (action_dims + perception_dims) / 8, "max_subevents_per_event"},
      // COIL_NO_MATCH_TREE: the SVII-A tree refitted on a full MTM
      {c.no_match_policy == COIL_NO_MATCH_TREE
           ? CandidateTree::fit_steps(n, perception_channels, action_channels)
           : 0.0,
       "mtm_capacity"},
  };
  WorkBound b{0, 0, "timeline_capacity"};
  double largest = 0;
  for (const Term& t : terms) {
    b.closing += t.steps;
    if (t.steps > largest) {
      largest = t.steps;
      b.dominant_cap = t.cap;
    }
  }
  // The MI search: every seed against every candidate (the distances), and
  // the tables over the distinct radii.  Its worst case seen, every
  // prototype distinct (bench_mi MiFilterLarge/fast_continuous), grows as
  // N^3 and took about N^3 / 46 ns at N = 2000; N^3 / 32 steps keeps a margin.
  b.filter = n * n * n / 32 + n * n * 2 * distance;
  if (b.filter > largest) b.dominant_cap = "mtm_capacity";
  return b;
}

coil_status check_work_bound(const coil_config& config, const coil_channel_def* defs,
                             std::uint32_t count, ErrorText& error, const char* fn) {
  const WorkBound b = tick_work_bound(config, defs, count);
  const double total = b.closing + b.filter;
  if (total <= kMaxTickSteps) return COIL_OK;
  return error.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: one tick could take {:.3g} steps with this config and these channels "
                   "(at most {:.3g}; docs/DESIGN.md \"Bounded cost\"): lower config->{}",
                   fn, total, kMaxTickSteps, b.dominant_cap);
}

}  // namespace coil
