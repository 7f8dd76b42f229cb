// The recording format's fixed words and limits (docs/FORMAT.md "Recorded
// demonstrations"), shared by the writer and the parser.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coil/coil.h"

namespace coil::recording {

constexpr const char* kMagic = "coil-recording";
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kMaxLine = COIL_MAX_RECORDING_LINE_BYTES;

// The words of a channel line, in the order they come.
constexpr const char* kind_word(std::int32_t kind) {
  return kind == COIL_KIND_ACTION ? "action" : "perception";
}
constexpr const char* role_word(std::int32_t role) {
  return role == COIL_ROLE_SEGMENT ? "segment" : "event";
}
constexpr const char* scale_word(std::int32_t scale) {
  return scale == COIL_SCALE_NOMINAL ? "nominal" : "ordinal";
}

}  // namespace coil::recording
