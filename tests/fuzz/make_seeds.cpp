// Writes the seed corpus of the fuzz targets (tests/fuzz/corpus/<target>/):
//
//   make_seeds <corpus dir>      (cmake --build <fuzz build> --target coil_fuzz_seeds)
//
// Each seed is a short program in the target's byte format (calls_format.hpp
// for fuzz_calls) that reaches one part of the API: the README's Task 1
// demonstration then act mode, the Task 2 channels, a failing and a
// misaligning allocator, a log callback with a budget, each op with good and
// bad operands.  The seeds are committed; rerun this after changing a format
// and commit what it writes (the files are named by what they do).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "calls_format.hpp"

using namespace fuzz::calls;

namespace {

struct Seed {
  std::vector<uint8_t> bytes;
  Seed& b(unsigned v) {
    bytes.push_back(static_cast<uint8_t>(v));
    return *this;
  }
  Seed& op(Op o) { return b(o); }
};

bool write(const std::string& dir, const std::string& name, const Seed& s) {
  std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    std::perror(path.c_str());
    return false;
  }
  bool ok = std::fwrite(s.bytes.data(), 1, s.bytes.size(), f) == s.bytes.size();
  ok = std::fclose(f) == 0 && ok;
  return ok;
}

// Task 1: rotation, motion (actions, -1 0 1 rest 0), bearing (perception,
// -1 0 1 100 rest 100, event role).
void task1_channels(Seed& s) {
  s.b(3 - 2);                                                             // 3 channels
  for (int i = 0; i < 2; ++i) s.b(0).b(label_byte(3, 1)).b(0).b(0).b(0);  // alternating set: 0 -1 1
  s.b(kChPerception).b(label_byte(4, 3)).b(0).b(0).b(0);  // 100 -1 1 -2 ... rest 100
}

// Task 2: rotation, firing (actions); affiliation (nominal), bearing
// (segment role).
void task2_channels(Seed& s) {
  s.b(4 - 2);
  s.b(0).b(label_byte(3, 1)).b(0).b(0).b(0);
  s.b(0).b(label_byte(2, 0)).b(0).b(0).b(0);
  s.b(kChPerception | kChNominal).b(label_byte(3, 0)).b(0).b(0).b(0);
  s.b(kChPerception | kChSegmentRole | kChSnap).b(label_byte(4, 3)).b(0).b(0).b(0);
}

// The config bytes with defaults-like choices.
void config_bytes(Seed& s, uint8_t odd = 0) {
  // stm t_a t_p mtm mtm_min mi kappa seg span a_sec fallback no_match seed
  s.b(24).b(0).b(0).b(191).b(9).b(2).b(2).b(0).b(3).b(3).b(1).b(0).b(7);
  // ltm timeline pairs subevents smoothing measure conflict log skip proto min_sub
  s.b(63).b(127).b(31).b(127).b(0).b(1).b(2).b(0).b(1).b(0).b(2);
  // relevance_alpha (0.3) max_relevant_channels (6), then the oddity byte
  s.b(0).b(5);
  s.b(odd);
}

