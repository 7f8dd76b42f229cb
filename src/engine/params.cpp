#include "engine/params.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>

namespace coil {

namespace {

// The experimental knobs: where each lives in coil_config::experimental,
// its default and its range (an integer knob takes only whole values).
struct Knob {
  std::int32_t id;
  const char* name;
  double default_value;
  double min, max;
  bool integer;
};
constexpr Knob kKnobs[] = {
    {COIL_EXPERIMENTAL_KAPPA, "COIL_EXPERIMENTAL_KAPPA", 1.0, 0.0, HUGE_VAL, false},
    {COIL_EXPERIMENTAL_MI_SMOOTHING, "COIL_EXPERIMENTAL_MI_SMOOTHING", COIL_SMOOTHING_GLOBAL,
     COIL_SMOOTHING_GLOBAL, COIL_SMOOTHING_SUPPORT, true},
    {COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES, "COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES",
     1.0, 0.0, 1.0, true},
    {COIL_EXPERIMENTAL_ITEM_PROTOTYPE, "COIL_EXPERIMENTAL_ITEM_PROTOTYPE", COIL_PROTOTYPE_SEED,
     COIL_PROTOTYPE_SEED, COIL_PROTOTYPE_MAJORITY, true},
    {COIL_EXPERIMENTAL_RECURRENCE, "COIL_EXPERIMENTAL_RECURRENCE", COIL_RECURRENCE_STM,
     COIL_RECURRENCE_STM, COIL_RECURRENCE_EPISODIC, true},
};
constexpr std::int32_t kFirstKnob = 1000;
constexpr std::size_t kSlots = sizeof(coil_config::experimental) / sizeof(double);
static_assert(sizeof kKnobs / sizeof kKnobs[0] <= kSlots, "more knobs than storage");

const Knob* knob_of(std::int32_t id) {
  for (const Knob& k : kKnobs)
    if (k.id == id) return &k;
  return nullptr;
}
std::size_t slot_of(const Knob& k) { return static_cast<std::size_t>(k.id - kFirstKnob); }

bool in_range(const Knob& k, double v) {
  if (!(v >= k.min && v <= k.max) || !std::isfinite(v)) return false;
  return !k.integer || v == std::floor(v);
}

}  // namespace

void default_config(coil_config* c) {
  std::memset(c, 0, sizeof *c);
  c->struct_size = sizeof(coil_config);
  // The paper's values where it gives one (§V-D: STM 25, t_a = t_p = 0);
  // the rest chosen on the arena's evidence (docs/PARAMETERS.md).
  c->stm_capacity = 25;
  c->mtm_capacity = 384;
  c->mtm_min = 10;
  c->ltm_capacity = 64;
  c->timeline_capacity = 256;
  c->max_segments_per_subevent = 1;
  c->max_span_channels = 4;
  c->max_pairs_per_ap_event = 32;
  c->max_subevents_per_event = 128;
  c->max_relevant_channels = 6;
  c->expectation_fallback = 1;
  c->no_match_policy = COIL_NO_MATCH_TREE;
  c->mi_measure = COIL_MI_NORMALISED_MIN;
  c->conflict_rule = COIL_CONFLICT_NARROWEST;
  c->log_level = COIL_LOG_INFO;
  c->t_a = 0.0;
  c->t_p = 0.0;
  c->mi_threshold = 0.05;
  c->max_a_event_seconds = 10.0;
  c->min_a_subevent_seconds = 0.25;
  c->relevance_alpha = 0.1;
  c->seed = 0x5EED;
  c->memory_budget = 0;
  c->handback_below = 0.0;
  for (const Knob& k : kKnobs) c->experimental[slot_of(k)] = k.default_value;
}

coil_status set_experimental(coil_config* config, std::int32_t knob, double value, ErrorText& error,
                             const char* fn) {
  const Knob* k = knob_of(knob);
  if (k == nullptr)
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: knob is {}, which is no COIL_EXPERIMENTAL_* knob of this libcoil", fn,
                     knob);
  if (!in_range(*k, value))
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: value {} for knob {} is out of its range ({}{}..{})", fn, value, k->name,
                     k->integer ? "a whole number " : "", k->min, k->max);
  config->experimental[slot_of(*k)] = value;
  return COIL_OK;
}

coil_status get_experimental(const coil_config& config, std::int32_t knob, double* out,
                             ErrorText& error, const char* fn) {
  const Knob* k = knob_of(knob);
  if (k == nullptr)
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: knob is {}, which is no COIL_EXPERIMENTAL_* knob of this libcoil", fn,
                     knob);
  *out = config.experimental[slot_of(*k)];
  return COIL_OK;
}

