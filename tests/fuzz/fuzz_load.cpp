// libFuzzer target: the model loader (docs/FORMAT.md) on any bytes.
//
//  - coil_load and coil_load_stream (fed in odd-sized chunks) of the input
//    as it is: a status of the model calls' set, the same from both, a
//    sentence on failure, *out NULL and nothing left allocated;
//  - the same input "resealed": when it starts with the magic, its header
//    CRC, stated size and trailer CRC are recomputed, so that mutations
//    pass the checksums and reach the sections' own checks;
//  - a model that loads saves again, loads again, and saves to the same
//    bytes; it answers a query, steps in its mode, reports its stats, and
//    returns every byte it took.
// The seeds (corpus/fuzz_load/) are real models written by
// make_model_seeds.cpp.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "coil/coil.h"

namespace {

[[noreturn]] void broken(const char* what, coil_status s) {
  std::fprintf(stderr, "libcoil fuzz: contract broken: %s (status %d: %s)\n", what, (int)s,
               coil_error_get(nullptr));
  std::abort();
}

// Counts what is held; refuses blocks over 64 MiB (a forged model may ask
// for a large instance: that is COIL_ERR_OUT_OF_MEMORY, not a finding).
struct Heap {
  long held = 0;
  static void* alloc(void* user, std::size_t size, std::size_t align) {
    Heap* h = static_cast<Heap*>(user);
    if (size > (64u << 20)) return nullptr;
    void* p = nullptr;
    if (posix_memalign(&p, align < sizeof(void*) ? sizeof(void*) : align, size) != 0)
      return nullptr;
    h->held++;
    return p;
  }
  static void free(void* user, void* p, std::size_t, std::size_t) {
    static_cast<Heap*>(user)->held--;
    std::free(p);
  }
};

std::uint32_t crc32c(const std::uint8_t* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}
void put(std::uint8_t* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

struct Chunks {
  const std::uint8_t* data;
  std::size_t size, at, step;
};
int32_t read_chunks(void* user, void* buffer, std::uint64_t size, std::uint64_t* out_read) {
  Chunks* c = static_cast<Chunks*>(user);
  std::size_t n = c->size - c->at;
  if (n > size) n = static_cast<std::size_t>(size);
  if (n > c->step) n = c->step;
  std::memcpy(buffer, c->data + c->at, n);
  c->at += n;
  *out_read = n;
  return 0;
}

bool model_status(coil_status s) {
  return s == COIL_OK || s == COIL_ERR_BAD_MODEL || s == COIL_ERR_MODEL_VERSION ||
         s == COIL_ERR_OUT_OF_MEMORY;
}

std::vector<std::uint8_t> save(const coil_t* h) {
  std::uint64_t size = 0;
  if (coil_save(h, nullptr, 0, &size) != COIL_ERR_BUFFER_TOO_SMALL || size == 0)
    broken("coil_save's size query", 0);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(size));
  coil_status s = coil_save(h, out.data(), size, &size);
  if (s != COIL_OK) broken("coil_save of a loaded model", s);
  return out;
}

// Uses a loaded instance a little: a query, a few steps, the stats.
void exercise(coil_t* h) {
  uint32_t channels = 0, perceptions = 0;
  if (coil_channel_count(h, &channels) != COIL_OK) broken("coil_channel_count", 0);
  double state[COIL_MAX_CHANNELS] = {0};
  double actions[COIL_MAX_CHANNELS];
  for (uint32_t c = 0; c < channels; ++c) {
    int32_t kind = 0;
    double labels[COIL_MAX_LABELS];
    uint32_t n = 0;
    if (coil_channel_get_kind(h, c, &kind) != COIL_OK ||
        coil_channel_get_labels(h, c, labels, COIL_MAX_LABELS, &n) != COIL_OK || n == 0)
      broken("a loaded channel's kind and labels", 0);
    if (kind == COIL_KIND_PERCEPTION) state[perceptions++] = labels[n - 1];
  }
  coil_decision d;
  std::memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.actions = actions;
  d.actions_capacity = COIL_MAX_CHANNELS;
  coil_status s = coil_query(h, state, perceptions, &d);
  if (s != COIL_OK) broken("coil_query on a loaded model", s);
  for (int k = 0; k < 4; ++k) {
    s = coil_step(h, 1e6 + k, &d);
    if (s != COIL_OK && s != COIL_ERR_TIMESTAMP) broken("coil_step on a loaded model", s);
    if (s == COIL_ERR_TIMESTAMP && coil_clock_reset(h) != COIL_OK) broken("coil_clock_reset", 0);
  }
  coil_stats st;
  std::memset(&st, 0, sizeof st);
  st.struct_size = sizeof st;
  if (coil_stats_get(h, &st) != COIL_OK) broken("coil_stats_get", 0);
}

void load_one(const std::uint8_t* data, std::size_t size) {
  Heap heap;
  coil_load_options o;
  coil_load_options_init(&o, sizeof o);
  o.allocator = coil_allocator{&Heap::alloc, &Heap::free, &heap};
  coil_t* h = reinterpret_cast<coil_t*>(1);
  const coil_status s = coil_load(data, size, &o, &h);
  if (!model_status(s)) broken("coil_load's status", s);
  if (s != COIL_OK) {
    if (h != nullptr) broken("a failed coil_load left *out set", s);
    if (coil_error_get(nullptr)[0] == '\0') broken("a failed coil_load has no sentence", s);
    if (heap.held != 0) broken("a failed coil_load left memory allocated", s);
  }
  // The stream form agrees.
  Chunks chunks{data, size, 0, 1 + size % 977};
  coil_t* hs = reinterpret_cast<coil_t*>(1);
  const coil_status ss = coil_load_stream(read_chunks, &chunks, &o, &hs);
  // A stream may stop inside the model (truncated) where a buffer has
  // bytes after it (refused too): both fail, or both load.
  if ((ss == COIL_OK) != (s == COIL_OK) && size <= chunks.at)
    broken("coil_load_stream and coil_load disagree", ss);
  if (ss != COIL_OK && hs != nullptr) broken("a failed coil_load_stream left *out set", ss);
  if (ss == COIL_OK) coil_destroy(hs);
  if (s == COIL_OK) {
    std::vector<std::uint8_t> a = save(h);
    coil_t* again = nullptr;
    coil_status s2 = coil_load(a.data(), a.size(), &o, &again);
    if (s2 != COIL_OK) broken("a saved model does not load", s2);
    if (save(again) != a) broken("save -> load -> save changed the bytes", 0);
    coil_destroy(again);
    exercise(h);
    coil_destroy(h);
  }
  if (heap.held != 0) broken("memory left allocated after destroy", 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  load_one(data, size);
  if (size >= 36 && std::memcmp(data, "COILMODL", 8) == 0) {
    std::vector<std::uint8_t> sealed(data, data + size);
    put(sealed.data() + 8, 1, 4);    // format version 1
    put(sealed.data() + 12, 32, 4);  // header bytes
    put(sealed.data() + 16, size, 8);
    put(sealed.data() + 28, crc32c(sealed.data(), 28), 4);
    put(sealed.data() + size - 4, crc32c(sealed.data(), size - 4), 4);
    load_one(sealed.data(), sealed.size());
  }
  return 0;
}
