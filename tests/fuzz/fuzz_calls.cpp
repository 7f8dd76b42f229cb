// libFuzzer target: call sequences through the public API.
//
// The input (calls_format.hpp) is decoded into a configuration, a channel
// set, an allocator (the C library's, a counting one, one that fails, one
// that misaligns) and a sequence of calls: pushes to declared and undeclared
// channels with labels, off-label values, NaN and infinities; steps with odd
// timestamps and decisions; scripted bursts of a demonstrating expert; mode
// switches; queries with wrong counts; the policy table with small
// capacities; item and channel introspection; stats; the feature helpers;
// memory estimates; calls with a NULL instance; destroy and re-create.
//
// Every call is checked against the status contract (fuzz_support.hpp), and
// against what the header promises of it: the status a model of the call
// expects, outputs that are declared labels and valid enumerations, and an
// instance that a rejected call (or a query) leaves as it was.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "calls_format.hpp"
#include "coil/coil.h"
#define COIL_EXPERIMENTAL_API  // the research knobs are fuzzed too
#include "coil/coil_experimental.h"
#include "features_check.hpp"
#include "fuzz_support.hpp"

using namespace fuzz;
using namespace fuzz::calls;

namespace {

constexpr unsigned kMaxOps = 3000;
constexpr unsigned kMaxTicks = 12000;
// An MI filter run compares every candidate with every seed, so its cost
// grows with the square of the candidate pool, and a long input with big
// capacities can run for seconds under the sanitizers while every tick stays
// within its documented bound (one CI input: 7,978 ticks, 594 MI runs over up
// to ~600 candidates, 12 s).  An input stops once the sum over MI runs of
// (candidates alive)^2 passes this: the fuzzer's time goes to more inputs,
// not to one long demonstration.  Counted from coil_stats, so an input always
// stops at the same op.
constexpr uint64_t kMaxMiWork = 1000000;
constexpr uint64_t kPolicyRowsChecked = 4096;  // larger tables: only the size is asked

// ------------------------------------------------------------------ setup

struct ChannelSpec {
  coil_channel_def def;
  char name[320];
  std::vector<double> labels;
  std::vector<const char*> label_names;
  bool valid = true;
};

struct Setup {
  bool config_given = false;
  coil_config config;
  bool config_valid = true;
  // Case 9 of decode_config (alloc without free) is the only fault that
  // build_config's allocator hooks overwrite: with them the config is valid.
  bool fault_is_allocator = false;
  AllocMode alloc = kAllocLibc;
  bool log = false;
  bool budget_given = false;
  uint8_t budget_byte = 0;
  std::vector<ChannelSpec> channels;
  std::vector<coil_channel_def> defs;  // what coil_create is given
  uint32_t channel_count = 0;          // what coil_create is told
  bool channels_valid = true;
  uint32_t actions = 0, perceptions = 0;
};

const char* const kLabelNames[] = {"l0", "l1", "l2", "l3", "l4", "l5", "l6", "l7"};

double label_value(unsigned set, unsigned k) {
  // Alternating signs around 0: 0, -1, 1, -2, 2, ...
  double alt = (k % 2 ? -1.0 : 1.0) * double((k + 1) / 2);
  switch (set) {
    case 1:
      return alt;
    case 2:
      return 0.5 * k;
    case 3: {
      static const double v[] = {100.0, -1.0, 0.0, 1.0, -2.0, 2.0};
      return k < 6 ? v[k] : double(k);
    }
    case 4: {
      static const double v[] = {0.0, 1e300, -1e300, 1e-300, -1e-300, 1.0};
      return k < 6 ? v[k] : 1e290 * k;
    }
    case 5: {
      static const double v[] = {0.0, DBL_MAX, -DBL_MAX, 1.0, -1.0, DBL_MAX / 2};
      return k < 6 ? v[k] : 1e300 * k;
    }
    default:
      return double(k);
  }
}

void decode_config(Input& in, Setup& s) {
  coil_config& c = s.config;
  FUZZ_EXPECT(nullptr, coil_config_init(&c, sizeof c), COIL_OK);
  static const double kThreshold[] = {0, 0, 0.05, 0.1, 0.25, 0.5, 1, 2};
  static const double kMi[] = {0, 0.01, 0.05, 0.1, 0.3, 0.9, 1, 5};
  static const double kKappa[] = {0, 0.5, 1, 2, 10, 1e-6, 100, 1};
  static const double kSeconds[] = {0, 0.1, 1, 10, 100, 0.5, 3, 1e9};
  static const double kMinSub[] = {0, 0.1, 0.25, 0.5, 1, 0, 0.05, 2};
  c.stm_capacity = in.pick(1, 40);
  c.t_a = kThreshold[in.u8() % 8];
  c.t_p = kThreshold[in.u8() % 8];
  c.mtm_capacity = 1 + 2u * in.u8();
  c.mtm_min = in.pick(1, 32);
  c.mi_threshold = kMi[in.u8() % 8];
  FUZZ_EXPECT(nullptr,
              coil_config_set_experimental(&c, COIL_EXPERIMENTAL_KAPPA, kKappa[in.u8() % 8]),
              COIL_OK);
  c.max_segments_per_subevent = in.pick(1, 4);
  c.max_span_channels = in.pick(1, 8);
  c.max_a_event_seconds = kSeconds[in.u8() % 8];
  const uint8_t fallback = in.u8();
  c.expectation_fallback = fallback & 1;
  // Bits 2-4: automatic switching (docs/API.md "Handing back"), off in
  // half the inputs.
  static const double kHandback[] = {0, 0, 0, 0, 0.25, 0.5, 0.9, 1};
  c.handback_below = kHandback[(fallback >> 2) & 7];
  if (fallback & 2) {  // the episodic memory, which matches exactly
    FUZZ_EXPECT(
        nullptr,
        coil_config_set_experimental(&c, COIL_EXPERIMENTAL_RECURRENCE, COIL_RECURRENCE_EPISODIC),
        COIL_OK);
    c.t_a = c.t_p = 0.0;
  }
  c.no_match_policy = static_cast<int32_t>(in.u8() % 4);
  c.seed = 0x9E3779B97F4A7C15ull * (1u + in.u8());
  c.ltm_capacity = in.pick(1, 80);
  c.timeline_capacity = 2 + 2u * in.u8();
  c.max_pairs_per_ap_event = in.pick(1, 64);
  c.max_subevents_per_event = 1u + in.u8();
  FUZZ_EXPECT(nullptr,
              coil_config_set_experimental(&c, COIL_EXPERIMENTAL_MI_SMOOTHING, in.u8() & 1),
              COIL_OK);
  c.mi_measure = in.u8() & 1;
  c.conflict_rule = static_cast<int32_t>(in.u8() % 3);
  c.log_level = static_cast<int32_t>(in.u8() % 4);
  FUZZ_EXPECT(
      nullptr,
      coil_config_set_experimental(&c, COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES, in.u8() & 1),
      COIL_OK);
  FUZZ_EXPECT(nullptr,
              coil_config_set_experimental(&c, COIL_EXPERIMENTAL_ITEM_PROTOTYPE, in.u8() % 3),
              COIL_OK);
  c.min_a_subevent_seconds = kMinSub[in.u8() % 8];
  static const double kAlpha[] = {0.3, 1.0, 0.0, 0.05, 0.5, 1e-6, 0.99, 0.3};
  c.relevance_alpha = kAlpha[in.u8() % 8];
  c.max_relevant_channels = in.pick(1, 8);
  uint8_t odd = in.u8();  // byte kConfigBytes
  if (odd < kConfigOdd) return;
  s.config_valid = false;
  switch (odd - kConfigOdd) {
    case 0:
      c.struct_size = 8;
      break;
    case 1:
      c.experimental[7] = 1;
      break;  // unused private storage
    case 2:
      c.t_a = NAN;
      break;
    case 3:
      c.stm_capacity = 0;
      break;
    case 4:
      c.mtm_capacity = 1u << 21;
      break;
    case 5:
      c.no_match_policy = -1;
      break;
    case 6:
      c.experimental[0] = -INFINITY;
      break;  // kappa, written past the setter
    case 7:
      c.timeline_capacity = 1;
      break;
    case 8:
      c.max_span_channels = 65;
      break;
    case 9:
      c.allocator.alloc = &Heap::alloc;
      s.fault_is_allocator = true;
      break;  // alloc without free
    case 10:
      c.log_level = 9;
      break;
    case 11:
      c.min_a_subevent_seconds = -1;
      break;
    case 12:
      c.experimental[2] = 0.5;
      break;  // skip_universal_categories, not whole
    case 13:
      c.experimental[3] = 3;
      break;  // item_prototype
    case 14:
      c.max_subevents_per_event = 0;
      break;
    case 15:
      c.relevance_alpha = 1.5;
      break;
    case 16:
      c.relevance_alpha = NAN;
      break;
    case 17:
      c.max_relevant_channels = 0;
      break;
    case 18:
      c.max_relevant_channels = 65;
      break;
    case 19:
      c.struct_size = COIL_MAX_STRUCT_SIZE + 1;
      break;
    case 20:
      c.struct_size =
          offsetof(coil_config, log_user) + sizeof(void*) - 8;  // the first layout's, short
      break;
    case 21:
      // Valid: the literal MI search, set through the experimental setter.
      FUZZ_EXPECT(nullptr,
                  coil_config_set_experimental(&c, COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES, 0),
                  COIL_OK);
      s.config_valid = true;
      break;
    default:
      // Valid after all, but as large as the ranges allow: coil_create must
      // refuse it through the budget or the allocator, not crash.
      c.mtm_capacity = 1u << 20;
      c.ltm_capacity = 1u << 20;
      s.config_valid = true;
      break;
  }
}

void decode_channels(Input& in, Setup& s) {
  uint8_t b = in.u8();
  uint32_t n = b < 0xF0 ? 2u + b % 7u : uint32_t(b - 0xF0);
  s.channel_count = n;
  s.channels.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    ChannelSpec& c = s.channels[i];
    coil_channel_def& d = c.def;
    FUZZ_EXPECT(nullptr, coil_channel_def_init(&d, sizeof d), COIL_OK);
    uint8_t flags = in.u8(), lb = in.u8(), rest = in.u8(), wb = in.u8(), odd = in.u8();
    (void)wb;
    static const double kWeight[] = {1, 1, 0.5, 2, 10, 0.01, 1e6, 1};
    d.kind = (flags & kChPerception) ? COIL_KIND_PERCEPTION : COIL_KIND_ACTION;
    d.role = (flags & kChSegmentRole) ? COIL_ROLE_SEGMENT : COIL_ROLE_EVENT;
    d.scale = (flags & kChNominal) ? COIL_SCALE_NOMINAL : COIL_SCALE_ORDINAL;
    d.snap = (flags & kChSnap) ? 1 : 0;
    d.weight = kWeight[(flags >> kChWeightShift) & 7];
    unsigned count = lb < 240 ? 1u + lb % 6u : (lb - 240u) * 16u + 7u;
    unsigned set = lb < 240 ? (lb / 6u) % 6u : 0u;
    c.labels.resize(count);
    for (unsigned k = 0; k < count; ++k) c.labels[k] = label_value(set, k);
    d.labels = c.labels.data();
    d.label_count = count;
    d.rest = c.labels[rest % count];
    if (flags & kChLabelNames && count <= 8) {
      c.label_names.assign(kLabelNames, kLabelNames + count);
      d.label_names = c.label_names.data();
    }
    std::snprintf(c.name, sizeof c.name, "%s%u", d.kind == COIL_KIND_ACTION ? "act" : "per", i);
    d.name = c.name;
    if (odd >= kOdd) {
      c.valid = false;
      switch (odd - kOdd) {
        case 0:
          if (i > 0)
            std::snprintf(c.name, sizeof c.name, "%s", s.channels[0].name);
          else
            c.valid = true;
          break;
        case 1:
          c.name[0] = '\0';
          break;
        case 2:
          d.name = nullptr;
          break;
        case 3:
          std::memcpy(c.name, "\xC3\x28x", 4);
          break;  // not UTF-8
        case 4:
          std::memset(c.name, 'n', 300);
          c.name[300] = '\0';
          break;
        case 5:
          d.weight = 0.0;
          break;
        case 6:
          d.weight = NAN;
          break;
        case 7:
          d.labels = nullptr;
          break;
        case 8:
          d.rest = 12345.678;
          break;
        case 9:
          if (count >= 2)
            c.labels[1] = c.labels[0];
          else
            c.valid = true;
          break;
        case 10:
          c.labels[0] = NAN;
          break;
        case 11:
          d.kind = 7;
          break;
        case 12:
          d.label_count = 0;
          break;
        case 13:
          c.labels.resize(256, 0.0);
          for (unsigned k = 0; k < 256; ++k) c.labels[k] = k;
          d.labels = c.labels.data();
          d.label_count = 256;
          break;
        case 14:
          d.scale = 5;
          break;
        case 15:
          d.weight = INFINITY;
          break;
        case 16:
          d.role = 2;
          break;  // invalid for a perception channel only
        case 17:
          d.struct_size = 4;
          break;
        case 18:
          c.labels[count - 1] = INFINITY;
          break;
        default:
          if (d.label_names) {
            c.label_names[0] = nullptr;
          } else {
            d.snap = 2;
          }
          break;
      }
    }
    bool action = d.kind == COIL_KIND_ACTION;
    if (odd == kOdd + 16 && action) c.valid = true;  // an action's role is not read
    if (action && count < 2 && c.valid) c.valid = false;
    if (!c.valid) s.channels_valid = false;
    if (d.kind == COIL_KIND_ACTION) s.actions++;
    if (d.kind == COIL_KIND_PERCEPTION) s.perceptions++;
  }
  if (n == 0 || n > 64 || s.actions == 0 || s.perceptions == 0) s.channels_valid = false;
  s.defs.resize(n);
  for (uint32_t i = 0; i < n; ++i) s.defs[i] = s.channels[i].def;
}

