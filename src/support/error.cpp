#include "support/error.hpp"

namespace coil {

std::size_t format_into(char* buf, std::size_t capacity, fmt::string_view format,
                        fmt::format_args args) {
  const auto result = fmt::vformat_to_n(buf, capacity - 1, format, args);
  const std::size_t n = result.size < capacity - 1 ? result.size : capacity - 1;
  buf[n] = '\0';
  return n;
}

ErrorText& thread_error() {
  // Per thread, so that two threads creating instances never race on it.
  static thread_local ErrorText text;
  return text;
}

}  // namespace coil
