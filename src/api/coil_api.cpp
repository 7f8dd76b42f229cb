// The C boundary: argument checks, then a thin call into the engine.
// Every entry point runs through guarded() (api/guarded.hpp), so no
// exception crosses into C, and says what was wrong in a sentence.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#include "api/guarded.hpp"
#include "api/struct_size.hpp"
#include "coil/coil.h"
#include "coil/coil_experimental.h"
#include "engine/bounds.hpp"
#include "engine/engine.hpp"
#include "engine/params.hpp"
#include "model/channels.hpp"
#include "recording/attach.hpp"
#include "support/error.hpp"

using coil::Engine;
using coil::ErrorText;

namespace coil::api {

coil_status internal_error(ErrorText& error, const char* fn) noexcept {
  try {
    return error.set(COIL_ERR_INTERNAL, "{}: internal error (please report this)", fn);
  } catch (...) {
    return COIL_ERR_INTERNAL;
  }
}

coil_status null_handle(const char* fn) noexcept {
  return guarded(thread_error(), fn, [&] {
    return thread_error().set(COIL_ERR_NULL_ARGUMENT, "{}: coil is NULL", fn);
  });
}

}  // namespace coil::api

using coil::api::check_struct_size;
using coil::api::guarded;

namespace {

// The struct_size of the first version of a struct: up to its last field.
#define COIL_V1_SIZE(T, last) \
  static_cast<std::uint32_t>(offsetof(T, last) + sizeof(static_cast<T*>(nullptr)->last))

constexpr std::uint32_t kChannelDefV1 = COIL_V1_SIZE(coil_channel_def, weight);
constexpr std::uint32_t kDecisionV1 = COIL_V1_SIZE(coil_decision, action_count);
constexpr std::uint32_t kPolicyV1 = COIL_V1_SIZE(coil_policy_table, runner_up_mutual_information);
constexpr std::uint32_t kItemInfoV1 = COIL_V1_SIZE(coil_item_info, prototype_count);
constexpr std::uint32_t kStatsV1 = COIL_V1_SIZE(coil_stats, clock_resets);
constexpr std::uint32_t kCandidateV1 = COIL_V1_SIZE(coil_experimental_candidate, label_count);

// The same for an init function's struct_size argument (the struct is
// being written, so there is no tail to read).
coil_status check_init_size(std::uint32_t size, std::uint32_t first, const char* type,
                            ErrorText& error, const char* fn) {
  if (size < first || size > COIL_MAX_STRUCT_SIZE)
    return error.set(COIL_ERR_STRUCT_SIZE,
                     "{}: struct_size is {} (expected sizeof({}): at least {}, at most "
                     "COIL_MAX_STRUCT_SIZE, {})",
                     fn, size, type, first, static_cast<int>(COIL_MAX_STRUCT_SIZE));
  return COIL_OK;
}

// Writes `full` (the library's whole struct) into the caller's struct of
// `size` bytes: the known part, then zeros.
void write_init(void* out, const void* full, std::size_t known, std::uint32_t size) {
  std::size_t n = size < known ? size : known;
  std::memcpy(out, full, n);
  if (size > known) std::memset(static_cast<unsigned char*>(out) + known, 0, size - known);
  std::memcpy(out, &size, sizeof size);  // struct_size is every struct's first field
}

void* default_alloc(void*, size_t size, size_t align) {
  return std::aligned_alloc(align, (size + align - 1) / align * align);
}
void default_free(void*, void* p, size_t, size_t) { std::free(p); }

// A caller's optional output array inside a struct (`field`, with
// `field`_capacity beside it): NULL with a capacity, or too small for the
// `needed` elements (`what`), is refused with a sentence naming the field.
coil_status check_out_array(ErrorText& error, const char* fn, const void* array,
                            std::uint32_t capacity, std::uint32_t needed, const char* field,
                            const char* what) {
  if (array == nullptr && capacity != 0)
    return error.set(COIL_ERR_NULL_ARGUMENT, "{}: {} is NULL but {}_capacity is {}", fn, field,
                     field, capacity);
  if (array != nullptr && capacity < needed)
    return error.set(COIL_ERR_BUFFER_TOO_SMALL, "{}: {}_capacity is {} but there are {} {}", fn,
                     field, capacity, needed, what);
  return COIL_OK;
}

// Out of line: inlined, its sentences' formatting gave coil_step's fast
// path a large frame to set up on every tick.
[[gnu::noinline]] coil_status check_decision(ErrorText& error, const char* fn,
                                             const coil_decision* d, std::uint32_t actions) {
  if (coil_status s = check_struct_size(d, d->struct_size, kDecisionV1, sizeof(coil_decision),
                                        "decision->", "coil_decision", error, fn))
    return s;
  return check_out_array(error, fn, d->actions, d->actions_capacity, actions, "decision->actions",
                         "action channels");
}

// Reads the caller's channel array with channels[0].struct_size as the
// stride, into full-size definitions (fields the caller's version lacks get
// their defaults), so that coil_channel_def can grow.  Every element must
// carry the stride as its struct_size, with a zero unknown tail; an
// element is read only after the one before it passed.  `out` holds
// kMaxChannels definitions.
coil_status read_channels(const coil_channel_def* in, std::uint32_t count, coil_channel_def* out,
                          ErrorText& error, const char* fn) {
  if (count == 0 || in == nullptr || count > coil::kMaxChannels)
    return coil::ChannelSet::validate(in, count, error, fn);  // says what is wrong
  const unsigned char* base = reinterpret_cast<const unsigned char*>(in);
  const std::uint32_t stride = in[0].struct_size;
  for (std::uint32_t i = 0; i < count; ++i) {
    const unsigned char* at = base + std::size_t(i) * stride;
    std::uint32_t size = 0;
    std::memcpy(&size, at, sizeof size);
    char what[24];
    std::snprintf(what, sizeof what, "channels[%u].", i);
    if (i > 0 && size != stride)
      return error.set(COIL_ERR_STRUCT_SIZE,
                       "{}: channels[{}].struct_size is {} but channels[0].struct_size is {} "
                       "(the array's stride: one array, one size)",
                       fn, i, size, stride);
    if (coil_status s = check_struct_size(at, size, kChannelDefV1, sizeof(coil_channel_def), what,
                                          "coil_channel_def", error, fn))
      return s;
    coil_channel_def d;
    std::memset(&d, 0, sizeof d);
    std::memcpy(&d, at, stride < sizeof d ? stride : sizeof d);
    d.struct_size = sizeof d;
    out[i] = d;
  }
  return coil::ChannelSet::validate(out, count, error, fn);
}

// The config and the channels, checked and read as coil_create reads them.
coil_status read_setup(const coil_config* config, const coil_channel_def* channels,
                       std::uint32_t count, coil::Config* cfg, coil_channel_def* defs,
                       ErrorText& err, const char* fn) {
  if (config != nullptr) {
    if (coil_status s = check_struct_size(config, config->struct_size, coil::kConfigV1Size,
                                          sizeof(coil_config), "config->", "coil_config", err, fn))
      return s;
  }
  if (coil_status s = coil::read_config(config, cfg, err, fn)) return s;
  return read_channels(channels, count, defs, err, fn);
}

// What coil_create checks before it allocates, in order: the memory
// budget, then the bound on one tick's work.  *bytes is set either way.
coil_status check_setup_cost(const coil::Config& cfg, const coil_channel_def* defs,
                             std::uint32_t count, std::size_t* bytes, ErrorText& err,
                             const char* fn) {
  *bytes = Engine::block_bytes(cfg, defs, count);
  if (cfg.memory_budget != 0 && *bytes > cfg.memory_budget)
    return err.set(COIL_ERR_OUT_OF_MEMORY,
                   "{}: the instance needs {} bytes but config->memory_budget is {} "
                   "(lower the capacities or raise the budget)",
                   fn, *bytes, cfg.memory_budget);
  return coil::check_work_bound(cfg, defs, count, err, fn);
}

coil_status check_channel(const Engine& e, std::uint32_t index, const char* fn) {
  if (index >= e.channels().count())
    return e.error().set(COIL_ERR_UNKNOWN_CHANNEL,
                         "{}: index is {} but only {} channels are declared", fn, index,
                         e.channels().count());
  return COIL_OK;
}

coil_status check_config_arg(const coil_config* config, ErrorText& err, const char* fn) {
  if (config == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: config is NULL", fn);
  return check_struct_size(config, config->struct_size, coil::kConfigV1Size, sizeof(coil_config),
                           "config->", "coil_config", err, fn);
}

// Writes one LTM item into the caller's coil_item_info.
coil_status write_item(const Engine& e, const coil::Item& it, coil_item_info* out) {
  const coil::ChannelSet& ch = e.channels();
  out->id = it.id;
  out->kind = it.motivation ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
  out->support = it.support;
  out->radius_a = it.radius_a;
  out->radius_p = it.radius_p;
  out->mutual_information = it.mi;
  out->created_at = it.created_at;
  out->a_span = out->p_span = 0;
  for (std::uint32_t g = 0; g < ch.count(); ++g) {
    const coil::Channel& c = ch.at(g);
    bool action = c.kind == COIL_KIND_ACTION;
    coil::Span span = action ? it.a_span : it.p_span;
    bool in = (span >> c.side_index) & 1;
    if (in) (action ? out->a_span : out->p_span) |= std::uint64_t(1) << g;
    if (out->prototype)
      out->prototype[g] =
          in ? ch.side(c.kind).summary(c.side_index, action ? it.a : it.p) : std::nan("");
  }
  out->prototype_count = ch.count();
  return COIL_OK;
}

// The checks of an item output before anything is written.
coil_status check_item_out(const Engine& e, const coil_item_info* out, const char* fn) {
  ErrorText& err = e.error();
  if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
  if (coil_status s = check_struct_size(out, out->struct_size, kItemInfoV1, sizeof(coil_item_info),
                                        "out->", "coil_item_info", err, fn))
    return s;
  return check_out_array(err, fn, out->prototype, out->prototype_capacity, e.channels().count(),
                         "out->prototype", "channels");
}

// Writes one MTM candidate, symbolically, into the caller's struct.
void write_candidate(const Engine& e, const coil::CandidateRef& c, bool batch_start,
                     coil_experimental_candidate* out) {
  const coil::ChannelSet& ch = e.channels();
  out->kind = c.perception_first ? COIL_ITEM_MOTIVATION : COIL_ITEM_EXPECTATION;
  out->a_span = out->p_span = 0;
  for (std::uint32_t g = 0; g < ch.count(); ++g) {
    const coil::Channel& k = ch.at(g);
    const bool action = k.kind == COIL_KIND_ACTION;
    const bool in = (((action ? c.a_span : c.p_span) >> k.side_index) & 1) != 0;
    if (in) (action ? out->a_span : out->p_span) |= std::uint64_t(1) << g;
    const coil::SideSpace& side = ch.side(k.kind);
    out->labels[g] =
        in ? side.slots[k.side_index].labels[side.nearest_label(k.side_index, action ? c.a : c.p)]
           : std::nan("");
  }
  out->label_count = ch.count();
  if (out->struct_size >= offsetof(coil_experimental_candidate, batch_start) + sizeof(std::int32_t))
    out->batch_start = batch_start ? 1 : 0;
}

}  // namespace

extern "C" {

COIL_API uint32_t coil_version_get(void) { return COIL_VERSION_NUMBER; }

COIL_API const char* coil_version_get_string(void) { return "1.0.0"; }

COIL_API const char* coil_status_get_string(coil_status status) {
  switch (status) {
    case COIL_OK:
      return "ok";
    case COIL_ERR_NULL_ARGUMENT:
      return "a required pointer is NULL";
    case COIL_ERR_STRUCT_SIZE:
      return "struct_size is wrong";
    case COIL_ERR_INVALID_ARGUMENT:
      return "an argument is out of its allowed range";
    case COIL_ERR_OUT_OF_MEMORY:
      return "out of memory";
    case COIL_ERR_UNKNOWN_CHANNEL:
      return "unknown channel";
    case COIL_ERR_BAD_VALUE:
      return "bad value";
    case COIL_ERR_TIMESTAMP:
      return "timestamp is not finite or does not increase";
    case COIL_ERR_BUFFER_TOO_SMALL:
      return "output buffer too small";
    case COIL_ERR_WRONG_LENGTH:
      return "input array has the wrong length";
    case COIL_ERR_OUT_OF_RANGE:
      return "index or size out of range";
    case COIL_ERR_INTERNAL:
      return "internal error";
    case COIL_ERR_NOT_FOUND:
      return "no item has that id";
    case COIL_ERR_IO:
      return "a file or a read/write callback failed";
    case COIL_ERR_BAD_MODEL:
      return "not a model file, or a truncated or corrupted one";
    case COIL_ERR_MODEL_VERSION:
      return "the model needs a newer libcoil";
    case COIL_ERR_MODEL_SCHEMA:
      return "the model's channels are not the ones expected";
    default:
      return "unknown status";
  }
}

COIL_API const char* coil_error_get(const coil_t* h) {
  return h ? reinterpret_cast<const Engine*>(h)->error().c_str() : coil::thread_error().c_str();
}

COIL_API coil_status coil_config_init(coil_config* config, uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  return guarded(err, "coil_config_init", [&]() -> coil_status {
    if (config == nullptr)
      return err.set(COIL_ERR_NULL_ARGUMENT, "coil_config_init: config is NULL");
    if (coil_status s = check_init_size(struct_size, coil::kConfigV1Size, "coil_config", err,
                                        "coil_config_init"))
      return s;
    coil_config full;
    coil::default_config(&full);
    write_init(config, &full, sizeof full, struct_size);
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_def_init(coil_channel_def* def, uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  return guarded(err, "coil_channel_def_init", [&]() -> coil_status {
    if (def == nullptr)
      return err.set(COIL_ERR_NULL_ARGUMENT, "coil_channel_def_init: def is NULL");
    if (coil_status s = check_init_size(struct_size, kChannelDefV1, "coil_channel_def", err,
                                        "coil_channel_def_init"))
      return s;
    coil_channel_def d;
    std::memset(&d, 0, sizeof d);
    d.kind = COIL_KIND_ACTION;
    d.role = COIL_ROLE_EVENT;
    d.scale = COIL_SCALE_ORDINAL;
    d.weight = 1.0;
    write_init(def, &d, sizeof d, struct_size);
    return COIL_OK;
  });
}

COIL_API coil_status coil_config_set_experimental(coil_config* config, int32_t knob, double value) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_config_set_experimental";
  return guarded(err, fn, [&]() -> coil_status {
    if (coil_status s = check_config_arg(config, err, fn)) return s;
    return coil::set_experimental(config, knob, value, err, fn);
  });
}

COIL_API coil_status coil_config_get_experimental(const coil_config* config, int32_t knob,
                                                  double* out_value) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_config_get_experimental";
  return guarded(err, fn, [&]() -> coil_status {
    if (coil_status s = check_config_arg(config, err, fn)) return s;
    if (out_value == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_value is NULL", fn);
    return coil::get_experimental(*config, knob, out_value, err, fn);
  });
}

COIL_API coil_status coil_memory_estimate(const coil_config* config,
                                          const coil_channel_def* channels, uint32_t channel_count,
                                          uint64_t* out_bytes) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_memory_estimate";
  return guarded(err, fn, [&]() -> coil_status {
    if (out_bytes == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_bytes is NULL", fn);
    coil::Config cfg;
    coil_channel_def defs[coil::kMaxChannels];
    if (coil_status s = read_setup(config, channels, channel_count, &cfg, defs, err, fn)) return s;
    std::size_t bytes = 0;
    coil_status s = check_setup_cost(cfg, defs, channel_count, &bytes, err, fn);
    *out_bytes = bytes;
    return s;
  });
}

COIL_API coil_status coil_create(const coil_config* config, const coil_channel_def* channels,
                                 uint32_t channel_count, coil_t** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_create";
  return guarded(err, fn, [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    *out = nullptr;
    coil::Config cfg;
    coil_channel_def defs[coil::kMaxChannels];
    if (coil_status s = read_setup(config, channels, channel_count, &cfg, defs, err, fn)) return s;
    std::size_t bytes = 0;
    if (coil_status s = check_setup_cost(cfg, defs, channel_count, &bytes, err, fn)) return s;
    if (cfg.allocator.alloc == nullptr) {
      cfg.allocator.alloc = default_alloc;
      cfg.allocator.free = default_free;
      cfg.allocator.user = nullptr;
    }
    constexpr std::size_t kAlign = 64;
    void* block = cfg.allocator.alloc(cfg.allocator.user, bytes, kAlign);
    if (block == nullptr)
      return err.set(COIL_ERR_OUT_OF_MEMORY, "{}: the allocator returned NULL for {} bytes", fn,
                     bytes);
    if (reinterpret_cast<std::uintptr_t>(block) % kAlign != 0) {
      cfg.allocator.free(cfg.allocator.user, block, bytes, kAlign);
      return err.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: config->allocator.alloc returned memory not aligned to {} bytes", fn,
                     kAlign);
    }
    Engine* e = Engine::build(block, bytes, cfg, defs, channel_count);
    if (e == nullptr) {
      cfg.allocator.free(cfg.allocator.user, block, bytes, kAlign);
      return err.set(COIL_ERR_INTERNAL, "{}: the memory layout did not fit (a bug)", fn);
    }
    *out = reinterpret_cast<coil_t*>(e);
    return COIL_OK;
  });
}

COIL_API coil_status coil_destroy(coil_t* h) {
  if (h == nullptr) return COIL_OK;
  return guarded(h, "coil_destroy", [&](Engine& e) -> coil_status {
    coil::recording::release(e);  // a running recording's buffer
    coil_allocator a = e.config().allocator;
    void* block = e.block();
    std::size_t size = e.block_size();
    e.~Engine();
    a.free(a.user, block, size, 64);
    return COIL_OK;
  });
}

// --- Channels -----------------------------------------------------------

COIL_API coil_status coil_channel_count(const coil_t* h, uint32_t* out_count) {
  constexpr const char* fn = "coil_channel_count";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (out_count == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = e.channels().count();
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_find(const coil_t* h, const char* name, uint32_t* out_index) {
  constexpr const char* fn = "coil_channel_find";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    ErrorText& err = e.error();
    if (name == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: name is NULL", fn);
    if (out_index == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_index is NULL", fn);
    std::int32_t i = e.channels().find(name);
    if (i < 0)
      return err.set(COIL_ERR_UNKNOWN_CHANNEL, "{}: no channel is named \"{:.64}\"", fn, name);
    *out_index = static_cast<std::uint32_t>(i);
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_get_kind(const coil_t* h, uint32_t index, int32_t* out_kind) {
  constexpr const char* fn = "coil_channel_get_kind";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_channel(e, index, fn)) return s;
    if (out_kind == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_kind is NULL", fn);
    *out_kind = e.channels().at(index).kind;
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_get_label_count(const coil_t* h, uint32_t index,
                                                  uint32_t* out_count) {
  constexpr const char* fn = "coil_channel_get_label_count";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_channel(e, index, fn)) return s;
    if (out_count == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = e.channels().slot(index).label_count;
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_get_name(const coil_t* h, uint32_t index, const char** out_name) {
  constexpr const char* fn = "coil_channel_get_name";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_channel(e, index, fn)) return s;
    if (out_name == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_name is NULL", fn);
    *out_name = e.channels().at(index).name;
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_get_labels(const coil_t* h, uint32_t index, double* labels,
                                             uint32_t capacity, uint32_t* out_count) {
  constexpr const char* fn = "coil_channel_get_labels";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_channel(e, index, fn)) return s;
    if (out_count == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    const coil::ChannelSlot& slot = e.channels().slot(index);
    *out_count = slot.label_count;
    if (labels == nullptr && capacity != 0)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: labels is NULL but capacity is {}", fn,
                           capacity);
    if (capacity < slot.label_count)
      return e.error().set(COIL_ERR_BUFFER_TOO_SMALL,
                           "{}: capacity is {} but channel {} has {} labels", fn, capacity, index,
                           slot.label_count);
    std::memcpy(labels, slot.labels, sizeof(double) * slot.label_count);
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_get_label_name(const coil_t* h, uint32_t index,
                                                 uint32_t label_index, const char** out_name) {
  constexpr const char* fn = "coil_channel_get_label_name";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_channel(e, index, fn)) return s;
    if (out_name == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_name is NULL", fn);
    const std::uint32_t n = e.channels().slot(index).label_count;
    if (label_index >= n)
      return e.error().set(COIL_ERR_OUT_OF_RANGE,
                           "{}: label_index is {} but channel {} has {} labels (0..{})", fn,
                           label_index, index, n, n - 1);
    *out_name = e.channels().label_name(index, label_index);
    return COIL_OK;
  });
}

// --- The tick -----------------------------------------------------------

COIL_API coil_status coil_channel_push(coil_t* h, uint32_t channel, double value) {
  return guarded(h, "coil_channel_push", [&](Engine& e) { return e.push(channel, value); });
}

COIL_API coil_status coil_step(coil_t* h, double timestamp, coil_decision* decision) {
  constexpr const char* fn = "coil_step";
  return guarded(h, fn, [&](Engine& e) -> coil_status {
    if (decision != nullptr) {
      coil_status s = check_decision(e.error(), fn, decision, e.channels().actions().channel_count);
      if (s != COIL_OK) return s;
    }
    return e.step(timestamp, decision);
  });
}

COIL_API coil_status coil_clock_reset(coil_t* h) {
  return guarded(h, "coil_clock_reset", [&](Engine& e) { return e.reset_clock(); });
}

COIL_API coil_status coil_mode_set(coil_t* h, int32_t mode) {
  return guarded(h, "coil_mode_set", [&](Engine& e) { return e.set_mode(mode); });
}

COIL_API coil_status coil_mode_get(const coil_t* h, int32_t* out_mode) {
  constexpr const char* fn = "coil_mode_get";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (out_mode == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_mode is NULL", fn);
    *out_mode = e.mode();
    return COIL_OK;
  });
}

// --- What was learned ---------------------------------------------------

COIL_API coil_status coil_query(const coil_t* h, const double* perception,
                                uint32_t perception_count, coil_decision* decision) {
  constexpr const char* fn = "coil_query";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (perception == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: perception is NULL", fn);
    if (decision == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: decision is NULL", fn);
    coil_status s = check_decision(e.error(), fn, decision, e.channels().actions().channel_count);
    if (s != COIL_OK) return s;
    return e.query(perception, perception_count, decision);
  });
}

COIL_API coil_status coil_policy_get(const coil_t* h, coil_policy_table* table) {
  constexpr const char* fn = "coil_policy_get";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (table == nullptr) return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: table is NULL", fn);
    if (coil_status s =
            check_struct_size(table, table->struct_size, kPolicyV1, sizeof(coil_policy_table),
                              "table->", "coil_policy_table", e.error(), fn))
      return s;
    if (table->reserved0 != 0)
      return e.error().set(COIL_ERR_INVALID_ARGUMENT, "{}: table->reserved0 is {} (must be 0)", fn,
                           table->reserved0);
    return e.policy(table);
  });
}

COIL_API coil_status coil_item_count(const coil_t* h, uint32_t* out_count) {
  constexpr const char* fn = "coil_item_count";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (out_count == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = e.ltm().size();
    return COIL_OK;
  });
}

COIL_API coil_status coil_item_get(const coil_t* h, uint32_t index, coil_item_info* out) {
  constexpr const char* fn = "coil_item_get";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_item_out(e, out, fn)) return s;
    if (index >= e.ltm().size())
      return e.error().set(COIL_ERR_OUT_OF_RANGE, "{}: index is {} but LTM holds {} items", fn,
                           index, e.ltm().size());
    return write_item(e, e.ltm().at(index), out);
  });
}

COIL_API coil_status coil_item_find(const coil_t* h, uint32_t id, coil_item_info* out) {
  constexpr const char* fn = "coil_item_find";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (coil_status s = check_item_out(e, out, fn)) return s;
    if (id == COIL_NO_ITEM)
      return e.error().set(COIL_ERR_NOT_FOUND, "{}: id is 0, COIL_NO_ITEM (ids start at 1)", fn);
    const std::int32_t index = e.ltm().find(id);
    if (index < 0)
      return e.error().set(COIL_ERR_NOT_FOUND,
                           "{}: no item has id {} (LTM holds {} items; an evicted item's id is "
                           "not reused)",
                           fn, id, e.ltm().size());
    return write_item(e, e.ltm().at(static_cast<std::uint32_t>(index)), out);
  });
}

