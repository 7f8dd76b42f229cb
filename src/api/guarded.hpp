// The one way a C entry point runs its body: whatever it throws becomes
// COIL_ERR_INTERNAL with a sentence, so no exception crosses into C.
// coil_api.cpp adds the form that takes an instance handle (the NULL check,
// then this, with the instance's sentence).
#pragma once

#include "coil/coil.h"
#include "support/error.hpp"

namespace coil::api {

// Sets `error` to "<fn>: internal error ..." without throwing.
coil_status internal_error(ErrorText& error, const char* fn) noexcept;

template <class Body>
coil_status guarded(ErrorText& error, const char* fn, Body&& body) noexcept {
  try {
    return body();
  } catch (...) {
    return internal_error(error, fn);
  }
}

}  // namespace coil::api
