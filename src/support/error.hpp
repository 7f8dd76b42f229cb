// The sentence that says what the last failed call got wrong.
//
// Formatting goes through format_into() into a fixed buffer, so setting an
// error never allocates.  The format string is checked where set() is
// called (fmt::format_string), but formatted out of line: instantiating
// fmt's formatter in every file that reports an error was most of the
// library's compile time (a 32-line file took 4.7 s, 1.2 s after).
#pragma once

#include <fmt/format.h>

#include <cstddef>

#include "coil/coil.h"

namespace coil {

// Formats into buf (capacity bytes, at least 1) and ends it with '\0',
// truncating; returns the length written.  Out of line (error.cpp), so
// that fmt's formatter is instantiated once in the library, not in every
// file that formats a sentence; callers keep fmt::format_string's
// compile-time check of the format.
std::size_t format_into(char* buf, std::size_t capacity, fmt::string_view format,
                        fmt::format_args args);

class ErrorText {
 public:
  static constexpr std::size_t kCapacity = 320;

  template <class... Args>
  coil_status set(coil_status status, fmt::format_string<Args...> format, Args&&... args) {
    format_into(text_, kCapacity, format, fmt::make_format_args(args...));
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
