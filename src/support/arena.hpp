// A bump allocator over one block of memory the instance owns.
//
// Every buffer of an instance is carved from one block allocated once, in
// coil_create, so a tick never calls the host allocator.  Layout is computed
// by running the same carving code twice: first over a "measuring" arena
// (no base pointer: it only adds up sizes), then over the real block.  Code
// that carves must therefore never touch memory while the arena measures.
//
// The same class serves as the per-step scratch arena: mark() before a step
// and release(mark) after it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

namespace coil {

class Arena {
 public:
  Arena() = default;
  // A measuring arena: alloc() returns nullptr and only counts bytes.
  static Arena measuring() { return Arena(); }
  Arena(void* base, std::size_t size) : base_(static_cast<unsigned char*>(base)), size_(size) {}

  bool measuring_only() const { return base_ == nullptr; }

  // Aligned bytes, zero-filled; nullptr when measuring or exhausted.
  void* alloc_bytes(std::size_t bytes, std::size_t align) {
    void* p = alloc_bytes_uninit(bytes, align);
    // A block holds no object larger than PTRDIFF_MAX, so p is null past
    // it; the bound is said again for gcc's -Wstringop-overflow, which
    // (under the sanitizers) propagated a test's SIZE_MAX - 7 into memset.
    if (p != nullptr && bytes <= std::size_t(PTRDIFF_MAX)) std::memset(p, 0, bytes);
    return p;
  }

  // Aligned bytes, not initialised: for scratch that is written before it
  // is read (a per-step scratch arena would otherwise clear every buffer
  // on every step).  nullptr when measuring or exhausted.
  void* alloc_bytes_uninit(std::size_t bytes, std::size_t align) {
    std::size_t start = (used_ + align - 1) & ~(align - 1);
    if (bytes > SIZE_MAX - start) {
      exhausted_ = true;
      return nullptr;
    }
    std::size_t end = start + bytes;
    if (base_ != nullptr && end > size_) {
      exhausted_ = true;
      return nullptr;
    }
    used_ = end;
    if (used_ > high_water_) high_water_ = used_;
    return base_ == nullptr ? nullptr : base_ + start;
  }

  // count zero-filled Ts; nullptr when measuring or exhausted (a count
  // whose bytes overflow size_t exhausts the arena).
  template <class T>
  T* alloc_array(std::size_t count) {
    return alloc_array_as<T>(count, /*zero=*/true);
  }

  // As alloc_array, without zero-filling (see alloc_bytes_uninit); for
  // trivially constructible types.
  template <class T>
  T* alloc_array_uninit(std::size_t count) {
    return alloc_array_as<T>(count, /*zero=*/false);
  }

  using Mark = std::size_t;
  Mark mark() const { return used_; }
  void release(Mark m) { used_ = m; }

  std::size_t used() const { return used_; }
  std::size_t size() const { return size_; }
  std::size_t high_water() const { return high_water_; }
  // True once any request could not be met (a sizing bug if it happens in
  // a real arena, since sizes were measured first).
  bool exhausted() const { return exhausted_; }

 private:
  unsigned char* base_ = nullptr;
  std::size_t size_ = 0;
  std::size_t used_ = 0;
  std::size_t high_water_ = 0;
  bool exhausted_ = false;

  template <class T>
  T* alloc_array_as(std::size_t count, bool zero) {
    if (count > SIZE_MAX / sizeof(T)) {
      exhausted_ = true;
      return nullptr;
    }
    const std::size_t bytes = count * sizeof(T);
    return static_cast<T*>(zero ? alloc_bytes(bytes, alignof(T))
                                : alloc_bytes_uninit(bytes, alignof(T)));
  }
};

}  // namespace coil
