// The sentence that says what the last failed call got wrong.
//
// Formatting goes through fmt::format_to_n into a fixed buffer, so setting
// an error never allocates.
#pragma once

#include <fmt/format.h>

#include <cstddef>

#include "coil/coil.h"

namespace coil {

class ErrorText {
 public:
  static constexpr std::size_t kCapacity = 320;

  template <class... Args>
  coil_status set(coil_status status, fmt::format_string<Args...> format, Args&&... args) {
    auto result = fmt::format_to_n(text_, kCapacity - 1, format, std::forward<Args>(args)...);
    std::size_t n = result.size < kCapacity - 1 ? result.size : kCapacity - 1;
    text_[n] = '\0';
    return status;
  }
  void clear() { text_[0] = '\0'; }
  const char* c_str() const { return text_; }

 private:
  char text_[kCapacity] = {0};
};

// The error sentence of calls that have no instance (coil_create, the init
// functions, the feature helpers), one per thread.
ErrorText& thread_error();

}  // namespace coil
