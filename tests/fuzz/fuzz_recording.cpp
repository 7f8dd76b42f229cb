// libFuzzer target: the recording reader (docs/FORMAT.md "Recorded
// demonstrations") on any bytes.
//
//  - coil_recording_reader_open of the input and _open_stream of it in
//    odd-sized chunks: a status of the reader's set (OK, BAD_RECORDING), a
//    sentence on failure, *out NULL, nothing left allocated, and the same
//    outcome, entries and sentence (less the function name) from both;
//  - every entry: a kind of COIL_RECORDING_*, a tick's values each a
//    declared label of its channel and its timestamp after the previous
//    one since the last reset; after the end, the end again; after an
//    error, the same error again;
//  - a header that opens is one coil_create accepts; replaying the input
//    into such an instance that records learns one tick per tick read and
//    stops where reading stopped; what it recorded reads back to the same
//    entries, and recording that again gives the same bytes.
// The seeds (corpus/fuzz_recording/) are written by make_recording_seeds.cpp.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "coil/coil.h"

namespace {

[[noreturn]] void broken(const char* what, coil_status s) {
  std::fprintf(stderr, "libcoil fuzz: contract broken: %s (status %d: %s)\n", what, (int)s,
               coil_error_get(nullptr));
  std::abort();
}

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

int32_t append(void* user, const void* data, std::uint64_t size) {
  static_cast<std::string*>(user)->append(static_cast<const char*>(data),
                                          static_cast<std::size_t>(size));
  return 0;
}

// The sentence without its function name.
std::string tail(const char* sentence) {
  const char* colon = std::strchr(sentence, ':');
  return colon ? colon : sentence;
}

// coil_error_get's sentences are cut at 319 bytes (support/error.hpp,
// ErrorText::kCapacity - 1).  The stream reader's function name is longer
// than the buffer reader's, so a sentence that long (a channel name of
// multi-byte characters quoted whole) is cut earlier in its tail: two
// readers agree when their tails are the same, or when one was cut and the
// shorter is a prefix of the longer.
constexpr std::size_t kSentenceBytes = 319;
bool same_sentence(const std::string& a, const std::string& b, std::size_t a_cut_at,
                   std::size_t b_cut_at) {
  if (a == b) return true;
  const bool cut = a.size() >= a_cut_at || b.size() >= b_cut_at;
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  return cut && a.compare(0, n, b, 0, n) == 0;
}

struct Entry {
  int32_t kind;
  double t;
  std::vector<double> values;
  bool operator==(const Entry& o) const {
    return kind == o.kind && std::memcmp(&t, &o.t, sizeof t) == 0 && values == o.values;
  }
};

// Everything a reader yields: the entries up to the end or the error, the
// final status and its sentence.
struct Reading {
  coil_status open = COIL_OK;
  coil_status last = COIL_OK;
  std::string sentence;
  std::uint32_t channels = 0;
  std::vector<Entry> entries;
  std::size_t ticks = 0;
};

bool reader_status(coil_status s) { return s == COIL_OK || s == COIL_ERR_BAD_RECORDING; }

Reading read_all(coil_recording_reader* r, coil_status open) {
  Reading out;
  out.open = open;
  if (!reader_status(open)) broken("coil_recording_reader_open's status", open);
  if (open != COIL_OK) {
    if (r != nullptr) broken("a failed open left *out set", open);
    out.sentence = tail(coil_error_get(nullptr));
    if (out.sentence.empty()) broken("a failed open has no sentence", open);
    return out;
  }
  if (coil_recording_reader_channel_count(r, &out.channels) != COIL_OK || out.channels == 0 ||
      out.channels > COIL_MAX_CHANNELS)
    broken("the channel count", 0);
  std::vector<coil_channel_def> defs(out.channels);
  for (std::uint32_t i = 0; i < out.channels; ++i) {
    coil_channel_def_init(&defs[i], sizeof defs[i]);
    if (coil_recording_reader_get_channel(r, i, &defs[i]) != COIL_OK) broken("get_channel", 0);
  }
  bool has_time = false;
  double last = 0;
  for (;;) {
    Entry e{};
    e.values.resize(out.channels);
    uint32_t count = 99;
    coil_status s =
        coil_recording_reader_next(r, &e.kind, &e.t, e.values.data(), out.channels, &count);
    if (!reader_status(s)) broken("coil_recording_reader_next's status", s);
    if (s != COIL_OK) {
      out.last = s;
      out.sentence = tail(coil_error_get(nullptr));
      if (out.sentence.empty()) broken("a failed next has no sentence", s);
      if (coil_recording_reader_next(r, &e.kind, &e.t, e.values.data(), out.channels, &count) !=
              s ||
          tail(coil_error_get(nullptr)) != out.sentence)
        broken("a failed reader did not stay at its error", s);
      return out;
    }
    if (e.kind == COIL_RECORDING_END) {
      if (count != 0) broken("the end has values", 0);
      if (coil_recording_reader_next(r, &e.kind, &e.t, e.values.data(), out.channels, &count) !=
              COIL_OK ||
          e.kind != COIL_RECORDING_END)
        broken("the end did not stay the end", 0);
      return out;
    }
    if (e.kind == COIL_RECORDING_CLOCK_RESET) {
      if (count != 0) broken("a reset has values", 0);
      has_time = false;
      e.values.clear();
      e.t = 0;
    } else if (e.kind == COIL_RECORDING_TICK) {
      if (count != out.channels) broken("a tick's value count", 0);
      if (!std::isfinite(e.t) || (has_time && !(e.t > last))) broken("a tick's timestamp", 0);
      has_time = true;
      last = e.t;
      for (std::uint32_t g = 0; g < out.channels; ++g) {
        bool declared = false;
        for (std::uint32_t k = 0; k < defs[g].label_count; ++k)
          declared |= std::memcmp(&defs[g].labels[k], &e.values[g], sizeof(double)) == 0;
        if (!declared) broken("a tick's value is not a declared label", 0);
      }
      ++out.ticks;
    } else {
      broken("an entry of no known kind", e.kind);
    }
    out.entries.push_back(e);
  }
}

coil_recording_options options_with(Heap* heap) {
  coil_recording_options o;
  coil_recording_options_init(&o, sizeof o);
  o.allocator = coil_allocator{&Heap::alloc, &Heap::free, heap};
  return o;
}

Reading read_buffer(const std::uint8_t* data, std::size_t size, Heap* heap) {
  coil_recording_options o = options_with(heap);
  coil_recording_reader* r = reinterpret_cast<coil_recording_reader*>(1);
  const coil_status s = coil_recording_reader_open(data, size, &o, &r);
  Reading out = read_all(r, s);
  coil_recording_reader_close(s == COIL_OK ? r : nullptr);
  return out;
}

// Replays the input into an instance of its channels that records; checks
// what it learned and what it recorded.
void replay(const std::uint8_t* data, std::size_t size, const Reading& direct, Heap* heap) {
  coil_recording_options o = options_with(heap);
  coil_recording_reader* r = nullptr;
  if (coil_recording_reader_open(data, size, &o, &r) != COIL_OK) broken("open again", 0);
  std::vector<coil_channel_def> defs(direct.channels);
  for (std::uint32_t i = 0; i < direct.channels; ++i) {
    coil_channel_def_init(&defs[i], sizeof defs[i]);
    coil_recording_reader_get_channel(r, i, &defs[i]);
  }
  coil_config config;
  coil_config_init(&config, sizeof config);
  config.allocator = coil_allocator{&Heap::alloc, &Heap::free, heap};
  config.timeline_capacity = 32;
  config.mtm_capacity = 16;
  config.ltm_capacity = 8;
  config.stm_capacity = 8;
  coil_t* h = nullptr;
  coil_status s = coil_create(&config, defs.data(), direct.channels, &h);
  if (s == COIL_ERR_INVALID_ARGUMENT || s == COIL_ERR_OUT_OF_MEMORY) {  // a cap, not the schema
    coil_recording_reader_close(r);
    return;
  }
  if (s != COIL_OK) broken("coil_create refused the definitions a recording opened with", s);
  std::string recorded;
  if (coil_recording_start(h, append, &recorded) != COIL_OK) broken("coil_recording_start", 0);
  s = coil_recording_replay(h, r);
  coil_recording_reader_close(r);
  if (s != direct.last) broken("replay and reading disagree", s);
  coil_stats st;
  std::memset(&st, 0, sizeof st);
  st.struct_size = sizeof st;
  coil_stats_get(h, &st);
  if (st.ticks != direct.ticks) broken("replay learned another number of ticks", 0);
  if (coil_recording_stop(h) != COIL_OK) broken("coil_recording_stop", 0);
  coil_destroy(h);
  // What the replay recorded reads back to the same entries (less the
  // end), and recording that again gives the same text.
  Reading again =
      read_buffer(reinterpret_cast<const std::uint8_t*>(recorded.data()), recorded.size(), heap);
  if (again.open != COIL_OK || again.last != COIL_OK) broken("a recorded text does not read", 0);
  if (again.entries != direct.entries) broken("a recorded text reads to other entries", 0);
  if (direct.last == COIL_OK && direct.entries.size() < 64) {
    coil_recording_reader* r2 = nullptr;
    if (coil_recording_reader_open(recorded.data(), recorded.size(), &o, &r2) != COIL_OK)
      broken("open a recorded text", 0);
    std::vector<coil_channel_def> defs2(direct.channels);
    for (std::uint32_t i = 0; i < direct.channels; ++i) {
      coil_channel_def_init(&defs2[i], sizeof defs2[i]);
      coil_recording_reader_get_channel(r2, i, &defs2[i]);
    }
    coil_t* h2 = nullptr;
    if (coil_create(&config, defs2.data(), direct.channels, &h2) != COIL_OK) broken("create", 0);
    std::string twice;
    coil_recording_start(h2, append, &twice);
    if (coil_recording_replay(h2, r2) != COIL_OK) broken("replaying a recorded text", 0);
    coil_recording_stop(h2);
    coil_destroy(h2);
    coil_recording_reader_close(r2);
    if (twice != recorded) broken("recording a recorded text changed it", 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Heap heap;
  const Reading direct = read_buffer(data, size, &heap);
  if (heap.held != 0) broken("memory left allocated by a buffer reader", 0);
  {
    coil_recording_options o = options_with(&heap);
    Chunks chunks{data, size, 0, 1 + size % 613};
    coil_recording_reader* r = reinterpret_cast<coil_recording_reader*>(1);
    const coil_status s = coil_recording_reader_open_stream(read_chunks, &chunks, &o, &r);
    const Reading streamed = read_all(r, s);
    coil_recording_reader_close(s == COIL_OK ? r : nullptr);
    // The tails' lengths at which each reader's sentence was cut.
    const std::size_t direct_cut = kSentenceBytes - std::strlen("coil_recording_reader_open");
    const std::size_t streamed_cut =
        kSentenceBytes - std::strlen("coil_recording_reader_open_stream");
    if (streamed.open != direct.open || streamed.last != direct.last ||
        !same_sentence(streamed.sentence, direct.sentence, streamed_cut, direct_cut) ||
        !(streamed.entries == direct.entries))
      broken("the stream and the buffer readers disagree", streamed.last);
  }
  if (heap.held != 0) broken("memory left allocated by a stream reader", 0);
  if (direct.open == COIL_OK) replay(data, size, direct, &heap);
  if (heap.held != 0) broken("memory left allocated after a replay", 0);
  return 0;
}