// ------------------------------------------------------------------ the run

struct Run {
  Setup setup;
  Heap heap;
  LogSink log;
  coil_config config;  // what coil_create was given (with hooks)
  const coil_config* config_arg = nullptr;
  uint64_t estimate = 0;
  bool estimate_ok = false;

  coil_t* h = nullptr;
  // The model of the instance.
  bool has_time = false;  // false: the next step may carry any finite time
  double last_t = 0;
  double max_t = -INFINITY;  // the latest step ever (items keep the old clock)
  uint64_t ticks = 0;
  int32_t mode = COIL_MODE_OBSERVE;
  uint64_t pattern_tick = 0;
  unsigned total_ticks = 0;
  uint64_t mi_work = 0;  // see kMaxMiWork

  std::vector<double> actions_buf, means_buf;
  std::vector<uint32_t> perception_globals, action_globals;
};

const ChannelSpec& channel(const Run& r, uint32_t g) { return r.setup.channels[g]; }

bool out_of_work(const Run& r) { return r.total_ticks >= kMaxTicks || r.mi_work >= kMaxMiWork; }

bool is_label(const ChannelSpec& c, double v) {
  for (double l : c.labels)
    if (l == v) return true;
  return false;
}
bool is_action_label(const Run& r, uint32_t k, double v) {
  return is_label(channel(r, r.action_globals[k]), v);
}

// The value a value spec names for channel g (which may be undeclared).
double decode_value(Input& in, const Run& r, uint32_t g) {
  uint8_t b = in.u8();
  static const double kOffset[] = {0.1, -0.1, 0.5, -0.5, 1e-12, 1e6, -1e6, 0.4999};
  double label = 0.0;
  if (g < r.setup.channels.size() && !r.setup.channels[g].labels.empty()) {
    const std::vector<double>& ls = r.setup.channels[g].labels;
    label = ls[b % ls.size()];
  }
  if (b < kValueOffset) return label;
  if (b < kValueSpecial) return label + kOffset[(b - kValueOffset) % 8];
  if (b < kValueRaw) return special_double(static_cast<uint8_t>(b - kValueSpecial));
  return in.f64();
}

// The status coil_channel_push must return.
coil_status push_expected(const Run& r, uint32_t g, double v) {
  if (g >= r.setup.channel_count) return COIL_ERR_UNKNOWN_CHANNEL;
  if (!std::isfinite(v)) return COIL_ERR_BAD_VALUE;
  const ChannelSpec& c = channel(r, g);
  if (c.def.snap || is_label(c, v)) return COIL_OK;
  return COIL_ERR_BAD_VALUE;
}

// A decision built from a spec; returns the status the checks of the
// decision alone must give (COIL_OK if it is well formed).
struct DecisionArg {
  coil_decision d;
  bool given = false;  // else NULL is passed
  coil_decision* ptr() { return given ? &d : nullptr; }
  coil_status expected = COIL_OK;
  bool null_actions_with_capacity = false;
};

DecisionArg decode_decision(uint8_t b, Run& r, bool allow_null) {
  DecisionArg a;
  std::memset(&a.d, 0, sizeof a.d);
  a.d.struct_size = sizeof a.d;
  uint32_t n = r.setup.actions;
  r.actions_buf.assign(n + 4, -7777.0);
  a.d.actions = r.actions_buf.data();
  a.d.actions_capacity = n + (b & 3);
  a.given = true;
  if (b < kDecisionGood) {
    a.given = false;
    if (!allow_null) a.expected = COIL_ERR_NULL_ARGUMENT;
    return a;
  }
  if (b < kDecisionSize0) return a;
  if (b < kDecisionSmall) {
    a.d.struct_size = 0;
    a.expected = COIL_ERR_STRUCT_SIZE;
  } else if (b < kDecisionNoActions) {
    a.d.struct_size = offsetof(coil_decision, action_count);
    a.expected = COIL_ERR_STRUCT_SIZE;
  } else if (b < kDecisionNullActions) {
    a.d.actions = nullptr;
    a.d.actions_capacity = 0;
  } else if (b < kDecisionShort) {
    a.d.actions = nullptr;
    a.d.actions_capacity = 3;
    a.expected = COIL_ERR_NULL_ARGUMENT;
    a.null_actions_with_capacity = true;
  } else {
    a.d.actions_capacity = n - 1;
    a.expected = COIL_ERR_BUFFER_TOO_SMALL;
  }
  return a;
}

// The id is held, by coil_item_find and by a walk over the indices, which
// must agree.
bool item_id_exists(const Run& r, uint32_t id) {
  uint32_t n = 0;
  FUZZ_EXPECT(r.h, coil_item_count(r.h, &n), COIL_OK);
  bool walked = false;
  for (uint32_t i = 0; i < n; ++i) {
    coil_item_info it;
    std::memset(&it, 0, sizeof it);
    it.struct_size = sizeof it;
    FUZZ_EXPECT(r.h, coil_item_get(r.h, i, &it), COIL_OK);
    if (it.id == id) walked = true;
  }
  coil_item_info found;
  std::memset(&found, 0, sizeof found);
  found.struct_size = sizeof found;
  coil_status s = FUZZ_CALL(r.h, coil_item_find(r.h, id, &found));
  FUZZ_REQUIRE((s == COIL_OK) == walked && (walked || s == COIL_ERR_NOT_FOUND),
               "coil_item_find(%u) returned %d; the index walk %s it", id, (int)s,
               walked ? "found" : "did not find");
  FUZZ_REQUIRE(!walked || found.id == id, "coil_item_find(%u) gave item %u", id, found.id);
  return walked;
}

