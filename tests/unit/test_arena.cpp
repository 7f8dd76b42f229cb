// The bump allocator every buffer of an instance is carved from
// (src/support/arena.hpp): alignment, zero-filling or not, the measuring
// arena that sizes the block, mark/release for the per-step scratch, and
// the requests it must refuse (past the block, or bytes that overflow
// size_t) without moving and without ever returning a short buffer.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "support/arena.hpp"

// CMocka's header declares C functions without extern "C"; it goes last.
extern "C" {
#include "cmocka_all.h"
}

using namespace coil;

namespace {

// A block aligned for anything, so offsets and addresses align alike.
struct Block {
  explicit Block(std::size_t bytes)
      : storage((bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t)) {}
  void* data() { return storage.data(); }
  std::size_t size() const { return storage.size() * sizeof(std::max_align_t); }
  std::vector<std::max_align_t> storage;
};

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

void test_alignment_and_padding(void**) {
  Block block(64);
  Arena arena(block.data(), block.size());
  void* a = arena.alloc_bytes(3, 1);
  assert_ptr_equal(a, block.data());
  assert_int_equal(arena.used(), 3);
  // 3 rounds up to 8 for an 8-aligned request: 5 bytes of padding.
  void* b = arena.alloc_bytes(8, 8);
  assert_int_equal(address(b) - address(block.data()), 8);
  assert_int_equal(address(b) % 8, 0);
  assert_int_equal(arena.used(), 16);
  auto* c = arena.alloc_array<std::uint32_t>(2);
  assert_int_equal(address(c) - address(block.data()), 16);
  assert_int_equal(arena.used(), 24);
  assert_int_equal(arena.high_water(), 24);
  assert_false(arena.exhausted());
}

// alloc_bytes and alloc_array clear what they hand out; the _uninit forms
// leave it as it was (a per-step scratch arena must not clear its buffers
// on every step).
void test_zero_fill_or_not(void**) {
  Block block(64);
  std::memset(block.data(), 0xAB, block.size());
  Arena arena(block.data(), block.size());
  const Arena::Mark start = arena.mark();
  auto* zeroed = arena.alloc_array<std::uint32_t>(4);
  assert_non_null(zeroed);
  for (int i = 0; i < 4; ++i) assert_int_equal(zeroed[i], 0);
  auto* bytes = static_cast<unsigned char*>(arena.alloc_bytes(5, 1));
  for (int i = 0; i < 5; ++i) assert_int_equal(bytes[i], 0);
  // The next bytes were not handed out: still the pattern.
  assert_int_equal(bytes[5], 0xAB);

  arena.release(start);
  zeroed[1] = 7;
  auto* again = arena.alloc_array_uninit<std::uint32_t>(4);
  assert_ptr_equal(again, zeroed);
  assert_int_equal(again[1], 7);
  assert_int_equal(again[0], 0);
  auto* raw = static_cast<unsigned char*>(arena.alloc_bytes_uninit(8, 1));
  assert_int_equal(raw[4], 0);     // the last byte alloc_bytes cleared above
  assert_int_equal(raw[5], 0xAB);  // never handed out before
}

// mark/release: the scratch arena's per-step reset.  used() goes back,
// high_water() keeps the most ever used.
void test_mark_release(void**) {
  Block block(128);
  Arena arena(block.data(), block.size());
  arena.alloc_bytes(10, 1);
  const Arena::Mark m = arena.mark();
  assert_int_equal(m, 10);
  void* first = arena.alloc_bytes(40, 8);
  assert_int_equal(arena.used(), 56);
  arena.release(m);
  assert_int_equal(arena.used(), 10);
  assert_int_equal(arena.high_water(), 56);
  // The same request after a release gets the same bytes.
  assert_ptr_equal(arena.alloc_bytes(40, 8), first);
  assert_int_equal(arena.high_water(), 56);
  assert_int_equal(arena.size(), block.size());
}

// A measuring arena returns nullptr and adds up exactly what the real
// block will need, padding included; it never runs out.
void test_measuring_matches_carving(void**) {
  auto carve = [](Arena& arena) {
    arena.alloc_bytes(3, 1);
    arena.alloc_array<double>(5);
    arena.alloc_array_uninit<std::uint16_t>(3);
    arena.alloc_bytes_uninit(1, 1);
    arena.alloc_array<std::uint64_t>(1);
  };
  Arena measure = Arena::measuring();
  assert_true(measure.measuring_only());
  assert_null(measure.alloc_bytes(3, 1));
  assert_null(measure.alloc_array<double>(1000000));  // no block behind it: never exhausted
  assert_false(measure.exhausted());
  measure.release(0);
  carve(measure);
  // 3, pad to 8, 40 -> 48, 6 -> 54, 1 -> 55, pad to 56, 8 -> 64.
  assert_int_equal(measure.used(), 64);
  assert_int_equal(measure.high_water(), 8 + 8000000);

  Block block(64);
  Arena exact(block.data(), 64);
  assert_false(exact.measuring_only());
  carve(exact);
  assert_int_equal(exact.used(), 64);
  assert_false(exact.exhausted());
}

// Past the end of the block: nullptr, the arena marked exhausted, and
// nothing moved, so what was carved before stays valid.
void test_exhausted_past_the_block(void**) {
  Block block(32);
  Arena arena(block.data(), 32);
  assert_non_null(arena.alloc_bytes(20, 1));
  assert_null(arena.alloc_bytes(13, 1));
  assert_true(arena.exhausted());
  assert_int_equal(arena.used(), 20);
  assert_int_equal(arena.high_water(), 20);
  // The padding counts: 12 bytes are left, but 8-aligned they start at 24.
  Arena padded(block.data(), 32);
  padded.alloc_bytes(20, 1);
  assert_null(padded.alloc_bytes(12, 8));
  assert_true(padded.exhausted());
  assert_int_equal(padded.used(), 20);
  // What still fits is still handed out (the flag only reports).
  assert_non_null(padded.alloc_bytes(12, 1));
  assert_int_equal(padded.used(), 32);
}

// Requests whose size cannot be represented: refused before any
// arithmetic wraps, in a measuring arena too (a wrapped size would
// measure a huge request as a small one).
void test_overflowing_requests(void**) {
  for (int measuring = 0; measuring < 2; ++measuring) {
    Block block(64);
    Arena arena = measuring ? Arena::measuring() : Arena(block.data(), block.size());
    arena.alloc_bytes(8, 8);
    // bytes > SIZE_MAX - start.
    assert_null(arena.alloc_bytes(SIZE_MAX - 7, 1));
    assert_true(arena.exhausted());
    assert_int_equal(arena.used(), 8);

    Arena counted = measuring ? Arena::measuring() : Arena(block.data(), block.size());
    // count * sizeof(T) overflows size_t: zero-filled and not.
    assert_null(counted.alloc_array<std::uint64_t>(SIZE_MAX / 8 + 1));
    assert_true(counted.exhausted());
    assert_int_equal(counted.used(), 0);
    Arena uninit = measuring ? Arena::measuring() : Arena(block.data(), block.size());
    assert_null(uninit.alloc_array_uninit<std::uint32_t>(SIZE_MAX / 4 + 1));
    assert_true(uninit.exhausted());
    assert_int_equal(uninit.used(), 0);
    assert_int_equal(uninit.high_water(), 0);
    // The largest count that does not overflow is measured, not refused.
    if (measuring) {
      Arena largest = Arena::measuring();
      assert_null(largest.alloc_array<std::uint64_t>(SIZE_MAX / 8));
      assert_false(largest.exhausted());
      assert_int_equal(largest.used(), SIZE_MAX / 8 * 8);
    }
  }
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_alignment_and_padding),
      cmocka_unit_test(test_zero_fill_or_not),
      cmocka_unit_test(test_mark_release),
      cmocka_unit_test(test_measuring_matches_carving),
      cmocka_unit_test(test_exhausted_past_the_block),
      cmocka_unit_test(test_overflowing_requests),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
