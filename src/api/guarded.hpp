// The one way a C entry point runs its body: whatever it throws becomes
// COIL_ERR_INTERNAL with a sentence, so no exception crosses into C.
// The form that takes an instance handle does the NULL check, then this,
// with the instance's sentence.
#pragma once

#include <type_traits>

#include "coil/coil.h"
#include "engine/engine.hpp"
#include "support/error.hpp"

namespace coil::api {

// Sets `error` to "<fn>: internal error ..." without throwing.
coil_status internal_error(ErrorText& error, const char* fn) noexcept;

// COIL_ERR_NULL_ARGUMENT, "<fn>: coil is NULL", in the thread's sentence.
// Out of line and cold, so that a call's fast path (coil_step's, every
// tick) keeps no registers or stack for formatting it.
[[gnu::cold, gnu::noinline]] coil_status null_handle(const char* fn) noexcept;

template <class Body>
coil_status guarded(ErrorText& error, const char* fn, Body&& body) noexcept {
  try {
    return body();
  } catch (...) {
    return internal_error(error, fn);
  }
}

// A call on an instance: coil == NULL is COIL_ERR_NULL_ARGUMENT in the
// thread's sentence; otherwise the body runs guarded, with the instance's
// sentence.  The body gets the engine (const for a const handle).
template <class Handle, class Body>
coil_status guarded(Handle* h, const char* fn, Body&& body) noexcept {
  using E = std::conditional_t<std::is_const_v<Handle>, const Engine, Engine>;
  if (h == nullptr) return null_handle(fn);
  E& e = *reinterpret_cast<E*>(h);
  return guarded(e.error(), fn, [&]() -> coil_status { return body(e); });
}

}  // namespace coil::api
