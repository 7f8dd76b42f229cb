// The byte format of fuzz_calls inputs, shared by the target (fuzz_calls.cpp)
// and the seed writer (make_seeds.cpp), so that the committed seeds say what
// they were written to say.  Bytes are read front to back; past the end of
// the input every byte reads as 0, and the op loop stops.
//
//   header   1 byte   kFlag* bits: config given, allocator, log, budget
//   budget   1 byte   (kFlagBudget) 0: the estimate, 1: the estimate - 1,
//                     else 2^(b % 28) bytes
//   config   kConfigBytes bytes (kFlagConfig): one byte per field, mapped by
//                     decode_config to a valid value; the last is an oddity
//                     byte (>= kConfigOdd: one field made invalid)
//   count    1 byte   channels: 2 + b % 7, or b - 0xF0 (0..15) for b >= 0xF0
//   channel  kChannelBytes bytes each: flags, label set, rest, weight, oddity
//   ops      1 opcode byte (% kOpCount) and its operands, to the end
//
// An "oddity" byte below kOdd changes nothing; kOdd + k makes the k-th kind
// of invalid field (see decode_channels / decode_config), so that mutations
// reach the validation errors without making most inputs invalid.
#pragma once

#include <cstdint>

namespace fuzz::calls {

enum : std::uint8_t {
  kFlagConfig = 1u << 0,
  kFlagAllocShift = 1,  // 2 bits: AllocMode
  kFlagLog = 1u << 3,
  kFlagBudget = 1u << 4,
};
enum AllocMode : std::uint8_t {
  kAllocLibc = 0,
  kAllocCounting = 1,
  kAllocFails = 2,
  kAllocMisaligns = 3
};

constexpr unsigned kConfigBytes = 27;
constexpr unsigned kChannelBytes = 5;
constexpr std::uint8_t kOdd = 236;        // channel oddity bytes >= kOdd: an invalid field
constexpr std::uint8_t kConfigOdd = 232;  // config oddity bytes >= kConfigOdd: the same

// Channel byte 0 (flags).
enum : std::uint8_t {
  kChPerception = 1u << 0,
  kChSegmentRole = 1u << 1,
  kChNominal = 1u << 2,
  kChSnap = 1u << 3,
  kChLabelNames = 1u << 4,
  kChWeightShift = 5,  // 3 bits: weight table
};
// Channel byte 1: label count 1 + b % 6 and label set (b / 6) % 6 below 240;
// b >= 240: (b - 240) * 16 + 7 labels (set 0).
inline std::uint8_t label_byte(unsigned count_1_to_6, unsigned set_0_to_5) {
  return static_cast<std::uint8_t>((count_1_to_6 - 1) + 6 * set_0_to_5);
}
// Label sets: 0: 0, 1, 2, ...  1: 0, -1, 1, -2, 2, ...  2: 0, 0.5, 1, ...
// 3: 100, -1, 0, 1, -2, 2 (bearing-like)  4: 0, 1e300, -1e300, 1e-300, ...
// 5: 0, DBL_MAX, -DBL_MAX, ...

enum Op : std::uint8_t {
  kOpPush = 0,    // channel byte (b % (n + 1); n means an undeclared one; 255: UINT32_MAX),
                  // value spec
  kOpStep,        // time spec, decision spec
  kOpBurst,       // ticks - 1, pattern seed: a scripted expert, pushes and steps
  kOpSetMode,     // mode byte: b % 2 below 250, else a raw int32 (4 bytes)
  kOpQuery,       // count spec, a value spec per perception channel, decision spec
  kOpPolicy,      // capacity spec, NULL-mask byte, row byte (compared with coil_query)
  kOpItem,        // index spec, means spec
  kOpStats,       // size spec
  kOpChannels,    // which byte, index byte
  kOpFeature,     // which byte, then that helper's operands
  kOpEstimate,    // none
  kOpNullHandle,  // which byte: a call with coil == NULL
  kOpRecreate,    // allocator mode byte: destroy, and create again
  kOpClockReset,  // none: coil_clock_reset (appended: the seeds, written with the numbers
                  // above, keep their meaning)
  kOpCount
};

// Value spec (one byte, maybe 8 more): < 176 label b % count; 176..207 a
// label plus an offset (snaps or is refused); 208..239 special_double;
// 240..255 a raw double from the next 8 bytes.
constexpr std::uint8_t kValueOffset = 176, kValueSpecial = 208, kValueRaw = 240;
// Time spec: < 192 the last time + {0.1, 0.05, 0.2, 1}[b % 4]; 192..207 the
// next double; 208..215 the same time; 216..223 one second back; 224..231
// NaN / inf; 232..239 + 1e6; 240..247 1e300; 248..255 a raw double.
constexpr std::uint8_t kTimeNext = 192, kTimeSame = 208, kTimeBack = 216, kTimeNonFinite = 224,
                       kTimeJump = 232, kTimeHuge = 240, kTimeRaw = 248;
// Decision spec: < 128 NULL; 128..223 a good decision; 224..231 struct_size
// 0; 232..239 struct_size too small; 240..247 actions NULL, capacity 0;
// 248..251 actions NULL, capacity 3; 252..255 capacity one short.
constexpr std::uint8_t kDecisionGood = 128, kDecisionSize0 = 224, kDecisionSmall = 232,
                       kDecisionNoActions = 240, kDecisionNullActions = 248, kDecisionShort = 252;

}  // namespace fuzz::calls