coil_status read_config(const coil_config* in, Config* out, ErrorText& error, const char* fn) {
  coil_config& c = *out;
  default_config(&c);
  if (in != nullptr) {
    // struct_size is checked by the caller (check_struct_size): at least
    // the first version's, at most COIL_MAX_STRUCT_SIZE, any unknown tail zero.
    std::size_t n = in->struct_size < sizeof(coil_config) ? in->struct_size : sizeof(coil_config);
    std::memcpy(&c, in, n);
    c.struct_size = sizeof(coil_config);
  }

  auto count_at_least = [&](std::uint32_t v, std::uint32_t min, std::uint32_t max,
                            const char* name) -> coil_status {
    if (v < min || v > max)
      return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: config->{} is {} (expected {}..{})", fn,
                       name, v, min, max);
    return COIL_OK;
  };
  auto finite_at_least = [&](double v, double min, const char* name) -> coil_status {
    if (!std::isfinite(v) || v < min)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: config->{} is {} (expected a finite number >= {})", fn, name, v, min);
    return COIL_OK;
  };
  auto one_of = [&](std::int32_t v, std::int32_t max, const char* name) -> coil_status {
    if (v < 0 || v > max)
      return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: config->{} is {} (expected 0..{})", fn, name,
                       v, max);
    return COIL_OK;
  };
  constexpr std::uint32_t kBig = 1u << 20;
  coil_status s;
  // In the order of the fields.
  if ((s = count_at_least(c.stm_capacity, 1, kBig, "stm_capacity"))) return s;
  if ((s = count_at_least(c.mtm_capacity, 1, kBig, "mtm_capacity"))) return s;
  if ((s = count_at_least(c.mtm_min, 1, kBig, "mtm_min"))) return s;
  if ((s = count_at_least(c.ltm_capacity, 1, kBig, "ltm_capacity"))) return s;
  if ((s = count_at_least(c.timeline_capacity, 2, kBig, "timeline_capacity"))) return s;
  if ((s = count_at_least(c.max_segments_per_subevent, 1, 1024, "max_segments_per_subevent")))
    return s;
  if ((s = count_at_least(c.max_span_channels, 1, 64, "max_span_channels"))) return s;
  if ((s = count_at_least(c.max_pairs_per_ap_event, 1, 65535, "max_pairs_per_ap_event"))) return s;
  if ((s = count_at_least(c.max_subevents_per_event, 1, 1u << 16, "max_subevents_per_event")))
    return s;
  if ((s = count_at_least(c.max_relevant_channels, 1, 64, "max_relevant_channels"))) return s;
  if ((s = one_of(c.expectation_fallback, 1, "expectation_fallback"))) return s;
  if ((s = one_of(c.no_match_policy, COIL_NO_MATCH_TREE, "no_match_policy"))) return s;
  if ((s = one_of(c.mi_measure, COIL_MI_NORMALISED_MIN, "mi_measure"))) return s;
  if ((s = one_of(c.conflict_rule, COIL_CONFLICT_NARROWEST, "conflict_rule"))) return s;
  if ((s = one_of(c.log_level, COIL_LOG_WARNING + 1, "log_level"))) return s;
  if ((s = finite_at_least(c.t_a, 0.0, "t_a"))) return s;
  if ((s = finite_at_least(c.t_p, 0.0, "t_p"))) return s;
  if ((s = finite_at_least(c.mi_threshold, 0.0, "mi_threshold"))) return s;
  if ((s = finite_at_least(c.max_a_event_seconds, 0.0, "max_a_event_seconds"))) return s;
  if ((s = finite_at_least(c.min_a_subevent_seconds, 0.0, "min_a_subevent_seconds"))) return s;
  if (!(c.relevance_alpha >= 0.0 && c.relevance_alpha <= 1.0))
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: config->relevance_alpha is {} (expected 0..1; 1 lets every channel in)",
                     fn, c.relevance_alpha);
  // The private storage: each knob within its range, the unused slots 0.
  for (std::size_t i = 0; i < kSlots; ++i) {
    const Knob* k = knob_of(kFirstKnob + static_cast<std::int32_t>(i));
    const double v = c.experimental[i];
    const bool zero = v == 0.0 && !std::signbit(v);
    if (k == nullptr ? !zero : !in_range(*k, v))
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: config->experimental[{}] is {} (the private storage of "
                       "coil_experimental.h: set it only with coil_config_set_experimental)",
                       fn, i, v);
  }
  if ((c.allocator.alloc == nullptr) != (c.allocator.free == nullptr))
    return error.set(COIL_ERR_NULL_ARGUMENT,
                     "{}: config->allocator has only one of alloc and free (give both or "
                     "neither)",
                     fn);
  if (!(c.handback_below >= 0.0 && c.handback_below <= 1.0))
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: config->handback_below is {} (expected 0..1; 0 always acts)", fn,
                     c.handback_below);
  out->kappa = c.experimental[slot_of(*knob_of(COIL_EXPERIMENTAL_KAPPA))];
  out->mi_smoothing =
      static_cast<std::int32_t>(c.experimental[slot_of(*knob_of(COIL_EXPERIMENTAL_MI_SMOOTHING))]);
  out->skip_universal_categories = static_cast<std::int32_t>(
      c.experimental[slot_of(*knob_of(COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES))]);
  out->item_prototype = static_cast<std::int32_t>(
      c.experimental[slot_of(*knob_of(COIL_EXPERIMENTAL_ITEM_PROTOTYPE))]);
  out->recurrence =
      static_cast<std::int32_t>(c.experimental[slot_of(*knob_of(COIL_EXPERIMENTAL_RECURRENCE))]);
  if (out->recurrence == COIL_RECURRENCE_EPISODIC) {
    // The episode matches pairs exactly, and holds stm_capacity x
    // max_pairs_per_ap_event of them.
    if (c.t_a != 0.0 || c.t_p != 0.0)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: config->t_a is {} and config->t_p {}, but COIL_EXPERIMENTAL_RECURRENCE "
                       "is COIL_RECURRENCE_EPISODIC, which matches pairs exactly (set both to 0)",
                       fn, c.t_a, c.t_p);
    const std::uint64_t pairs = episode_pairs(c);
    if (pairs > kMaxEpisodePairs)
      return error.set(COIL_ERR_INVALID_ARGUMENT,
                       "{}: config->stm_capacity x config->max_pairs_per_ap_event is {}, the "
                       "pairs an episode holds with COIL_RECURRENCE_EPISODIC (at most {}: lower "
                       "stm_capacity)",
                       fn, pairs, kMaxEpisodePairs);
  }
  return COIL_OK;
}

}  // namespace coil
