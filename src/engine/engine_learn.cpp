// Observe mode: one tick through segmentation, co-occurrence, recurrence
// and mutual-information filtering.
#include <cstring>

#include "cooccurrence/ap_events.hpp"
#include "engine/engine.hpp"
#include "segmentation/subevents.hpp"

namespace coil {

void Engine::observe_tick(double t) {
  candidates_arrived_ = false;
  ClosedAEvent closed{0, 0, 0, 0, false};
  bool closes = segmenter_.closes(t, held_, &closed);
  if (closes) {
    close_a_event(closed);
    tree_is_stale();
  }
  bool dropped = false;
  const bool had_record = !timeline_.empty();
  const std::uint64_t last = had_record ? timeline_.last_seq() : 0;
  if (segmenter_.advance(t, held_, closes, &dropped)) ++stats_.p_events;
  if (dropped) ++stats_.timeline_evicted;
  // A new record closes the previous one: its labels held until now.
  if (had_record && timeline_.last_seq() != last)
    relevance_.observe(timeline_.labels(last), t - timeline_.start(last), held_, last_dt_);
  // Tested here so that the idle tick (most ticks) makes no call.
  if (candidates_arrived_) filter_candidates(t);
}

void Engine::warn_once(Cause cause, const char* text) {
  if (warned_ & cause) return;
  warned_ |= cause;
  log(COIL_LOG_WARNING, text);
}

void Engine::close_a_event(const ClosedAEvent& a) {
  ++stats_.a_events;
  if (a.cut) ++stats_.a_events_cut;
  const SideSpace& as = channels_.actions();
  const SideSpace& ps = channels_.perceptions();
  const std::uint32_t r = config_.timeline_capacity, s = config_.max_subevents_per_event;
  const std::uint32_t dims = as.dims > ps.dims ? as.dims : ps.dims;

  // Every buffer here is written before it is read (segments, P-events
  // and triples up to the count returned; tmp, bits and recurred cleared by
  // their users), so none is zero-filled.
  Arena::Mark mark = scratch_.mark();
  Segment* a_segments = scratch_.alloc_array_uninit<Segment>(r);
  Segment* p_segments = scratch_.alloc_array_uninit<Segment>(r);
  PEventRange* p_events = scratch_.alloc_array_uninit<PEventRange>(r);
  double* tmp = scratch_.alloc_array_uninit<double>(2 * std::size_t(dims));
  SubeventSet xa, xp;
  bool ok = xa.init(scratch_, s, as.dims) && xp.init(scratch_, s, ps.dims);
  std::uint64_t* bits = scratch_.alloc_array_uninit<std::uint64_t>(coinciding_bitset_words(s, s));
  Triple* triples = scratch_.alloc_array_uninit<Triple>(s);
  std::uint8_t* recurred = scratch_.alloc_array_uninit<std::uint8_t>(s);
  if (!ok || !a_segments || !p_segments || !p_events || !tmp || !bits || !triples || !recurred) {
    // Cannot happen: scratch is sized from the capacities.  Never fail the
    // tick; drop the event and say so.
    scratch_.release(mark);
    log(COIL_LOG_WARNING, "scratch arena too small: an A-event was dropped");
    return;
  }

  // Only the perception channels the expert's actions depend on take part
  // (relevance/relevance.hpp): they alone split P-events and segments and
  // enter P-spans.
  relevance_.update();
  const Span relevant = relevance_.collected();
  stats_.relevant_channels = static_cast<std::uint64_t>(span_size(relevance_.relevant()));
  stats_.relevant_capped = relevance_.capped();
  if (relevance_.capped() > 0)
    warn_once(kRelevantCapped,
              "more perception channels pass the relevance test than max_relevant_channels: "
              "the weakest are left out (coil_stats.relevant_capped)");

  SubeventLimits a_limits{config_.max_segments_per_subevent, config_.max_span_channels, true,
                          config_.min_a_subevent_seconds};
  a_limits.tick_seconds = last_dt_;
  SubeventLimits p_limits{config_.max_segments_per_subevent, config_.max_span_channels, false, 0.0};
  p_limits.allowed = relevant;
  p_limits.window_start = a.start;
  p_limits.window_end = a.end;
  const std::uint64_t dropped_before = stats_.subevents_dropped,
                      pairs_before = stats_.pairs_dropped;
  auto count = [&](const SubeventCount& c) {
    stats_.subevents_dropped += c.dropped;
    if (c.dropped > 0) ++stats_.span_sizes_dropped;
  };
  std::uint32_t na = read_segments(timeline_, channels_, COIL_KIND_ACTION, a.first_seq, a.last_seq,
                                   a.start, a.end, a_segments, r);
  count(enumerate_subevents(channels_, COIL_KIND_ACTION, a_segments, na, a_limits, tmp, tmp + dims,
                            xa));

  // P-events are split only by relevant channels: a channel collected on
  // trial would otherwise cut every P-event at its own changes, and the
  // relevant channels' subevents with it.
  // Once some channel is relevant, only relevant channels split P-events: a
  // channel collected on trial would otherwise cut every P-event at its own
  // changes, and the relevant channels' subevents with it.
  const Span splitting = relevance_.relevant() != 0 ? relevance_.relevant() : relevant;
  std::uint32_t np = overlapping_p_events(timeline_, a, p_events, r, &channels_,
                                          splitting & channels_.event_role_mask());
  if (np > 0) p_limits.max_occurrences = s / np;
  const RecurrenceParams rp{config_.t_a, config_.t_p};
  const bool episodic = config_.recurrence == COIL_RECURRENCE_EPISODIC;
  bool batch_start = true;  // the first candidate of this A-event
  // A P-event's room goes first to the spans over the relevant channels
  // alone, read from segments only they split; the spans that hold a
  // channel collected on trial get what is left (DESIGN.md "Fair caps": a
  // distractor's changes and its spans would otherwise crowd out the
  // relevant channels' pairs).
  const Span core = splitting & relevant;
  const Span on_trial = relevant & ~core;
  SubeventLimits core_limits = p_limits;
  core_limits.allowed = core;
  SubeventLimits trial_limits = p_limits;
  trial_limits.required = on_trial;
  for (std::uint32_t e = 0; e < np; ++e) {
    const PEventRange& pe = p_events[e];
    std::uint32_t n = read_segments(timeline_, channels_, COIL_KIND_PERCEPTION, pe.first_seq,
                                    pe.last_seq, pe.start, pe.end, p_segments, r, core);
    xp.clear();
    count(enumerate_subevents(channels_, COIL_KIND_PERCEPTION, p_segments, n, core_limits, tmp,
                              tmp + dims, xp));
    const std::uint32_t used = xp.occurrence_count();  // by the relevant channels' spans
    if (on_trial != 0) {
      trial_limits.max_occurrences =
          p_limits.max_occurrences > used ? p_limits.max_occurrences - used : 0;
      n = read_segments(timeline_, channels_, COIL_KIND_PERCEPTION, pe.first_seq, pe.last_seq,
                        pe.start, pe.end, p_segments, r, relevant);
      count(enumerate_subevents(channels_, COIL_KIND_PERCEPTION, p_segments, n, trial_limits, tmp,
                                tmp + dims, xp));
    }
    std::uint32_t nt = coinciding_pairs(xa, xp, bits, triples, s, &stats_.pairs_dropped, used);
    if (episodic)
      episode_.find_recurrences(xa, xp, triples, nt, recurred);
    else
      stm_.find_recurrences(as, ps, rp, xa, xp, triples, nt, scratch_, recurred);
    for (std::uint32_t i = 0; i < nt; ++i) {
      if (!recurred[i]) continue;
      const Triple& tr = triples[i];
      if (mtm_.push(xa.span(tr.a_value), xa.coords(tr.a_value), xp.span(tr.p_value),
                    xp.coords(tr.p_value), tr.perception_first, batch_start))
        ++stats_.candidates_evicted;
      ++stats_.candidates;
      batch_start = false;
      candidates_arrived_ = true;
    }
    if (episodic)
      stats_.stm_evicted += episode_.push(xa, xp, triples, nt);  // pairs forgotten
    else if (stm_.push(xa, xp, triples, nt, &stats_.pairs_dropped))
      ++stats_.stm_evicted;
    ++stats_.ap_events;
  }
  scratch_.release(mark);
  if (stats_.subevents_dropped != dropped_before)
    warn_once(kSubeventsDropped,
              "an event made more subevents than max_subevents_per_event: the largest spans were "
              "dropped (coil_stats.subevents_dropped); raise the cap or lower max_span_channels");
  if (stats_.pairs_dropped != pairs_before)
    warn_once(kPairsDropped,
              "an AP-event had more coinciding pairs than max_pairs_per_ap_event "
              "(coil_stats.pairs_dropped); raise the cap or lower max_span_channels");
}

void Engine::filter_candidates(double now) {
  if (!candidates_arrived_ || mtm_.size() < config_.mtm_min) return;
  candidates_arrived_ = false;
  // Items are made only over relevant channels: the filter runs on the
  // candidates whose P-span lies inside them.  The others stay in MTM as
  // evidence in waiting (a channel may prove relevant later).
  const Span relevant = relevance_.usable();
  auto inside = [relevant](const CandidateRef& c) { return (c.p_span & ~relevant) == 0; };
  std::uint32_t included = 0;
  for (std::uint32_t j = 0; j < mtm_.size(); ++j) included += inside(mtm_.at(j));
  if (included < config_.mtm_min) return;
  Arena::Mark mark = scratch_.mark();
  const std::uint32_t most = items_per_filter_run(config_);
  NewItem* made = scratch_.alloc_array_uninit<NewItem>(most);  // filled up to the count returned
  double* representative = scratch_.alloc_array<double>(channels_.actions().dims);
  // When some candidates are left out, the filter runs on a scratch copy of
  // the others, and its seeds and absorptions are mapped back.
  Mtm view;
  std::uint32_t* full_index = nullptr;
  const bool copy = included < mtm_.size();
  bool ok = made != nullptr && representative != nullptr;
  if (copy) {
    ok = view.init(scratch_, included, mtm_.a_dims(), mtm_.p_dims(), false) && ok;
    full_index = scratch_.alloc_array_uninit<std::uint32_t>(included);
    ok = ok && full_index != nullptr;
  }
  if (!ok) {
    scratch_.release(mark);
    log(COIL_LOG_WARNING, "scratch arena too small: mutual-information filtering skipped");
    return;
  }
  if (copy)
    for (std::uint32_t j = 0; j < mtm_.size(); ++j) {
      const CandidateRef c = mtm_.at(j);
      if (!inside(c)) continue;
      full_index[view.size()] = j;
      view.push(c.a_span, c.a, c.p_span, c.p, c.perception_first, false);
      if (c.absorbed) view.mark_absorbed(view.size() - 1);
    }
  ++stats_.mi_runs;
  const MiParams params{config_.kappa, config_.mi_threshold, config_.mi_smoothing,
                        config_.mi_measure, config_.skip_universal_categories != 0};
  std::uint32_t n = mi_filter_run(copy ? view : mtm_, channels_.actions(), channels_.perceptions(),
                                  params, scratch_, made, most);
  if (copy) {
    for (std::uint32_t j = 0; j < view.size(); ++j)
      if (view.at(j).absorbed) mtm_.mark_absorbed(full_index[j]);
    for (std::uint32_t i = 0; i < n; ++i) made[i].seed = full_index[made[i].seed];
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const NewItem& m = made[i];
    CandidateRef c = mtm_.at(m.seed);
    const double* a = c.a;
    if (config_.item_prototype != COIL_PROTOTYPE_SEED) a = representative_a(c, m, representative);
    Item item{0,          m.perception_first, c.a_span, c.p_span,  a,  c.p,
              m.radius_a, m.radius_p,         m.score,  m.support, now};
    Ltm::Added added = ltm_.add(channels_.actions(), channels_.perceptions(), item);
    if (added == Ltm::Added::merged) {
      ++stats_.items_merged;
    } else {
      if (added != Ltm::Added::refused) ++stats_.items;
      if (added == Ltm::Added::added_evicting || added == Ltm::Added::refused) {
        ++stats_.items_evicted;
        warn_once(kItemsEvicted,
                  "LTM is full: the item of least support x I was forgotten "
                  "(coil_stats.items_evicted); raise ltm_capacity");
      }
    }
    if (config_.log != nullptr && config_.log_level <= COIL_LOG_INFO) {
      char text[160];
      const char* how = added == Ltm::Added::merged ? "merged" : "new";
      const char* kind = m.perception_first ? "Motivation" : "Expectation";
      format_into(
          text, sizeof text, "{} {} item: I={:.4f} r_a={:.4f} r_p={:.4f} support={} at t={}",
          fmt::make_format_args(how, kind, m.score, m.radius_a, m.radius_p, m.support, now));
      log(COIL_LOG_INFO, text);
    }
  }
  scratch_.release(mark);
}

// A new item's A-prototype other than its seed's (config.item_prototype):
// the mean of the candidates inside both of its spheres (its seed's span
// and flag), or per channel the label most of them are nearest to.  Either
// is the "most representative" action of the unit when the seed sits at
// the edge of its cluster.
const double* Engine::representative_a(const CandidateRef& seed, const NewItem& item,
                                       double* out) const {
  const SideSpace& as = channels_.actions();
  const SideSpace& ps = channels_.perceptions();
  auto inside = [&](const CandidateRef& y) {
    return candidate_distance_a(as, seed, y) <= item.radius_a &&
           candidate_distance_p(ps, seed, y) <= item.radius_p;
  };
  std::memset(out, 0, sizeof(double) * as.dims);
  if (config_.item_prototype == COIL_PROTOTYPE_CENTROID) {
    std::uint32_t members = 0;
    for (std::uint32_t j = 0; j < mtm_.size(); ++j) {
      const CandidateRef y = mtm_.at(j);
      if (!inside(y)) continue;
      for (std::uint32_t d = 0; d < as.dims; ++d) out[d] += y.a[d];
      ++members;
    }
    for (std::uint32_t d = 0; d < as.dims; ++d) out[d] /= members;  // the seed is a member
    return out;
  }
  for (Span s = seed.a_span; s != 0; s &= s - 1) {
    const std::uint32_t k = static_cast<std::uint32_t>(__builtin_ctzll(s));
    std::uint32_t votes[kMaxLabels] = {0};
    for (std::uint32_t j = 0; j < mtm_.size(); ++j) {
      const CandidateRef y = mtm_.at(j);
      if (inside(y)) ++votes[as.nearest_label(k, y.a)];
    }
    std::uint32_t best = as.nearest_label(k, seed.a);  // ties keep the seed's label
    for (std::uint32_t l = 0; l < as.slots[k].label_count; ++l)
      if (votes[l] > votes[best]) best = l;
    as.set_pure(k, best, out);
  }
  return out;
}

void Engine::log(std::int32_t level, const char* text) const {
  if (config_.log != nullptr && level >= config_.log_level)
    config_.log(config_.log_user, level, text);
}

}  // namespace coil
