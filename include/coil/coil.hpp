/*
 * libcoil C++ facade: header-only RAII over the C API in coil.h.
 *
 * It adds ownership (a move-only Engine that destroys its instance), typed
 * builders with the C defaults, value types for what the C API writes into
 * caller buffers, and nothing else: every operation is one or a few C calls,
 * so a program can mix the facade with the C API through Engine::get().
 *
 * Errors.  Every fallible call returns Result<T> (or Status = Result<void>),
 * which holds either a value or an Error {code, message}; the message is the
 * instance's coil_error_get() sentence, copied.  The facade never throws by
 * itself.  Result::value() on an error throws coil::Exception when the
 * including code has exceptions enabled, and calls std::abort() when it is
 * compiled with -fno-exceptions (test ok() first there).  Define
 * COIL_HPP_NO_EXCEPTIONS to get the -fno-exceptions behaviour anyway.
 * Memory exhaustion in std::vector / std::string behaves as the standard
 * library does in the including code.
 *
 * Thread-safety and ownership are those of coil.h: an Engine belongs to one
 * thread at a time (const members included); distinct Engines are
 * independent.  Value types (Decision, Item, PolicyTable, ...) own copies
 * and do not refer to the instance.  Config and channel builders copy their
 * strings; pointers a builder hands out through raw() are valid while the
 * builder lives and is not modified.
 */
#ifndef COIL_COIL_HPP
#define COIL_COIL_HPP

#include <coil/coil.h>
#if defined(COIL_EXPERIMENTAL_API)
#include <coil/coil_experimental.h>
#endif

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#if !defined(COIL_HPP_EXCEPTIONS)
#if !defined(COIL_HPP_NO_EXCEPTIONS) && \
    (defined(__cpp_exceptions) || defined(__EXCEPTIONS) || defined(_CPPUNWIND))
#define COIL_HPP_EXCEPTIONS 1
#else
#define COIL_HPP_EXCEPTIONS 0
#endif
#endif

#if COIL_HPP_EXCEPTIONS
#include <stdexcept>
#endif

namespace coil {
// The facade's own inline namespace: users write coil::Engine, but the
// mangled names (coil::facade_v1::...) cannot collide with anything else in
// namespace coil, such as the library's internals when libcoil.a is linked
// statically into a C++ program.
inline namespace facade_v1 {

// ------------------------------------------------------------------
// Enumerations, pinned to the C values.
// ------------------------------------------------------------------
enum class StatusCode : coil_status {
  kOk = COIL_OK,
  kNullArgument = COIL_ERR_NULL_ARGUMENT,
  kStructSize = COIL_ERR_STRUCT_SIZE,
  kInvalidArgument = COIL_ERR_INVALID_ARGUMENT,
  kOutOfMemory = COIL_ERR_OUT_OF_MEMORY,
  kUnknownChannel = COIL_ERR_UNKNOWN_CHANNEL,
  kBadValue = COIL_ERR_BAD_VALUE,
  kTimestamp = COIL_ERR_TIMESTAMP,
  kBufferTooSmall = COIL_ERR_BUFFER_TOO_SMALL,
  kWrongLength = COIL_ERR_WRONG_LENGTH,
  kOutOfRange = COIL_ERR_OUT_OF_RANGE,
  kInternal = COIL_ERR_INTERNAL,
  kNotFound = COIL_ERR_NOT_FOUND
};
enum class Kind : int32_t { kAction = COIL_KIND_ACTION, kPerception = COIL_KIND_PERCEPTION };
enum class Role : int32_t { kEvent = COIL_ROLE_EVENT, kSegment = COIL_ROLE_SEGMENT };
enum class Scale : int32_t { kOrdinal = COIL_SCALE_ORDINAL, kNominal = COIL_SCALE_NOMINAL };
enum class Mode : int32_t { kObserve = COIL_MODE_OBSERVE, kAct = COIL_MODE_ACT };
enum class NoMatch : int32_t {
  kNone = COIL_NO_MATCH_NONE,
  kHold = COIL_NO_MATCH_HOLD,
  kRandom = COIL_NO_MATCH_RANDOM,
  kTree = COIL_NO_MATCH_TREE
};
enum class MiMeasure : int32_t { kBits = COIL_MI_BITS, kNormalisedMin = COIL_MI_NORMALISED_MIN };
enum class ConflictRule : int32_t {
  kHighestMi = COIL_CONFLICT_HIGHEST_MI,
  kMostSpecific = COIL_CONFLICT_MOST_SPECIFIC,
  kNarrowest = COIL_CONFLICT_NARROWEST
};
enum class ItemKind : int32_t {
  kNone = COIL_ITEM_NONE,
  kMotivation = COIL_ITEM_MOTIVATION,
  kExpectation = COIL_ITEM_EXPECTATION
};
enum class Outcome : int32_t {
  kNone = COIL_OUTCOME_NONE,
  kMatched = COIL_OUTCOME_MATCHED,
  kRepeated = COIL_OUTCOME_REPEATED,
  kNoMatch = COIL_OUTCOME_NO_MATCH,
  kRandom = COIL_OUTCOME_RANDOM,
  kHeld = COIL_OUTCOME_HELD,
  kHandedBack = COIL_OUTCOME_HANDED_BACK,
  kTree = COIL_OUTCOME_TREE
};
enum class LogLevel : int32_t {
  kDebug = COIL_LOG_DEBUG,
  kInfo = COIL_LOG_INFO,
  kWarning = COIL_LOG_WARNING
};
enum class Bearing : int32_t {
  kAnticlockwise = COIL_BEARING_ANTICLOCKWISE,
  kAhead = COIL_BEARING_AHEAD,
  kClockwise = COIL_BEARING_CLOCKWISE,
  kNone = COIL_BEARING_NONE
};

// Static strings; safe from any thread.
inline uint32_t version() { return coil_version_get(); }
inline const char* version_string() { return coil_version_get_string(); }
inline const char* status_string(coil_status code) { return coil_status_get_string(code); }
// True when the library loaded at run time has the ABI major this header
// was written for.
inline bool header_matches_library() {
  return coil_version_get() / 10000u == static_cast<uint32_t>(COIL_VERSION_MAJOR);
}

// ------------------------------------------------------------------
// Errors and results.
// ------------------------------------------------------------------
struct Error {
  coil_status code = COIL_OK;
  std::string message;  // coil_error_get() at the time of the failure
  StatusCode status() const { return static_cast<StatusCode>(code); }
  const char* name() const { return coil_status_get_string(code); }
};

#if COIL_HPP_EXCEPTIONS
class Exception : public std::runtime_error {
 public:
  explicit Exception(Error error)
      : std::runtime_error(std::string(error.name()) + ": " + error.message),
        error_(std::move(error)) {}
  const Error& error() const noexcept { return error_; }

 private:
  Error error_;
};
#endif

namespace detail {
[[noreturn]] inline void fail(const Error& error) {
#if COIL_HPP_EXCEPTIONS
  throw Exception(error);
#else
  (void)error;
  std::abort();
#endif
}
}  // namespace detail

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}      // NOLINT: implicit on purpose
  Result(Error error) : error_(std::move(error)) {}  // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return error_; }
  coil_status code() const { return error_.code; }

