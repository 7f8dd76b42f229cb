// The two archives of a model file (docs/FORMAT.md): Writer turns values
// into little-endian bytes, Reader reads them back with every length
// checked.  Each engine component has one function, persist(Archive&),
// that lists its state once; run with a Writer it saves, with a Reader it
// loads (the *_persist.cpp files beside the components).  Both have the
// same calls:
//
//   ar.u8(x) ar.u32(x) ar.i32(x) ar.u64(x) ar.f64(x) ar.flag(b)
//   ar.f64s(p, n) ar.u8s(p, n)         arrays of a length known to both
//   ar.real(x, lo, hi, what)           a real that must be in [lo, hi]
//   ar.reals(p, n, lo, hi, what)
//   ar.check(cond, format, args...)    a Reader fails with the sentence
//                                      when cond is false; a Writer ignores it
//   ar.ok()                            nothing failed so far
//
// A Writer reads its arguments and never writes them (so saving a const
// object through the same function needs a const_cast, and is safe); a
// Reader writes them.  Nothing here allocates or throws.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "persist/crc32c.hpp"
#include "support/error.hpp"

namespace coil::persist {

class Writer {
 public:
  static constexpr bool kLoading = false;
  // Bytes go to emit(user, data, n) (false: it failed, and the writer
  // stops), through a buffer of kChunk bytes; emit == nullptr only counts.
  using Emit = bool (*)(void* user, const unsigned char* data, std::size_t n);
  Writer(Emit emit, void* user) : emit_(emit), user_(user) {}

  void bytes(const void* data, std::size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    count_ += n;
    if (emit_ == nullptr) return;  // counting only: no bytes, no checksum
    while (n > 0 && ok_) {
      std::size_t take = kChunk - used_ < n ? kChunk - used_ : n;
      std::memcpy(chunk_ + used_, p, take);
      used_ += take;
      p += take;
      n -= take;
      if (used_ == kChunk) flush();
    }
  }
  void u8(const std::uint8_t& v) { bytes(&v, 1); }
  void u32(const std::uint32_t& v) { le(v, 4); }
  void i32(const std::int32_t& v) { le(static_cast<std::uint32_t>(v), 4); }
  void u64(const std::uint64_t& v) { le(v, 8); }
  void f64(const double& v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    le(bits, 8);
  }
  void flag(const bool& b) {
    const std::uint8_t v = b ? 1 : 0;
    u8(v);
  }
  void f64s(const double* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) f64(p[i]);
  }
  void u8s(const std::uint8_t* p, std::size_t n) { bytes(p, n); }
  // Reals that must lie in [lo, hi] (so finite): written as f64s.
  void reals(const double* p, std::size_t n, double, double, const char*) { f64s(p, n); }
  void real(const double& v, double, double, const char*) { f64(v); }
  template <class... Args>
  bool check(bool, fmt::format_string<Args...>, Args&&...) {
    return true;
  }
  bool ok() const { return ok_; }

  // Sends what is buffered; false if emit failed (now or before).
  bool flush() {
    crc_ = crc32c_update(crc_, chunk_, used_);
    if (emit_ != nullptr && ok_ && used_ > 0) ok_ = emit_(user_, chunk_, used_);
    used_ = 0;
    return ok_;
  }
  std::uint64_t count() const { return count_; }
  // The running CRC-32C of every byte so far (flushes; an emitting
  // writer only).
  std::uint32_t crc_state() {
    flush();
    return crc_;
  }

 private:
  void le(std::uint64_t v, int n) {
    unsigned char b[8];
    for (int i = 0; i < n; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, static_cast<std::size_t>(n));
  }
  static constexpr std::size_t kChunk = 4096;
  Emit emit_;
  void* user_;
  bool ok_ = true;
  std::uint64_t count_ = 0;
  std::uint32_t crc_ = crc32c_begin();
  std::size_t used_ = 0;
  unsigned char chunk_[kChunk];
};

class Reader {
 public:
  static constexpr bool kLoading = true;
  Reader(const unsigned char* data, std::size_t size) : p_(data), end_(data + size) {}

  // n bytes, or nullptr (and the reader fails) if fewer are left.
  const unsigned char* take(std::size_t n) {
    if (!ok_) return nullptr;
    if (static_cast<std::size_t>(end_ - p_) < n) {
      fail("it ends {} bytes early", n - static_cast<std::size_t>(end_ - p_));
      return nullptr;
    }
    const unsigned char* at = p_;
    p_ += n;
    return at;
  }
  void bytes(void* out, std::size_t n) {
    const unsigned char* at = take(n);
    if (at != nullptr)
      std::memcpy(out, at, n);
    else
      std::memset(out, 0, n);
  }
  void u8(std::uint8_t& v) { v = static_cast<std::uint8_t>(le(1)); }
  void u32(std::uint32_t& v) { v = static_cast<std::uint32_t>(le(4)); }
  void i32(std::int32_t& v) { v = static_cast<std::int32_t>(static_cast<std::uint32_t>(le(4))); }
  void u64(std::uint64_t& v) { v = le(8); }
  void f64(double& v) {
    std::uint64_t bits = le(8);
    std::memcpy(&v, &bits, 8);
  }
  void flag(bool& b) {
    std::uint8_t v = 0;
    u8(v);
    check(v <= 1, "a flag byte is {} (expected 0 or 1)", v);
    b = v == 1;
  }
  void f64s(double* p, std::size_t n) {
    for (std::size_t i = 0; i < n && ok_; ++i) f64(p[i]);
  }
  void u8s(std::uint8_t* p, std::size_t n) { bytes(p, n); }
  // Reals that must lie in [lo, hi]: a NaN, an infinity or a value outside
  // fails with `what` named (engine code converts some of them to
  // indices, so a forged file must not carry them in).
  void reals(double* p, std::size_t n, double lo, double hi, const char* what) {
    for (std::size_t i = 0; i < n && ok_; ++i) real(p[i], lo, hi, what);
  }
  void real(double& v, double lo, double hi, const char* what) {
    f64(v);
    check(v >= lo && v <= hi, "{} is {} (expected {} to {})", what, v, lo, hi);
  }

  template <class... Args>
  bool check(bool cond, fmt::format_string<Args...> format, Args&&... args) {
    if (!cond) fail(format, std::forward<Args>(args)...);
    return ok_;
  }
  template <class... Args>
  void fail(fmt::format_string<Args...> format, Args&&... args) {
    if (!ok_) return;
    ok_ = false;
    format_into(why_, sizeof why_, format, fmt::make_format_args(args...));
  }
  bool ok() const { return ok_; }
  const char* why() const { return why_; }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  std::uint64_t le(int n) {
    const unsigned char* at = take(static_cast<std::size_t>(n));
    std::uint64_t v = 0;
    if (at == nullptr) return 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(at[i]) << (8 * i);
    return v;
  }
  const unsigned char* p_;
  const unsigned char* end_;
  bool ok_ = true;
  char why_[200] = {0};
};

}  // namespace coil::persist
