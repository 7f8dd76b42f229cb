// The C entry points of recorded demonstrations (docs/FORMAT.md "Recorded
// demonstrations"): argument checks, then src/recording/.  Recording calls
// report in the instance's sentence; reader calls, which have no instance,
// in the thread's; coil_recording_replay in the instance's.
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <new>

#include "api/guarded.hpp"
#include "api/struct_size.hpp"
#include "coil/coil.h"
#include "engine/engine.hpp"
#include "model/channels.hpp"
#include "persist/model.hpp"
#include "recording/attach.hpp"
#include "recording/parser.hpp"
#include "recording/writer.hpp"
#include "support/error.hpp"

using coil::Engine;
using coil::ErrorText;
using coil::api::check_struct_size;
using coil::api::guarded;
using coil::recording::Parser;

// The reader: its allocator, then the parser (all of its memory).
struct coil_recording_reader {
  coil_allocator allocator{};
  Parser parser;
};

namespace {

constexpr std::uint32_t kOptionsV1 = static_cast<std::uint32_t>(
    offsetof(coil_recording_options, allocator) + sizeof(coil_allocator));
constexpr std::uint32_t kChannelDefV1 =
    static_cast<std::uint32_t>(offsetof(coil_channel_def, weight) + sizeof(double));

coil_status read_options(const coil_recording_options* in, coil_allocator* out, ErrorText& err,
                         const char* fn) {
  std::memset(out, 0, sizeof *out);
  if (in == nullptr) return COIL_OK;
  if (coil_status s =
          check_struct_size(in, in->struct_size, kOptionsV1, sizeof(coil_recording_options),
                            "options->", "coil_recording_options", err, fn))
    return s;
  coil_recording_options o;
  std::memset(&o, 0, sizeof o);
  std::memcpy(&o, in, in->struct_size < sizeof o ? in->struct_size : sizeof o);
  if (o.reserved0 != 0)
    return err.set(COIL_ERR_INVALID_ARGUMENT, "{}: options->reserved0 is {} (must be 0)", fn,
                   o.reserved0);
  if ((o.allocator.alloc == nullptr) != (o.allocator.free == nullptr))
    return err.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: options->allocator has alloc or free but not both (both or neither)", fn);
  *out = o.allocator;
  return COIL_OK;
}

void free_reader(coil_recording_reader* r) {
  const coil_allocator a = r->allocator;
  r->parser.source().close();
  r->~coil_recording_reader();
  coil::persist::load_free(a, r, sizeof(coil_recording_reader));
}

// Allocates a reader, lets `open` give its parser a source, reads the
// header; on any failure nothing is left (open's file is closed).
template <class Open>
coil_status open_reader(const coil_recording_options* options, coil_recording_reader** out,
                        ErrorText& err, const char* fn, Open&& open) {
  coil_allocator a;
  if (coil_status s = read_options(options, &a, err, fn)) return s;
  void* block = coil::persist::load_alloc(a, sizeof(coil_recording_reader));
  if (block == nullptr)
    return err.set(COIL_ERR_OUT_OF_MEMORY,
                   "{}: the allocator returned NULL for the reader's {} bytes", fn,
                   sizeof(coil_recording_reader));
  // Built in place: the parser's buffers (most of its size) are left
  // uninitialised, and no copy of it ever sits on the stack.
  coil_recording_reader* r = new (block) coil_recording_reader;
  r->allocator = a;
  if (coil_status s = open(r->parser.source())) {
    free_reader(r);
    return s;
  }
  if (coil_status s = r->parser.read_header(err, fn)) {
    free_reader(r);
    return s;
  }
  *out = r;
  return COIL_OK;
}

// The first way the instance's channels differ from the recording's, as
// COIL_ERR_RECORDING_SCHEMA with a sentence; COIL_OK when they agree.
coil_status schema_check(const Engine& e, const Parser& p, ErrorText& err, const char* fn) {
  const coil::ChannelSet& ch = e.channels();
  if (ch.count() != p.channel_count())
    return err.set(COIL_ERR_RECORDING_SCHEMA,
                   "{}: the recording declares {} channels, the instance {}", fn, p.channel_count(),
                   ch.count());
  for (std::uint32_t g = 0; g < ch.count(); ++g) {
    const coil_channel_def h = coil::recording::channel_def(ch, g);
    const coil_channel_def& w = p.channel(g);
    const char* field = nullptr;
    if (std::strcmp(w.name, h.name) != 0)
      field = "name";
    else if (w.kind != h.kind)
      field = "kind";
    else if (w.label_count != h.label_count)
      field = "label count";
    else if (std::memcmp(w.labels, h.labels, sizeof(double) * h.label_count) != 0)
      field = "labels";
    else if (!(w.rest == h.rest))  // as coil_create finds it among the labels: -0 is 0
      field = "rest";
    else if (h.kind == COIL_KIND_PERCEPTION && w.role != h.role)
      field = "role";
    else if (w.scale != h.scale)
      field = "scale";
    else if ((w.snap != 0) != (h.snap != 0))
      field = "snap";
    else if (std::memcmp(&w.weight, &h.weight, sizeof(double)) != 0)
      field = "weight";
    else if ((w.label_names == nullptr) != (h.label_names == nullptr))
      field = "label names";
    for (std::uint32_t k = 0; field == nullptr && w.label_names && k < h.label_count; ++k)
      if (std::strcmp(w.label_names[k], h.label_names[k]) != 0) field = "label names";
    if (field != nullptr)
      return err.set(COIL_ERR_RECORDING_SCHEMA,
                     "{}: the recording's channel {} (\"{:.64}\") differs from the instance's "
                     "(\"{:.64}\") in its {}",
                     fn, g, w.name, h.name, field);
  }
  return COIL_OK;
}

}  // namespace

