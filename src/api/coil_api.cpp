// The C boundary: argument checks, then a thin call into the engine.
// Every entry point catches everything, so no exception crosses into C.
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "coil/coil.h"
#include "engine/bounds.hpp"
#include "engine/engine.hpp"
#include "engine/params.hpp"
#include "model/channels.hpp"
#include "support/error.hpp"

using coil::Engine;
using coil::ErrorText;

namespace {

Engine* engine_of(coil_t* h) { return reinterpret_cast<Engine*>(h); }
const Engine* engine_of(const coil_t* h) { return reinterpret_cast<const Engine*>(h); }

// The struct_size of the first version of a struct: up to its last field.
#define COIL_V1_SIZE(T, last) \
  static_cast<std::uint32_t>(offsetof(T, last) + sizeof(static_cast<T*>(nullptr)->last))

template <class Body>
coil_status guarded(ErrorText& error, const char* fn, Body&& body) {
  try {
    return body();
  } catch (...) {
    return error.set(COIL_ERR_INTERNAL, "{}: internal error (please report this)", fn);
  }
}

void* default_alloc(void*, size_t size, size_t align) {
  return std::aligned_alloc(align, (size + align - 1) / align * align);
}
void default_free(void*, void* p, size_t, size_t) { std::free(p); }

coil_status check_decision(ErrorText& error, const char* fn, const coil_decision* d,
                           std::uint32_t actions) {
  constexpr std::uint32_t min = COIL_V1_SIZE(coil_decision, action_count);
  if (d->struct_size < min)
    return error.set(
        COIL_ERR_STRUCT_SIZE,
        "{}: decision->struct_size is {} (expected at least {}, sizeof(coil_decision))", fn,
        d->struct_size, min);
  if (d->actions == nullptr && d->actions_capacity != 0)
    return error.set(COIL_ERR_NULL_ARGUMENT,
                     "{}: decision->actions is NULL but decision->actions_capacity is {}", fn,
                     d->actions_capacity);
  if (d->actions != nullptr && d->actions_capacity < actions)
    return error.set(COIL_ERR_BUFFER_TOO_SMALL,
                     "{}: decision->actions_capacity is {} but there are {} action channels", fn,
                     d->actions_capacity, actions);
  return COIL_OK;
}

// Reads the caller's channel array with the caller's struct_size as the
// stride, into full-size definitions (fields the caller's version lacks get
// their defaults), so that coil_channel_def can grow.  `out` holds
// kMaxChannels definitions.
coil_status read_channels(const coil_channel_def* in, std::uint32_t count, coil_channel_def* out,
                          ErrorText& error, const char* fn) {
  if (count == 0 || in == nullptr || count > coil::kMaxChannels)
    return coil::ChannelSet::validate(in, count, error);  // says what is wrong
  const std::uint32_t stride = in[0].struct_size;
  constexpr std::uint32_t min = COIL_V1_SIZE(coil_channel_def, weight);
  if (stride < min)
    return error.set(COIL_ERR_STRUCT_SIZE,
                     "{}: channels[0].struct_size is {} (expected at least {}; fill it with "
                     "coil_channel_def_init)",
                     fn, stride, min);
  const unsigned char* base = reinterpret_cast<const unsigned char*>(in);
  for (std::uint32_t i = 0; i < count; ++i) {
    coil_channel_def d;
    std::memset(&d, 0, sizeof d);
    std::memcpy(&d, base + std::size_t(i) * stride, stride < sizeof d ? stride : sizeof d);
    if (d.struct_size != stride)
      return error.set(COIL_ERR_STRUCT_SIZE,
                       "{}: channels[{}].struct_size is {} but channels[0].struct_size is {} "
                       "(one array, one size)",
                       fn, i, d.struct_size, stride);
    d.struct_size = sizeof d;
    out[i] = d;
  }
  return coil::ChannelSet::validate(out, count, error);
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
      return "index out of range";
    case COIL_ERR_INTERNAL:
      return "internal error";
    default:
      return "unknown status";
  }
}