// A decision the library wrote: valid outcome, labels, item.
void check_decision(const Run& r, const coil_decision& d, const char* call, bool observe,
                    bool query) {
  uint32_t n = r.setup.actions;
  FUZZ_REQUIRE(d.action_count == n, "%s: action_count %u, %u action channels", call, d.action_count,
               n);
  if (observe) {
    FUZZ_REQUIRE(d.outcome == COIL_OUTCOME_NONE && d.item_id == COIL_NO_ITEM,
                 "%s in observe mode: outcome %d item %u", call, d.outcome, d.item_id);
  } else {
    const bool handing_back = r.config.handback_below > 0.0;
    bool ok = d.outcome == COIL_OUTCOME_MATCHED || d.outcome == COIL_OUTCOME_NO_MATCH ||
              d.outcome == COIL_OUTCOME_RANDOM || d.outcome == COIL_OUTCOME_HELD ||
              d.outcome == COIL_OUTCOME_TREE || (!query && d.outcome == COIL_OUTCOME_REPEATED) ||
              (!query && handing_back && d.outcome == COIL_OUTCOME_HANDED_BACK);
    FUZZ_REQUIRE(ok, "%s: outcome %d", call, d.outcome);
    int32_t policy = r.config.no_match_policy;
    FUZZ_REQUIRE(d.outcome != COIL_OUTCOME_RANDOM || policy == COIL_NO_MATCH_RANDOM,
                 "%s: outcome RANDOM with no_match_policy %d", call, policy);
    FUZZ_REQUIRE(d.outcome != COIL_OUTCOME_HELD || policy == COIL_NO_MATCH_HOLD,
                 "%s: outcome HELD with no_match_policy %d", call, policy);
    FUZZ_REQUIRE(d.outcome != COIL_OUTCOME_TREE || policy == COIL_NO_MATCH_TREE,
                 "%s: outcome TREE with no_match_policy %d", call, policy);
    if (d.outcome == COIL_OUTCOME_MATCHED) {
      FUZZ_REQUIRE(d.item_id != COIL_NO_ITEM && item_id_exists(r, d.item_id),
                   "%s: MATCHED names item %u, not in LTM", call, d.item_id);
      FUZZ_REQUIRE(d.item_kind == COIL_ITEM_MOTIVATION || d.item_kind == COIL_ITEM_EXPECTATION,
                   "%s: item_kind %d", call, d.item_kind);
      FUZZ_REQUIRE(std::isfinite(d.mutual_information), "%s: mutual_information %g", call,
                   d.mutual_information);
    }
    if (d.outcome == COIL_OUTCOME_NO_MATCH || d.outcome == COIL_OUTCOME_RANDOM ||
        d.outcome == COIL_OUTCOME_TREE) {
      FUZZ_REQUIRE(d.item_id == COIL_NO_ITEM && d.item_kind == COIL_ITEM_NONE,
                   "%s: outcome %d with item %u kind %d", call, d.outcome, d.item_id, d.item_kind);
    }
    // Confidence: in 0..1, never 1; above 0 exactly when an item decided,
    // or the tree (whose leaf may rate itself 0).
    FUZZ_REQUIRE(d.confidence >= 0.0 && d.confidence < 1.0, "%s: confidence %g", call,
                 d.confidence);
    // The tree's leaf and evidence: on a tree decision (a hand-back may be
    // one), and on no other new one.
    FUZZ_REQUIRE(d.tree_leaf_agreeing >= 0.0 && d.tree_leaf_agreeing <= d.tree_leaf_cases &&
                     std::isfinite(d.tree_leaf_cases),
                 "%s: tree leaf %u with %g of %g cases", call, d.tree_leaf, d.tree_leaf_agreeing,
                 d.tree_leaf_cases);
    FUZZ_REQUIRE((d.tree_leaf == 0) == (d.tree_leaf_cases == 0.0) &&
                     (d.tree_leaf == 0 || d.tree_leaf_agreeing > 0.0),
                 "%s: tree leaf %u with %g of %g cases", call, d.tree_leaf, d.tree_leaf_agreeing,
                 d.tree_leaf_cases);
    if (d.outcome == COIL_OUTCOME_TREE)
      FUZZ_REQUIRE(d.tree_leaf != 0, "%s: a tree decision without a leaf", call);
    else if (d.outcome != COIL_OUTCOME_REPEATED && d.outcome != COIL_OUTCOME_HANDED_BACK)
      FUZZ_REQUIRE(d.tree_leaf == 0, "%s: outcome %d names tree leaf %u", call, d.outcome,
                   d.tree_leaf);
    if (d.outcome == COIL_OUTCOME_HANDED_BACK)
      FUZZ_REQUIRE(d.confidence < r.config.handback_below,
                   "%s: handed back with confidence %g, handback_below %g", call, d.confidence,
                   r.config.handback_below);
    else if (d.outcome != COIL_OUTCOME_REPEATED && d.outcome != COIL_OUTCOME_TREE)
      FUZZ_REQUIRE((d.confidence > 0.0) == (d.outcome == COIL_OUTCOME_MATCHED),
                   "%s: outcome %d with confidence %g", call, d.outcome, d.confidence);
    if ((d.outcome == COIL_OUTCOME_MATCHED || d.outcome == COIL_OUTCOME_TREE) && handing_back &&
        !query)  // a query never hands back
      FUZZ_REQUIRE(d.confidence >= r.config.handback_below,
                   "%s: acted with confidence %g under handback_below %g", call, d.confidence,
                   r.config.handback_below);
    // Expectations: none in a query; on a new decision, an Expectation item.
    FUZZ_REQUIRE(d.surprise == 0 || (d.surprise == 1 && !query), "%s: surprise %d", call,
                 d.surprise);
    if (query) {
      FUZZ_REQUIRE(d.expected_item_id == COIL_NO_ITEM, "%s: a query expects item %u", call,
                   d.expected_item_id);
    } else if (d.outcome != COIL_OUTCOME_REPEATED && d.expected_item_id != COIL_NO_ITEM) {
      coil_item_info it{};
      it.struct_size = sizeof it;
      FUZZ_REQUIRE(coil_item_find(r.h, d.expected_item_id, &it) == COIL_OK &&
                       it.kind == COIL_ITEM_EXPECTATION,
                   "%s: expects item %u, not an Expectation item in LTM", call, d.expected_item_id);
    }
  }
  if (d.actions == nullptr) return;
  for (uint32_t k = 0; k < n; ++k) {
    FUZZ_REQUIRE(is_action_label(r, k, d.actions[k]), "%s: actions[%u] = %g is not a label", call,
                 k, d.actions[k]);
    if (d.outcome == COIL_OUTCOME_NO_MATCH) {
      double rest = channel(r, r.action_globals[k]).def.rest;
      FUZZ_REQUIRE(d.actions[k] == rest, "%s: outcome %d but actions[%u] = %g, rest %g", call,
                   d.outcome, k, d.actions[k], rest);
    }
  }
}

// ------------------------------------------------------------------ create

void build_config(Run& r) {
  Setup& s = r.setup;
  r.config_arg = nullptr;
  if (s.config_given) {
    r.config = s.config;
  } else {
    FUZZ_EXPECT(nullptr, coil_config_init(&r.config, sizeof r.config), COIL_OK);
  }
  // Hooks: given when the config is, or always for the non-libc modes.
  if (s.alloc != kAllocLibc) r.config.allocator = r.heap.hooks();
  if (s.log) {
    r.config.log = &LogSink::log;
    r.config.log_user = &r.log;
    r.log.least = r.config.log_level;
  }
  if (s.config_given || s.alloc != kAllocLibc || s.log) r.config_arg = &r.config;
}

