#include "support/error.hpp"

namespace coil {

ErrorText& thread_error() {
  // Per thread, so that two threads creating instances never race on it.
  static thread_local ErrorText text;
  return text;
}

}  // namespace coil