  // The value; on an error: throws coil::Exception, or aborts without
  // exceptions.
  T& value() & {
    if (!ok()) detail::fail(error_);
    return *value_;
  }
  const T& value() const& {
    if (!ok()) detail::fail(error_);
    return *value_;
  }
  T&& value() && {
    if (!ok()) detail::fail(error_);
    return std::move(*value_);
  }
  T value_or(T fallback) const& { return ok() ? *value_ : std::move(fallback); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::optional<T> value_;
  Error error_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT

  bool ok() const { return error_.code == COIL_OK; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return error_; }
  coil_status code() const { return error_.code; }
  // Throws coil::Exception (or aborts without exceptions) on an error.
  void value() const {
    if (!ok()) detail::fail(error_);
  }

 private:
  Error error_;
};
using Status = Result<void>;

namespace detail {
inline Error make_error(coil_status code, const coil_t* coil) {
  Error error;
  error.code = code;
  error.message = coil_error_get(coil);
  return error;
}
inline Status check(coil_status code, const coil_t* coil) {
  if (code == COIL_OK) return Status();
  return make_error(code, coil);
}
}  // namespace detail

// ------------------------------------------------------------------
// Configuration builder: starts from coil_config_init's defaults.
// ------------------------------------------------------------------
class Config {
 public:
  Config() {
    raw_ = coil_config{};
    init_ = coil_config_init(&raw_, static_cast<uint32_t>(sizeof raw_));
    if (init_ != COIL_OK) init_message_ = coil_error_get(nullptr);
  }
  // COIL_OK unless coil_config_init (or an experimental() knob) failed;
  // Engine::create and memory_estimate then report the failure.
  coil_status init_status() const { return init_; }

  Config& stm_capacity(uint32_t v) { return set(raw_.stm_capacity, v); }
  Config& t_a(double v) { return set(raw_.t_a, v); }
  Config& t_p(double v) { return set(raw_.t_p, v); }
  Config& mtm_capacity(uint32_t v) { return set(raw_.mtm_capacity, v); }
  Config& mtm_min(uint32_t v) { return set(raw_.mtm_min, v); }
  Config& mi_threshold(double v) { return set(raw_.mi_threshold, v); }
  Config& max_segments_per_subevent(uint32_t v) { return set(raw_.max_segments_per_subevent, v); }
  Config& max_span_channels(uint32_t v) { return set(raw_.max_span_channels, v); }
  Config& max_a_event_seconds(double v) { return set(raw_.max_a_event_seconds, v); }
  Config& expectation_fallback(bool v) { return set(raw_.expectation_fallback, v ? 1 : 0); }
  Config& no_match_policy(NoMatch v) { return set(raw_.no_match_policy, static_cast<int32_t>(v)); }
  Config& seed(uint64_t v) { return set(raw_.seed, v); }
  Config& ltm_capacity(uint32_t v) { return set(raw_.ltm_capacity, v); }
  Config& timeline_capacity(uint32_t v) { return set(raw_.timeline_capacity, v); }
  Config& max_pairs_per_ap_event(uint32_t v) { return set(raw_.max_pairs_per_ap_event, v); }
  Config& max_subevents_per_event(uint32_t v) { return set(raw_.max_subevents_per_event, v); }
  Config& mi_measure(MiMeasure v) { return set(raw_.mi_measure, static_cast<int32_t>(v)); }
  Config& conflict_rule(ConflictRule v) { return set(raw_.conflict_rule, static_cast<int32_t>(v)); }
  Config& min_a_subevent_seconds(double v) { return set(raw_.min_a_subevent_seconds, v); }
  Config& relevance_alpha(double v) { return set(raw_.relevance_alpha, v); }
  Config& max_relevant_channels(uint32_t v) { return set(raw_.max_relevant_channels, v); }
  Config& allocator(const coil_allocator& v) { return set(raw_.allocator, v); }
  Config& memory_budget(uint64_t bytes) { return set(raw_.memory_budget, bytes); }
  // Act only where confidence >= v; under it, hand back (Outcome::kHandedBack).
  Config& handback_below(double v) { return set(raw_.handback_below, v); }
  // fn is called synchronously on the thread using the instance.
  Config& log(coil_log_fn fn, void* user, LogLevel least = LogLevel::kInfo) {
    raw_.log = fn;
    raw_.log_user = user;
    raw_.log_level = static_cast<int32_t>(least);
    return *this;
  }

#if defined(COIL_EXPERIMENTAL_API)
  // A research knob of coil_experimental.h (COIL_EXPERIMENTAL_*; may change
  // in any release).  A knob or value the library refuses is reported by
  // Engine::create (init_status() holds it).
  Config& experimental(int32_t knob, double value) {
    coil_status s = coil_config_set_experimental(&raw_, knob, value);
    if (s != COIL_OK && init_ == COIL_OK) {
      init_ = s;
      init_message_ = coil_error_get(nullptr);
    }
    return *this;
  }
#endif