extern "C" {

COIL_API coil_status coil_recording_start(coil_t* h, coil_write_fn write, void* user) {
  constexpr const char* fn = "coil_recording_start";
  return guarded(h, fn, [&](Engine& e) -> coil_status {
    if (write == nullptr) return e.error().set(COIL_ERR_NULL_ARGUMENT, "{}: write is NULL", fn);
    return coil::recording::attach(e, write, user, fn);
  });
}

COIL_API coil_status coil_recording_stop(coil_t* h) {
  constexpr const char* fn = "coil_recording_stop";
  return guarded(h, fn, [&](Engine& e) -> coil_status { return coil::recording::stop(e, fn); });
}

COIL_API coil_status coil_recording_options_init(coil_recording_options* options,
                                                 uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_options_init";
  return guarded(err, fn, [&]() -> coil_status {
    if (options == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: options is NULL", fn);
    if (struct_size < kOptionsV1 || struct_size > COIL_MAX_STRUCT_SIZE)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "{}: struct_size is {} (expected sizeof(coil_recording_options): at least "
                     "{}, at most COIL_MAX_STRUCT_SIZE, {})",
                     fn, struct_size, kOptionsV1, static_cast<int>(COIL_MAX_STRUCT_SIZE));
    std::memset(options, 0, struct_size);
    options->struct_size = struct_size;
    return COIL_OK;
  });
}

COIL_API coil_status coil_recording_reader_open(const void* data, uint64_t size,
                                                const coil_recording_options* options,
                                                coil_recording_reader** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_open";
  return guarded(err, fn, [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    *out = nullptr;
    if (data == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: data is NULL", fn);
    if (size > SIZE_MAX)
      return err.set(COIL_ERR_INVALID_ARGUMENT, "{}: size is {}, more than memory holds", fn, size);
    return open_reader(options, out, err, fn, [&](coil::recording::LineSource& s) -> coil_status {
      s.open_buffer(static_cast<const unsigned char*>(data), static_cast<std::size_t>(size));
      return COIL_OK;
    });
  });
}

COIL_API coil_status coil_recording_reader_open_file(const char* path,
                                                     const coil_recording_options* options,
                                                     coil_recording_reader** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_open_file";
  return guarded(err, fn, [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    *out = nullptr;
    if (path == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: path is NULL", fn);
    return open_reader(options, out, err, fn, [&](coil::recording::LineSource& s) -> coil_status {
      std::FILE* f = std::fopen(path, "rb");
      if (f == nullptr)
        return err.set(COIL_ERR_IO, "{}: cannot open \"{:.128}\": {}", fn, path,
                       std::strerror(errno));
      s.open_file(f);
      return COIL_OK;
    });
  });
}

COIL_API coil_status coil_recording_reader_open_stream(coil_read_fn read, void* user,
                                                       const coil_recording_options* options,
                                                       coil_recording_reader** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_open_stream";
  return guarded(err, fn, [&]() -> coil_status {
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    *out = nullptr;
    if (read == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: read is NULL", fn);
    return open_reader(options, out, err, fn, [&](coil::recording::LineSource& s) -> coil_status {
      s.open_stream(read, user);
      return COIL_OK;
    });
  });
}

COIL_API coil_status coil_recording_reader_close(coil_recording_reader* reader) {
  if (reader == nullptr) return COIL_OK;
  return guarded(coil::thread_error(), "coil_recording_reader_close", [&]() -> coil_status {
    free_reader(reader);
    return COIL_OK;
  });
}

COIL_API coil_status coil_recording_reader_channel_count(const coil_recording_reader* reader,
                                                         uint32_t* out_count) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_channel_count";
  return guarded(err, fn, [&]() -> coil_status {
    if (reader == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: reader is NULL", fn);
    if (out_count == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    *out_count = reader->parser.channel_count();
    return COIL_OK;
  });
}

COIL_API coil_status coil_recording_reader_get_channel(const coil_recording_reader* reader,
                                                       uint32_t index, coil_channel_def* out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_get_channel";
  return guarded(err, fn, [&]() -> coil_status {
    if (reader == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: reader is NULL", fn);
    if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
    if (coil_status s =
            check_struct_size(out, out->struct_size, kChannelDefV1, sizeof(coil_channel_def),
                              "out->", "coil_channel_def", err, fn))
      return s;
    const std::uint32_t n = reader->parser.channel_count();
    if (index >= n)
      return err.set(COIL_ERR_OUT_OF_RANGE, "{}: index is {} but the recording has {} channels", fn,
                     index, n);
    const std::uint32_t size = out->struct_size;
    coil_channel_def d = reader->parser.channel(index);
    d.struct_size = size;
    std::memcpy(out, &d, size < sizeof d ? size : sizeof d);
    return COIL_OK;
  });
}

COIL_API coil_status coil_recording_reader_next(coil_recording_reader* reader, int32_t* out_kind,
                                                double* out_timestamp, double* values,
                                                uint32_t capacity, uint32_t* out_count) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_next";
  return guarded(err, fn, [&]() -> coil_status {
    if (reader == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: reader is NULL", fn);
    if (out_kind == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_kind is NULL", fn);
    if (out_count == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_count is NULL", fn);
    const std::uint32_t n = reader->parser.channel_count();
    if (values == nullptr && capacity != 0)
      return err.set(COIL_ERR_NULL_ARGUMENT, "{}: values is NULL but capacity is {}", fn, capacity);
    if (capacity < n) {
      *out_count = n;
      return err.set(COIL_ERR_BUFFER_TOO_SMALL,
                     "{}: capacity is {} but the recording has {} channels (*out_count)", fn,
                     capacity, n);
    }
    double t = 0.0;
    double labels[coil::kMaxChannels];
    std::int32_t kind = COIL_RECORDING_END;
    if (coil_status s = reader->parser.next(&kind, &t, labels, err, fn)) return s;
    *out_kind = kind;
    *out_count = 0;
    if (kind == COIL_RECORDING_TICK) {
      std::memcpy(values, labels, sizeof(double) * n);
      *out_count = n;
      if (out_timestamp != nullptr) *out_timestamp = t;
    }
    return COIL_OK;
  });
}

COIL_API coil_status coil_recording_reader_get_position(const coil_recording_reader* reader,
                                                        uint64_t* out_line, uint64_t* out_bytes) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_recording_reader_get_position";
  return guarded(err, fn, [&]() -> coil_status {
    if (reader == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: reader is NULL", fn);
    if (out_line != nullptr) *out_line = reader->parser.line();
    if (out_bytes != nullptr) *out_bytes = reader->parser.source().bytes_read();
    return COIL_OK;
  });
}

COIL_API coil_status coil_recording_replay(coil_t* h, coil_recording_reader* reader) {
  constexpr const char* fn = "coil_recording_replay";
  return guarded(h, fn, [&](Engine& e) -> coil_status {
    ErrorText& err = e.error();
    if (reader == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: reader is NULL", fn);
    if (e.mode() != COIL_MODE_OBSERVE)
      return err.set(COIL_ERR_INVALID_ARGUMENT,
                     "{}: the instance is in act mode (replay needs COIL_MODE_OBSERVE)", fn);
    Parser& p = reader->parser;
    if (coil_status s = schema_check(e, p, err, fn)) return s;
    double labels[coil::kMaxChannels];
    for (;;) {
      std::int32_t kind = COIL_RECORDING_END;
      double t = 0.0;
      if (coil_status s = p.next(&kind, &t, labels, err, fn)) return s;
      if (kind == COIL_RECORDING_END) return COIL_OK;
      coil_status s = COIL_OK;
      if (kind == COIL_RECORDING_CLOCK_RESET) {
        s = e.reset_clock();
      } else {
        for (std::uint32_t g = 0; g < p.channel_count() && s == COIL_OK; ++g)
          s = e.push(g, labels[g]);
        if (s == COIL_OK) s = e.step(t, nullptr);
      }
      if (s != COIL_OK) {
        // The instance's own sentence, kept before it is overwritten.
        char why[ErrorText::kCapacity];
        std::memcpy(why, err.c_str(), sizeof why);
        return err.set(s, "{}: line {}: {}", fn, p.line(), why);
      }
    }
  });
}

}  // extern "C"