bool create(Run& r, AllocMode mode) {
  Setup& s = r.setup;
  s.alloc = mode;
  r.heap.mode = mode == kAllocFails       ? Heap::kFails
                : mode == kAllocMisaligns ? Heap::kMisaligns
                                          : Heap::kWorks;
  build_config(r);
  const coil_channel_def* defs = s.defs.empty() ? nullptr : s.defs.data();
  bool hooks_mend_config = s.fault_is_allocator && s.alloc != kAllocLibc;
  bool valid = (s.config_valid || hooks_mend_config) && s.channels_valid;

  uint64_t bytes = 0;
  coil_status es =
      FUZZ_CALL(nullptr, coil_memory_estimate(r.config_arg, defs, s.channel_count, &bytes));
  // A setup whose every field is in range may still be refused as a whole
  // (COIL_ERR_INVALID_ARGUMENT: one tick's worst-case work over the bound).
  FUZZ_REQUIRE(valid ? (es == COIL_OK || es == COIL_ERR_INVALID_ARGUMENT) : es != COIL_OK,
               "coil_memory_estimate returned %d for a %s setup: %s", (int)es,
               valid ? "valid" : "invalid", coil_error_get(nullptr));
  r.estimate_ok = es == COIL_OK;
  r.estimate = bytes;
  bool refuse_budget = false;
  if (es == COIL_OK) {
    FUZZ_REQUIRE(bytes > 0, "coil_memory_estimate: 0 bytes");
    if (s.budget_given && r.config_arg != nullptr) {
      uint8_t b = s.budget_byte;
      r.config.memory_budget = b == 0 ? bytes : b == 1 ? bytes - 1 : (uint64_t(1) << (b % 28));
    }
    // The C library's allocator is not asked for more than the heap limit.
    if (mode == kAllocLibc && bytes > r.heap.limit) {
      r.config.memory_budget = r.heap.limit;
      r.config_arg = &r.config;
    }
    refuse_budget =
        r.config_arg != nullptr && r.config.memory_budget != 0 && bytes > r.config.memory_budget;
  }
  unsigned long calls_before = r.heap.alloc_calls;
  coil_t* h = reinterpret_cast<coil_t*>(&r);  // must be overwritten
  coil_status cs = FUZZ_CALL(nullptr, coil_create(r.config_arg, defs, s.channel_count, &h));
  bool hooked = mode != kAllocLibc;
  if (cs != COIL_OK) {
    FUZZ_REQUIRE(h == nullptr, "coil_create failed with %d but *out is not NULL", (int)cs);
    r.heap.require_empty("after a failed coil_create");
    if (es != COIL_OK) {
      FUZZ_REQUIRE(same_refusal(es, cs), "coil_create returned %d, coil_memory_estimate %d",
                   (int)cs, (int)es);
      FUZZ_REQUIRE(r.heap.alloc_calls == calls_before,
                   "coil_create called the allocator for an invalid setup");
    } else if (refuse_budget) {
      FUZZ_REQUIRE(cs == COIL_ERR_OUT_OF_MEMORY, "coil_create over budget returned %d", (int)cs);
    } else if (hooked && (r.heap.mode == Heap::kFails || bytes > r.heap.limit)) {
      FUZZ_REQUIRE(cs == COIL_ERR_OUT_OF_MEMORY, "coil_create with a failing allocator: %d",
                   (int)cs);
    } else {
      FUZZ_REQUIRE(hooked && r.heap.mode == Heap::kMisaligns,
                   "coil_create failed (%d: %s) for a valid setup and a working allocator", (int)cs,
                   coil_error_get(nullptr));
    }
    return false;
  }
  FUZZ_REQUIRE(es == COIL_OK && !refuse_budget,
               "coil_create succeeded for an invalid setup (estimate %d)", (int)es);
  FUZZ_REQUIRE(h != nullptr, "coil_create returned COIL_OK and a NULL instance");
  FUZZ_REQUIRE(!hooked || r.heap.mode == Heap::kWorks,
               "coil_create accepted a failing or misaligning allocator");
  if (hooked) {
    FUZZ_REQUIRE(r.heap.alloc_calls == calls_before + 1, "coil_create made %lu allocator calls",
                 r.heap.alloc_calls - calls_before);
    FUZZ_REQUIRE(r.heap.live_size == bytes,
                 "coil_create asked for %zu bytes, coil_memory_estimate said %llu",
                 r.heap.live_size, (unsigned long long)bytes);
  }
  r.h = h;
  r.has_time = false;
  r.ticks = 0;
  r.mode = COIL_MODE_OBSERVE;
  coil_stats st = stats_of(h);
  FUZZ_REQUIRE(st.ticks == 0 && st.items == 0 && st.allocator_calls == 1,
               "a new instance's stats: ticks %llu items %llu allocator_calls %llu",
               (unsigned long long)st.ticks, (unsigned long long)st.items,
               (unsigned long long)st.allocator_calls);
  FUZZ_REQUIRE(st.arena_bytes == bytes, "stats.arena_bytes %llu, estimate %llu",
               (unsigned long long)st.arena_bytes, (unsigned long long)bytes);
  return true;
}

// COIL_FUZZ_TRACE=1: a line per instance saying what an input reached.
bool tracing() {
  static const bool on = std::getenv("COIL_FUZZ_TRACE") != nullptr;
  return on;
}

void destroy(Run& r) {
  if (r.h == nullptr) return;
  if (tracing()) {
    coil_stats st = stats_of(r.h);
    std::fprintf(stderr,
                 "fuzz_calls: %u channels, %llu ticks, %llu A-events, %llu candidates, %llu MI "
                 "runs, %llu items made, %llu decisions, mode %d\n",
                 r.setup.channel_count, (unsigned long long)st.ticks,
                 (unsigned long long)st.a_events, (unsigned long long)st.candidates,
                 (unsigned long long)st.mi_runs, (unsigned long long)st.items,
                 (unsigned long long)st.decisions, r.mode);
  }
  unsigned long allocs = r.heap.alloc_calls;
  FUZZ_EXPECT(nullptr, coil_destroy(r.h), COIL_OK);
  r.h = nullptr;
  FUZZ_REQUIRE(r.heap.alloc_calls == allocs, "coil_destroy called alloc");
  r.heap.require_empty("after coil_destroy");
}

// ------------------------------------------------------------------ ops

void after_step(Run& r, coil_status s, const Snapshot& before, double t, DecisionArg& a,
                int32_t mode_before) {
  if (s != COIL_OK) {
    require_unchanged(r.h, before, "a rejected coil_step");
    return;
  }
  r.has_time = true;
  r.last_t = t;
  if (t > r.max_t) r.max_t = t;
  r.ticks++;
  r.total_ticks++;
  coil_stats now = stats_of(r.h);
  if (now.mi_runs > before.stats.mi_runs && now.candidates >= now.candidates_evicted)
    r.mi_work += (now.mi_runs - before.stats.mi_runs) * (now.candidates - now.candidates_evicted) *
                 (now.candidates - now.candidates_evicted);
  FUZZ_REQUIRE(now.ticks == r.ticks, "stats.ticks %llu after %llu steps",
               (unsigned long long)now.ticks, (unsigned long long)r.ticks);
  FUZZ_REQUIRE(counters_grew(before.stats, now), "a counter of coil_stats went down in a step");
  FUZZ_REQUIRE(now.arena_high_water <= now.arena_bytes && now.arena_bytes_in_use <= now.arena_bytes,
               "stats: in use %llu, high water %llu, of %llu",
               (unsigned long long)now.arena_bytes_in_use, (unsigned long long)now.arena_high_water,
               (unsigned long long)now.arena_bytes);
  uint32_t items = 0;
  FUZZ_EXPECT(r.h, coil_item_count(r.h, &items), COIL_OK);
  FUZZ_REQUIRE(items <= r.config.ltm_capacity, "LTM holds %u items, ltm_capacity %u", items,
               r.config.ltm_capacity);
  // Handed back, act mode learns (docs/API.md "Handing back").
  if (mode_before == COIL_MODE_ACT && r.config.handback_below == 0.0)
    FUZZ_REQUIRE(items == before.items, "a step in act mode changed LTM (%u -> %u items)",
                 before.items, items);
  if (a.given) check_decision(r, a.d, "coil_step", mode_before == COIL_MODE_OBSERVE, false);
}

void do_step(Run& r, double t, DecisionArg a) {
  Snapshot before = snapshot(r.h);
  coil_status expected = a.expected;
  if (expected == COIL_OK && (!std::isfinite(t) || (r.has_time && !(t > r.last_t))))
    expected = COIL_ERR_TIMESTAMP;
  coil_status s = FUZZ_CALL(r.h, coil_step(r.h, t, a.ptr()));
  if (a.null_actions_with_capacity && s == COIL_ERR_INVALID_ARGUMENT) s = COIL_ERR_NULL_ARGUMENT;
  FUZZ_REQUIRE(s == expected, "coil_step(%g) returned %d, expected %d (last %g): %s", t, (int)s,
               (int)expected, r.last_t, coil_error_get(r.h));
  after_step(r, s, before, t, a, before.mode);
}

double decode_time(Input& in, const Run& r) {
  uint8_t b = in.u8();
  static const double kDt[] = {0.1, 0.05, 0.2, 1.0};
  double last = r.has_time ? r.last_t : 0.0;
  if (b < kTimeNext) return r.has_time ? last + kDt[b % 4] : 0.1 * (b % 4);
  if (b < kTimeSame) return std::nextafter(last, INFINITY);
  if (b < kTimeBack) return last;
  if (b < kTimeNonFinite) return last - 1.0;
  if (b < kTimeJump) return special_double(static_cast<uint8_t>(16 + b % 4));
  if (b < kTimeHuge) return last + 1e6;
  if (b < kTimeRaw) return 1e300;
  return in.f64();
}

void op_push(Input& in, Run& r) {
  uint8_t cb = in.u8();
  uint32_t g = cb == 255 ? UINT32_MAX : cb % (r.setup.channel_count + 1);
  double v = decode_value(in, r, g);
  Snapshot before = snapshot(r.h);
  coil_status s = FUZZ_CALL(r.h, coil_channel_push(r.h, g, v));
  coil_status want = push_expected(r, g, v);
  FUZZ_REQUIRE(s == want, "coil_channel_push(%u, %g) returned %d, expected %d: %s", g, v, (int)s,
               (int)want, coil_error_get(r.h));
  if (s != COIL_OK) require_unchanged(r.h, before, "a rejected coil_channel_push");
}