  const coil_config& raw() const { return raw_; }
  coil_config& raw() { return raw_; }
  // The sentence of a failed coil_config_init or experimental(), else "".
  const std::string& init_message() const { return init_message_; }

 private:
  template <class F, class V>
  Config& set(F& field, V value) {
    field = static_cast<F>(value);
    return *this;
  }
  coil_config raw_;
  coil_status init_ = COIL_OK;
  std::string init_message_;
};

// ------------------------------------------------------------------
// Channel definitions.  ActionChannel and PerceptionChannel start from
// coil_channel_def_init's defaults and set the kind; the setters both have
// (scale, snap, weight, label_names) live once in ChannelBuilder.  Both
// slice to ChannelDef, which is what Engine::create takes.
// ------------------------------------------------------------------
class ChannelDef {
 public:
  const std::string& name() const { return name_; }
  Kind kind() const { return static_cast<Kind>(def_.kind); }
  const std::vector<double>& labels() const { return labels_; }
  const std::vector<std::string>& label_names() const { return label_names_; }

  // The C definition; its pointers refer to this object and stay valid
  // while it lives and is not modified.
  const coil_channel_def& raw() const {
    label_name_ptrs_.clear();
    for (const std::string& s : label_names_) label_name_ptrs_.push_back(s.c_str());
    def_.name = name_.c_str();
    def_.labels = labels_.empty() ? nullptr : labels_.data();
    def_.label_count = static_cast<uint32_t>(labels_.size());
    def_.label_names = label_names_.empty() ? nullptr : label_name_ptrs_.data();
    return def_;
  }

 protected:
  ChannelDef(Kind kind, std::string name, std::vector<double> labels)
      : name_(std::move(name)), labels_(std::move(labels)) {
    def_ = coil_channel_def{};
    coil_channel_def_init(&def_, static_cast<uint32_t>(sizeof def_));
    def_.kind = static_cast<int32_t>(kind);
  }

  mutable coil_channel_def def_;
  std::vector<std::string> label_names_;

 private:
  std::string name_;
  std::vector<double> labels_;
  mutable std::vector<const char*> label_name_ptrs_;
};

// The setters common to both kinds; each returns the derived builder.
template <class Derived>
class ChannelBuilder : public ChannelDef {
 public:
  Derived& scale(Scale v) { return set(def_.scale, static_cast<int32_t>(v)); }
  Derived& snap(bool v) { return set(def_.snap, v ? 1 : 0); }
  Derived& weight(double v) { return set(def_.weight, v); }
  // One name per label, in order (kept by the instance: Engine::channel).
  Derived& label_names(std::vector<std::string> names) {
    label_names_ = std::move(names);
    return self();
  }

