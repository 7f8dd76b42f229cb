// Shared by the libFuzzer targets in tests/fuzz (docs/FUZZING.md): the
// input reader, the status contract, a counting (and on request failing or
// misaligning) allocator, and the instance snapshots that show whether a
// call changed what it must not.
//
// Every target uses libcoil through include/coil/coil.h only.  A broken
// contract is reported on stderr and ends the run with abort(), which
// libFuzzer records as a crash (with the input that caused it).
#pragma once

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "coil/coil.h"

namespace fuzz {

// ------------------------------------------------------------------ failing

[[noreturn]] inline void fail(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::fputs("libcoil fuzz: contract broken: ", stderr);
  std::vfprintf(stderr, format, args);
  std::fputc('\n', stderr);
  va_end(args);
  std::abort();
}

#define FUZZ_REQUIRE(cond, ...)             \
  do {                                      \
    if (!(cond)) ::fuzz::fail(__VA_ARGS__); \
  } while (0)

// ------------------------------------------------------------------ input

// Bytes read front to back; past the end every read is 0 (so a short input
// is still a complete, if dull, program).
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  bool empty() const { return i_ >= n_; }
  std::size_t left() const { return i_ < n_ ? n_ - i_ : 0; }
  std::uint8_t u8() { return i_ < n_ ? p_[i_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | (std::uint32_t(u16()) << 16); }
  std::uint64_t u64() { return static_cast<std::uint64_t>(u32()) | (std::uint64_t(u32()) << 32); }
  double f64() {
    std::uint64_t bits = u64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  // A number in [lo, hi] from one byte.
  std::uint32_t pick(std::uint32_t lo, std::uint32_t hi) {
    return lo + static_cast<std::uint32_t>(u8()) % (hi - lo + 1);
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t i_ = 0;
};

// Doubles that make trouble; the first few are finite.
inline double special_double(std::uint8_t which) {
  static const double kSpecial[] = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-300,
                                    4.9e-324 /* smallest denormal */, 2.2250738585072014e-308,
                                    1e300, -1e300, 1.7976931348623157e308, -1.7976931348623157e308,
                                    9007199254740993.0, 3.141592653589793, -3.141592653589793, 1e-9,
                                    // not finite
                                    NAN, -NAN, INFINITY, -INFINITY};
  return kSpecial[which % (sizeof kSpecial / sizeof kSpecial[0])];
}

// ------------------------------------------------------------------ statuses

// Every status the headers define (COIL_ERR_INTERNAL is not the last: the
// statuses of item lookup, model files and recordings follow it).
inline bool known_status(coil_status s) { return s <= COIL_OK && s >= COIL_ERR_RECORDING_SCHEMA; }

// The contract every call keeps: a status from the header's list, never
// COIL_ERR_INTERNAL, and a failure comes with a sentence (from the
// instance, or from the thread for calls without one).
inline coil_status checked(coil_status s, const coil_t* h, const char* call) {
  FUZZ_REQUIRE(known_status(s), "%s returned %d, not a coil_status of coil.h", call, (int)s);
  FUZZ_REQUIRE(s != COIL_ERR_INTERNAL, "%s returned COIL_ERR_INTERNAL: %s", call,
               coil_error_get(h));
  const char* name = coil_status_get_string(s);
  FUZZ_REQUIRE(name != nullptr && name[0] != '\0' && std::strcmp(name, "unknown status") != 0,
               "coil_status_get_string(%d) is \"%s\"", (int)s, name ? name : "(null)");
  if (s != COIL_OK) {
    const char* text = coil_error_get(h);
    FUZZ_REQUIRE(text != nullptr, "%s failed with %d and coil_error_get is NULL", call, (int)s);
    FUZZ_REQUIRE(text[0] != '\0', "%s failed with %d (%s) and coil_error_get is empty", call,
                 (int)s, name);
  }
  return s;
}

// checked(), and the status is one of `allowed`.
inline coil_status expect(coil_status s, const coil_t* h, const char* call,
                          std::initializer_list<coil_status> allowed) {
  checked(s, h, call);
  for (coil_status a : allowed)
    if (a == s) return s;
  char want[128] = {0};
  std::size_t n = 0;
  for (coil_status a : allowed)
    n += (std::size_t)std::snprintf(want + n, sizeof want - n, "%s%d", n ? ", " : "", (int)a);
  fail("%s returned %d (%s), expected one of {%s}; error: %s", call, (int)s,
       coil_status_get_string(s), want, coil_error_get(h));
}

#define FUZZ_CALL(h, call) ::fuzz::checked((call), (h), #call)
#define FUZZ_EXPECT(h, call, ...) ::fuzz::expect((call), (h), #call, {__VA_ARGS__})

// coil_create refuses what coil_memory_estimate refused, for the same
// reason (status): both check the config, the channels, the memory budget
// and then the work bound, in that order (the order differed before 1.0:
// docs/FUZZING.md "Findings").
inline bool same_refusal(coil_status estimate, coil_status create) { return create == estimate; }

// ------------------------------------------------------------------ allocator

// A host allocator that counts, checks what free is given, and on request
// fails or returns misaligned memory.  Blocks come from malloc, so the
// sanitizers see them.
struct Heap {
  enum Mode { kWorks = 0, kFails = 1, kMisaligns = 2, kFailsAboveLimit = 3 };
  Mode mode = kWorks;
  std::size_t limit = 64u << 20;  // larger requests fail in every mode
  unsigned long alloc_calls = 0, free_calls = 0;
  void* live = nullptr;  // the one block an instance holds
  void* raw = nullptr;   // what malloc returned for it
  std::size_t live_size = 0, live_align = 0, last_request = 0;

  static void* alloc(void* user, std::size_t size, std::size_t align) {
    Heap* h = static_cast<Heap*>(user);
    h->alloc_calls++;
    h->last_request = size;
    FUZZ_REQUIRE(align != 0 && (align & (align - 1)) == 0 && align <= 64,
                 "allocator asked for alignment %zu", align);
    FUZZ_REQUIRE(h->live == nullptr, "allocator asked for a second block (one per instance)");
    if (h->mode == kFails || size > h->limit) return nullptr;
    unsigned char* raw = static_cast<unsigned char*>(std::malloc(size + 2 * align + 1));
    if (raw == nullptr) return nullptr;
    std::uintptr_t at = (reinterpret_cast<std::uintptr_t>(raw) + align - 1) / align * align;
    if (h->mode == kMisaligns) at += align / 2 ? align / 2 : 1;
    h->raw = raw;
    h->live = reinterpret_cast<void*>(at);
    h->live_size = size;
    h->live_align = align;
    return h->live;
  }
  static void free(void* user, void* ptr, std::size_t size, std::size_t align) {
    Heap* h = static_cast<Heap*>(user);
    h->free_calls++;
    FUZZ_REQUIRE(ptr != nullptr && ptr == h->live, "free was given %p, not the block %p", ptr,
                 h->live);
    FUZZ_REQUIRE(size == h->live_size && align == h->live_align,
                 "free was given size %zu align %zu for a block of %zu, %zu", size, align,
                 h->live_size, h->live_align);
    std::free(h->raw);
    h->live = h->raw = nullptr;
    h->live_size = h->live_align = 0;
  }
  coil_allocator hooks() { return coil_allocator{&Heap::alloc, &Heap::free, this}; }
  // Nothing is held: every block handed out was freed.
  void require_empty(const char* when) const {
    FUZZ_REQUIRE(live == nullptr, "%s: the allocator still holds a block of %zu bytes", when,
                 live_size);
  }
};

// ------------------------------------------------------------------ log

struct LogSink {
  int32_t least = COIL_LOG_DEBUG;
  unsigned long calls = 0;
  static void log(void* user, int32_t level, const char* message) {
    LogSink* s = static_cast<LogSink*>(user);
    s->calls++;
    FUZZ_REQUIRE(level >= COIL_LOG_DEBUG && level <= COIL_LOG_WARNING, "log level %d", (int)level);
    FUZZ_REQUIRE(level >= s->least, "log level %d below config.log_level %d", (int)level,
                 (int)s->least);
    FUZZ_REQUIRE(message != nullptr, "log message is NULL");
    (void)std::strlen(message);  // NUL-terminated (the sanitizer checks the read)
  }
};

// ------------------------------------------------------------------ snapshots

inline coil_stats stats_of(const coil_t* h) {
  coil_stats s;
  std::memset(&s, 0, sizeof s);
  s.struct_size = sizeof s;
  FUZZ_EXPECT(h, coil_stats_get(h, &s), COIL_OK);
  return s;
}

// The learning counters (not the scratch figures in_use / high_water).
inline bool same_counters(const coil_stats& a, const coil_stats& b) {
  return a.ticks == b.ticks && a.a_events == b.a_events && a.a_events_cut == b.a_events_cut &&
         a.p_events == b.p_events && a.ap_events == b.ap_events && a.stm_evicted == b.stm_evicted &&
         a.candidates == b.candidates && a.candidates_evicted == b.candidates_evicted &&
         a.mi_runs == b.mi_runs && a.items == b.items && a.items_merged == b.items_merged &&
         a.items_evicted == b.items_evicted && a.timeline_evicted == b.timeline_evicted &&
         a.subevents_dropped == b.subevents_dropped && a.pairs_dropped == b.pairs_dropped &&
         a.decisions == b.decisions && a.arena_bytes == b.arena_bytes &&
         a.allocator_calls == b.allocator_calls && a.relevant_channels == b.relevant_channels &&
         a.relevant_capped == b.relevant_capped && a.span_sizes_dropped == b.span_sizes_dropped;
}

// No counter went down from a to b.
inline bool counters_grew(const coil_stats& a, const coil_stats& b) {
  return b.ticks >= a.ticks && b.a_events >= a.a_events && b.a_events_cut >= a.a_events_cut &&
         b.p_events >= a.p_events && b.ap_events >= a.ap_events && b.stm_evicted >= a.stm_evicted &&
         b.candidates >= a.candidates && b.candidates_evicted >= a.candidates_evicted &&
         b.mi_runs >= a.mi_runs && b.items >= a.items && b.items_merged >= a.items_merged &&
         b.items_evicted >= a.items_evicted && b.timeline_evicted >= a.timeline_evicted &&
         b.subevents_dropped >= a.subevents_dropped && b.pairs_dropped >= a.pairs_dropped &&
         b.decisions >= a.decisions && a.arena_bytes == b.arena_bytes &&
         a.allocator_calls == b.allocator_calls && b.span_sizes_dropped >= a.span_sizes_dropped &&
         b.handbacks >= a.handbacks && b.handback_ticks >= a.handback_ticks &&
         b.predictions >= a.predictions && b.surprises >= a.surprises &&
         b.surprises <= b.predictions && b.handbacks <= b.handback_ticks;
}

// What a call may not change: the counters, the LTM size and the mode.
struct Snapshot {
  coil_stats stats;
  uint32_t items = 0;
  int32_t mode = -1;
};

inline Snapshot snapshot(const coil_t* h) {
  Snapshot s;
  s.stats = stats_of(h);
  FUZZ_EXPECT(h, coil_item_count(h, &s.items), COIL_OK);
  FUZZ_EXPECT(h, coil_mode_get(h, &s.mode), COIL_OK);
  return s;
}

inline void require_unchanged(const coil_t* h, const Snapshot& before, const char* call) {
  Snapshot now = snapshot(h);
  FUZZ_REQUIRE(same_counters(before.stats, now.stats),
               "%s changed the counters of coil_stats (ticks %llu -> %llu, items %llu -> %llu)",
               call, (unsigned long long)before.stats.ticks, (unsigned long long)now.stats.ticks,
               (unsigned long long)before.stats.items, (unsigned long long)now.stats.items);
  FUZZ_REQUIRE(before.items == now.items, "%s changed the item count %u -> %u", call, before.items,
               now.items);
  FUZZ_REQUIRE(before.mode == now.mode, "%s changed the mode %d -> %d", call, before.mode,
               now.mode);
}

}  // namespace fuzz