// A scripted expert: perceptions change every few ticks, actions follow the
// first perception channel a tick later.
void op_burst(Input& in, Run& r) {
  unsigned ticks = 1u + in.u8();
  uint8_t seed = in.u8();
  const Setup& s = r.setup;
  double dt = (seed & 0x40) ? 0.05 : 0.1;
  bool push_all = seed & 0x10;
  unsigned prev_p0 = 0;
  for (unsigned k = 0; k < ticks && !out_of_work(r); ++k, ++r.pattern_tick) {
    uint64_t tick = r.pattern_tick;
    unsigned j = 0, a = 0;
    unsigned p0 = 0;
    for (uint32_t g = 0; g < s.channel_count; ++g) {
      const ChannelSpec& c = s.channels[g];
      size_t count = c.labels.size();
      unsigned idx;
      if (c.def.kind == COIL_KIND_PERCEPTION) {
        unsigned period = 2u + ((seed >> (j % 4)) & 7u);
        idx = static_cast<unsigned>(((tick / period) * (1u + (seed & 3u)) + j) % count);
        if (j == 0) p0 = idx;
        ++j;
      } else {
        idx = static_cast<unsigned>((prev_p0 + a + (seed >> 6)) % count);
        ++a;
      }
      bool changed = tick == 0 || push_all || (tick % 3 == g % 3);
      if (!changed) continue;
      coil_status st = FUZZ_CALL(r.h, coil_channel_push(r.h, g, c.labels[idx]));
      FUZZ_REQUIRE(st == COIL_OK, "coil_channel_push of a declared label returned %d: %s", (int)st,
                   coil_error_get(r.h));
    }
    prev_p0 = p0;
    double t = r.has_time ? r.last_t + dt : 0.0;
    if (r.has_time && !(t > r.last_t)) t = std::nextafter(r.last_t, INFINITY);
    if (!std::isfinite(t)) return;
    DecisionArg d =
        decode_decision(r.mode == COIL_MODE_ACT ? 200 : (seed & 0x80 ? 200 : 0), r, true);
    do_step(r, t, d);
  }
}

void op_set_mode(Input& in, Run& r) {
  uint8_t b = in.u8();
  int32_t mode = b < 250 ? int32_t(b % 2) : static_cast<int32_t>(in.u32());
  Snapshot before = snapshot(r.h);
  coil_status s = FUZZ_CALL(r.h, coil_mode_set(r.h, mode));
  bool valid = mode == COIL_MODE_OBSERVE || mode == COIL_MODE_ACT;
  FUZZ_REQUIRE((s == COIL_OK) == valid && (valid || s == COIL_ERR_INVALID_ARGUMENT),
               "coil_mode_set(%d) returned %d", (int)mode, (int)s);
  if (s != COIL_OK) {
    require_unchanged(r.h, before, "a rejected coil_mode_set");
    return;
  }
  Snapshot now = snapshot(r.h);
  FUZZ_REQUIRE(now.mode == mode, "coil_mode_get is %d after coil_mode_set(%d)", now.mode, mode);
  FUZZ_REQUIRE(counters_grew(before.stats, now.stats), "coil_mode_set made a counter go down");
  FUZZ_REQUIRE(now.stats.ticks == before.stats.ticks, "coil_mode_set changed stats.ticks");
  FUZZ_REQUIRE(now.items <= r.config.ltm_capacity, "LTM over capacity after coil_mode_set");
  if (mode != r.mode) {  // a switch restarts the clock
    r.has_time = false;
    FUZZ_REQUIRE(now.stats.clock_resets == before.stats.clock_resets + 1,
                 "a mode switch did not count a clock reset");
  }
  r.mode = mode;
}

// coil_clock_reset: always OK; keeps the mode, the ticks and LTM within its
// capacity; the next step may carry any finite timestamp.
void op_clock_reset(Run& r) {
  Snapshot before = snapshot(r.h);
  FUZZ_EXPECT(r.h, coil_clock_reset(r.h), COIL_OK);
  Snapshot now = snapshot(r.h);
  FUZZ_REQUIRE(now.mode == before.mode, "coil_clock_reset changed the mode");
  FUZZ_REQUIRE(counters_grew(before.stats, now.stats), "coil_clock_reset made a counter go down");
  FUZZ_REQUIRE(now.stats.ticks == before.stats.ticks, "coil_clock_reset changed stats.ticks");
  FUZZ_REQUIRE(now.stats.clock_resets == before.stats.clock_resets + 1,
               "coil_clock_reset did not count");
  FUZZ_REQUIRE(now.items <= r.config.ltm_capacity, "LTM over capacity after coil_clock_reset");
  if (r.mode == COIL_MODE_ACT && r.config.handback_below == 0.0)
    FUZZ_REQUIRE(now.items == before.items, "coil_clock_reset in act mode changed LTM");
  r.has_time = false;
}

void do_query(Run& r, const double* state, uint32_t count, DecisionArg a, coil_decision* out_copy) {
  Snapshot before = snapshot(r.h);
  coil_status expected = a.given ? a.expected : COIL_ERR_NULL_ARGUMENT;
  if (expected == COIL_OK && state == nullptr) expected = COIL_ERR_NULL_ARGUMENT;
  if (expected == COIL_OK && count != r.setup.perceptions) expected = COIL_ERR_WRONG_LENGTH;
  if (expected == COIL_OK) {
    for (uint32_t k = 0; k < count; ++k) {
      const ChannelSpec& c = channel(r, r.perception_globals[k]);
      if (!std::isfinite(state[k]) || (!c.def.snap && !is_label(c, state[k]))) {
        expected = COIL_ERR_BAD_VALUE;
        break;
      }
    }
  }
  coil_status s = FUZZ_CALL(r.h, coil_query(r.h, state, count, a.ptr()));
  if (a.null_actions_with_capacity && s == COIL_ERR_INVALID_ARGUMENT) s = COIL_ERR_NULL_ARGUMENT;
  // With several faults the first one checked is reported: any of them.
  FUZZ_REQUIRE(s == expected || (expected != COIL_OK && s != COIL_OK),
               "coil_query returned %d, expected %d: %s", (int)s, (int)expected,
               coil_error_get(r.h));
  require_unchanged(r.h, before, "coil_query");
  if (s != COIL_OK) return;
  check_decision(r, a.d, "coil_query", false, true);
  if (out_copy) *out_copy = a.d;
}

void op_query(Input& in, Run& r) {
  uint8_t cb = in.u8();
  uint32_t n = r.setup.perceptions;
  uint32_t count = cb < 200 ? n : cb < 220 ? n + 1 : cb < 240 ? (n ? n - 1 : 0) : 0;
  std::vector<double> state(n + 2, 0.0);
  for (uint32_t k = 0; k < n + 1; ++k)
    state[k] = decode_value(in, r, k < n ? r.perception_globals[k] : UINT32_MAX);
  uint8_t db = in.u8();
  if (db >= 16 && db < kDecisionGood) db = kDecisionGood;  // a NULL decision now and then
  DecisionArg a = decode_decision(db, r, false);
  const double* arg = cb == 255 ? nullptr : state.data();
  coil_decision first;
  std::memset(&first, 0, sizeof first);
  first.outcome = -1;
  do_query(r, arg, count, a, &first);
  if (first.outcome < 0 || a.d.actions == nullptr) return;
  // Repeatable: the same state gives the same decision.
  std::vector<double> again_actions(r.setup.actions + 1);
  coil_decision again;
  std::memset(&again, 0, sizeof again);
  again.struct_size = sizeof again;
  again.actions = again_actions.data();
  again.actions_capacity = r.setup.actions;
  FUZZ_EXPECT(r.h, coil_query(r.h, arg, count, &again), COIL_OK);
  FUZZ_REQUIRE(again.outcome == first.outcome && again.item_id == first.item_id,
               "coil_query is not repeatable: outcome %d/%d item %d/%d", first.outcome,
               again.outcome, first.item_id, again.item_id);
  for (uint32_t k = 0; k < r.setup.actions; ++k)
    FUZZ_REQUIRE(std::memcmp(&again.actions[k], &r.actions_buf[k], sizeof(double)) == 0,
                 "coil_query is not repeatable: actions[%u] %g then %g", k, r.actions_buf[k],
                 again.actions[k]);
}