 protected:
  using ChannelDef::ChannelDef;
  Derived& self() { return static_cast<Derived&>(*this); }
  template <class F, class V>
  Derived& set(F& field, V value) {
    field = static_cast<F>(value);
    return self();
  }
};

class ActionChannel : public ChannelBuilder<ActionChannel> {
 public:
  ActionChannel(std::string name, std::vector<double> labels)
      : ChannelBuilder(Kind::kAction, std::move(name), std::move(labels)) {}
  // The "not doing this" label.
  ActionChannel& rest(double v) { return set(def_.rest, v); }
};

class PerceptionChannel : public ChannelBuilder<PerceptionChannel> {
 public:
  PerceptionChannel(std::string name, std::vector<double> labels)
      : ChannelBuilder(Kind::kPerception, std::move(name), std::move(labels)) {}
  PerceptionChannel& role(Role v) { return set(def_.role, static_cast<int32_t>(v)); }
  // The value before the first push (coil_channel_def.rest).
  PerceptionChannel& initial(double v) { return set(def_.rest, v); }
};

// ------------------------------------------------------------------
// Value types.
// ------------------------------------------------------------------
struct Decision {
  Outcome outcome = Outcome::kNone;
  uint32_t item_id = COIL_NO_ITEM;
  ItemKind item_kind = ItemKind::kNone;
  double mutual_information = 0.0;
  double confidence = 0.0;  // 0..1 (docs/API.md "Confidence")
  // Act mode: the Expectation item predicting what the action leads to
  // (COIL_NO_ITEM: none), and whether this state was a surprise.
  uint32_t expected_item_id = COIL_NO_ITEM;
  bool surprise = false;
  // The SVII-A tree's leaf that decided (Outcome::kTree; 0: not the tree),
  // and its evidence: the weight of its cases, and of those proposing this.
  uint32_t tree_leaf = 0;
  double tree_leaf_cases = 0.0;
  double tree_leaf_agreeing = 0.0;
  std::vector<double> actions;  // one label per action channel, in order
};

namespace detail {
// A C decision over d's action storage (one slot per action channel), and
// the C decision's fields back into d: shared by Engine and Actor.
inline coil_decision prepare_decision(Decision& d, uint32_t actions) {
  d.actions.resize(actions);
  coil_decision raw{};
  raw.struct_size = static_cast<uint32_t>(sizeof raw);
  raw.actions = d.actions.empty() ? nullptr : d.actions.data();
  raw.actions_capacity = static_cast<uint32_t>(d.actions.size());
  return raw;
}
inline void read_decision(const coil_decision& raw, Decision& d) {
  d.outcome = static_cast<Outcome>(raw.outcome);
  d.item_id = raw.item_id;
  d.item_kind = static_cast<ItemKind>(raw.item_kind);
  d.mutual_information = raw.mutual_information;
  d.confidence = raw.confidence;
  d.expected_item_id = raw.expected_item_id;
  d.surprise = raw.surprise != 0;
  d.tree_leaf = raw.tree_leaf;
  d.tree_leaf_cases = raw.tree_leaf_cases;
  d.tree_leaf_agreeing = raw.tree_leaf_agreeing;
  d.actions.resize(raw.action_count < raw.actions_capacity ? raw.action_count
                                                           : raw.actions_capacity);
}
}  // namespace detail

struct Item {
  uint32_t id = COIL_NO_ITEM;
  ItemKind kind = ItemKind::kMotivation;
  uint32_t support = 0;
  uint64_t a_span = 0;  // bit i: channel i
  uint64_t p_span = 0;
  double radius_a = 0.0;
  double radius_p = 0.0;
  double mutual_information = 0.0;
  double created_at = 0.0;
  std::vector<double> prototype;  // one per channel; NaN outside the spans
};

struct PolicyRow {
  std::vector<double> perception;  // one label per perception channel
  std::vector<double> actions;     // the choice, one per action channel
  Outcome outcome = Outcome::kNone;
  uint32_t item_id = COIL_NO_ITEM;
  double mutual_information = 0.0;
  std::vector<double> runner_up_actions;
  uint32_t runner_up_item_id = COIL_NO_ITEM;
  double runner_up_mutual_information = 0.0;
  double confidence = 0.0;
};

struct PolicyTable {
  uint32_t perception_count = 0;
  uint32_t action_count = 0;
  std::vector<PolicyRow> rows;  // odometer order, last channel fastest
};

struct ChannelInfo {
  std::string name;
  Kind kind = Kind::kAction;
  std::vector<double> labels;
  std::vector<std::string> label_names;  // empty when declared without names
};

using Stats = coil_stats;

struct ViewCone {
  double half_angle = 0.0;
  double ahead_half_angle = 0.0;
  double range = 0.0;  // <= 0: no limit
  coil_view_cone raw() const {
    coil_view_cone c{};
    c.struct_size = static_cast<uint32_t>(sizeof c);
    c.half_angle = half_angle;
    c.ahead_half_angle = ahead_half_angle;
    c.range = range;
    return c;
  }
};

struct BearingResult {
  double label = COIL_BEARING_NONE;  // COIL_BEARING_*
  int32_t target_index = -1;         // -1 when none is visible
};

// ------------------------------------------------------------------
// The engine: owns one coil_t.
// ------------------------------------------------------------------
class Engine {
 public:
  Engine() = default;
  // Takes ownership of an instance made by coil_create.
  explicit Engine(coil_t* adopt) : coil_(adopt) { count_actions(); }
  ~Engine() { coil_destroy(coil_); }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;
  Engine(Engine&& other) noexcept
      : coil_(std::exchange(other.coil_, nullptr)),
        channels_(std::exchange(other.channels_, 0u)),
        actions_(std::exchange(other.actions_, 0u)) {}
  Engine& operator=(Engine&& other) noexcept {
    if (this != &other) {
      coil_destroy(coil_);
      coil_ = std::exchange(other.coil_, nullptr);
      channels_ = std::exchange(other.channels_, 0u);
      actions_ = std::exchange(other.actions_, 0u);
    }
    return *this;
  }

  static Result<Engine> create(const std::vector<ChannelDef>& channels,
                               const Config& config = Config()) {
    if (config.init_status() != COIL_OK) return config_error(config);
    std::vector<coil_channel_def> defs;
    defs.reserve(channels.size());
    for (const ChannelDef& c : channels) defs.push_back(c.raw());
    coil_t* coil = nullptr;
    coil_status s = coil_create(&config.raw(), defs.empty() ? nullptr : defs.data(),
                                static_cast<uint32_t>(defs.size()), &coil);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return Engine(coil);
  }

  // Bytes coil_create would ask the allocator for.
  static Result<uint64_t> memory_estimate(const std::vector<ChannelDef>& channels,
                                          const Config& config = Config()) {
    if (config.init_status() != COIL_OK) return config_error(config);
    std::vector<coil_channel_def> defs;
    defs.reserve(channels.size());
    for (const ChannelDef& c : channels) defs.push_back(c.raw());
    uint64_t bytes = 0;
    coil_status s = coil_memory_estimate(&config.raw(), defs.empty() ? nullptr : defs.data(),
                                         static_cast<uint32_t>(defs.size()), &bytes);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return bytes;
  }

  // The raw handle, still owned by this Engine.
  coil_t* get() const { return coil_; }
  // Gives up ownership; the caller must coil_destroy the handle.
  coil_t* release() {
    channels_ = actions_ = 0;
    return std::exchange(coil_, nullptr);
  }
  explicit operator bool() const { return coil_ != nullptr; }
  // The sentence of the last failed call on this instance ("" if none).
  const char* last_error() const { return coil_error_get(coil_); }

