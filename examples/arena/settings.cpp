// The research knobs are set through coil/coil_experimental.h, which may
// change in any release: the arena sweeps them (docs/ARENA.md).
#define COIL_EXPERIMENTAL_API
#include "settings.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "coil/coil_experimental.h"

namespace arena {

namespace {

// XP: an experimental knob (coil_config_set_experimental), offset the knob.
enum class Type { U32, U64, F64, I32, XP };

struct Named {
  const char* name;
  int value;
};

const Named kMeasures[] = {{"bits", COIL_MI_BITS}, {"normalised_min", COIL_MI_NORMALISED_MIN}};
const Named kSmoothing[] = {{"global", COIL_SMOOTHING_GLOBAL}, {"support", COIL_SMOOTHING_SUPPORT}};
const Named kConflict[] = {{"highest_mi", COIL_CONFLICT_HIGHEST_MI},
                           {"most_specific", COIL_CONFLICT_MOST_SPECIFIC},
                           {"narrowest", COIL_CONFLICT_NARROWEST}};
const Named kNoMatch[] = {{"none", COIL_NO_MATCH_NONE},
                          {"hold", COIL_NO_MATCH_HOLD},
                          {"random", COIL_NO_MATCH_RANDOM},
                          {"tree", COIL_NO_MATCH_TREE}};
const Named kPrototypes[] = {{"seed", COIL_PROTOTYPE_SEED},
                             {"centroid", COIL_PROTOTYPE_CENTROID},
                             {"majority", COIL_PROTOTYPE_MAJORITY}};
const Named kRecurrence[] = {{"stm", COIL_RECURRENCE_STM}, {"episodic", COIL_RECURRENCE_EPISODIC}};
const Named kScales[] = {{"ordinal", COIL_SCALE_ORDINAL}, {"nominal", COIL_SCALE_NOMINAL}};

struct Field {
  const char* name;
  Type type;
  std::size_t offset;
  const Named* names;
  std::size_t name_count;
};

#define ARENA_FIELD(n, t) \
  Field { #n, Type::t, offsetof(coil_config, n), nullptr, 0 }
#define ARENA_ENUM(n, table) \
  Field { #n, Type::I32, offsetof(coil_config, n), table, sizeof(table) / sizeof(table[0]) }
#define ARENA_KNOB(n, knob) \
  Field { #n, Type::XP, knob, nullptr, 0 }
#define ARENA_KNOB_ENUM(n, knob, table) \
  Field { #n, Type::XP, knob, table, sizeof(table) / sizeof(table[0]) }

const Field kFields[] = {
    ARENA_FIELD(stm_capacity, U32),
    ARENA_FIELD(t_a, F64),
    ARENA_FIELD(t_p, F64),
    ARENA_FIELD(mtm_capacity, U32),
    ARENA_FIELD(mtm_min, U32),
    ARENA_FIELD(mi_threshold, F64),
    ARENA_FIELD(max_segments_per_subevent, U32),
    ARENA_FIELD(max_span_channels, U32),
    ARENA_FIELD(max_a_event_seconds, F64),
    ARENA_FIELD(expectation_fallback, I32),
    ARENA_ENUM(no_match_policy, kNoMatch),
    ARENA_FIELD(seed, U64),
    ARENA_FIELD(ltm_capacity, U32),
    ARENA_FIELD(timeline_capacity, U32),
    ARENA_FIELD(max_pairs_per_ap_event, U32),
    ARENA_FIELD(max_subevents_per_event, U32),
    ARENA_ENUM(mi_measure, kMeasures),
    ARENA_ENUM(conflict_rule, kConflict),
    ARENA_FIELD(memory_budget, U64),
    ARENA_FIELD(min_a_subevent_seconds, F64),
    ARENA_FIELD(relevance_alpha, F64),
    ARENA_FIELD(max_relevant_channels, U32),
    ARENA_FIELD(handback_below, F64),
    // Experimental (coil_experimental.h): not in the stable coil_config.
    ARENA_KNOB(kappa, COIL_EXPERIMENTAL_KAPPA),
    ARENA_KNOB_ENUM(mi_smoothing, COIL_EXPERIMENTAL_MI_SMOOTHING, kSmoothing),
    ARENA_KNOB(skip_universal_categories, COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES),
    ARENA_KNOB_ENUM(item_prototype, COIL_EXPERIMENTAL_ITEM_PROTOTYPE, kPrototypes),
    ARENA_KNOB_ENUM(recurrence, COIL_EXPERIMENTAL_RECURRENCE, kRecurrence),
};

#undef ARENA_FIELD
#undef ARENA_ENUM
#undef ARENA_KNOB
#undef ARENA_KNOB_ENUM

const char* const kChannels[] = {"rotation",    "motion",   "bearing",        "firing",
                                 "affiliation", "distance", "friend_in_line", "kind"};

// distractor0, distractor1 ... (--distractors K).
bool is_distractor_name(const std::string& ch) {
  const std::string prefix = "distractor";
  if (ch.size() <= prefix.size() || ch.compare(0, prefix.size(), prefix) != 0) return false;
  for (std::size_t i = prefix.size(); i < ch.size(); ++i) {
    if (ch[i] < '0' || ch[i] > '9') return false;
  }
  return true;
}

bool parse_number(const std::string& v, double* out) {
  if (v.empty()) return false;
  char* end = nullptr;
  double d = std::strtod(v.c_str(), &end);
  if (*end != '\0' || !std::isfinite(d)) return false;
  *out = d;
  return true;
}

bool lookup(const Named* names, std::size_t n, const std::string& v, int* out) {
  for (std::size_t i = 0; i < n; ++i) {
    if (v == names[i].name) {
      *out = names[i].value;
      return true;
    }
  }
  return false;
}

}  // namespace

bool init_settings(LearnerSettings& s, std::string* error) {
  coil_status st = coil_config_init(&s.config, sizeof s.config);
  if (st != COIL_OK) {
    if (error) *error = std::string("coil_config_init: ") + coil_error_get(nullptr);
    return false;
  }
  // The paper sets firing far from not firing (§VI-B).
  s.channels["firing"].has_weight = true;
  s.channels["firing"].weight = 4.0;
  // Affiliation is a class without order (DESIGN.md "Metrics").
  s.channels["affiliation"].has_scale = true;
  s.channels["affiliation"].scale = COIL_SCALE_NOMINAL;
  // So is bearing, whose "nothing visible" the paper had to encode as 100
  // to push it away: on the ordinal scale r_p = 100 around "none" holds
  // "ahead" and "clockwise" too (docs/ARENA.md).
  s.channels["bearing"].has_scale = true;
  s.channels["bearing"].scale = COIL_SCALE_NOMINAL;
  return true;
}

bool set_learner_param(LearnerSettings& s, const std::string& name, const std::string& value,
                       std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = "--set " + name + "=" + value + ": " + why;
    return false;
  };
  const std::size_t dot = name.find('.');
  if (dot != std::string::npos) {
    const std::string ch = name.substr(0, dot), field = name.substr(dot + 1);
    bool known = is_distractor_name(ch);
    for (const char* c : kChannels) known = known || ch == c;
    if (!known)
      return fail("no channel '" + ch +
                  "' (rotation, motion, bearing, firing, affiliation, distance, friend_in_line, "
                  "kind, distractorN)");
    ChannelOverride& o = s.channels[ch];
    if (field == "weight") {
      double d = 0.0;
      if (!parse_number(value, &d) || !(d > 0.0)) return fail("a weight is a number > 0");
      o.has_weight = true;
      o.weight = d;
    } else if (field == "scale") {
      int sc = 0;
      if (!lookup(kScales, 2, value, &sc)) return fail("a scale is ordinal or nominal");
      o.has_scale = true;
      o.scale = sc;
    } else {
      return fail("a channel has 'weight' and 'scale'");
    }
    s.applied.push_back(name + "=" + value);
    return true;
  }
  for (const Field& f : kFields) {
    if (name != f.name) continue;
    char* base = f.type == Type::XP ? nullptr : reinterpret_cast<char*>(&s.config) + f.offset;
    double d = 0.0;
    int e = 0;
    if (f.names && lookup(f.names, f.name_count, value, &e)) {
      d = e;
    } else if (!parse_number(value, &d)) {
      return fail("not a number" + std::string(f.names ? " or a name" : ""));
    }
    switch (f.type) {
      case Type::U32:
        if (d < 0 || d > 4294967295.0 || d != std::floor(d)) return fail("not a count");
        *reinterpret_cast<uint32_t*>(base) = static_cast<uint32_t>(d);
        break;
      case Type::U64:
        if (d < 0 || d != std::floor(d)) return fail("not a count");
        *reinterpret_cast<uint64_t*>(base) = static_cast<uint64_t>(d);
        break;
      case Type::I32:
        if (d != std::floor(d) || std::fabs(d) > 2147483647.0) return fail("not an integer");
        *reinterpret_cast<int32_t*>(base) = static_cast<int32_t>(d);
        break;
      case Type::F64:
        *reinterpret_cast<double*>(base) = d;
        break;
      case Type::XP:
        if (coil_config_set_experimental(&s.config, static_cast<int32_t>(f.offset), d) != COIL_OK)
          return fail(coil_error_get(nullptr));
        break;
    }
    s.applied.push_back(name + "=" + value);
    return true;
  }
  return fail("unknown parameter (see --help)");
}

std::vector<std::string> describe_config(const coil_config& c) {
  std::vector<std::string> out;
  for (const Field& f : kFields) {
    const char* base = f.type == Type::XP ? nullptr : reinterpret_cast<const char*>(&c) + f.offset;
    char buf[128];
    double knob = 0.0;
    switch (f.type) {
      case Type::U32:
        std::snprintf(buf, sizeof buf, "%s=%u", f.name, *reinterpret_cast<const uint32_t*>(base));
        break;
      case Type::U64:
        std::snprintf(buf, sizeof buf, "%s=%llu", f.name,
                      static_cast<unsigned long long>(*reinterpret_cast<const uint64_t*>(base)));
        break;
      case Type::I32: {
        int32_t v = *reinterpret_cast<const int32_t*>(base);
        const char* nm = nullptr;
        for (std::size_t i = 0; i < f.name_count; ++i) {
          if (f.names[i].value == v) nm = f.names[i].name;
        }
        if (nm) {
          std::snprintf(buf, sizeof buf, "%s=%s", f.name, nm);
        } else {
          std::snprintf(buf, sizeof buf, "%s=%d", f.name, v);
        }
        break;
      }
      case Type::F64:
        std::snprintf(buf, sizeof buf, "%s=%g", f.name, *reinterpret_cast<const double*>(base));
        break;
      case Type::XP: {
        coil_config_get_experimental(&c, static_cast<int32_t>(f.offset), &knob);
        const char* nm = nullptr;
        for (std::size_t i = 0; i < f.name_count; ++i) {
          if (static_cast<double>(f.names[i].value) == knob) nm = f.names[i].name;
        }
        if (nm) {
          std::snprintf(buf, sizeof buf, "%s=%s", f.name, nm);
        } else {
          std::snprintf(buf, sizeof buf, "%s=%g", f.name, knob);
        }
        break;
      }
    }
    out.emplace_back(buf);
  }
  return out;
}

std::vector<std::string> learner_param_names() {
  std::vector<std::string> out;
  for (const Field& f : kFields) out.emplace_back(f.name);
  for (const char* c : kChannels) {
    out.push_back(std::string(c) + ".weight");
    out.push_back(std::string(c) + ".scale");
  }
  return out;
}

}  // namespace arena