void op_policy(Input& in, Run& r) {
  uint8_t cap_b = in.u8(), mask = in.u8(), row_b = in.u8();
  uint64_t rows = 1;
  bool too_many = false;
  for (uint32_t g : r.perception_globals) {
    rows *= channel(r, g).labels.size();
    if (rows > COIL_MAX_POLICY_ROWS) {
      too_many = true;
      break;
    }
  }
  uint32_t np = r.setup.perceptions, na = r.setup.actions;
  uint64_t cap = 0;
  if (!too_many && rows <= kPolicyRowsChecked) {
    cap = cap_b < 96 ? rows : cap_b < 128 ? rows + 5 : cap_b < 192 ? rows - 1 : 0;
  }
  coil_policy_table t;
  std::memset(&t, 0, sizeof t);
  t.struct_size = sizeof t;
  if (cap_b >= 250)
    t.struct_size = cap_b == 255 ? 0 : offsetof(coil_policy_table, runner_up_mutual_information);
  t.row_capacity = static_cast<uint32_t>(cap);
  const double kCanary = -9191.0;
  size_t c = static_cast<size_t>(cap);
  std::vector<double> perception(c * np + 1, kCanary), actions(c * na + 1, kCanary),
      mi(c + 1, kCanary), runner(c * na + 1, kCanary), runner_mi(c + 1, kCanary);
  std::vector<int32_t> outcome(c + 1, -99);
  std::vector<uint32_t> item(c + 1, 9999), runner_item(c + 1, 9999);
  if (!(mask & 1)) t.perception = perception.data();
  if (!(mask & 2)) t.actions = actions.data();
  if (!(mask & 4)) t.outcome = outcome.data();
  if (!(mask & 8)) t.item_id = item.data();
  if (!(mask & 16)) t.mutual_information = mi.data();
  if (!(mask & 32)) t.runner_up_actions = runner.data();
  if (!(mask & 64)) t.runner_up_item_id = runner_item.data();
  if (!(mask & 128)) t.runner_up_mutual_information = runner_mi.data();
  Snapshot before = snapshot(r.h);
  coil_status s = FUZZ_CALL(r.h, coil_policy_get(r.h, &t));
  require_unchanged(r.h, before, "coil_policy_get");
  if (cap_b >= 250) {
    FUZZ_REQUIRE(s == COIL_ERR_STRUCT_SIZE, "coil_policy_get with struct_size %u returned %d",
                 t.struct_size, (int)s);
    return;
  }
  if (too_many) {
    // Refused before anything is written, even the counts.
    FUZZ_REQUIRE(s == COIL_ERR_OUT_OF_RANGE && t.row_count == 0 && t.perception_count == 0,
                 "coil_policy_get of more than COIL_MAX_POLICY_ROWS rows returned %d, row_count "
                 "%u",
                 (int)s, t.row_count);
    return;
  }
  FUZZ_REQUIRE(t.row_count == rows, "coil_policy_get: row_count %u, %llu rows", t.row_count,
               (unsigned long long)rows);
  FUZZ_REQUIRE(t.perception_count == np && t.action_count == na,
               "coil_policy_get: %u perception and %u action columns", t.perception_count,
               t.action_count);
  if (cap < rows) {
    FUZZ_REQUIRE(s == COIL_ERR_BUFFER_TOO_SMALL, "coil_policy_get with capacity %llu < %llu: %d",
                 (unsigned long long)cap, (unsigned long long)rows, (int)s);
    for (size_t i = 0; i < perception.size(); ++i)
      FUZZ_REQUIRE(perception[i] == kCanary, "coil_policy_get wrote rows into a small table");
    for (size_t i = 0; i < outcome.size(); ++i)
      FUZZ_REQUIRE(outcome[i] == -99 && item[i] == 9999,
                   "coil_policy_get wrote into a small table");
    return;
  }
  FUZZ_REQUIRE(s == COIL_OK, "coil_policy_get with capacity %llu >= %llu rows: %d: %s",
               (unsigned long long)cap, (unsigned long long)rows, (int)s, coil_error_get(r.h));
  // Rows in odometer order, choices declared labels, outcomes valid.
  std::vector<uint32_t> odo(np, 0);
  for (uint64_t row = 0; row < rows; ++row) {
    for (uint32_t k = 0; k < np; ++k) {
      double want = channel(r, r.perception_globals[k]).labels[odo[k]];
      if (t.perception)
        FUZZ_REQUIRE(t.perception[row * np + k] == want, "policy row %llu column %u is %g, not %g",
                     (unsigned long long)row, k, t.perception[row * np + k], want);
    }
    for (uint32_t k = 0; k < na; ++k) {
      if (t.actions)
        FUZZ_REQUIRE(is_action_label(r, k, t.actions[row * na + k]),
                     "policy row %llu: action %g is not a label", (unsigned long long)row,
                     t.actions[row * na + k]);
      if (t.runner_up_actions)
        FUZZ_REQUIRE(is_action_label(r, k, t.runner_up_actions[row * na + k]),
                     "policy row %llu: runner-up action %g is not a label", (unsigned long long)row,
                     t.runner_up_actions[row * na + k]);
    }
    if (t.outcome) {
      int32_t o = t.outcome[row];
      FUZZ_REQUIRE(o == COIL_OUTCOME_MATCHED || o == COIL_OUTCOME_NO_MATCH ||
                       o == COIL_OUTCOME_RANDOM || o == COIL_OUTCOME_HELD ||
                       (o == COIL_OUTCOME_TREE && r.config.no_match_policy == COIL_NO_MATCH_TREE),
                   "policy row %llu: outcome %d", (unsigned long long)row, o);
      if (t.item_id)
        FUZZ_REQUIRE((o == COIL_OUTCOME_MATCHED) == (t.item_id[row] != COIL_NO_ITEM),
                     "policy row %llu: outcome %d, item %u", (unsigned long long)row, o,
                     t.item_id[row]);
    }
    if (t.mutual_information)
      FUZZ_REQUIRE(std::isfinite(t.mutual_information[row]), "policy row %llu: I = %g",
                   (unsigned long long)row, t.mutual_information[row]);
    if (t.runner_up_mutual_information)
      FUZZ_REQUIRE(std::isfinite(t.runner_up_mutual_information[row]),
                   "policy row %llu: runner-up I = %g", (unsigned long long)row,
                   t.runner_up_mutual_information[row]);
    for (uint32_t k = np; k-- > 0;) {
      if (++odo[k] < channel(r, r.perception_globals[k]).labels.size()) break;
      odo[k] = 0;
    }
  }
  // One row against coil_query for its state.
  if (!t.perception || !t.actions || !t.outcome || !t.item_id) return;
  uint64_t row = row_b % rows;
  std::vector<double> qa(na + 1);
  coil_decision d;
  std::memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.actions = qa.data();
  d.actions_capacity = na;
  FUZZ_EXPECT(r.h, coil_query(r.h, &t.perception[row * np], np, &d), COIL_OK);
  FUZZ_REQUIRE(d.outcome == t.outcome[row] && d.item_id == t.item_id[row],
               "policy row %llu says outcome %d item %u, coil_query outcome %d item %u",
               (unsigned long long)row, t.outcome[row], t.item_id[row], d.outcome, d.item_id);
  for (uint32_t k = 0; k < na; ++k)
    FUZZ_REQUIRE(d.actions[k] == t.actions[row * na + k],
                 "policy row %llu action %u is %g, coil_query says %g", (unsigned long long)row, k,
                 t.actions[row * na + k], d.actions[k]);
}

void op_item(Input& in, Run& r) {
  uint8_t ib = in.u8(), mb = in.u8();
  uint32_t count = 0;
  FUZZ_EXPECT(r.h, coil_item_count(r.h, &count), COIL_OK);
  uint32_t n = r.setup.channel_count;
  uint32_t index = ib < 192 ? (count ? ib % count : 0) : ib < 224 ? count : UINT32_MAX;
  coil_item_info it;
  std::memset(&it, 0, sizeof it);
  it.struct_size = ib >= 240 ? offsetof(coil_item_info, prototype_count) : sizeof it;
  r.means_buf.assign(n + 2, -5555.0);
  coil_status want = it.struct_size < sizeof it ? COIL_ERR_STRUCT_SIZE
                     : index >= count           ? COIL_ERR_OUT_OF_RANGE
                                                : COIL_OK;
  if (mb < 64) {
    it.prototype = nullptr;
    it.prototype_capacity = 0;
  } else if (mb < 192) {
    it.prototype = r.means_buf.data();
    it.prototype_capacity = n + (mb & 1);
  } else if (mb < 224) {
    it.prototype = r.means_buf.data();
    it.prototype_capacity = n - 1;
    if (want == COIL_OK) want = COIL_ERR_BUFFER_TOO_SMALL;
  } else {
    it.prototype = nullptr;
    it.prototype_capacity = 2;
    if (want == COIL_OK) want = COIL_ERR_NULL_ARGUMENT;
  }
  Snapshot before = snapshot(r.h);
  coil_status s = FUZZ_CALL(r.h, coil_item_get(r.h, index, &it));
  require_unchanged(r.h, before, "coil_item_get");
  FUZZ_REQUIRE(s == want || (want != COIL_OK && s != COIL_OK),
               "coil_item_get(%u of %u) returned %d, expected %d: %s", index, count, (int)s,
               (int)want, coil_error_get(r.h));
  if (s != COIL_OK) return;
  FUZZ_REQUIRE(it.kind == COIL_ITEM_MOTIVATION || it.kind == COIL_ITEM_EXPECTATION,
               "item %u: kind %d", index, it.kind);
  FUZZ_REQUIRE(it.support >= 1, "item %u: support 0", index);
  FUZZ_REQUIRE(it.prototype_count == n, "item %u: prototype_count %u of %u channels", index,
               it.prototype_count, n);
  FUZZ_REQUIRE(std::isfinite(it.radius_a) && it.radius_a >= 0 && std::isfinite(it.radius_p) &&
                   it.radius_p >= 0,
               "item %u: radii %g %g", index, it.radius_a, it.radius_p);
  FUZZ_REQUIRE(std::isfinite(it.mutual_information), "item %u: I = %g", index,
               it.mutual_information);
  // On the clock of its time: a later restart does not move it.
  FUZZ_REQUIRE(std::isfinite(it.created_at) && it.created_at <= r.max_t,
               "item %u: created_at %g, latest step %g", index, it.created_at, r.max_t);
  FUZZ_REQUIRE(it.a_span != 0 && it.p_span != 0, "item %u: spans %llx %llx", index,
               (unsigned long long)it.a_span, (unsigned long long)it.p_span);
  FUZZ_REQUIRE((it.a_span & it.p_span) == 0, "item %u: a channel in both spans", index);
  for (uint32_t g = 0; g < 64; ++g) {
    bool in_a = (it.a_span >> g) & 1, in_p = (it.p_span >> g) & 1;
    if (!in_a && !in_p) {
      if (it.prototype && g < n)
        FUZZ_REQUIRE(std::isnan(it.prototype[g]), "item %u: mean of channel %u outside spans is %g",
                     index, g, it.prototype[g]);
      continue;
    }
    FUZZ_REQUIRE(g < n, "item %u: span bit %u of %u channels", index, g, n);
    const ChannelSpec& c = channel(r, g);
    FUZZ_REQUIRE(in_a == (c.def.kind == COIL_KIND_ACTION),
                 "item %u: channel %u of kind %d in the %s span", index, g, c.def.kind,
                 in_a ? "A" : "P");
    if (!it.prototype) continue;
    double m = it.prototype[g];
    if (c.def.scale == COIL_SCALE_NOMINAL) {
      FUZZ_REQUIRE(is_label(c, m), "item %u: nominal channel %u mean %g is not a label", index, g,
                   m);
    } else {
      double lo = c.labels[0], hi = c.labels[0];
      for (double l : c.labels) {
        lo = l < lo ? l : lo;
        hi = l > hi ? l : hi;
      }
      double slack = 1e-9 * (std::fabs(lo) > std::fabs(hi) ? std::fabs(lo) : std::fabs(hi));
      FUZZ_REQUIRE(std::isfinite(m) && m >= lo - slack && m <= hi + slack,
                   "item %u: ordinal channel %u mean %g outside [%g, %g]", index, g, m, lo, hi);
    }
  }
  if (it.prototype)
    FUZZ_REQUIRE(r.means_buf[n + 1] == -5555.0, "coil_item_get wrote past prototype_capacity");
}