// A demonstration burst, act mode, a query of every bearing, the policy.
void learn_and_act(Seed& s, unsigned bursts) {
  for (unsigned i = 0; i < bursts; ++i) s.op(kOpBurst).b(255).b(i * 37 + 5);
  s.op(kOpItem).b(0).b(100);
  s.op(kOpStats).b(0);
  s.op(kOpSetMode).b(1);
  for (unsigned v = 0; v < 4; ++v) s.op(kOpQuery).b(0).b(v).b(0).b(200);
  s.op(kOpPolicy).b(0).b(0).b(1);
  s.op(kOpBurst).b(40).b(3);
  s.op(kOpStep).b(0).b(200);
  s.op(kOpSetMode).b(0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr,
                 "usage: %s <corpus dir>  (writes <dir>/fuzz_calls/*, <dir>/fuzz_setup/*)\n",
                 argv[0]);
    return 2;
  }
  std::string calls = std::string(argv[1]) + "/fuzz_calls";
  std::string setup = std::string(argv[1]) + "/fuzz_setup";
  std::error_code error;
  std::filesystem::create_directories(calls, error);
  std::filesystem::create_directories(setup, error);
  bool ok = true;

  {  // The README's Task 1, default config.
    Seed s;
    s.b(0);
    task1_channels(s);
    learn_and_act(s, 3);
    ok &= write(calls, "task1-default-config", s);
  }
  {  // Task 1 with a config, the counting allocator and a log.
    Seed s;
    s.b(kFlagConfig | (kAllocCounting << kFlagAllocShift) | kFlagLog);
    config_bytes(s);
    task1_channels(s);
    learn_and_act(s, 4);
    s.op(kOpItem).b(1).b(100).op(kOpItem).b(200).b(100).op(kOpItem).b(0).b(200);
    ok &= write(calls, "task1-config-counting-allocator-log", s);
  }
  {  // Task 2, nominal and segment-role perception, random no-match policy.
    Seed s;
    s.b(kFlagConfig);
    config_bytes(s);
    s.bytes[1 + 11] = 2;  // no_match_policy RANDOM
    task2_channels(s);
    learn_and_act(s, 4);
    ok &= write(calls, "task2-random-no-match", s);
  }
  for (unsigned proto = 1; proto <= 2; ++proto) {  // COIL_PROTOTYPE_CENTROID, _MAJORITY
    Seed s;
    s.b(kFlagConfig);
    config_bytes(s);
    s.bytes[1 + 22] = static_cast<uint8_t>(proto);  // item_prototype
    s.bytes[1 + 24] = 1;                            // relevance_alpha 1: every channel
    task2_channels(s);
    learn_and_act(s, 4);
    ok &= write(calls, proto == 1 ? "task2-prototype-centroid" : "task2-prototype-majority", s);
  }
  {  // Task 2 handing back (handback_below 0.5): act-mode steps that learn.
    Seed s;
    s.b(kFlagConfig);
    config_bytes(s);
    s.bytes[1 + 10] = static_cast<uint8_t>(1 | (5 << 2));  // fallback on, handback_below 0.5
    task2_channels(s);
    learn_and_act(s, 2);
    s.op(kOpSetMode).b(1);
    s.op(kOpBurst).b(255).b(91).op(kOpClockReset).op(kOpBurst).b(120).b(92);
    s.op(kOpStats).b(0);
    s.op(kOpPolicy).b(0).b(0).b(1);
    ok &= write(calls, "task2-handback", s);
  }
  {  // A failing allocator, then re-created with a working one.
    Seed s;
    s.b(kAllocFails << kFlagAllocShift);
    task1_channels(s);
    s.op(kOpRecreate).b(kAllocCounting);
    s.op(kOpBurst).b(100).b(9);
    s.op(kOpRecreate).b(kAllocMisaligns);
    s.op(kOpRecreate).b(kAllocCounting);
    s.op(kOpStats).b(0);
    ok &= write(calls, "allocator-fails-then-works", s);
  }
  {  // A budget one byte short of the estimate.
    Seed s;
    s.b(kFlagConfig | kFlagBudget | (kAllocCounting << kFlagAllocShift));
    s.b(1);
    config_bytes(s);
    task1_channels(s);
    ok &= write(calls, "budget-one-short", s);
  }
  {  // Pushes: labels, off-label values, NaN, infinities, undeclared channels.
    Seed s;
    s.b(0);
    task2_channels(s);  // channel 3 snaps
    for (unsigned ch = 0; ch < 5; ++ch)
      for (unsigned v : {0u, 1u, 2u, 180u, 190u, 208u + 16, 208u + 18, 208u + 10})
        s.op(kOpPush).b(ch).b(v);
    s.op(kOpPush).b(255).b(0);
    s.op(kOpPush).b(0).b(kValueRaw).b(1).b(2).b(3).b(4).b(5).b(6).b(0xF8).b(0x7F);
    s.op(kOpStep).b(0).b(0);
    ok &= write(calls, "push-values", s);
  }
  {  // Steps: odd timestamps and decisions, in both modes.
    Seed s;
    s.b(0);
    task1_channels(s);
    for (unsigned mode = 0; mode < 2; ++mode) {
      s.op(kOpSetMode).b(mode);
      for (unsigned t : {0u, 1u, unsigned(kTimeNext), unsigned(kTimeSame), unsigned(kTimeBack),
                         unsigned(kTimeNonFinite), kTimeNonFinite + 1u, kTimeNonFinite + 2u,
                         unsigned(kTimeJump), unsigned(kTimeHuge), 3u})
        for (unsigned d : {0u, 200u, unsigned(kDecisionSize0), unsigned(kDecisionSmall),
                           unsigned(kDecisionNoActions), unsigned(kDecisionNullActions),
                           unsigned(kDecisionShort)})
          s.op(kOpStep).b(t).b(d);
    }
    s.op(kOpSetMode).b(250).b(7).b(0).b(0).b(0);
    ok &= write(calls, "step-timestamps-decisions", s);
  }
  {  // Queries with wrong counts and values, the policy with small tables.
    Seed s;
    s.b(kFlagConfig);
    config_bytes(s);
    task2_channels(s);
    s.op(kOpBurst).b(255).b(77).op(kOpBurst).b(255).b(78);
    for (unsigned c : {0u, 210u, 230u, 245u, 255u}) s.op(kOpQuery).b(c).b(0).b(1).b(2).b(200);
    s.op(kOpQuery).b(0).b(208 + 16).b(180).b(0).b(200);
    s.op(kOpQuery).b(0).b(0).b(0).b(0).b(kDecisionShort);
    for (unsigned cap : {0u, 100u, 150u, 200u, 250u, 255u})
      for (unsigned mask : {0u, 0x55u, 0xFFu}) s.op(kOpPolicy).b(cap).b(mask).b(cap + mask);
    ok &= write(calls, "query-policy", s);
  }
  {  // Introspection: channels, items, stats, estimate, NULL instances.
    Seed s;
    s.b(0);
    task2_channels(s);
    for (unsigned w = 0; w < 64; ++w) s.op(kOpChannels).b(w).b((w * 41) % 256);
    s.op(kOpBurst).b(255).b(11);
    for (unsigned i : {0u, 1u, 200u, 230u, 245u})
      for (unsigned m : {0u, 100u, 101u, 200u, 230u}) s.op(kOpItem).b(i).b(m);
    for (unsigned st : {0u, 190u, 220u, 240u}) s.op(kOpStats).b(st);
    s.op(kOpEstimate);
    for (unsigned k = 0; k < 17; ++k) s.op(kOpNullHandle).b(k);
    ok &= write(calls, "introspection-null-handles", s);
  }
  {  // The clock restarted: mid-event, after a huge timestamp, in act mode;
     // label names read back; the NULL-instance calls of 1.0.
    Seed s;
    s.b(0);
    s.b(3 - 2);
    s.b(kChLabelNames).b(label_byte(3, 1)).b(0).b(0).b(0);
    s.b(0).b(label_byte(3, 1)).b(0).b(0).b(0);
    s.b(kChPerception | kChLabelNames).b(label_byte(4, 3)).b(0).b(0).b(0);
    s.op(kOpBurst).b(255).b(21);
    s.op(kOpClockReset);
    s.op(kOpStep).b(kTimeHuge).b(0);
    s.op(kOpClockReset);
    s.op(kOpBurst).b(255).b(22);
    s.op(kOpSetMode).b(1);
    s.op(kOpStep).b(0).b(200);
    s.op(kOpClockReset);
    s.op(kOpStep).b(kTimeBack).b(200);
    for (unsigned w : {6u, 6u + 8u, 6u + 16u, 13u, 20u, 27u}) s.op(kOpChannels).b(w).b(w % 3);
    for (unsigned k = 17; k < 20; ++k) s.op(kOpNullHandle).b(k);
    ok &= write(calls, "clock-reset-label-names", s);
  }
  {  // The feature helpers: good, NULL outputs, NaN, inf, out-of-range.
    Seed s;
    s.b(0);
    task1_channels(s);
    for (unsigned which = 0; which < 4; ++which)
      for (unsigned variant = 0; variant < 6; ++variant) {
        s.op(kOpFeature).b(which | (variant == 5 ? 0xF0 : 0));
        if (which == 3) s.b(variant * 0x13 + 2);  // bearing shape: targets, NULLs, sizes
        for (unsigned k = 0; k < 9; ++k)
          s.b(variant == 0   ? 64 + 8 * k
              : variant == 1 ? 128 + 16 + k % 4
                             : (variant * 29 + k * 7) % 128);
      }
    ok &= write(calls, "feature-helpers", s);
  }
  {  // Odd channel sets: one channel, no perception, bad names and labels.
    for (unsigned odd = 0; odd < 256u - kOdd; ++odd) {
      Seed s;
      s.b(0);
      s.b(2 - 2);
      s.b(0).b(label_byte(3, 1)).b(0).b(0).b(kOdd + odd);
      s.b(kChPerception).b(label_byte(4, 3)).b(0).b(0).b(kOdd + odd);
      s.op(kOpNullHandle).b(16);
      ok &= write(calls, "channels-odd-" + std::to_string(odd), s);
    }
    Seed none;
    none.b(0).b(0xF0);
    ok &= write(calls, "channels-none", none);
    Seed huge;  // extreme labels, nominal and ordinal
    huge.b(0).b(4 - 2);
    huge.b(0).b(label_byte(6, 5)).b(1).b(0).b(0);
    huge.b(kChNominal).b(label_byte(5, 4)).b(0).b(0).b(0);
    huge.b(kChPerception).b(label_byte(6, 5)).b(2).b(0).b(0);
    huge.b(kChPerception | kChNominal).b(label_byte(6, 4)).b(0).b(0).b(0);
    learn_and_act(huge, 3);
    ok &= write(calls, "labels-extreme", huge);
  }
  {  // Odd configs.
    for (unsigned odd = 0; odd < 256u - kConfigOdd; ++odd) {
      Seed s;
      s.b(kFlagConfig);
      config_bytes(s, static_cast<uint8_t>(kConfigOdd + odd));
      task1_channels(s);
      s.op(kOpBurst).b(20).b(1);
      ok &= write(calls, "config-odd-" + std::to_string(odd), s);
    }
  }

  // fuzz_setup: a few shapes (its format is the order of reads in
  // fuzz_setup.cpp; an empty input is the defaults).
  {
    Seed s;
    ok &= write(setup, "empty", s);
    Seed t1;  // Task-1-like: 3 channels, counting allocator
    t1.b(10).b(10).b(0).b(0).b(1);
    for (unsigned i = 0; i < 3; ++i) t1.b(i == 2 ? 1 : 0).b(0).b(2).b(0).b(1).b(0).b(0);
    t1.b(0);
    ok &= write(setup, "three-channels", t1);
    Seed raw;  // raw labels and names, a wide stride
    raw.b(250).b(250).b(0x05).b(3).b(3).b(200).b(13).b(201).b(6).b(0).b(0);
    for (unsigned i = 0; i < 2; ++i) {
      raw.b(i).b(205).b('a').b('b').b(0xC3).b(0xA9).b('c').b(3).b(230);
      for (unsigned k = 0; k < 4; ++k) raw.b(128 + k * 5);
      raw.b(241).b(200).b(0);
    }
    raw.b(220);
    ok &= write(setup, "raw-labels-wide-stride", raw);
    Seed big;  // capacities at their limits
    big.b(0).b(0).b(0).b(4).b(3).b(192).b(13).b(192).b(16).b(209);
    big.b(0);
    ok &= write(setup, "big-capacities", big);
  }
  if (!ok) return 1;
  std::printf("make_seeds: wrote %s and %s\n", calls.c_str(), setup.c_str());
  return 0;
}
