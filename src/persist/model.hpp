// A whole model file (docs/FORMAT.md): written from an engine, or read
// into a new instance.  The C entry points are src/api/persist_api.cpp.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coil/coil.h"
#include "persist/codec.hpp"
#include "support/error.hpp"

namespace coil {
class Engine;
}

namespace coil::persist {

// Writes the model file of `e` to `w` and flushes it.  Returns its size;
// w.ok() says whether every byte reached the writer's target.  The same
// engine state always gives the same bytes.
std::uint64_t write_model(const Engine& e, Writer& w);

// The model's size in bytes (a counting pass of write_model).
std::uint64_t model_bytes(const Engine& e);

// What the 32-byte header says.
struct Header {
  std::uint32_t version;
  std::uint64_t file_bytes;
  std::uint32_t sections;
};

// Checks the header among the first `size` bytes: magic, the header's
// checksum, the format version and the file size it states.  COIL_OK, or
// COIL_ERR_BAD_MODEL / COIL_ERR_MODEL_VERSION with the sentence in `err`.
coil_status read_header(const unsigned char* data, std::size_t size, Header* out, ErrorText& err,
                        const char* fn);

// What the caller asked of a load.
struct LoadSetup {
  const coil_channel_def* expected = nullptr;  // full-size definitions, or nullptr
  std::uint32_t expected_count = 0;
  coil_allocator allocator{};  // all NULL: the C library's
  coil_log_fn log = nullptr;
  void* log_user = nullptr;
};

// A new instance from a whole model file of `size` bytes.  On failure *out
// stays NULL, nothing is left allocated, and `err` says which check failed.
coil_status load_model(const unsigned char* data, std::size_t size, const LoadSetup& setup,
                       coil_t** out, ErrorText& err, const char* fn);

// The host allocator of a load (the C library's when all NULL), for the
// file buffer of a path or stream load.
void* load_alloc(const coil_allocator& a, std::size_t size);
void load_free(const coil_allocator& a, void* p, std::size_t size);

}  // namespace coil::persist
