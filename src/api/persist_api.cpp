// The C entry points of model files (docs/FORMAT.md): argument checks,
// then src/persist/model.cpp.  Saves report in the instance's sentence;
// loads, which have no instance yet, in the thread's.
#include <sys/stat.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstring>

#if defined(_WIN32)
#include <io.h>
#include <process.h>
#include <windows.h>
#else
#include <fcntl.h>
#include <unistd.h>
#endif
#if defined(_WIN32) && !defined(S_ISREG)
#define S_ISREG(m) (((m)&S_IFMT) == S_IFREG)
#endif

#include "api/guarded.hpp"
#include "api/load.hpp"
#include "api/struct_size.hpp"
#include "coil/coil.h"
#include "engine/engine.hpp"
#include "model/channels.hpp"
#include "persist/format.hpp"
#include "persist/model.hpp"
#include "support/error.hpp"

using coil::Engine;
using coil::ErrorText;
using coil::api::check_struct_size;
using coil::api::guarded;

namespace {

constexpr std::uint32_t kLoadOptionsV1 =
    static_cast<std::uint32_t>(offsetof(coil_load_options, log_user) + sizeof(void*));
constexpr std::uint32_t kChannelDefV1 =
    static_cast<std::uint32_t>(offsetof(coil_channel_def, weight) + sizeof(double));

// --- Saving ---------------------------------------------------------------

struct BufferTarget {
  unsigned char* at;
};
bool emit_buffer(void* user, const unsigned char* data, std::size_t n) {
  BufferTarget* t = static_cast<BufferTarget*>(user);
  std::memcpy(t->at, data, n);
  t->at += n;
  return true;
}

struct FileTarget {
  std::FILE* f;
  int error;
};
bool emit_file(void* user, const unsigned char* data, std::size_t n) {
  FileTarget* t = static_cast<FileTarget*>(user);
  if (std::fwrite(data, 1, n, t->f) == n) return true;
  t->error = errno;
  return false;
}

struct StreamTarget {
  coil_write_fn write;
  void* user;
  std::int32_t result;
};
bool emit_stream(void* user, const unsigned char* data, std::size_t n) {
  StreamTarget* t = static_cast<StreamTarget*>(user);
  t->result = t->write(t->user, data, n);
  return t->result == 0;
}

// --- Loading --------------------------------------------------------------

// The options, read as their struct_size says, and the expected channels
// copied at their stride into full-size definitions (as coil_create reads
// its array).
coil_status read_options(const coil_load_options* in, coil::persist::LoadSetup* setup,
                         coil_channel_def* expected, ErrorText& err, const char* fn) {
  if (in == nullptr) return COIL_OK;
  if (coil_status s =
          check_struct_size(in, in->struct_size, kLoadOptionsV1, sizeof(coil_load_options),
                            "options->", "coil_load_options", err, fn))
    return s;
  coil_load_options o;
  std::memset(&o, 0, sizeof o);
  std::memcpy(&o, in, in->struct_size < sizeof o ? in->struct_size : sizeof o);
  if ((o.allocator.alloc == nullptr) != (o.allocator.free == nullptr))
    return err.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: options->allocator has alloc or free but not both (both or neither)", fn);
  setup->allocator = o.allocator;
  setup->log = o.log;
  setup->log_user = o.log_user;
  if (o.channel_count == 0 && o.channels == nullptr) return COIL_OK;
  if (o.channels == nullptr)
    return err.set(COIL_ERR_NULL_ARGUMENT,
                   "{}: options->channels is NULL but options->channel_count is {}", fn,
                   o.channel_count);
  if (o.channel_count == 0 || o.channel_count > coil::kMaxChannels)
    return err.set(COIL_ERR_INVALID_ARGUMENT,
                   "{}: options->channel_count is {} (1..COIL_MAX_CHANNELS, {}, with channels)", fn,
                   o.channel_count, coil::kMaxChannels);
  const unsigned char* base = reinterpret_cast<const unsigned char*>(o.channels);
  const std::uint32_t stride = o.channels[0].struct_size;
  for (std::uint32_t i = 0; i < o.channel_count; ++i) {
    const unsigned char* at = base + std::size_t(i) * stride;
    std::uint32_t size = 0;
    std::memcpy(&size, at, sizeof size);
    if (i > 0 && size != stride)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "{}: options->channels[{}].struct_size is {} but channels[0].struct_size "
                     "is {} (the array's stride: one array, one size)",
                     fn, i, size, stride);
    char what[40];
    std::snprintf(what, sizeof what, "options->channels[%u].", i);
    if (coil_status s = check_struct_size(at, size, kChannelDefV1, sizeof(coil_channel_def), what,
                                          "coil_channel_def", err, fn))
      return s;
    std::memset(&expected[i], 0, sizeof expected[i]);
    std::memcpy(&expected[i], at, stride < sizeof expected[i] ? stride : sizeof expected[i]);
  }
  setup->expected = expected;
  setup->expected_count = o.channel_count;
  return COIL_OK;
}