COIL_API const char* coil_error_get(const coil_t* h) {
  return h ? engine_of(h)->error().c_str() : coil::thread_error().c_str();
}

COIL_API coil_status coil_config_init(coil_config* config, uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  return guarded(err, "coil_config_init", [&]() -> coil_status {
    if (config == nullptr)
      return err.set(COIL_ERR_NULL_ARGUMENT, "coil_config_init: config is NULL");
    constexpr std::uint32_t min = COIL_V1_SIZE(coil_config, min_a_subevent_seconds);
    if (struct_size < min)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "coil_config_init: struct_size is {} (expected sizeof(coil_config), at "
                     "least {})",
                     struct_size, min);
    coil_config full;
    coil::default_config(&full);
    std::size_t n = struct_size < sizeof full ? struct_size : sizeof full;
    std::memcpy(config, &full, n);
    config->struct_size = static_cast<std::uint32_t>(n);
    return COIL_OK;
  });
}

COIL_API coil_status coil_channel_def_init(coil_channel_def* def, uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  return guarded(err, "coil_channel_def_init", [&]() -> coil_status {
    if (def == nullptr)
      return err.set(COIL_ERR_NULL_ARGUMENT, "coil_channel_def_init: def is NULL");
    constexpr std::uint32_t min = COIL_V1_SIZE(coil_channel_def, weight);
    if (struct_size < min)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "coil_channel_def_init: struct_size is {} (expected "
                     "sizeof(coil_channel_def), at least {})",
                     struct_size, min);
    coil_channel_def d;
    std::memset(&d, 0, sizeof d);
    d.kind = COIL_KIND_ACTION;
    d.role = COIL_ROLE_EVENT;
    d.scale = COIL_SCALE_ORDINAL;
    d.weight = 1.0;
    std::size_t n = struct_size < sizeof d ? struct_size : sizeof d;
    std::memcpy(def, &d, n);
    def->struct_size = static_cast<std::uint32_t>(n);
    return COIL_OK;
  });
}

COIL_API coil_status coil_memory_estimate(const coil_config* config,
                                          const coil_channel_def* channels, uint32_t channel_count,
                                          uint64_t* out_bytes) {
  ErrorText& err = coil::thread_error();
  return guarded(err, "coil_memory_estimate", [&]() -> coil_status {
    if (out_bytes == nullptr)
      return err.set(COIL_ERR_NULL_ARGUMENT, "coil_memory_estimate: out_bytes is NULL");
    coil_config cfg;
    coil_status s = coil::read_config(config, &cfg, err, "coil_memory_estimate");
    if (s != COIL_OK) return s;
    coil_channel_def defs[coil::kMaxChannels];
    s = read_channels(channels, channel_count, defs, err, "coil_memory_estimate");
    if (s != COIL_OK) return s;
    s = coil::check_work_bound(cfg, defs, channel_count, err, "coil_memory_estimate");
    if (s != COIL_OK) return s;
    *out_bytes = Engine::block_bytes(cfg, defs, channel_count);
    return COIL_OK;
  });
}