  // Channels.
  uint32_t channel_count() const { return channels_; }
  uint32_t action_count() const { return actions_; }
  Result<uint32_t> find_channel(const std::string& name) const {
    uint32_t index = 0;
    coil_status s = coil_channel_find(coil_, name.c_str(), &index);
    if (s != COIL_OK) return detail::make_error(s, coil_);
    return index;
  }
  Result<ChannelInfo> channel(uint32_t index) const {
    ChannelInfo info;
    int32_t kind = 0;
    uint32_t count = 0;
    const char* name = nullptr;
    coil_status s = coil_channel_get_kind(coil_, index, &kind);
    if (s == COIL_OK) s = coil_channel_get_label_count(coil_, index, &count);
    if (s == COIL_OK) s = coil_channel_get_name(coil_, index, &name);
    if (s == COIL_OK) {
      info.labels.resize(count);
      s = coil_channel_get_labels(coil_, index, info.labels.data(), count, &count);
    }
    for (uint32_t k = 0; s == COIL_OK && k < count; ++k) {
      const char* label_name = nullptr;
      s = coil_channel_get_label_name(coil_, index, k, &label_name);
      if (s == COIL_OK && label_name != nullptr) info.label_names.emplace_back(label_name);
    }
    if (s != COIL_OK) return detail::make_error(s, coil_);
    info.name = name;
    info.kind = static_cast<Kind>(kind);
    info.labels.resize(count);
    return info;
  }

  // The tick.
  Status push(uint32_t channel, double value) {
    return detail::check(coil_channel_push(coil_, channel, value), coil_);
  }
  // Closes the tick; `out` may be nullptr.  Reuses out->actions' storage.
  Status step(double timestamp, Decision* out) {
    if (out == nullptr) return detail::check(coil_step(coil_, timestamp, nullptr), coil_);
    coil_decision raw = prepare(*out);
    return fill_decision(coil_step(coil_, timestamp, &raw), raw, *out);
  }
  Result<Decision> step(double timestamp) {
    Decision d;
    Status s = step(timestamp, &d);
    if (!s) return s.error();
    return d;
  }
  // Switching mode also restarts the clock (coil_mode_set).
  Status set_mode(Mode mode) {
    return detail::check(coil_mode_set(coil_, static_cast<int32_t>(mode)), coil_);
  }
  // The next step may carry any finite timestamp (coil_clock_reset).
  Status reset_clock() { return detail::check(coil_clock_reset(coil_), coil_); }
  Result<Mode> mode() const {
    int32_t m = 0;
    coil_status s = coil_mode_get(coil_, &m);
    if (s != COIL_OK) return detail::make_error(s, coil_);
    return static_cast<Mode>(m);
  }

  // What was learned.
  Result<Decision> query(const std::vector<double>& perception) const {
    Decision d;
    coil_decision raw = prepare(d);
    Status s = fill_decision(coil_query(coil_, perception.empty() ? nullptr : perception.data(),
                                        static_cast<uint32_t>(perception.size()), &raw),
                             raw, d);
    if (!s) return s.error();
    return d;
  }

  Result<PolicyTable> policy() const {
    coil_policy_table t{};
    t.struct_size = static_cast<uint32_t>(sizeof t);
    coil_status s = coil_policy_get(coil_, &t);  // capacity 0: asks for the size
    if (s != COIL_OK && s != COIL_ERR_BUFFER_TOO_SMALL) return detail::make_error(s, coil_);
    const uint32_t rows = t.row_count;
    const uint32_t pc = t.perception_count;
    const uint32_t ac = t.action_count;
    std::vector<double> perception(size_t{rows} * pc), actions(size_t{rows} * ac),
        runner(size_t{rows} * ac), mi(rows), runner_mi(rows), confidence(rows);
    std::vector<int32_t> outcome(rows);
    std::vector<uint32_t> item(rows), runner_item(rows);
    t.row_capacity = rows;
    t.perception = perception.data();
    t.actions = actions.data();
    t.outcome = outcome.data();
    t.item_id = item.data();
    t.mutual_information = mi.data();
    t.runner_up_actions = runner.data();
    t.runner_up_item_id = runner_item.data();
    t.runner_up_mutual_information = runner_mi.data();
    t.confidence = confidence.data();
    if (rows > 0) {
      s = coil_policy_get(coil_, &t);
      if (s != COIL_OK) return detail::make_error(s, coil_);
    }
    PolicyTable table;
    table.perception_count = pc;
    table.action_count = ac;
    table.rows.resize(t.row_count);
    for (uint32_t r = 0; r < t.row_count; ++r) {
      PolicyRow& row = table.rows[r];
      row.perception.assign(perception.begin() + r * pc, perception.begin() + (r + 1) * pc);
      row.actions.assign(actions.begin() + r * ac, actions.begin() + (r + 1) * ac);
      row.runner_up_actions.assign(runner.begin() + r * ac, runner.begin() + (r + 1) * ac);
      row.outcome = static_cast<Outcome>(outcome[r]);
      row.item_id = item[r];
      row.mutual_information = mi[r];
      row.runner_up_item_id = runner_item[r];
      row.runner_up_mutual_information = runner_mi[r];
      row.confidence = confidence[r];
    }
    return table;
  }

  Result<uint32_t> item_count() const {
    uint32_t n = 0;
    coil_status s = coil_item_count(coil_, &n);
    if (s != COIL_OK) return detail::make_error(s, coil_);
    return n;
  }
  // Item `index` of LTM, 0 = the oldest held: a snapshot order that a
  // later step may shift (follow an item by its id: find_item).
  Result<Item> item(uint32_t index) const {
    return read_item([&](coil_item_info* info) { return coil_item_get(coil_, index, info); });
  }
  // The item with this id; error kNotFound once LTM no longer holds it.
  Result<Item> find_item(uint32_t id) const {
    return read_item([&](coil_item_info* info) { return coil_item_find(coil_, id, info); });
  }
  // All of LTM, oldest first.
  Result<std::vector<Item>> items() const {
    Result<uint32_t> n = item_count();
    if (!n) return n.error();
    std::vector<Item> all;
    all.reserve(*n);
    for (uint32_t i = 0; i < *n; ++i) {
      Result<Item> it = item(i);
      if (!it) return it.error();
      all.push_back(std::move(*it));
    }
    return all;
  }

