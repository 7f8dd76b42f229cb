// The ring of slots under STM and MTM (src/support/ring.hpp): which slot
// holds the i-th oldest entry, which slot a new entry takes, and the arrays
// it carves from an Arena.
#include <cstdint>
#include <vector>

#include "support/arena.hpp"
#include "support/ring.hpp"

// CMocka's header declares C functions without extern "C"; it goes last.
extern "C" {
#include "cmocka_all.h"
}

using namespace coil;

namespace {

// A FIFO of ints kept in an array the ring carved, checked against a
// plain model after every push.
void check_against_model(std::uint32_t capacity, std::uint32_t pushes) {
  std::vector<unsigned char> block(std::size_t(capacity) * sizeof(int) + 64);
  Arena arena(block.data(), block.size());
  Ring ring;
  ring.init(capacity);
  int* value = ring.carve<int>(arena);
  assert_non_null(value);
  std::vector<int> model;  // oldest first
  for (std::uint32_t k = 0; k < pushes; ++k) {
    const Ring::Taken taken = ring.push();
    assert_true(taken.slot < capacity);
    assert_int_equal(taken.evicted, model.size() == capacity);
    if (taken.evicted) model.erase(model.begin());
    value[taken.slot] = static_cast<int>(k);
    model.push_back(static_cast<int>(k));
    assert_int_equal(ring.size(), model.size());
    for (std::uint32_t i = 0; i < ring.size(); ++i) assert_int_equal(value[ring.slot(i)], model[i]);
  }
}

void test_fifo(void**) {
  for (std::uint32_t capacity : {1u, 2u, 3u, 5u, 25u})
    for (std::uint32_t pushes : {0u, 1u, capacity, capacity + 1, 3 * capacity + 2})
      check_against_model(capacity, pushes);
}

void test_slots_in_order_until_full(void**) {
  Ring ring;
  ring.init(4);
  for (std::uint32_t k = 0; k < 4; ++k) {
    const Ring::Taken taken = ring.push();
    assert_int_equal(taken.slot, k);
    assert_false(taken.evicted);
  }
  // Full: each new entry takes the oldest's slot, and the oldest moves on.
  const Ring::Taken taken = ring.push();
  assert_int_equal(taken.slot, 0);
  assert_true(taken.evicted);
  assert_int_equal(ring.size(), 4);
  assert_int_equal(ring.slot(0), 1);
  assert_int_equal(ring.slot(3), 0);
}

void test_clear(void**) {
  Ring ring;
  ring.init(3);
  for (int k = 0; k < 5; ++k) ring.push();
  ring.clear();
  assert_int_equal(ring.size(), 0);
  assert_int_equal(ring.capacity(), 3);
  const Ring::Taken taken = ring.push();
  assert_int_equal(taken.slot, 0);
  assert_false(taken.evicted);
}

// carve(): per_slot values for each slot, zero-filled, from the arena; a
// measuring arena counts the same bytes and returns nullptr.
void test_carve(void**) {
  Ring ring;
  ring.init(6);
  Arena measure = Arena::measuring();
  assert_null(ring.carve<double>(measure, 3));
  assert_int_equal(measure.used(), 6 * 3 * sizeof(double));

  std::vector<double> block(6 * 3 + 1, 1.0);
  Arena arena(block.data(), block.size() * sizeof(double));
  double* d = ring.carve<double>(arena, 3);
  assert_non_null(d);
  for (int i = 0; i < 18; ++i) assert_true(d[i] == 0.0);
  assert_int_equal(arena.used(), 6 * 3 * sizeof(double));
  // Exhausted: nullptr, never a short array.
  assert_null(ring.carve<double>(arena, 3));
  assert_true(arena.exhausted());
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_fifo),
      cmocka_unit_test(test_slots_in_order_until_full),
      cmocka_unit_test(test_clear),
      cmocka_unit_test(test_carve),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