// A model read whole into a buffer from the load's allocator.
class FileBuffer {
 public:
  explicit FileBuffer(const coil_allocator& a) : a_(a) {}
  ~FileBuffer() { coil::persist::load_free(a_, data_, size_); }
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  bool allocate(std::size_t n) {
    size_ = n;
    data_ = static_cast<unsigned char*>(coil::persist::load_alloc(a_, n));
    return data_ != nullptr;
  }
  unsigned char* data() const { return data_; }

 private:
  coil_allocator a_;
  unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
};

// Reads a model from `read(buffer, n) -> bytes read, or -1 on an error`:
// the header first, then the rest into a buffer of the size it says.
template <class Read>
coil_status load_from(Read&& read, const coil::persist::LoadSetup& setup, coil_t** out,
                      ErrorText& err, const char* fn, const char* source) {
  unsigned char header[coil::persist::kHeaderBytes];
  const long long got = read(header, sizeof header);
  if (got < 0) return err.set(COIL_ERR_IO, "{}: reading {} failed", fn, source);
  coil::persist::Header h{};
  if (coil_status s =
          coil::persist::read_header(header, static_cast<std::size_t>(got), &h, err, fn))
    return s;
  if (h.file_bytes > SIZE_MAX)
    return err.set(COIL_ERR_OUT_OF_MEMORY, "{}: the model is {} bytes, more than memory holds", fn,
                   h.file_bytes);
  const std::size_t size = static_cast<std::size_t>(h.file_bytes);
  FileBuffer buffer(setup.allocator);
  if (!buffer.allocate(size))
    return err.set(COIL_ERR_OUT_OF_MEMORY,
                   "{}: the allocator returned NULL for the model's {} bytes", fn, size);
  std::memcpy(buffer.data(), header, sizeof header);
  const std::size_t rest = size - sizeof header;
  const long long more = read(buffer.data() + sizeof header, rest);
  if (more < 0) return err.set(COIL_ERR_IO, "{}: reading {} failed", fn, source);
  if (static_cast<std::size_t>(more) < rest)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is truncated: {} bytes of the {} its header says", fn,
                   sizeof header + static_cast<std::size_t>(more), size);
  return coil::persist::load_model(buffer.data(), size, setup, out, err, fn);
}

// --- Saving to a file -------------------------------------------------------
//
// The model goes to a temporary file beside the target (the target's name,
// ".tmp-", a unique suffix), which is flushed, synced and closed, then
// renamed over the target.  On any failure the temporary alone is removed
// and the target is untouched; nothing the library did not create is ever
// removed.  A target that exists and is not a regular file (a device, a
// directory, a FIFO) is refused before anything is created.

constexpr std::size_t kMaxPath = 4096;

// The temporary's name: path + ".tmp-" + pid + "-" + counter + "-" + clock.
void temporary_name(char* out, std::size_t cap, const char* path, unsigned attempt) {
  static std::atomic<unsigned> counter{0};
  const unsigned n = counter.fetch_add(1, std::memory_order_relaxed);
  const auto t =
      static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
#if defined(_WIN32)
  const unsigned long pid = static_cast<unsigned long>(_getpid());
#else
  const unsigned long pid = static_cast<unsigned long>(getpid());
#endif
  std::snprintf(out, cap, "%s.tmp-%lu-%u-%llx", path, pid, n + attempt,
                (t ^ (static_cast<unsigned long long>(attempt) << 32)) & 0xffffffffffULL);
}

#if defined(_WIN32)
std::FILE* open_temporary(const char* name, int mode, int* code) {
  (void)mode;
  std::FILE* f = std::fopen(name, "wbx");
  *code = f == nullptr ? errno : 0;
  return f;
}
bool sync_file(std::FILE* f) { return _commit(_fileno(f)) == 0; }
bool replace_file(const char* from, const char* to) {
  return MoveFileExA(from, to, MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH) != 0;
}
#else
// Created exclusively (O_EXCL: never an existing file), with the mode
// fopen would give (0666 less the umask), or the replaced target's mode
// (mode >= 0).
std::FILE* open_temporary(const char* name, int mode, int* code) {
  const int fd = ::open(name, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    *code = errno;
    return nullptr;
  }
  if (mode >= 0) (void)::fchmod(fd, static_cast<mode_t>(mode));  // best effort
  std::FILE* f = ::fdopen(fd, "wb");
  if (f == nullptr) *code = errno, ::close(fd), ::unlink(name);
  return f;
}
bool sync_file(std::FILE* f) { return ::fsync(::fileno(f)) == 0; }
bool replace_file(const char* from, const char* to) { return std::rename(from, to) == 0; }
#endif

