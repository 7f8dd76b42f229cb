// The C entry points of shared models and actors (docs/ACTORS.md):
// argument checks, then src/actor/.  Neither object holds an error
// sentence: every call reports in the calling thread's (coil_error_get(NULL)).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "actor/actor.hpp"
#include "actor/model.hpp"
#include "api/guarded.hpp"
#include "api/load.hpp"
#include "api/struct_size.hpp"
#include "coil/coil.h"
#include "engine/engine.hpp"
#include "support/error.hpp"

using coil::Actor;
using coil::Engine;
using coil::ErrorText;
using coil::Model;
using coil::api::check_struct_size;
using coil::api::guarded;

namespace {

constexpr std::uint32_t kActorOptionsV1 =
    static_cast<std::uint32_t>(offsetof(coil_actor_options, allocator) + sizeof(coil_allocator));
constexpr std::uint32_t kDecisionV1 =
    static_cast<std::uint32_t>(offsetof(coil_decision, action_count) + sizeof(std::uint32_t));

// A block from the host allocator, or the C library's when it has none.
void* allocate(const coil_allocator& a, std::size_t size, std::size_t align) {
  if (a.alloc != nullptr) return a.alloc(a.user, size, align);
  return std::aligned_alloc(align, (size + align - 1) / align * align);
}
void release(const coil_allocator& a, void* p, std::size_t size, std::size_t align) {
  if (a.free != nullptr)
    a.free(a.user, p, size, align);
  else
    std::free(p);
}

// A block of `bytes` aligned to `align`, or a status and a sentence.
coil_status allocate_block(const coil_allocator& a, std::size_t bytes, std::size_t align,
                           void** out, ErrorText& err, const char* fn, const char* what) {
  void* block = allocate(a, bytes, align);
  if (block == nullptr)
    return err.set(COIL_ERR_OUT_OF_MEMORY, "{}: the allocator returned NULL for the {}'s {} bytes",
                   fn, what, bytes);
  if (reinterpret_cast<std::uintptr_t>(block) % align != 0) {
    release(a, block, bytes, align);
    return err.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: the allocator returned memory not aligned to {} bytes", fn, align);
  }
  *out = block;
  return COIL_OK;
}

coil_status make_model(const Engine& e, coil_model** out, ErrorText& err, const char* fn) {
  const coil_allocator a = e.config().allocator;
  const std::size_t bytes = Model::block_bytes(e);
  void* block = nullptr;
  if (coil_status s = allocate_block(a, bytes, Model::kBlockAlign, &block, err, fn, "model"))
    return s;
  Model* m = Model::build(block, bytes, e, a);
  if (m == nullptr) {
    release(a, block, bytes, Model::kBlockAlign);
    return err.set(COIL_ERR_INTERNAL, "{}: the model's memory layout did not fit (a bug)", fn);
  }
  *out = reinterpret_cast<coil_model*>(m);
  return COIL_OK;
}

// A model from an instance loaded by `load` (one of coil::api::load_*),
// which is destroyed again.
template <class Load>
coil_status model_from_load(coil_model** out, ErrorText& err, const char* fn, Load&& load) {
  if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
  *out = nullptr;
  coil_t* loaded = nullptr;
  if (coil_status s = load(&loaded)) return s;
  coil_status s = make_model(*reinterpret_cast<const Engine*>(loaded), out, err, fn);
  coil_destroy(loaded);
  return s;
}

// A call on a model: NULL is refused, the body runs guarded.
template <class Body>
coil_status on_model(const coil_model* model, const char* fn, Body&& body) noexcept {
  ErrorText& err = coil::thread_error();
  return guarded(err, fn, [&]() -> coil_status {
    if (model == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: model is NULL", fn);
    return body(*reinterpret_cast<const Model*>(model), err);
  });
}

template <class Body>
coil_status on_actor(coil_actor* actor, const char* fn, Body&& body) noexcept {
  ErrorText& err = coil::thread_error();
  return guarded(err, fn, [&]() -> coil_status {
    if (actor == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: actor is NULL", fn);
    return body(*reinterpret_cast<Actor*>(actor), err);
  });
}

// The caller's decision: its struct_size and its actions buffer.
coil_status check_decision(const coil_decision* d, std::uint32_t actions, ErrorText& err,
                           const char* fn) {
  if (coil_status s = check_struct_size(d, d->struct_size, kDecisionV1, sizeof(coil_decision),
                                        "decision->", "coil_decision", err, fn))
    return s;
  if (d->actions == nullptr && d->actions_capacity != 0)
    return err.set(COIL_ERR_NULL_ARGUMENT,
                   "{}: decision->actions is NULL but decision->actions_capacity is {}", fn,
                   d->actions_capacity);
  if (d->actions != nullptr && d->actions_capacity < actions)
    return err.set(COIL_ERR_BUFFER_TOO_SMALL,
                   "{}: decision->actions_capacity is {} but there are {} action channels", fn,
                   d->actions_capacity, actions);
  return COIL_OK;
}

std::uint32_t action_channels(const Actor& a) {
  return a.model().channels().actions().channel_count;
}

}  // namespace

extern "C" {

// --- Models ----------------------------------------------------------------

COIL_API coil_status coil_model_create(const coil_t* coil, coil_model** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_model_create";
  return guarded(err, fn, [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    *out = nullptr;
    if (coil == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: coil is NULL", fn);
    return make_model(*reinterpret_cast<const Engine*>(coil), out, err, fn);
  });
}

COIL_API coil_status coil_model_load(const void* data, uint64_t size,
                                     const coil_load_options* options, coil_model** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_model_load";
  return guarded(err, fn, [&]() -> coil_status {
    return model_from_load(out, err, fn, [&](coil_t** loaded) -> coil_status {
      return coil::api::load_buffer(data, size, options, loaded, err, fn);
    });
  });
}

COIL_API coil_status coil_model_load_file(const char* path, const coil_load_options* options,
                                          coil_model** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_model_load_file";
  return guarded(err, fn, [&]() -> coil_status {
    return model_from_load(out, err, fn, [&](coil_t** loaded) -> coil_status {
      return coil::api::load_file(path, options, loaded, err, fn);
    });
  });
}

COIL_API coil_status coil_model_load_stream(coil_read_fn read, void* user,
                                            const coil_load_options* options, coil_model** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_model_load_stream";
  return guarded(err, fn, [&]() -> coil_status {
    return model_from_load(out, err, fn, [&](coil_t** loaded) -> coil_status {
      return coil::api::load_stream(read, user, options, loaded, err, fn);
    });
  });
}

COIL_API coil_status coil_model_destroy(coil_model* model) {
  if (model == nullptr) return COIL_OK;
  return on_model(model, "coil_model_destroy", [&](const Model& m, ErrorText& err) -> coil_status {
    const std::uint32_t live = m.live_actors();
    if (live != 0)
      return err.set(COIL_ERR_INVALID_ARGUMENT,
                     "coil_model_destroy: model still has {} live actors (destroy them first; "
                     "the model is left as it is)",
                     live);
    const coil_allocator a = m.allocator();
    void* block = m.block();
    const std::size_t size = m.block_size();
    m.~Model();
    release(a, block, size, Model::kBlockAlign);
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_channel_count(const coil_model* model, uint32_t* out_count) {
  constexpr const char* fn = "coil_model_channel_count";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (out_count == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = m.channels().count();
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_channel_find(const coil_model* model, const char* name,
                                             uint32_t* out_index) {
  constexpr const char* fn = "coil_model_channel_find";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (name == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: name is NULL", fn);
    if (out_index == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_index is NULL", fn);
    const std::int32_t i = m.channels().find(name);
    if (i < 0)
      return err.set(COIL_ERR_UNKNOWN_CHANNEL, "{}: no channel is named \"{:.64}\"", fn, name);
    *out_index = static_cast<std::uint32_t>(i);
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_channel_get_kind(const coil_model* model, uint32_t index,
                                                 int32_t* out_kind) {
  constexpr const char* fn = "coil_model_channel_get_kind";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (index >= m.channels().count())
      return err.set(COIL_ERR_UNKNOWN_CHANNEL,
                     "{}: index is {} but the model declares only {} channels", fn, index,
                     m.channels().count());
    if (out_kind == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_kind is NULL", fn);
    *out_kind = m.channels().at(index).kind;
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_channel_get_name(const coil_model* model, uint32_t index,
                                                 const char** out_name) {
  constexpr const char* fn = "coil_model_channel_get_name";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (index >= m.channels().count())
      return err.set(COIL_ERR_UNKNOWN_CHANNEL,
                     "{}: index is {} but the model declares only {} channels", fn, index,
                     m.channels().count());
    if (out_name == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_name is NULL", fn);
    *out_name = m.channels().at(index).name;
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_item_count(const coil_model* model, uint32_t* out_count) {
  constexpr const char* fn = "coil_model_item_count";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (out_count == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = m.items();
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_get_actor_bytes(const coil_model* model, uint64_t* out_bytes) {
  constexpr const char* fn = "coil_model_get_actor_bytes";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (out_bytes == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_bytes is NULL", fn);
    *out_bytes = Actor::block_bytes(m);
    return COIL_OK;
  });
}

COIL_API coil_status coil_model_get_actor_count(const coil_model* model, uint32_t* out_count) {
  constexpr const char* fn = "coil_model_get_actor_count";
  return on_model(model, fn, [&](const Model& m, ErrorText& err) -> coil_status {
    if (out_count == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = m.live_actors();
    return COIL_OK;
  });
}

// --- Actors ----------------------------------------------------------------

COIL_API coil_status coil_actor_options_init(coil_actor_options* options, uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_actor_options_init";
  return guarded(err, fn, [&]() -> coil_status {
    if (options == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: options is NULL", fn);
    if (struct_size < kActorOptionsV1 || struct_size > COIL_MAX_STRUCT_SIZE)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "{}: struct_size is {} (expected sizeof(coil_actor_options): at least {}, at "
                     "most COIL_MAX_STRUCT_SIZE, {})",
                     fn, struct_size, kActorOptionsV1, static_cast<int>(COIL_MAX_STRUCT_SIZE));
    std::memset(options, 0, struct_size);
    options->struct_size = struct_size;
    return COIL_OK;
  });
}

COIL_API coil_status coil_actor_create(const coil_model* model, const coil_actor_options* options,
                                       coil_actor** out) {
  constexpr const char* fn = "coil_actor_create";
  ErrorText& err = coil::thread_error();
  return guarded(err, fn, [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    *out = nullptr;
    if (model == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: model is NULL", fn);
    const Model& m = *reinterpret_cast<const Model*>(model);
    coil_actor_options o;
    std::memset(&o, 0, sizeof o);
    if (options != nullptr) {
      if (coil_status s = check_struct_size(options, options->struct_size, kActorOptionsV1,
                                            sizeof(coil_actor_options), "options->",
                                            "coil_actor_options", err, fn))
        return s;
      std::memcpy(&o, options, options->struct_size < sizeof o ? options->struct_size : sizeof o);
    }
    if (o.reserved0 != 0)
      return err.set(COIL_ERR_INVALID_ARGUMENT, "{}: options->reserved0 is {} (must be 0)", fn,
                     o.reserved0);
    if ((o.allocator.alloc == nullptr) != (o.allocator.free == nullptr))
      return err.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: options->allocator has alloc or free but not both (both or neither)", fn);
    const coil_allocator a = o.allocator.alloc != nullptr ? o.allocator : m.allocator();
    const std::size_t bytes = Actor::block_bytes(m);
    void* block = nullptr;
    if (coil_status s = allocate_block(a, bytes, Actor::kBlockAlign, &block, err, fn, "actor"))
      return s;
    Actor* actor = Actor::build(block, bytes, m, o.seed, a);
    if (actor == nullptr) {
      release(a, block, bytes, Actor::kBlockAlign);
      return err.set(COIL_ERR_INTERNAL, "{}: the actor's memory layout did not fit (a bug)", fn);
    }
    m.attach();
    *out = reinterpret_cast<coil_actor*>(actor);
    return COIL_OK;
  });
}

COIL_API coil_status coil_actor_destroy(coil_actor* actor) {
  if (actor == nullptr) return COIL_OK;
  return on_actor(actor, "coil_actor_destroy", [&](Actor& a, ErrorText&) -> coil_status {
    const Model& m = a.model();
    const coil_allocator alloc = a.allocator();
    const std::size_t size = a.block_size();
    void* block = a.block();
    a.~Actor();
    release(alloc, block, size, Actor::kBlockAlign);
    m.detach();
    return COIL_OK;
  });
}

COIL_API coil_status coil_actor_channel_push(coil_actor* actor, uint32_t channel, double value) {
  return on_actor(actor, "coil_actor_channel_push", [&](Actor& a, ErrorText& err) -> coil_status {
    return a.push(channel, value, err);
  });
}

COIL_API coil_status coil_actor_step(coil_actor* actor, double timestamp, coil_decision* decision) {
  constexpr const char* fn = "coil_actor_step";
  return on_actor(actor, fn, [&](Actor& a, ErrorText& err) -> coil_status {
    if (decision != nullptr)
      if (coil_status s = check_decision(decision, action_channels(a), err, fn)) return s;
    return a.step(timestamp, decision, err);
  });
}

COIL_API coil_status coil_actor_clock_reset(coil_actor* actor) {
  return on_actor(actor, "coil_actor_clock_reset", [&](Actor& a, ErrorText&) -> coil_status {
    a.reset_clock();
    return COIL_OK;
  });
}

COIL_API coil_status coil_actor_query(coil_actor* actor, const double* perception,
                                      uint32_t perception_count, coil_decision* decision) {
  constexpr const char* fn = "coil_actor_query";
  return on_actor(actor, fn, [&](Actor& a, ErrorText& err) -> coil_status {
    if (perception == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: perception is NULL", fn);
    if (decision == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: decision is NULL", fn);
    if (coil_status s = check_decision(decision, action_channels(a), err, fn)) return s;
    return a.query(perception, perception_count, decision, err);
  });
}

}  // extern "C"