void op_stats(Input& in, Run& r) {
  uint8_t b = in.u8();
  coil_stats st[2];
  std::memset(st, 0xAB, sizeof st);
  // The first version ends at clock_resets (later fields are appended).  A
  // newer caller's larger struct (its tail zero) is accepted and its tail
  // left alone; a size under the first version's or a non-zero tail is
  // refused.
  const uint32_t v1 = offsetof(coil_stats, clock_resets) + sizeof(uint64_t);
  const bool newer = b >= 180 && b < 210;
  uint32_t size = b < 180   ? sizeof(coil_stats)
                  : newer   ? uint32_t(sizeof(coil_stats) + 8)
                  : b < 235 ? uint32_t(offsetof(coil_stats, allocator_calls) + sizeof(uint64_t))
                            : 0;
  unsigned char* tail = reinterpret_cast<unsigned char*>(&st[1]);
  if (newer && (b & 1)) std::memset(tail, 0, 8);
  const bool tail_zero = !newer || (b & 1);
  st[0].struct_size = size;
  Snapshot before = snapshot(r.h);
  coil_status s = FUZZ_CALL(r.h, coil_stats_get(r.h, &st[0]));
  require_unchanged(r.h, before, "coil_stats_get");
  FUZZ_REQUIRE((s == COIL_OK) == (size >= v1 && tail_zero),
               "coil_stats_get with struct_size %u returned %d", size, (int)s);
  if (s != COIL_OK) {
    FUZZ_REQUIRE(s == COIL_ERR_STRUCT_SIZE, "coil_stats_get: %d", (int)s);
    return;
  }
  FUZZ_REQUIRE(st[0].ticks == r.ticks, "stats.ticks %llu, %llu steps",
               (unsigned long long)st[0].ticks, (unsigned long long)r.ticks);
  FUZZ_REQUIRE(st[0].struct_size == size, "coil_stats_get changed struct_size to %u",
               st[0].struct_size);
  for (size_t i = newer ? 8 : 0; i < sizeof st[1]; ++i)
    FUZZ_REQUIRE(tail[i] == 0xAB, "coil_stats_get wrote past its struct");
  for (size_t i = 0; newer && i < 8; ++i)
    FUZZ_REQUIRE(tail[i] == 0, "coil_stats_get wrote into a newer caller's tail");
}

void op_channels(Input& in, Run& r) {
  uint8_t which = in.u8(), ib = in.u8();
  uint32_t n = r.setup.channel_count;
  uint32_t index = ib < 200 ? ib % n : ib < 230 ? n : UINT32_MAX;
  bool valid = index < n;
  Snapshot before = snapshot(r.h);
  switch (which % 7) {
    case 6: {
      // Label names: NULL for a channel declared without them, else the
      // declared strings; out of range past the labels.
      uint32_t labels = valid ? uint32_t(channel(r, index).labels.size()) : 0;
      uint32_t k = valid && labels ? (which >> 3) % (labels + 1) : 0;
      const char* name = reinterpret_cast<const char*>(&r);
      coil_status s = FUZZ_CALL(r.h, coil_channel_get_label_name(r.h, index, k, &name));
      coil_status want = !valid        ? COIL_ERR_UNKNOWN_CHANNEL
                         : k >= labels ? COIL_ERR_OUT_OF_RANGE
                                       : COIL_OK;
      FUZZ_REQUIRE(s == want, "coil_channel_get_label_name(%u, %u) returned %d, expected %d", index,
                   k, (int)s, (int)want);
      if (s == COIL_OK) {
        const ChannelSpec& c = channel(r, index);
        if (c.def.label_names == nullptr)
          FUZZ_REQUIRE(name == nullptr, "channel %u has no label names, got \"%s\"", index, name);
        else
          FUZZ_REQUIRE(name != nullptr && std::strcmp(name, c.def.label_names[k]) == 0,
                       "channel %u label %u is named \"%s\"", index, k, name ? name : "(null)");
      }
      break;
    }
    case 0: {
      uint32_t count = 0;
      FUZZ_EXPECT(r.h, coil_channel_count(r.h, &count), COIL_OK);
      FUZZ_REQUIRE(count == n, "coil_channel_count %u of %u", count, n);
      FUZZ_EXPECT(r.h, coil_channel_count(r.h, nullptr), COIL_ERR_NULL_ARGUMENT);
      break;
    }
    case 1: {
      uint32_t at = 12345;
      if (valid) {
        FUZZ_EXPECT(r.h, coil_channel_find(r.h, channel(r, index).name, &at), COIL_OK);
        FUZZ_REQUIRE(at == index, "coil_channel_find(\"%s\") is %u, not %u", channel(r, index).name,
                     at, index);
      } else {
        FUZZ_EXPECT(r.h, coil_channel_find(r.h, "no such channel", &at), COIL_ERR_UNKNOWN_CHANNEL);
        FUZZ_EXPECT(r.h, coil_channel_find(r.h, nullptr, &at), COIL_ERR_NULL_ARGUMENT);
        FUZZ_EXPECT(r.h, coil_channel_find(r.h, "", &at), COIL_ERR_UNKNOWN_CHANNEL);
      }
      break;
    }
    case 2: {
      int32_t kind = -1;
      uint32_t labels = 0;
      coil_status s = FUZZ_CALL(r.h, coil_channel_get_kind(r.h, index, &kind));
      FUZZ_REQUIRE((s == COIL_OK) == valid && (valid || s == COIL_ERR_UNKNOWN_CHANNEL),
                   "coil_channel_get_kind(%u) returned %d", index, (int)s);
      s = FUZZ_CALL(r.h, coil_channel_get_label_count(r.h, index, &labels));
      FUZZ_REQUIRE((s == COIL_OK) == valid && (valid || s == COIL_ERR_UNKNOWN_CHANNEL),
                   "coil_channel_get_label_count(%u) returned %d", index, (int)s);
      if (valid)
        FUZZ_REQUIRE(
            kind == channel(r, index).def.kind && labels == channel(r, index).labels.size(),
            "channel %u: kind %d, %u labels", index, kind, labels);
      if (valid) {
        FUZZ_EXPECT(r.h, coil_channel_get_kind(r.h, index, nullptr), COIL_ERR_NULL_ARGUMENT);
        FUZZ_EXPECT(r.h, coil_channel_get_label_count(r.h, index, nullptr), COIL_ERR_NULL_ARGUMENT);
      }
      break;
    }
    case 3: {
      const char* name = nullptr;
      coil_status s = FUZZ_CALL(r.h, coil_channel_get_name(r.h, index, &name));
      FUZZ_REQUIRE((s == COIL_OK) == valid, "coil_channel_get_name(%u) returned %d", index, (int)s);
      if (valid)
        FUZZ_REQUIRE(name && std::strcmp(name, channel(r, index).name) == 0,
                     "coil_channel_get_name(%u) is \"%s\"", index, name ? name : "(null)");
      break;
    }
    default: {
      size_t want = valid ? channel(r, index).labels.size() : 0;
      uint32_t cap = (which & 8) ? static_cast<uint32_t>(want) : (which & 16) ? 0u : 300u;
      std::vector<double> out(301, -3.5);
      uint32_t count = 0;
      double* buf = (which & 32) ? nullptr : out.data();
      coil_status s = FUZZ_CALL(r.h, coil_channel_get_labels(r.h, index, buf, cap, &count));
      if (!valid) {
        FUZZ_REQUIRE(s == COIL_ERR_UNKNOWN_CHANNEL, "coil_channel_get_labels(%u): %d", index,
                     (int)s);
        break;
      }
      FUZZ_REQUIRE(count == want, "coil_channel_get_labels: count %u, %zu labels", count, want);
      if (buf == nullptr && cap != 0) {
        FUZZ_REQUIRE(s == COIL_ERR_NULL_ARGUMENT, "coil_channel_get_labels(NULL, %u): %d", cap,
                     (int)s);
      } else if (cap < want) {
        FUZZ_REQUIRE(s == COIL_ERR_BUFFER_TOO_SMALL, "coil_channel_get_labels(cap %u < %zu): %d",
                     cap, want, (int)s);
      } else {
        FUZZ_REQUIRE(s == COIL_OK, "coil_channel_get_labels: %d", (int)s);
        for (size_t k = 0; k < want; ++k)
          FUZZ_REQUIRE(out[k] == channel(r, index).labels[k], "label %zu of channel %u is %g", k,
                       index, out[k]);
        FUZZ_REQUIRE(out[want] == -3.5, "coil_channel_get_labels wrote past the labels");
      }
      break;
    }
  }
  require_unchanged(r.h, before, "a channel query");
}