COIL_API coil_status coil_create(const coil_config* config, const coil_channel_def* channels,
                                 uint32_t channel_count, coil_t** out) {
  ErrorText& err = coil::thread_error();
  return guarded(err, "coil_create", [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "coil_create: out is NULL");
    *out = nullptr;
    coil_config cfg;
    coil_status s = coil::read_config(config, &cfg, err, "coil_create");
    if (s != COIL_OK) return s;
    coil_channel_def defs[coil::kMaxChannels];
    s = read_channels(channels, channel_count, defs, err, "coil_create");
    if (s != COIL_OK) return s;
    std::size_t bytes = Engine::block_bytes(cfg, defs, channel_count);
    if (cfg.memory_budget != 0 && bytes > cfg.memory_budget)
      return err.set(COIL_ERR_OUT_OF_MEMORY,
                     "coil_create: the instance needs {} bytes but config->memory_budget is {} "
                     "(lower the capacities or raise the budget)",
                     bytes, cfg.memory_budget);
    s = coil::check_work_bound(cfg, defs, channel_count, err, "coil_create");
    if (s != COIL_OK) return s;
    if (cfg.allocator.alloc == nullptr) {
      cfg.allocator.alloc = default_alloc;
      cfg.allocator.free = default_free;
      cfg.allocator.user = nullptr;
    }
    constexpr std::size_t kAlign = 64;
    void* block = cfg.allocator.alloc(cfg.allocator.user, bytes, kAlign);
    if (block == nullptr)
      return err.set(COIL_ERR_OUT_OF_MEMORY,
                     "coil_create: the allocator returned NULL for {} bytes", bytes);
    if (reinterpret_cast<std::uintptr_t>(block) % kAlign != 0) {
      cfg.allocator.free(cfg.allocator.user, block, bytes, kAlign);
      return err.set(COIL_ERR_INVALID_ARGUMENT,
                     "coil_create: config->allocator.alloc returned memory not aligned to {} bytes",
                     kAlign);
    }
    Engine* e = Engine::build(block, bytes, cfg, defs, channel_count);
    if (e == nullptr) {
      cfg.allocator.free(cfg.allocator.user, block, bytes, kAlign);
      return err.set(COIL_ERR_INTERNAL, "coil_create: the memory layout did not fit (a bug)");
    }
    *out = reinterpret_cast<coil_t*>(e);
    return COIL_OK;
  });
}

COIL_API coil_status coil_destroy(coil_t* h) {
  if (h == nullptr) return COIL_OK;
  Engine* e = engine_of(h);
  coil_allocator a = e->config().allocator;
  void* block = e->block();
  std::size_t size = e->block_size();
  e->~Engine();
  a.free(a.user, block, size, 64);
  return COIL_OK;
}

// --- Channels -----------------------------------------------------------

#define COIL_NEED_HANDLE(h, fn)                                                     \
  do {                                                                              \
    if ((h) == nullptr)                                                             \
      return coil::thread_error().set(COIL_ERR_NULL_ARGUMENT, fn ": coil is NULL"); \
  } while (0)

COIL_API coil_status coil_channel_count(const coil_t* h, uint32_t* out_count) {
  COIL_NEED_HANDLE(h, "coil_channel_count");
  ErrorText& err = engine_of(h)->error();
  if (out_count == nullptr)
    return err.set(COIL_ERR_NULL_ARGUMENT, "coil_channel_count: out_count is NULL");
  *out_count = engine_of(h)->channels().count();
  return COIL_OK;
}

COIL_API coil_status coil_channel_find(const coil_t* h, const char* name, uint32_t* out_index) {
  COIL_NEED_HANDLE(h, "coil_channel_find");
  const Engine* e = engine_of(h);
  ErrorText& err = e->error();
  if (name == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "coil_channel_find: name is NULL");
  if (out_index == nullptr)
    return err.set(COIL_ERR_NULL_ARGUMENT, "coil_channel_find: out_index is NULL");
  std::int32_t i = e->channels().find(name);
  if (i < 0)
    return err.set(COIL_ERR_UNKNOWN_CHANNEL, "coil_channel_find: no channel is named \"{:.64}\"",
                   name);
  *out_index = static_cast<std::uint32_t>(i);
  return COIL_OK;
}

namespace {
coil_status check_channel(const Engine* e, std::uint32_t index, const char* fn) {
  if (index >= e->channels().count())
    return e->error().set(COIL_ERR_UNKNOWN_CHANNEL,
                          "{}: index is {} but only {} channels are declared", fn, index,
                          e->channels().count());
  return COIL_OK;
}
}  // namespace

COIL_API coil_status coil_channel_get_kind(const coil_t* h, uint32_t index, int32_t* out_kind) {
  COIL_NEED_HANDLE(h, "coil_channel_get_kind");
  const Engine* e = engine_of(h);
  if (coil_status s = check_channel(e, index, "coil_channel_get_kind")) return s;
  if (out_kind == nullptr)
    return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_channel_get_kind: out_kind is NULL");
  *out_kind = e->channels().at(index).kind;
  return COIL_OK;
}