  // Model files (docs/FORMAT.md).  The model's bytes (coil_save).
  Result<std::vector<std::uint8_t>> save() const {
    uint64_t size = 0;
    coil_status s = coil_save(coil_, nullptr, 0, &size);
    if (s != COIL_OK && s != COIL_ERR_BUFFER_TOO_SMALL) return detail::make_error(s, coil_);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    s = coil_save(coil_, bytes.data(), size, &size);
    if (s != COIL_OK) return detail::make_error(s, coil_);
    return bytes;
  }
  // Saves to a file, replaced whole or not at all (coil_save_file).
  Status save_file(const std::string& path) const {
    return detail::check(coil_save_file(coil_, path.c_str()), coil_);
  }
  // A new Engine from a model's bytes (coil_load).  `expected` empty: take
  // the model's channels; otherwise a model declaring others is refused
  // with COIL_ERR_MODEL_SCHEMA.
  static Result<Engine> load(const void* data, std::size_t size,
                             const std::vector<ChannelDef>& expected = {}) {
    return load_with(expected, [&](const coil_load_options* o, coil_t** out) {
      return coil_load(data == nullptr && size == 0 ? "" : data, size, o, out);
    });
  }
  static Result<Engine> load(const std::vector<std::uint8_t>& bytes,
                             const std::vector<ChannelDef>& expected = {}) {
    return load(bytes.data(), bytes.size(), expected);
  }
  // The same from a file (coil_load_file).
  static Result<Engine> load_file(const std::string& path,
                                  const std::vector<ChannelDef>& expected = {}) {
    return load_with(expected, [&](const coil_load_options* o, coil_t** out) {
      return coil_load_file(path.c_str(), o, out);
    });
  }

  Result<Stats> stats() const {
    Stats st{};
    st.struct_size = static_cast<uint32_t>(sizeof st);
    coil_status s = coil_stats_get(coil_, &st);
    if (s != COIL_OK) return detail::make_error(s, coil_);
    return st;
  }

 private:
  static Error config_error(const Config& config) {
    Error error;
    error.code = config.init_status();
    error.message = config.init_message();
    return error;
  }
  template <class Load>
  static Result<Engine> load_with(const std::vector<ChannelDef>& expected, Load load) {
    coil_load_options options{};
    coil_status s = coil_load_options_init(&options, static_cast<uint32_t>(sizeof options));
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    std::vector<coil_channel_def> defs;
    defs.reserve(expected.size());
    for (const ChannelDef& c : expected) defs.push_back(c.raw());
    options.channel_count = static_cast<uint32_t>(defs.size());
    options.channels = defs.empty() ? nullptr : defs.data();
    coil_t* coil = nullptr;
    s = load(&options, &coil);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return Engine(coil);
  }
  void count_actions() {
    channels_ = actions_ = 0;
    if (coil_ == nullptr || coil_channel_count(coil_, &channels_) != COIL_OK) return;
    for (uint32_t i = 0; i < channels_; ++i) {
      int32_t kind = -1;
      if (coil_channel_get_kind(coil_, i, &kind) == COIL_OK && kind == COIL_KIND_ACTION) {
        ++actions_;
      }
    }
  }
  template <class Read>
  Result<Item> read_item(Read read) const {
    Item out;
    out.prototype.resize(channels_);
    coil_item_info info{};
    info.struct_size = static_cast<uint32_t>(sizeof info);
    info.prototype = out.prototype.empty() ? nullptr : out.prototype.data();
    info.prototype_capacity = static_cast<uint32_t>(out.prototype.size());
    coil_status s = read(&info);
    if (s != COIL_OK) return detail::make_error(s, coil_);
    out.id = info.id;
    out.kind = static_cast<ItemKind>(info.kind);
    out.support = info.support;
    out.a_span = info.a_span;
    out.p_span = info.p_span;
    out.radius_a = info.radius_a;
    out.radius_p = info.radius_p;
    out.mutual_information = info.mutual_information;
    out.created_at = info.created_at;
    out.prototype.resize(info.prototype_count < info.prototype_capacity ? info.prototype_count
                                                                        : info.prototype_capacity);
    return out;
  }
  coil_decision prepare(Decision& d) const { return detail::prepare_decision(d, actions_); }
  Status fill_decision(coil_status s, const coil_decision& raw, Decision& d) const {
    if (s != COIL_OK) return detail::make_error(s, coil_);
    detail::read_decision(raw, d);
    return Status();
  }

