// The research knobs are set through coil/coil_experimental.h, which may
// change in any release.
#define COIL_EXPERIMENTAL_API
#include "config_settings.hpp"

#include <coil/coil_experimental.h>
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "errors.hpp"

namespace coil_tool {

namespace {

// KNOB: an experimental knob (coil_config_set_experimental); offset is the knob.
enum class Type { U32, U64, I32, F64, KNOB };

struct Named {
  const char* name;
  int value;
};

const Named kNoMatch[] = {
    {"none", COIL_NO_MATCH_NONE}, {"hold", COIL_NO_MATCH_HOLD}, {"random", COIL_NO_MATCH_RANDOM}};
const Named kMeasures[] = {{"bits", COIL_MI_BITS}, {"normalised_min", COIL_MI_NORMALISED_MIN}};
const Named kConflict[] = {{"highest_mi", COIL_CONFLICT_HIGHEST_MI},
                           {"most_specific", COIL_CONFLICT_MOST_SPECIFIC},
                           {"narrowest", COIL_CONFLICT_NARROWEST}};
const Named kLogLevels[] = {{"debug", COIL_LOG_DEBUG},
                            {"info", COIL_LOG_INFO},
                            {"warning", COIL_LOG_WARNING},
                            {"nothing", COIL_LOG_WARNING + 1}};
const Named kSmoothing[] = {{"global", COIL_SMOOTHING_GLOBAL}, {"support", COIL_SMOOTHING_SUPPORT}};
const Named kPrototypes[] = {{"seed", COIL_PROTOTYPE_SEED},
                             {"centroid", COIL_PROTOTYPE_CENTROID},
                             {"majority", COIL_PROTOTYPE_MAJORITY}};

struct Field {
  const char* name;
  Type type;
  std::size_t offset;  // into coil_config, or the knob
  const Named* names;
  std::size_t name_count;
};

#define COIL_TOOL_FIELD(n, t) \
  Field { #n, Type::t, offsetof(coil_config, n), nullptr, 0 }
#define COIL_TOOL_ENUM(n, table) \
  Field { #n, Type::I32, offsetof(coil_config, n), table, sizeof(table) / sizeof(table[0]) }
#define COIL_TOOL_KNOB(n, knob, table, count) \
  Field { #n, Type::KNOB, knob, table, count }

// coil.h's order.
const Field kFields[] = {
    COIL_TOOL_FIELD(stm_capacity, U32),
    COIL_TOOL_FIELD(mtm_capacity, U32),
    COIL_TOOL_FIELD(mtm_min, U32),
    COIL_TOOL_FIELD(ltm_capacity, U32),
    COIL_TOOL_FIELD(timeline_capacity, U32),
    COIL_TOOL_FIELD(max_segments_per_subevent, U32),
    COIL_TOOL_FIELD(max_span_channels, U32),
    COIL_TOOL_FIELD(max_pairs_per_ap_event, U32),
    COIL_TOOL_FIELD(max_subevents_per_event, U32),
    COIL_TOOL_FIELD(max_relevant_channels, U32),
    COIL_TOOL_FIELD(expectation_fallback, I32),
    COIL_TOOL_ENUM(no_match_policy, kNoMatch),
    COIL_TOOL_ENUM(mi_measure, kMeasures),
    COIL_TOOL_ENUM(conflict_rule, kConflict),
    COIL_TOOL_ENUM(log_level, kLogLevels),
    COIL_TOOL_FIELD(t_a, F64),
    COIL_TOOL_FIELD(t_p, F64),
    COIL_TOOL_FIELD(mi_threshold, F64),
    COIL_TOOL_FIELD(max_a_event_seconds, F64),
    COIL_TOOL_FIELD(min_a_subevent_seconds, F64),
    COIL_TOOL_FIELD(relevance_alpha, F64),
    COIL_TOOL_FIELD(seed, U64),
    COIL_TOOL_FIELD(memory_budget, U64),
    COIL_TOOL_FIELD(handback_below, F64),
    COIL_TOOL_KNOB(kappa, COIL_EXPERIMENTAL_KAPPA, nullptr, 0),
    COIL_TOOL_KNOB(mi_smoothing, COIL_EXPERIMENTAL_MI_SMOOTHING, kSmoothing, 2),
    COIL_TOOL_KNOB(skip_universal_categories, COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES, nullptr,
                   0),
    COIL_TOOL_KNOB(item_prototype, COIL_EXPERIMENTAL_ITEM_PROTOTYPE, kPrototypes, 3),
};

#undef COIL_TOOL_FIELD
#undef COIL_TOOL_ENUM
#undef COIL_TOOL_KNOB

std::string names_of(const Field& f) {
  std::string s;
  for (std::size_t i = 0; i < f.name_count; ++i)
    s += (i ? ", " : "") + std::string(f.names[i].name);
  return s;
}

// Integers are read as integers (a u64 seed keeps all its bits).
bool parse_u64(const std::string& v, std::uint64_t* out) {
  if (v.empty() || v[0] == '-' || v[0] == '+') return false;
  errno = 0;
  char* end = nullptr;
  unsigned long long x = std::strtoull(v.c_str(), &end, 0);
  if (*end != '\0' || errno == ERANGE) return false;
  *out = x;
  return true;
}

bool parse_i64(const std::string& v, std::int64_t* out) {
  if (v.empty()) return false;
  errno = 0;
  char* end = nullptr;
  long long x = std::strtoll(v.c_str(), &end, 0);
  if (*end != '\0' || errno == ERANGE) return false;
  *out = x;
  return true;
}

bool parse_f64(const std::string& v, double* out) {
  if (v.empty()) return false;
  char* end = nullptr;
  double d = std::strtod(v.c_str(), &end);
  if (*end != '\0' || !std::isfinite(d)) return false;
  *out = d;
  return true;
}

std::string value_of(const coil_config& c, const Field& f) {
  const char* base = reinterpret_cast<const char*>(&c) + (f.type == Type::KNOB ? 0 : f.offset);
  double knob = 0;
  std::int64_t number = 0;
  switch (f.type) {
    case Type::U32:
      return fmt::format("{}", *reinterpret_cast<const std::uint32_t*>(base));
    case Type::U64:
      return fmt::format("{}", *reinterpret_cast<const std::uint64_t*>(base));
    case Type::F64:
      return fmt::format("{}", *reinterpret_cast<const double*>(base));
    case Type::I32:
      number = *reinterpret_cast<const std::int32_t*>(base);
      break;
    case Type::KNOB:
      coil_config_get_experimental(&c, static_cast<std::int32_t>(f.offset), &knob);
      if (!f.names) return fmt::format("{}", knob);
      number = static_cast<std::int64_t>(knob);
      break;
  }
  for (std::size_t i = 0; i < f.name_count; ++i) {
    if (f.names[i].value == number) return f.names[i].name;
  }
  return fmt::format("{}", number);
}

}  // namespace

void apply_setting(coil_config& config, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  auto fail = [&](const std::string& why) {
    throw ToolError(kExitUsage, "--set " + assignment + ": " + why);
  };
  if (eq == std::string::npos || eq == 0) fail("give it as NAME=VALUE");
  const std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const Field* field = nullptr;
  for (const Field& f : kFields) {
    if (name == f.name) field = &f;
  }
  if (!field) {
    if (name == "allocator" || name == "log" || name == "log_user" || name == "struct_size" ||
        name == "experimental")
      fail("'" + name + "' is a coil_config field a command line cannot set");
    fail("no setting '" + name + "' (the names: " + setting_names() + ")");
  }
  const Field& f = *field;
  char* base = reinterpret_cast<char*>(&config) + (f.type == Type::KNOB ? 0 : f.offset);
  // An enumeration's name stands for its number.
  std::string text = value;
  for (std::size_t i = 0; i < f.name_count; ++i) {
    if (value == f.names[i].name) text = std::to_string(f.names[i].value);
  }
  const std::string names = f.names ? " or one of " + names_of(f) : "";
  std::uint64_t u = 0;
  std::int64_t i = 0;
  double d = 0;
  switch (f.type) {
    case Type::U32:
      if (!parse_u64(text, &u) || u > UINT32_MAX) fail("not a count from 0 to 4294967295");
      *reinterpret_cast<std::uint32_t*>(base) = static_cast<std::uint32_t>(u);
      break;
    case Type::U64:
      if (!parse_u64(text, &u)) fail("not a count from 0 to 18446744073709551615");
      *reinterpret_cast<std::uint64_t*>(base) = u;
      break;
    case Type::I32:
      if (!parse_i64(text, &i) || i < INT32_MIN || i > INT32_MAX) fail("not an integer" + names);
      *reinterpret_cast<std::int32_t*>(base) = static_cast<std::int32_t>(i);
      break;
    case Type::F64:
      if (!parse_f64(text, &d)) fail("not a finite number");
      *reinterpret_cast<double*>(base) = d;
      break;
    case Type::KNOB: {
      if (!parse_f64(text, &d)) fail("not a finite number" + names);
      coil_config trial = config;
      if (coil_config_set_experimental(&trial, static_cast<std::int32_t>(f.offset), d) != COIL_OK)
        fail(coil_error_get(nullptr));
      config = trial;
      break;
    }
  }
}

std::vector<std::string> describe_settings(const coil_config& config) {
  std::vector<std::string> out;
  for (const Field& f : kFields) out.push_back(std::string(f.name) + "=" + value_of(config, f));
  return out;
}

std::string setting_names() {
  std::string s;
  for (const Field& f : kFields) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

}  // namespace coil_tool