void op_feature(Input& in, Run& r) {
  std::string before_error = coil_error_get(r.h);
  Snapshot before = snapshot(r.h);
  features::run_one(in);
  require_unchanged(r.h, before, "a feature helper");
  FUZZ_REQUIRE(before_error == coil_error_get(r.h),
               "a feature helper changed the instance's error sentence");
}

void op_estimate(Run& r) {
  uint64_t bytes = 0;
  const coil_channel_def* defs = r.setup.defs.data();
  coil_config c = r.config;
  c.memory_budget = 0;
  FUZZ_EXPECT(nullptr, coil_memory_estimate(&c, defs, r.setup.channel_count, &bytes), COIL_OK);
  FUZZ_REQUIRE(bytes == r.estimate, "coil_memory_estimate changed: %llu then %llu",
               (unsigned long long)r.estimate, (unsigned long long)bytes);
  FUZZ_EXPECT(nullptr, coil_memory_estimate(&c, defs, r.setup.channel_count, nullptr),
              COIL_ERR_NULL_ARGUMENT);
}

void op_null_handle(Input& in) {
  uint8_t b = in.u8();
  uint32_t u = 0;
  int32_t i = 0;
  double d[4] = {0, 0, 0, 0};
  const char* name = nullptr;
  coil_decision dec;
  std::memset(&dec, 0, sizeof dec);
  dec.struct_size = sizeof dec;
  coil_policy_table t;
  std::memset(&t, 0, sizeof t);
  t.struct_size = sizeof t;
  coil_item_info it;
  std::memset(&it, 0, sizeof it);
  it.struct_size = sizeof it;
  coil_stats st;
  std::memset(&st, 0, sizeof st);
  st.struct_size = sizeof st;
  switch (b % 20) {
    case 0:
      FUZZ_EXPECT(nullptr, coil_channel_count(nullptr, &u), COIL_ERR_NULL_ARGUMENT);
      break;
    case 1:
      FUZZ_EXPECT(nullptr, coil_channel_find(nullptr, "x", &u), COIL_ERR_NULL_ARGUMENT);
      break;
    case 2:
      FUZZ_EXPECT(nullptr, coil_channel_get_kind(nullptr, 0, &i), COIL_ERR_NULL_ARGUMENT);
      FUZZ_EXPECT(nullptr, coil_channel_get_label_count(nullptr, 0, &u), COIL_ERR_NULL_ARGUMENT);
      break;
    case 3:
      FUZZ_EXPECT(nullptr, coil_channel_get_name(nullptr, 0, &name), COIL_ERR_NULL_ARGUMENT);
      break;
    case 4:
      FUZZ_EXPECT(nullptr, coil_channel_get_labels(nullptr, 0, d, 4, &u), COIL_ERR_NULL_ARGUMENT);
      break;
    case 5:
      FUZZ_EXPECT(nullptr, coil_channel_push(nullptr, 0, 0.0), COIL_ERR_NULL_ARGUMENT);
      break;
    case 6:
      FUZZ_EXPECT(nullptr, coil_step(nullptr, 1.0, nullptr), COIL_ERR_NULL_ARGUMENT);
      break;
    case 7:
      FUZZ_EXPECT(nullptr, coil_mode_set(nullptr, COIL_MODE_ACT), COIL_ERR_NULL_ARGUMENT);
      break;
    case 8:
      FUZZ_EXPECT(nullptr, coil_mode_get(nullptr, &i), COIL_ERR_NULL_ARGUMENT);
      break;
    case 9:
      FUZZ_EXPECT(nullptr, coil_query(nullptr, d, 1, &dec), COIL_ERR_NULL_ARGUMENT);
      break;
    case 10:
      FUZZ_EXPECT(nullptr, coil_policy_get(nullptr, &t), COIL_ERR_NULL_ARGUMENT);
      break;
    case 11:
      FUZZ_EXPECT(nullptr, coil_item_count(nullptr, &u), COIL_ERR_NULL_ARGUMENT);
      break;
    case 12:
      FUZZ_EXPECT(nullptr, coil_item_get(nullptr, 0, &it), COIL_ERR_NULL_ARGUMENT);
      break;
    case 13:
      FUZZ_EXPECT(nullptr, coil_stats_get(nullptr, &st), COIL_ERR_NULL_ARGUMENT);
      break;
    case 17:
      FUZZ_EXPECT(nullptr, coil_clock_reset(nullptr), COIL_ERR_NULL_ARGUMENT);
      break;
    case 18:
      FUZZ_EXPECT(nullptr, coil_item_find(nullptr, 1, &it), COIL_ERR_NULL_ARGUMENT);
      break;
    case 19:
      FUZZ_EXPECT(nullptr, coil_channel_get_label_name(nullptr, 0, 0, &name),
                  COIL_ERR_NULL_ARGUMENT);
      break;
    case 14:
      FUZZ_EXPECT(nullptr, coil_destroy(nullptr), COIL_OK);
      break;
    case 15: {
      coil_t* out = nullptr;
      FUZZ_EXPECT(nullptr, coil_create(nullptr, nullptr, 0, &out), COIL_ERR_INVALID_ARGUMENT,
                  COIL_ERR_NULL_ARGUMENT);
      FUZZ_REQUIRE(out == nullptr, "a failed coil_create left *out set");
      FUZZ_EXPECT(nullptr, coil_create(nullptr, nullptr, 2, nullptr), COIL_ERR_NULL_ARGUMENT);
      break;
    }
    default: {
      coil_config c;
      coil_channel_def ch;
      FUZZ_EXPECT(nullptr, coil_config_init(nullptr, sizeof c), COIL_ERR_NULL_ARGUMENT);
      FUZZ_EXPECT(nullptr, coil_config_init(&c, 4), COIL_ERR_STRUCT_SIZE);
      FUZZ_EXPECT(nullptr, coil_channel_def_init(nullptr, sizeof ch), COIL_ERR_NULL_ARGUMENT);
      FUZZ_EXPECT(nullptr, coil_channel_def_init(&ch, 0), COIL_ERR_STRUCT_SIZE);
      FUZZ_REQUIRE(coil_version_get() == COIL_VERSION_NUMBER, "coil_version_get %u",
                   coil_version_get());
      FUZZ_REQUIRE(coil_version_get_string() && coil_version_get_string()[0],
                   "coil_version_get_string");
      const char* unknown = coil_status_get_string(static_cast<coil_status>(in.u32()));
      FUZZ_REQUIRE(unknown != nullptr, "coil_status_get_string returned NULL");
      break;
    }
  }
}

void run(Input& in) {
  Run r;
  uint8_t flags = in.u8();
  Setup& s = r.setup;
  s.config_given = flags & kFlagConfig;
  AllocMode alloc = static_cast<AllocMode>((flags >> kFlagAllocShift) & 3);
  s.log = flags & kFlagLog;
  s.budget_given = flags & kFlagBudget;
  if (s.budget_given) s.budget_byte = in.u8();
  if (s.config_given) {
    decode_config(in, s);
  } else {
    FUZZ_EXPECT(nullptr, coil_config_init(&s.config, sizeof s.config), COIL_OK);
  }
  decode_channels(in, s);
  for (uint32_t g = 0; g < s.channel_count; ++g) {
    if (s.channels[g].def.kind == COIL_KIND_PERCEPTION) r.perception_globals.push_back(g);
    if (s.channels[g].def.kind == COIL_KIND_ACTION) r.action_globals.push_back(g);
  }
  bool alive = create(r, alloc);
  for (unsigned op = 0; op < kMaxOps && !in.empty() && !out_of_work(r); ++op) {
    uint8_t code = in.u8() % kOpCount;
    if (code == kOpNullHandle) {
      op_null_handle(in);
      continue;
    }
    if (code == kOpFeature && !alive) {
      features::run_one(in);
      continue;
    }
    if (code == kOpRecreate) {
      uint8_t b = in.u8();
      destroy(r);
      if (!s.config_valid || !s.channels_valid) return;
      alive = create(r, static_cast<AllocMode>(b % 4));
      continue;
    }
    if (!alive) return;  // nothing else to do without an instance
    switch (code) {
      case kOpPush:
        op_push(in, r);
        break;
      case kOpStep: {
        double t = decode_time(in, r);
        do_step(r, t, decode_decision(in.u8(), r, true));
        break;
      }
      case kOpBurst:
        op_burst(in, r);
        break;
      case kOpSetMode:
        op_set_mode(in, r);
        break;
      case kOpQuery:
        op_query(in, r);
        break;
      case kOpPolicy:
        op_policy(in, r);
        break;
      case kOpItem:
        op_item(in, r);
        break;
      case kOpStats:
        op_stats(in, r);
        break;
      case kOpChannels:
        op_channels(in, r);
        break;
      case kOpFeature:
        op_feature(in, r);
        break;
      case kOpEstimate:
        op_estimate(r);
        break;
      case kOpClockReset:
        op_clock_reset(r);
        break;
      default:
        break;
    }
  }
  destroy(r);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in(data, size);
  run(in);
  return 0;
}