  coil_t* coil_ = nullptr;
  uint32_t channels_ = 0;
  uint32_t actions_ = 0;
};

// ------------------------------------------------------------------
// Feature helpers (safe from any thread).
// ------------------------------------------------------------------
inline Result<double> wrap_angle(double angle) {
  double out = 0.0;
  coil_status s = coil_feature_wrap_angle(angle, &out);
  if (s != COIL_OK) return detail::make_error(s, nullptr);
  return out;
}
inline Result<double> turn(double heading_before, double heading_after, double dt,
                           double dead_band) {
  double out = 0.0;
  coil_status s = coil_feature_classify_turn(heading_before, heading_after, dt, dead_band, &out);
  if (s != COIL_OK) return detail::make_error(s, nullptr);
  return out;
}
inline Result<double> motion(double dx, double dy, double dt, double heading, double dead_band,
                             double forward_half_angle) {
  double out = 0.0;
  coil_status s =
      coil_feature_classify_motion(dx, dy, dt, heading, dead_band, forward_half_angle, &out);
  if (s != COIL_OK) return detail::make_error(s, nullptr);
  return out;
}
// targets_xy holds (x, y) pairs.
inline Result<BearingResult> bearing(double x, double y, double heading, const ViewCone& cone,
                                     const std::vector<double>& targets_xy) {
  BearingResult out;
  coil_view_cone c = cone.raw();
  coil_status s = coil_feature_classify_bearing(
      x, y, heading, &c, targets_xy.empty() ? nullptr : targets_xy.data(),
      static_cast<uint32_t>(targets_xy.size() / 2), &out.label, &out.target_index);
  if (s != COIL_OK) return detail::make_error(s, nullptr);
  return out;
}

// ------------------------------------------------------------------
// Recorded demonstrations (docs/FORMAT.md "Recorded demonstrations").
// ------------------------------------------------------------------

// Starts recording what `engine` observes through `write` (see
// coil_recording_start: `write` and `user` must outlive the recording).
inline Status recording_start(Engine& engine, coil_write_fn write, void* user) {
  return detail::check(coil_recording_start(engine.get(), write, user), engine.get());
}
// Writes the end line and stops; an error if any write failed.
inline Status recording_stop(Engine& engine) {
  return detail::check(coil_recording_stop(engine.get()), engine.get());
}

enum class RecordingEntry : int32_t {
  kEnd = COIL_RECORDING_END,
  kTick = COIL_RECORDING_TICK,
  kClockReset = COIL_RECORDING_CLOCK_RESET
};

// One line of a recording: a tick (its timestamp and every channel's
// label, channel order), a clock reset, or the end.
struct RecordingLine {
  RecordingEntry kind = RecordingEntry::kEnd;
  double timestamp = 0.0;
  std::vector<double> values;
};

// A recording being read (move-only; closes its reader).  Errors carry
// the thread's sentence (coil_error_get(NULL)), replay's the engine's.
class RecordingReader {
 public:
  RecordingReader() = default;
  ~RecordingReader() { coil_recording_reader_close(reader_); }
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;
  RecordingReader(RecordingReader&& other) noexcept
      : reader_(std::exchange(other.reader_, nullptr)) {}
  RecordingReader& operator=(RecordingReader&& other) noexcept {
    if (this != &other) {
      coil_recording_reader_close(reader_);
      reader_ = std::exchange(other.reader_, nullptr);
    }
    return *this;
  }

  // From `size` bytes at `data`, which must outlive the reader.
  static Result<RecordingReader> open(const void* data, std::size_t size) {
    return opened([&](coil_recording_reader** r) {
      return coil_recording_reader_open(data, size, nullptr, r);
    });
  }
  static Result<RecordingReader> open_file(const std::string& path) {
    return opened([&](coil_recording_reader** r) {
      return coil_recording_reader_open_file(path.c_str(), nullptr, r);
    });
  }

  coil_recording_reader* get() const { return reader_; }

  uint32_t channel_count() const {
    uint32_t n = 0;
    coil_recording_reader_channel_count(reader_, &n);
    return n;
  }
  // The recording's channel definitions, in channel order; their pointers
  // are the reader's, valid while it lives.
  std::vector<coil_channel_def> channels() const {
    std::vector<coil_channel_def> defs(channel_count());
    for (uint32_t i = 0; i < defs.size(); ++i) {
      coil_channel_def_init(&defs[i], static_cast<uint32_t>(sizeof defs[i]));
      coil_recording_reader_get_channel(reader_, i, &defs[i]);
    }
    return defs;
  }
  // A new engine of the recording's channels.
  Result<Engine> create_engine(const Config& config = Config()) const {
    if (config.init_status() != COIL_OK) return detail::make_error(config.init_status(), nullptr);
    std::vector<coil_channel_def> defs = channels();
    coil_t* coil = nullptr;
    coil_status s =
        coil_create(&config.raw(), defs.data(), static_cast<uint32_t>(defs.size()), &coil);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return Engine(coil);
  }

  Result<RecordingLine> next() {
    RecordingLine line;
    line.values.resize(channel_count());
    int32_t kind = COIL_RECORDING_END;
    uint32_t count = 0;
    coil_status s = coil_recording_reader_next(reader_, &kind, &line.timestamp, line.values.data(),
                                               static_cast<uint32_t>(line.values.size()), &count);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    line.kind = static_cast<RecordingEntry>(kind);
    line.values.resize(count);
    return line;
  }

  // Every remaining line into `engine` (coil_recording_replay).
  Status replay_into(Engine& engine) {
    return detail::check(coil_recording_replay(engine.get(), reader_), engine.get());
  }

 private:
  explicit RecordingReader(coil_recording_reader* r) : reader_(r) {}
  template <class Open>
  static Result<RecordingReader> opened(Open&& open) {
    coil_recording_reader* r = nullptr;
    coil_status s = open(&r);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return RecordingReader(r);
  }
  coil_recording_reader* reader_ = nullptr;
};

// ------------------------------------------------------------------
// One model, many actors (docs/ACTORS.md).
// ------------------------------------------------------------------
// A Model is a read-only snapshot of what an Engine learned, shared by
// any number of Actors on any threads; an Actor is one bot (move-only,
// one thread at a time).  Actors must be destroyed before their Model: a
// Model destroyed with live actors is left allocated (coil_model_destroy
// refuses) rather than freed under them.  Errors carry the calling
// thread's sentence (coil_error_get(NULL)), where models and actors
// report.
class Actor {
 public:
  Actor() = default;
  // Takes ownership of an actor made by coil_actor_create; `actions` is
  // the model's number of action channels.
  Actor(coil_actor* adopt, uint32_t actions) : actor_(adopt), actions_(actions) {}
  ~Actor() { coil_actor_destroy(actor_); }
  Actor(const Actor&) = delete;
  Actor& operator=(const Actor&) = delete;
  Actor(Actor&& other) noexcept
      : actor_(std::exchange(other.actor_, nullptr)), actions_(other.actions_) {}
  Actor& operator=(Actor&& other) noexcept {
    if (this != &other) {
      coil_actor_destroy(actor_);
      actor_ = std::exchange(other.actor_, nullptr);
      actions_ = other.actions_;
    }
    return *this;
  }
  coil_actor* get() const { return actor_; }
  explicit operator bool() const { return actor_ != nullptr; }