coil_status save_file_replacing(const Engine& e, const char* path, ErrorText& err, const char* fn) {
  const std::size_t length = std::strlen(path);
  if (length == 0) return err.set(COIL_ERR_INVALID_ARGUMENT, "{}: path is empty", fn);
  if (length > kMaxPath)
    return err.set(COIL_ERR_INVALID_ARGUMENT, "{}: path is {} bytes long (at most {})", fn, length,
                   kMaxPath);
  struct stat st;
  int mode = -1;
  if (::stat(path, &st) == 0) {
    if (S_ISREG(st.st_mode)) mode = static_cast<int>(st.st_mode & 07777);
  } else {
    std::memset(&st, 0, sizeof st);
    st.st_mode = S_IFREG;
  }
  if (!S_ISREG(st.st_mode))
    return err.set(COIL_ERR_IO, "{}: \"{:.128}\" exists and is not a regular file (left as it is)",
                   fn, path);
  char name[kMaxPath + 64];
  std::FILE* f = nullptr;
  int code = 0;
  for (unsigned attempt = 0; attempt < 16 && f == nullptr; ++attempt) {
    temporary_name(name, sizeof name, path, attempt);
    f = open_temporary(name, mode, &code);
    if (f == nullptr && code != EEXIST) break;
  }
  if (f == nullptr)
    return err.set(COIL_ERR_IO, "{}: cannot open \"{:.128}\" for writing: {}", fn, name,
                   std::strerror(code));
  FileTarget target{f, 0};
  coil::persist::Writer w(emit_file, &target);
  coil::persist::write_model(e, w);
  // Each step is checked; the first that fails names itself (with errno),
  // and the rename is tried only when all before it succeeded.
  bool ok = w.ok();
  int error = target.error;
  const char* step = "writing";
  const char* what = name;
  const auto check = [&](bool done, const char* failed_step, const char* on) {
    if (ok && !done) {
      ok = false;
      error = errno;
      step = failed_step;
      what = on;
    }
  };
  check(std::fflush(f) == 0, "flushing", name);
  check(sync_file(f), "syncing", name);
  check(std::fclose(f) == 0, "closing", name);
  if (ok) check(replace_file(name, path), "renaming the model onto", path);
  if (!ok) {
    std::remove(name);  // ours alone: created above with O_EXCL
    return err.set(COIL_ERR_IO, "{}: {} \"{:.128}\" failed: {} (the target is untouched)", fn, step,
                   what, std::strerror(error));
  }
  return COIL_OK;
}

}  // namespace

extern "C" {

COIL_API coil_status coil_load_options_init(coil_load_options* options, uint32_t struct_size) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_load_options_init";
  return guarded(err, fn, [&]() -> coil_status {
    if (options == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: options is NULL", fn);
    if (struct_size < kLoadOptionsV1 || struct_size > COIL_MAX_STRUCT_SIZE)
      return err.set(COIL_ERR_STRUCT_SIZE,
                     "{}: struct_size is {} (expected sizeof(coil_load_options): at least {}, at "
                     "most COIL_MAX_STRUCT_SIZE, {})",
                     fn, struct_size, kLoadOptionsV1, static_cast<int>(COIL_MAX_STRUCT_SIZE));
    std::memset(options, 0, struct_size);
    options->struct_size = struct_size;
    return COIL_OK;
  });
}

COIL_API coil_status coil_save(const coil_t* h, void* buffer, uint64_t capacity,
                               uint64_t* out_size) {
  constexpr const char* fn = "coil_save";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    ErrorText& err = e.error();
    if (out_size == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out_size is NULL", fn);
    const std::uint64_t size = coil::persist::model_bytes(e);
    *out_size = size;
    if (buffer == nullptr && capacity != 0)
      return err.set(COIL_ERR_NULL_ARGUMENT, "{}: buffer is NULL but capacity is {}", fn, capacity);
    if (capacity < size)
      return err.set(COIL_ERR_BUFFER_TOO_SMALL,
                     "{}: capacity is {} but the model is {} bytes (*out_size)", fn, capacity,
                     size);
    BufferTarget target{static_cast<unsigned char*>(buffer)};
    coil::persist::Writer w(emit_buffer, &target);
    coil::persist::write_model(e, w);
    return COIL_OK;
  });
}

COIL_API coil_status coil_save_file(const coil_t* h, const char* path) {
  constexpr const char* fn = "coil_save_file";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    ErrorText& err = e.error();
    if (path == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: path is NULL", fn);
    return save_file_replacing(e, path, err, fn);
  });
}