COIL_API coil_status coil_channel_get_label_count(const coil_t* h, uint32_t index,
                                                  uint32_t* out_count) {
  COIL_NEED_HANDLE(h, "coil_channel_get_label_count");
  const Engine* e = engine_of(h);
  if (coil_status s = check_channel(e, index, "coil_channel_get_label_count")) return s;
  if (out_count == nullptr)
    return e->error().set(COIL_ERR_NULL_ARGUMENT,
                          "coil_channel_get_label_count: out_count is NULL");
  *out_count = e->channels().slot(index).label_count;
  return COIL_OK;
}

COIL_API coil_status coil_channel_get_name(const coil_t* h, uint32_t index, const char** out_name) {
  COIL_NEED_HANDLE(h, "coil_channel_get_name");
  const Engine* e = engine_of(h);
  if (coil_status s = check_channel(e, index, "coil_channel_get_name")) return s;
  if (out_name == nullptr)
    return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_channel_get_name: out_name is NULL");
  *out_name = e->channels().at(index).name;
  return COIL_OK;
}

COIL_API coil_status coil_channel_get_labels(const coil_t* h, uint32_t index, double* labels,
                                             uint32_t capacity, uint32_t* out_count) {
  COIL_NEED_HANDLE(h, "coil_channel_get_labels");
  const Engine* e = engine_of(h);
  if (coil_status s = check_channel(e, index, "coil_channel_get_labels")) return s;
  if (out_count == nullptr)
    return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_channel_get_labels: out_count is NULL");
  const coil::ChannelSlot& slot = e->channels().slot(index);
  *out_count = slot.label_count;
  if (labels == nullptr && capacity != 0)
    return e->error().set(COIL_ERR_NULL_ARGUMENT,
                          "coil_channel_get_labels: labels is NULL but capacity is {}", capacity);
  if (capacity < slot.label_count)
    return e->error().set(COIL_ERR_BUFFER_TOO_SMALL,
                          "coil_channel_get_labels: capacity is {} but channel {} has {} labels",
                          capacity, index, slot.label_count);
  std::memcpy(labels, slot.labels, sizeof(double) * slot.label_count);
  return COIL_OK;
}

// --- The tick -----------------------------------------------------------

COIL_API coil_status coil_channel_push(coil_t* h, uint32_t channel, double value) {
  COIL_NEED_HANDLE(h, "coil_channel_push");
  Engine* e = engine_of(h);
  return guarded(e->error(), "coil_channel_push", [&] { return e->push(channel, value); });
}

COIL_API coil_status coil_step(coil_t* h, double timestamp, coil_decision* decision) {
  COIL_NEED_HANDLE(h, "coil_step");
  Engine* e = engine_of(h);
  return guarded(e->error(), "coil_step", [&]() -> coil_status {
    if (decision != nullptr) {
      coil_status s =
          check_decision(e->error(), "coil_step", decision, e->channels().actions().channel_count);
      if (s != COIL_OK) return s;
    }
    return e->step(timestamp, decision);
  });
}

COIL_API coil_status coil_mode_set(coil_t* h, int32_t mode) {
  COIL_NEED_HANDLE(h, "coil_mode_set");
  Engine* e = engine_of(h);
  return guarded(e->error(), "coil_mode_set", [&] { return e->set_mode(mode); });
}

COIL_API coil_status coil_mode_get(const coil_t* h, int32_t* out_mode) {
  COIL_NEED_HANDLE(h, "coil_mode_get");
  if (out_mode == nullptr)
    return engine_of(h)->error().set(COIL_ERR_NULL_ARGUMENT, "coil_mode_get: out_mode is NULL");
  *out_mode = engine_of(h)->mode();
  return COIL_OK;
}

// --- What was learned ---------------------------------------------------

