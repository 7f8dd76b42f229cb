#include "engine/params.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>

namespace coil {

void default_config(coil_config* c) {
  std::memset(c, 0, sizeof *c);
  c->struct_size = sizeof(coil_config);
  // The paper's values where it gives one (§V-D: STM 25, t_a = t_p = 0);
  // the rest chosen on the arena's evidence (docs/PARAMETERS.md).
  c->stm_capacity = 25;
  c->t_a = 0.0;
  c->t_p = 0.0;
  c->mtm_capacity = 384;
  c->mtm_min = 10;
  c->mi_threshold = 0.05;
  c->kappa = 1.0;
  c->max_segments_per_subevent = 1;
  c->max_span_channels = 4;
  c->max_a_event_seconds = 10.0;
  c->expectation_fallback = 1;
  c->no_match_policy = COIL_NO_MATCH_NONE;
  c->seed = 0x5EED;
  c->ltm_capacity = 64;
  c->timeline_capacity = 256;
  c->max_pairs_per_ap_event = 32;
  c->max_subevents_per_event = 128;
  c->mi_smoothing = COIL_SMOOTHING_GLOBAL;
  c->mi_measure = COIL_MI_NORMALISED_MIN;
  c->conflict_rule = COIL_CONFLICT_NARROWEST;
  c->memory_budget = 0;
  c->log_level = COIL_LOG_INFO;
  c->skip_universal_categories = 1;
  c->item_prototype = COIL_PROTOTYPE_SEED;
  c->min_a_subevent_seconds = 0.25;
  c->relevance_alpha = 0.3;
  c->max_relevant_channels = 6;
}

coil_status read_config(const coil_config* in, coil_config* out, ErrorText& error, const char* fn) {
  default_config(out);
  if (in == nullptr) return COIL_OK;
  constexpr std::size_t kFirstVersion =
      offsetof(coil_config, min_a_subevent_seconds) + sizeof(double);
  if (in->struct_size < kFirstVersion)
    return error.set(COIL_ERR_STRUCT_SIZE,
                     "{}: config->struct_size is {} (expected at least {}; fill the config with "
                     "coil_config_init)",
                     fn, in->struct_size, kFirstVersion);
  std::size_t n = in->struct_size < sizeof(coil_config) ? in->struct_size : sizeof(coil_config);
  std::memcpy(out, in, n);
  out->struct_size = sizeof(coil_config);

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
  if ((s = count_at_least(out->stm_capacity, 1, kBig, "stm_capacity"))) return s;
  if ((s = finite_at_least(out->t_a, 0.0, "t_a"))) return s;
  if ((s = finite_at_least(out->t_p, 0.0, "t_p"))) return s;
  if ((s = count_at_least(out->mtm_capacity, 1, kBig, "mtm_capacity"))) return s;
  if ((s = count_at_least(out->mtm_min, 1, kBig, "mtm_min"))) return s;
  if ((s = finite_at_least(out->mi_threshold, 0.0, "mi_threshold"))) return s;
  if ((s = finite_at_least(out->kappa, 0.0, "kappa"))) return s;
  if ((s = count_at_least(out->max_segments_per_subevent, 1, 1024, "max_segments_per_subevent")))
    return s;
  if ((s = count_at_least(out->max_span_channels, 1, 64, "max_span_channels"))) return s;
  if ((s = finite_at_least(out->max_a_event_seconds, 0.0, "max_a_event_seconds"))) return s;
  if ((s = finite_at_least(out->min_a_subevent_seconds, 0.0, "min_a_subevent_seconds"))) return s;
  if ((s = one_of(out->expectation_fallback, 1, "expectation_fallback"))) return s;
  if ((s = one_of(out->no_match_policy, COIL_NO_MATCH_RANDOM, "no_match_policy"))) return s;
  if ((s = count_at_least(out->ltm_capacity, 1, kBig, "ltm_capacity"))) return s;
  if ((s = count_at_least(out->timeline_capacity, 2, kBig, "timeline_capacity"))) return s;
  if ((s = count_at_least(out->max_pairs_per_ap_event, 1, 65535, "max_pairs_per_ap_event")))
    return s;
  if ((s = count_at_least(out->max_subevents_per_event, 1, 1u << 16, "max_subevents_per_event")))
    return s;
  if ((s = one_of(out->mi_smoothing, COIL_SMOOTHING_SUPPORT, "mi_smoothing"))) return s;
  if ((s = one_of(out->mi_measure, COIL_MI_NORMALISED_MIN, "mi_measure"))) return s;
  if ((s = one_of(out->conflict_rule, COIL_CONFLICT_NARROWEST, "conflict_rule"))) return s;
  if (out->reserved0 != 0 || out->reserved1 != 0 || out->reserved2 != 0 || out->reserved3 != 0)
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: config->reserved0, reserved1, reserved2 and reserved3 must be 0", fn);
  if ((s = one_of(out->item_prototype, COIL_PROTOTYPE_MAJORITY, "item_prototype"))) return s;
  if ((s = one_of(out->skip_universal_categories, 1, "skip_universal_categories"))) return s;
  if ((out->allocator.alloc == nullptr) != (out->allocator.free == nullptr))
    return error.set(COIL_ERR_NULL_ARGUMENT,
                     "{}: config->allocator has only one of alloc and free (give both or "
                     "neither)",
                     fn);
  if ((s = one_of(out->log_level, COIL_LOG_WARNING + 1, "log_level"))) return s;
  if (!(out->relevance_alpha >= 0.0 && out->relevance_alpha <= 1.0))
    return error.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: config->relevance_alpha is {} (expected 0..1; 1 lets every channel in)",
                     fn, out->relevance_alpha);
  if ((s = count_at_least(out->max_relevant_channels, 1, 64, "max_relevant_channels"))) return s;
  if (out->reserved4 != 0)
    return error.set(COIL_ERR_INVALID_ARGUMENT, "{}: config->reserved4 must be 0", fn);
  return COIL_OK;
}

}  // namespace coil
