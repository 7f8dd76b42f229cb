// libFuzzer target: the set-up surface with raw field values.
//
//  - coil_config_init and coil_channel_def_init with any struct_size
//    succeed exactly from the first version's size to COIL_MAX_STRUCT_SIZE,
//    and then write exactly that many bytes (a newer caller's tail zeroed);
//  - a configuration and a channel array decoded field by field from the
//    input (any integer, NaN, infinities, names of any bytes, label arrays
//    with repeats, label names, a channel stride other than
//    sizeof(coil_channel_def), a newer caller's config with a zero or
//    non-zero tail, experimental knobs in and past the setter) go to
//    coil_memory_estimate and coil_create with a counting allocator: both
//    agree (same status; create asks the allocator for exactly the estimate,
//    once, or fails cleanly with nothing allocated);
//  - an instance that was created shows back what it was given (channel
//    count, names, kinds, labels in order), accepts every declared label,
//    steps, answers a query, and is destroyed with every byte returned.
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "coil/coil.h"
#define COIL_EXPERIMENTAL_API  // the research knobs are fuzzed too
#include "coil/coil_experimental.h"
#include "fuzz_support.hpp"

using namespace fuzz;

namespace {

constexpr uint32_t kConfigV1 = offsetof(coil_config, log_user) + sizeof(void*);
constexpr uint32_t kChannelV1 = offsetof(coil_channel_def, weight) + sizeof(double);

uint32_t u32_value(Input& in) {
  uint8_t b = in.u8();
  static const uint32_t kEdge[] = {
      1u << 20, (1u << 20) + 1, 65535,       65536, 1024, 1025, 64,      65, 255,
      256,      UINT32_MAX,     0x80000000u, 2,     1,    0,    1u << 16};
  if (b < 128) return b % 16;
  if (b < 192) return (b - 128u) * 64u;
  if (b < 224) return kEdge[b % 16];
  return in.u32();
}
int32_t i32_value(Input& in) {
  uint8_t b = in.u8();
  if (b < 200) return int32_t(b % 5) - 1;  // -1..3
  return static_cast<int32_t>(in.u32());
}
double f64_value(Input& in) {
  uint8_t b = in.u8();
  if (b < 128) return double(b) / 16.0;
  if (b < 224) return special_double(b);
  return in.f64();
}

// coil_*_init succeeds exactly when struct_size is from the first version's
// size to COIL_MAX_STRUCT_SIZE; it then writes exactly struct_size bytes:
// the known fields, then zeros (a newer caller's fields), and sets
// struct_size to the caller's.
template <class T, class Init>
void check_init(Input& in, Init init, uint32_t v1, const char* call) {
  alignas(64) static unsigned char buf[COIL_MAX_STRUCT_SIZE + 96];
  std::memset(buf, 0xCD, sizeof buf);
  uint8_t b = in.u8();
  uint32_t size = b < 200   ? b % (sizeof(T) + 64)
                  : b < 240 ? uint32_t(sizeof(T))
                  : b < 250 ? COIL_MAX_STRUCT_SIZE - 1u + (b % 3u)
                            : in.u32();
  coil_status s = checked(init(reinterpret_cast<T*>(buf), size), nullptr, call);
  FUZZ_REQUIRE((s == COIL_OK) == (size >= v1 && size <= COIL_MAX_STRUCT_SIZE),
               "%s(size %u) returned %d", call, size, (int)s);
  size_t written = s == COIL_OK ? size : 0;
  for (size_t i = sizeof(T); i < written; ++i)
    FUZZ_REQUIRE(buf[i] == 0, "%s(size %u) left byte %zu of the tail", call, size, i);
  for (size_t i = written; i < sizeof buf; ++i)
    FUZZ_REQUIRE(buf[i] == 0xCD, "%s(size %u) wrote byte %zu", call, size, i);
  if (s == COIL_OK) {
    uint32_t got;
    std::memcpy(&got, buf, sizeof got);
    FUZZ_REQUIRE(got == size, "%s(size %u) set struct_size %u", call, size, got);
  } else {
    FUZZ_REQUIRE(s == COIL_ERR_STRUCT_SIZE, "%s(size %u) returned %d", call, size, (int)s);
  }
}

void edit_config(Input& in, coil_config& c) {
  unsigned edits = in.u8() % 8;
  for (unsigned e = 0; e < edits; ++e) {
    switch (in.u8() % 32) {
      case 0:
        c.stm_capacity = u32_value(in);
        break;
      case 1:
        c.t_a = f64_value(in);
        break;
      case 2:
        c.t_p = f64_value(in);
        break;
      case 3:
        c.mtm_capacity = u32_value(in);
        break;
      case 4:
        c.mtm_min = u32_value(in);
        break;
      case 5:
        c.mi_threshold = f64_value(in);
        break;
      case 6:
        c.experimental[0] = f64_value(in);
        break;  // kappa, past the setter
      case 7:
        c.max_segments_per_subevent = u32_value(in);
        break;
      case 8:
        c.max_span_channels = u32_value(in);
        break;
      case 9:
        c.max_a_event_seconds = f64_value(in);
        break;
      case 10:
        c.expectation_fallback = i32_value(in);
        break;
      case 11:
        c.no_match_policy = i32_value(in);
        break;
      case 12:
        c.seed = in.u64();
        break;
      case 13:
        c.ltm_capacity = u32_value(in);
        break;
      case 14:
        c.timeline_capacity = u32_value(in);
        break;
      case 15:
        c.max_pairs_per_ap_event = u32_value(in);
        break;
      case 16:
        c.max_subevents_per_event = u32_value(in);
        break;
      case 17:
        c.experimental[1] = i32_value(in);
        break;  // mi_smoothing
      case 18:
        c.mi_measure = i32_value(in);
        break;
      case 19:
        c.conflict_rule = i32_value(in);
        break;
      case 20:
        c.experimental[4 + in.u8() % 4] = f64_value(in);
        break;  // the recurrence knob (slot 4) and the unused slots
      case 21:
        c.memory_budget = in.u8() < 128 ? 0 : in.u64() >> (in.u8() % 64);
        break;
      case 22:
        c.log_level = i32_value(in);
        break;
      case 23: {  // through the setter: any knob number, any value
        coil_config before = c;
        int32_t knob = in.u8() < 200 ? 1000 + int32_t(in.u8() % 6) : i32_value(in);
        coil_status s = checked(coil_config_set_experimental(&c, knob, f64_value(in)), nullptr,
                                "coil_config_set_experimental");
        FUZZ_REQUIRE(s == COIL_OK || s == COIL_ERR_INVALID_ARGUMENT,
                     "coil_config_set_experimental returned %d", (int)s);
        if (s != COIL_OK)
          FUZZ_REQUIRE(std::memcmp(&before, &c, sizeof c) == 0,
                       "a refused coil_config_set_experimental changed the config");
        break;
      }
      case 24:
        c.experimental[2] = i32_value(in);
        break;  // skip_universal_categories
      case 25:
        c.experimental[2] = f64_value(in);
        break;
      case 26:
        c.experimental[3] = i32_value(in);
        break;  // item_prototype
      case 27:
        c.experimental[3] = f64_value(in);
        break;
      case 28:
        c.min_a_subevent_seconds = f64_value(in);
        break;
      case 29:
        c.relevance_alpha = f64_value(in);
        break;
      case 30:
        c.max_relevant_channels = u32_value(in);
        break;
      default:
        c.experimental[0] = -f64_value(in);
        break;
    }
  }
}

struct Channel {
  std::vector<char> name;
  std::vector<double> labels;
  std::vector<std::vector<char>> names;
  std::vector<const char*> name_ptrs;
  coil_channel_def def;
};

void decode_channel(Input& in, Channel& ch, uint32_t i) {
  coil_channel_def& d = ch.def;
  FUZZ_EXPECT(nullptr, coil_channel_def_init(&d, sizeof d), COIL_OK);
  uint8_t f = in.u8();
  d.kind = (f & 0xE0) == 0xE0 ? i32_value(in) : (f & 1);
  d.role = (f & 0x1C) == 0x1C ? i32_value(in) : ((f >> 1) & 1);
  d.scale = (f >> 2) & 1;
  d.snap = (f >> 3) & 1;
  if ((f & 0x30) == 0x30) d.snap = i32_value(in);
  // The name: usually "ch<i>", else bytes from the input (any, up to 300).
  uint8_t nb = in.u8();
  if (nb < 200) {
    char tmp[16];
    std::snprintf(tmp, sizeof tmp, "ch%u", i % (nb < 190 ? 64u : 2u));
    ch.name.assign(tmp, tmp + std::strlen(tmp) + 1);
  } else {
    size_t len = nb < 250 ? nb - 200u : 250u + in.u8() % 51u;
    ch.name.resize(len + 1);
    for (size_t k = 0; k < len; ++k) {
      uint8_t c = in.u8();
      ch.name[k] = static_cast<char>(c ? c : 'z');
    }
    ch.name[len] = '\0';
  }
  d.name = (f & 0x0F) == 0x0F ? nullptr : ch.name.data();
  // Labels: small integers, or doubles from the input.
  uint8_t lb = in.u8();
  uint32_t count = lb < 240 ? 1u + lb % 8u : lb == 255 ? 256u : (lb - 240u) * 17u;
  ch.labels.resize(count + 1);
  bool raw = in.u8() >= 224;
  for (uint32_t k = 0; k < count; ++k) ch.labels[k] = raw ? f64_value(in) : double(k) - 1.0;
  d.labels = (lb == 254) ? nullptr : ch.labels.data();
  d.label_count = count;
  uint8_t rb = in.u8();
  d.rest = rb < 240 ? (count ? ch.labels[rb % count] : 0.0) : f64_value(in);
  uint8_t wb = in.u8();
  d.weight = wb < 200 ? 1.0 + wb / 50.0 : f64_value(in);
  uint8_t lnb = in.u8();
  if (lnb >= 200 && count > 0 && count <= 16) {
    ch.names.resize(count);
    ch.name_ptrs.resize(count);
    for (uint32_t k = 0; k < count; ++k) {
      char tmp[16];
      std::snprintf(tmp, sizeof tmp, "label%u", k);
      ch.names[k].assign(tmp, tmp + std::strlen(tmp) + 1);
      if (lnb >= 250 && k == count - 1) ch.names[k] = {'\xff', '\xfe', '\0'};  // not UTF-8
      ch.name_ptrs[k] = ch.names[k].data();
    }
    if (lnb == 249) ch.name_ptrs[0] = nullptr;
    d.label_names = ch.name_ptrs.data();
  }
}

void exercise(coil_t* h, const std::vector<Channel>& chans, uint32_t count) {
  uint32_t n = 0;
  FUZZ_EXPECT(h, coil_channel_count(h, &n), COIL_OK);
  FUZZ_REQUIRE(n == count, "coil_channel_count %u, created with %u", n, count);
  uint32_t perceptions = 0;
  std::vector<double> state;
  for (uint32_t i = 0; i < n; ++i) {
    const coil_channel_def& d = chans[i].def;
    const char* name = nullptr;
    FUZZ_EXPECT(h, coil_channel_get_name(h, i, &name), COIL_OK);
    FUZZ_REQUIRE(name && std::strcmp(name, d.name) == 0, "channel %u is named \"%s\"", i,
                 name ? name : "(null)");
    uint32_t at = 999;
    FUZZ_EXPECT(h, coil_channel_find(h, d.name, &at), COIL_OK);
    FUZZ_REQUIRE(at == i, "coil_channel_find(channel %u's name) is %u", i, at);
    int32_t kind = -1;
    uint32_t lc = 0;
    FUZZ_EXPECT(h, coil_channel_get_kind(h, i, &kind), COIL_OK);
    FUZZ_EXPECT(h, coil_channel_get_label_count(h, i, &lc), COIL_OK);
    FUZZ_REQUIRE(kind == d.kind && lc == d.label_count, "channel %u: kind %d, %u labels", i, kind,
                 lc);
    std::vector<double> labels(lc + 1, -1.25);
    uint32_t got = 0;
    FUZZ_EXPECT(h, coil_channel_get_labels(h, i, labels.data(), lc, &got), COIL_OK);
    FUZZ_REQUIRE(got == lc, "channel %u: %u labels", i, got);
    for (uint32_t k = 0; k < lc; ++k) {
      FUZZ_REQUIRE(std::memcmp(&labels[k], &d.labels[k], sizeof(double)) == 0,
                   "channel %u label %u is %g, declared %g", i, k, labels[k], d.labels[k]);
      FUZZ_EXPECT(h, coil_channel_push(h, i, d.labels[k]), COIL_OK);
    }
    if (d.kind == COIL_KIND_PERCEPTION) {
      perceptions++;
      state.push_back(d.rest);
    }
  }
  coil_stats st;
  std::memset(&st, 0, sizeof st);
  st.struct_size = sizeof st;
  for (int k = 0; k < 3; ++k) FUZZ_EXPECT(h, coil_step(h, 0.1 * k, nullptr), COIL_OK);
  FUZZ_EXPECT(h, coil_mode_set(h, COIL_MODE_ACT), COIL_OK);
  coil_decision dec;
  std::memset(&dec, 0, sizeof dec);
  dec.struct_size = sizeof dec;
  FUZZ_EXPECT(h, coil_step(h, 1.0, &dec), COIL_OK);
  FUZZ_EXPECT(h, coil_query(h, state.data(), perceptions, &dec), COIL_OK);
  FUZZ_EXPECT(h, coil_stats_get(h, &st), COIL_OK);
  FUZZ_REQUIRE(st.ticks == 4, "stats.ticks %llu after 4 steps", (unsigned long long)st.ticks);
}

void run(Input& in) {
  check_init<coil_config>(in, coil_config_init, kConfigV1, "coil_config_init");
  check_init<coil_channel_def>(in, coil_channel_def_init, kChannelV1, "coil_channel_def_init");

  // A newer caller's config: coil_config and a tail this library does not
  // know, zero or not.
  struct NewerConfig {
    coil_config c;
    unsigned char tail[64];
  } newer;
  std::memset(&newer, 0, sizeof newer);
  coil_config& config = newer.c;
  FUZZ_EXPECT(nullptr, coil_config_init(&config, sizeof config), COIL_OK);
  uint8_t shape = in.u8();
  edit_config(in, config);
  if ((shape & 0x03) == 0x03) {
    // Any size, but not one that claims more of the caller's memory than
    // there is, unless it is past COIL_MAX_STRUCT_SIZE (refused unread).
    uint32_t size = u32_value(in);
    config.struct_size = size > COIL_MAX_STRUCT_SIZE ? size : size % (sizeof newer + 1);
  }
  if ((shape & 0x03) == 0x02) {
    config.struct_size = sizeof newer;
    if (shape & 0x80) newer.tail[shape % 64] = 1;  // a field that is set: refused
  }
  Heap heap;
  bool hooked = !(shape & 0x04);
  if (hooked) config.allocator = heap.hooks();
  // Without hooks, the C library's allocator is asked: keep it to the limit.
  const coil_config* config_arg = (shape & 0x08) && !hooked ? nullptr : &config;

  uint8_t cb = in.u8();
  uint32_t count = cb < 240 ? 2u + cb % 6u : cb == 255 ? 65u : cb == 254 ? 64u : cb - 240u;
  std::vector<Channel> chans(count);
  for (uint32_t i = 0; i < count; ++i) decode_channel(in, chans[i], i);
  // The array as the caller lays it out: channels[0].struct_size is the
  // stride (a newer caller's larger struct, say).
  uint8_t sb = in.u8();
  uint32_t stride = sb < 200   ? uint32_t(sizeof(coil_channel_def))
                    : sb < 250 ? uint32_t(sizeof(coil_channel_def)) + 8u * (sb % 5u)
                               : kChannelV1 - 8u * (sb % 3u);
  uint32_t odd_one = (sb & 0x0F) == 0x0B && count > 1 ? 1u + sb % (count - 1) : UINT32_MAX;
  // A newer caller's tail is zero (accepted) or not (refused), by sb's low bit.
  std::vector<unsigned char> array(size_t(count) * stride + 1, (sb & 1) ? 0x5A : 0);
  for (uint32_t i = 0; i < count; ++i) {
    coil_channel_def d = chans[i].def;
    d.struct_size = i == odd_one ? stride + 8 : stride;
    std::memcpy(array.data() + size_t(i) * stride, &d, stride < sizeof d ? stride : sizeof d);
  }
  const coil_channel_def* defs =
      (cb == 253) ? nullptr : reinterpret_cast<const coil_channel_def*>(array.data());

  uint64_t bytes = 0;
  coil_status es = FUZZ_CALL(nullptr, coil_memory_estimate(config_arg, defs, count, &bytes));
  if (es == COIL_OK && !hooked && bytes > heap.limit) {
    // Ask for it through the budget instead.
    config.memory_budget = heap.limit;
    config_arg = &config;
  }
  coil_t* h = reinterpret_cast<coil_t*>(&heap);
  coil_status cs = FUZZ_CALL(nullptr, coil_create(config_arg, defs, count, &h));
  if (es != COIL_OK) {
    FUZZ_REQUIRE(same_refusal(es, cs),
                 "coil_create returned %d where coil_memory_estimate returned %d", (int)cs,
                 (int)es);
    FUZZ_REQUIRE(heap.alloc_calls == 0, "coil_create called the allocator for a refused setup");
  } else {
    FUZZ_REQUIRE(bytes > 0, "coil_memory_estimate: 0 bytes");
    bool over_budget = config_arg && config.memory_budget != 0 && bytes > config.memory_budget;
    if (over_budget) {
      FUZZ_REQUIRE(cs == COIL_ERR_OUT_OF_MEMORY, "coil_create over budget returned %d", (int)cs);
    } else if (hooked) {
      FUZZ_REQUIRE(heap.alloc_calls == 1, "coil_create made %lu allocator calls", heap.alloc_calls);
      FUZZ_REQUIRE(heap.last_request == bytes,
                   "coil_create asked for %zu bytes, coil_memory_estimate said %llu",
                   heap.last_request, (unsigned long long)bytes);
      FUZZ_REQUIRE(cs == (bytes > heap.limit ? COIL_ERR_OUT_OF_MEMORY : COIL_OK),
                   "coil_create of %llu bytes returned %d: %s", (unsigned long long)bytes, (int)cs,
                   coil_error_get(nullptr));
    } else {
      FUZZ_REQUIRE(cs == COIL_OK, "coil_create returned %d: %s", (int)cs, coil_error_get(nullptr));
    }
  }
  if (std::getenv("COIL_FUZZ_TRACE"))  // what an input reached
    std::fprintf(stderr, "fuzz_setup: %u channels, estimate %d (%llu bytes), create %d%s%s\n",
                 count, (int)es, (unsigned long long)bytes, (int)cs, cs ? ": " : "",
                 cs ? coil_error_get(nullptr) : "");
  if (cs != COIL_OK) {
    FUZZ_REQUIRE(h == nullptr, "a failed coil_create left *out set");
    heap.require_empty("after a failed coil_create");
    return;
  }
  FUZZ_REQUIRE(h != nullptr, "coil_create returned COIL_OK and NULL");
  exercise(h, chans, count);
  FUZZ_EXPECT(nullptr, coil_destroy(h), COIL_OK);
  heap.require_empty("after coil_destroy");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Input in(data, size);
  run(in);
  return 0;
}