COIL_API coil_status coil_query(const coil_t* h, const double* perception,
                                uint32_t perception_count, coil_decision* decision) {
  COIL_NEED_HANDLE(h, "coil_query");
  const Engine* e = engine_of(h);
  return guarded(e->error(), "coil_query", [&]() -> coil_status {
    if (perception == nullptr)
      return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_query: perception is NULL");
    if (decision == nullptr)
      return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_query: decision is NULL");
    coil_status s =
        check_decision(e->error(), "coil_query", decision, e->channels().actions().channel_count);
    if (s != COIL_OK) return s;
    return e->query(perception, perception_count, decision);
  });
}

COIL_API coil_status coil_policy_get(const coil_t* h, coil_policy_table* table) {
  COIL_NEED_HANDLE(h, "coil_policy_get");
  const Engine* e = engine_of(h);
  return guarded(e->error(), "coil_policy_get", [&]() -> coil_status {
    if (table == nullptr)
      return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_policy_get: table is NULL");
    constexpr std::uint32_t min = COIL_V1_SIZE(coil_policy_table, runner_up_mutual_information);
    if (table->struct_size < min)
      return e->error().set(COIL_ERR_STRUCT_SIZE,
                            "coil_policy_get: table->struct_size is {} (expected at least {})",
                            table->struct_size, min);
    return e->policy(table);
  });
}

COIL_API coil_status coil_item_count(const coil_t* h, uint32_t* out_count) {
  COIL_NEED_HANDLE(h, "coil_item_count");
  if (out_count == nullptr)
    return engine_of(h)->error().set(COIL_ERR_NULL_ARGUMENT, "coil_item_count: out_count is NULL");
  *out_count = engine_of(h)->ltm().size();
  return COIL_OK;
}

COIL_API coil_status coil_item_get(const coil_t* h, uint32_t index, coil_item_info* out) {
  COIL_NEED_HANDLE(h, "coil_item_get");
  const Engine* e = engine_of(h);
  ErrorText& err = e->error();
  return guarded(err, "coil_item_get", [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "coil_item_get: out is NULL");
    constexpr std::uint32_t min = COIL_V1_SIZE(coil_item_info, means_count);
    if (out->struct_size < min)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "coil_item_get: out->struct_size is {} (expected at least {})",
                     out->struct_size, min);
    if (index >= e->ltm().size())
      return err.set(COIL_ERR_OUT_OF_RANGE, "coil_item_get: index is {} but LTM holds {} items",
                     index, e->ltm().size());
    const coil::ChannelSet& ch = e->channels();
    if (out->means == nullptr && out->means_capacity != 0)
      return err.set(COIL_ERR_NULL_ARGUMENT,
                     "coil_item_get: out->means is NULL but out->means_capacity is {}",
                     out->means_capacity);
    if (out->means != nullptr && out->means_capacity < ch.count())
      return err.set(COIL_ERR_BUFFER_TOO_SMALL,
                     "coil_item_get: out->means_capacity is {} but there are {} channels",
                     out->means_capacity, ch.count());
    coil::Item it = e->ltm().at(index);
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
      if (out->means)
        out->means[g] =
            in ? ch.side(c.kind).summary(c.side_index, action ? it.a : it.p) : std::nan("");
    }
    out->means_count = ch.count();
    return COIL_OK;
  });
}

COIL_API coil_status coil_stats_get(const coil_t* h, coil_stats* out) {
  COIL_NEED_HANDLE(h, "coil_stats_get");
  const Engine* e = engine_of(h);
  if (out == nullptr) return e->error().set(COIL_ERR_NULL_ARGUMENT, "coil_stats_get: out is NULL");
  constexpr std::uint32_t min = COIL_V1_SIZE(coil_stats, allocator_calls);
  if (out->struct_size < min)
    return e->error().set(COIL_ERR_STRUCT_SIZE,
                          "coil_stats_get: out->struct_size is {} (expected at least {})",
                          out->struct_size, min);
  e->stats(out);
  return COIL_OK;
}

}  // extern "C"