COIL_API coil_status coil_save_stream(const coil_t* h, coil_write_fn write, void* user) {
  constexpr const char* fn = "coil_save_stream";
  return guarded(h, fn, [&](const Engine& e) -> coil_status {
    ErrorText& err = e.error();
    if (write == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: write is NULL", fn);
    StreamTarget target{write, user, 0};
    coil::persist::Writer w(emit_stream, &target);
    coil::persist::write_model(e, w);
    if (!w.ok())
      return err.set(COIL_ERR_IO, "{}: the write callback returned {}", fn, target.result);
    return COIL_OK;
  });
}

}  // extern "C"

// The loads, with the name of the C function that reports (coil_load*, or
// coil_model_load*, src/api/actor_api.cpp, which loads through these).
namespace coil::api {

coil_status load_buffer(const void* data, uint64_t size, const coil_load_options* options,
                        coil_t** out, ErrorText& err, const char* fn) {
  if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
  *out = nullptr;
  if (data == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: data is NULL", fn);
  coil::persist::LoadSetup setup;
  coil_channel_def expected[coil::kMaxChannels];
  if (coil_status s = read_options(options, &setup, expected, err, fn)) return s;
  if (size > SIZE_MAX)
    return err.set(COIL_ERR_BAD_MODEL, "{}: size is {}, more than memory holds", fn, size);
  return coil::persist::load_model(static_cast<const unsigned char*>(data),
                                   static_cast<std::size_t>(size), setup, out, err, fn);
}

coil_status load_file(const char* path, const coil_load_options* options, coil_t** out,
                      ErrorText& err, const char* fn) {
  if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
  *out = nullptr;
  if (path == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: path is NULL", fn);
  coil::persist::LoadSetup setup;
  coil_channel_def expected[coil::kMaxChannels];
  if (coil_status s = read_options(options, &setup, expected, err, fn)) return s;
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr)
    return err.set(COIL_ERR_IO, "{}: cannot open \"{:.128}\": {}", fn, path, std::strerror(errno));
  bool failed = false;
  auto read = [&](unsigned char* p, std::size_t n) -> long long {
    const std::size_t got = std::fread(p, 1, n, f);
    if (got < n && std::ferror(f)) failed = true;
    return failed ? -1 : static_cast<long long>(got);
  };
  coil_status s = load_from(read, setup, out, err, fn, "the file");
  // A model file is the model alone.
  if (s == COIL_OK && std::fgetc(f) != EOF) {
    coil_destroy(*out);
    *out = nullptr;
    s = err.set(COIL_ERR_BAD_MODEL,
                "{}: \"{:.128}\" holds more bytes after the model (not a model file alone)", fn,
                path);
  }
  std::fclose(f);
  return s;
}

coil_status load_stream(coil_read_fn read_fn, void* user, const coil_load_options* options,
                        coil_t** out, ErrorText& err, const char* fn) {
  if (out == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: out is NULL", fn);
  *out = nullptr;
  if (read_fn == nullptr) return err.set(COIL_ERR_NULL_ARGUMENT, "{}: read is NULL", fn);
  coil::persist::LoadSetup setup;
  coil_channel_def expected[coil::kMaxChannels];
  if (coil_status s = read_options(options, &setup, expected, err, fn)) return s;
  std::int32_t result = 0;
  auto read = [&](unsigned char* p, std::size_t n) -> long long {
    std::size_t total = 0;
    while (total < n) {
      std::uint64_t got = 0;
      result = read_fn(user, p + total, n - total, &got);
      if (result != 0 || got > n - total) return -1;
      if (got == 0) break;  // the end of the stream
      total += static_cast<std::size_t>(got);
    }
    return static_cast<long long>(total);
  };
  coil_status s = load_from(read, setup, out, err, fn, "the stream");
  if (s == COIL_ERR_IO)
    return err.set(COIL_ERR_IO, "{}: the read callback returned {}", fn, result);
  return s;
}

}  // namespace coil::api

extern "C" {

COIL_API coil_status coil_load(const void* data, uint64_t size, const coil_load_options* options,
                               coil_t** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_load";
  return guarded(err, fn,
                 [&] { return coil::api::load_buffer(data, size, options, out, err, fn); });
}

COIL_API coil_status coil_load_file(const char* path, const coil_load_options* options,
                                    coil_t** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_load_file";
  return guarded(err, fn, [&] { return coil::api::load_file(path, options, out, err, fn); });
}

COIL_API coil_status coil_load_stream(coil_read_fn read_fn, void* user,
                                      const coil_load_options* options, coil_t** out) {
  ErrorText& err = coil::thread_error();
  constexpr const char* fn = "coil_load_stream";
  return guarded(err, fn,
                 [&] { return coil::api::load_stream(read_fn, user, options, out, err, fn); });
}

}  // extern "C"