COIL_API coil_status coil_experimental_candidate_count(const coil_t* h, uint32_t* out_count) {
  constexpr const char* fn = "coil_experimental_candidate_count";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (out_count == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = e.mtm().size();
    return COIL_OK;
  });
}

COIL_API coil_status coil_experimental_candidate_get(const coil_t* h, uint32_t index,
                                                     coil_experimental_candidate* out) {
  constexpr const char* fn = "coil_experimental_candidate_get";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    ErrorText& err = e.error();
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    if (coil_status s = check_struct_size(out, out->struct_size, kCandidateV1,
                                          sizeof(coil_experimental_candidate), "out->",
                                          "coil_experimental_candidate", err, fn))
      return s;
    if (out->labels == nullptr)
      return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out->labels is NULL", fn);
    if (coil_status s = check_out_array(err, fn, out->labels, out->label_capacity,
                                        e.channels().count(), "out->labels", "channels"))
      return s;
    if (index >= e.mtm().size())
      return err.set(COIL_ERR_OUT_OF_RANGE, "{}: index is {} but MTM holds {} candidates", fn,
                     index, e.mtm().size());
    write_candidate(e, e.mtm().at(index), e.mtm().batch_start(index), out);
    return COIL_OK;
  });
}

COIL_API coil_status coil_experimental_usable_channels(const coil_t* h, uint64_t* out_mask) {
  constexpr const char* fn = "coil_experimental_usable_channels";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (out_mask == nullptr)
      return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out_mask is NULL", fn);
    const coil::ChannelSet& ch = e.channels();
    const coil::Span usable = e.relevant_perceptions();
    std::uint64_t mask = 0;
    for (std::uint32_t k = 0; k < ch.perceptions().channel_count; ++k)
      if ((usable >> k) & 1) mask |= std::uint64_t(1) << ch.global_index(COIL_KIND_PERCEPTION, k);
    *out_mask = mask;
    return COIL_OK;
  });
}

COIL_API coil_status coil_stats_get(const coil_t* h, coil_stats* out) {
  constexpr const char* fn = "coil_stats_get";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    if (out == nullptr) return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    if (coil_status s = check_struct_size(out, out->struct_size, kStatsV1, sizeof(coil_stats),
                                          "out->", "coil_stats", e.error(), fn))
      return s;
    e.stats(out);
    return COIL_OK;
  });
}

}  // extern "C"