  // A perception channel's label (global index, as the model's channels).
  Status push(uint32_t channel, double value) {
    return check(coil_actor_channel_push(actor_, channel, value));
  }
  // Decides for the labels pushed (coil_actor_step); reuses out->actions.
  Status step(double timestamp, Decision* out) {
    if (out == nullptr) return check(coil_actor_step(actor_, timestamp, nullptr));
    coil_decision raw = prepare(*out);
    return fill(coil_actor_step(actor_, timestamp, &raw), raw, *out);
  }
  Result<Decision> step(double timestamp) {
    Decision d;
    Status s = step(timestamp, &d);
    if (!s) return s.error();
    return d;
  }
  Status reset_clock() { return check(coil_actor_clock_reset(actor_)); }
  // What the model decides for a perceptual state (coil_actor_query).
  Result<Decision> query(const std::vector<double>& perception) {
    Decision d;
    coil_decision raw = prepare(d);
    Status s = fill(coil_actor_query(actor_, perception.empty() ? nullptr : perception.data(),
                                     static_cast<uint32_t>(perception.size()), &raw),
                    raw, d);
    if (!s) return s.error();
    return d;
  }

 private:
  static Status check(coil_status s) { return detail::check(s, nullptr); }
  coil_decision prepare(Decision& d) const { return detail::prepare_decision(d, actions_); }
  static Status fill(coil_status s, const coil_decision& raw, Decision& d) {
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    detail::read_decision(raw, d);
    return Status();
  }

  coil_actor* actor_ = nullptr;
  uint32_t actions_ = 0;
};

class Model {
 public:
  Model() = default;
  // Takes ownership of a model made by coil_model_create or _load*.
  explicit Model(coil_model* adopt) : model_(adopt) { count_actions(); }
  ~Model() { coil_model_destroy(model_); }
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  Model(Model&& other) noexcept
      : model_(std::exchange(other.model_, nullptr)), actions_(other.actions_) {}
  Model& operator=(Model&& other) noexcept {
    if (this != &other) {
      coil_model_destroy(model_);
      model_ = std::exchange(other.model_, nullptr);
      actions_ = other.actions_;
    }
    return *this;
  }

  // A snapshot of what `learner` has learned (coil_model_create).
  static Result<Model> from(const Engine& learner) {
    return made([&](coil_model** out) { return coil_model_create(learner.get(), out); });
  }
  // From a model's bytes or file, as Engine::load reads them.
  static Result<Model> load(const std::vector<std::uint8_t>& bytes) {
    return made([&](coil_model** out) {
      return coil_model_load(bytes.empty() ? "" : static_cast<const void*>(bytes.data()),
                             bytes.size(), nullptr, out);
    });
  }
  static Result<Model> load_file(const std::string& path) {
    return made([&](coil_model** out) { return coil_model_load_file(path.c_str(), nullptr, out); });
  }

  coil_model* get() const { return model_; }
  explicit operator bool() const { return model_ != nullptr; }

  Result<uint32_t> channel_count() const {
    return read<uint32_t>([&](uint32_t* v) { return coil_model_channel_count(model_, v); });
  }
  Result<uint32_t> find_channel(const std::string& name) const {
    return read<uint32_t>(
        [&](uint32_t* v) { return coil_model_channel_find(model_, name.c_str(), v); });
  }
  Result<uint32_t> item_count() const {
    return read<uint32_t>([&](uint32_t* v) { return coil_model_item_count(model_, v); });
  }
  Result<uint64_t> actor_bytes() const {
    return read<uint64_t>([&](uint64_t* v) { return coil_model_get_actor_bytes(model_, v); });
  }
  Result<uint32_t> actor_count() const {
    return read<uint32_t>([&](uint32_t* v) { return coil_model_get_actor_count(model_, v); });
  }

  // A new actor with this COIL_NO_MATCH_RANDOM seed (coil_actor_create).
  Result<Actor> actor(uint64_t seed = 0) const {
    coil_actor_options o{};
    coil_status s = coil_actor_options_init(&o, static_cast<uint32_t>(sizeof o));
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    o.seed = seed;
    coil_actor* a = nullptr;
    s = coil_actor_create(model_, &o, &a);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return Actor(a, actions_);
  }

 private:
  template <class Make>
  static Result<Model> made(Make make) {
    coil_model* m = nullptr;
    coil_status s = make(&m);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return Model(m);
  }
  template <class T, class Get>
  Result<T> read(Get get) const {
    T v{};
    coil_status s = get(&v);
    if (s != COIL_OK) return detail::make_error(s, nullptr);
    return v;
  }
  void count_actions() {
    uint32_t n = 0;
    actions_ = 0;
    if (model_ == nullptr || coil_model_channel_count(model_, &n) != COIL_OK) return;
    for (uint32_t i = 0; i < n; ++i) {
      int32_t kind = -1;
      if (coil_model_channel_get_kind(model_, i, &kind) == COIL_OK && kind == COIL_KIND_ACTION)
        ++actions_;
    }
  }

  coil_model* model_ = nullptr;
  uint32_t actions_ = 0;
};

}  // namespace facade_v1
}  // namespace coil

#endif /* COIL_COIL_HPP */
