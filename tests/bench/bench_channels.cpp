// Tick costs against the number of perception channels (issue 7: the
// learner on a real bot's perception), through the public API, defaults.
//
// Channels: one action, rotation {-1, 0, 1}; perception channel 0 "target"
// {0 none, 1 left, 2 right} (nominal), and binary channels p1.. {0, 1}
// (ordinal), all in the event role; 2, 8, 16, 32 and 63 perception
// channels (63 + 1 is the most an instance takes).
//
//   BM_ClosingTick/n          a typical A-event: the expert turns toward the
//                             target for four ticks while four perception
//                             channels change (the target and three binary
//                             channels; with two perception channels, both),
//                             the rest hold; the tick that returns to rest is
//                             timed.  Warm: STM full (25), MTM and LTM filled
//                             by a minute of the same demonstration.
//   BM_ClosingTick_AllChange/n the worst case: every perception channel
//                             changes on every tick (the acting ticks and the
//                             closing one), warm-up likewise.
//   BM_Memory/n               coil_memory_estimate, nothing stepped.
//   BM_IdleTick/n             a tick on which nothing changed, after the
//                             typical warm-up (percentiles in wall time only;
//                             candidates_per_tick is the total, and must be 0).
//
// Each timed tick is measured on its own: p50_us/p99_us (wall) and
// p50_cpu_us/p99_cpu_us (the thread's CPU time, which other processes on a
// shared machine do not inflate) are counters; the iteration time is the
// mean.  instance_KiB is coil_memory_estimate for the size;
// candidates_per_tick and mi_runs_per_tick say how much learning the timed
// ticks did (a fast closing tick that learns nothing is no result).  All
// sizes run in one process so ratios between them can be quoted;
// BM_Baseline_CoilVersion is a call through the same library.
//
//   build/tests/bench/bench_channels --benchmark_repetitions=3
//   build/tests/bench/bench_channels --benchmark_filter='/(2|8|16)/'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "coil/coil.h"

namespace {

const double kTri[] = {-1, 0, 1};
const double kTarget[] = {0, 1, 2};  // none, left, right
const double kBinary[] = {0, 1};

std::uint64_t splitmix64(std::uint64_t* s) {
  std::uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint32_t uniform(std::uint64_t* s, std::uint32_t lo, std::uint32_t hi) {
  return lo + static_cast<std::uint32_t>(splitmix64(s) % (hi - lo + 1));
}

double thread_cpu_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e6 + double(ts.tv_nsec) / 1e3;
}

void percentiles(benchmark::State& state, std::vector<double>& v, const char* p50,
                 const char* p99) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return;
  state.counters[p50] = v[v.size() / 2];
  state.counters[p99] = v[std::min(v.size() - 1, v.size() * 99 / 100)];
}

// An instance with `perceptions` perception channels and its world: the
// label index of every channel (0: the action), pushed on change only.
struct Bot {
  std::uint32_t perceptions = 0, channels = 0;
  std::vector<coil_channel_def> ch;
  std::vector<std::string> names;
  std::vector<std::uint32_t> value;
  coil_t* h = nullptr;
  double t = 0.0;
  std::uint64_t rng = 0x1234;
  std::uint64_t bytes = 0;

  explicit Bot(std::uint32_t n) : perceptions(n), channels(n + 1), ch(n + 1), value(n + 1, 0) {
    names.reserve(channels);
    for (std::uint32_t c = 0; c < channels; ++c)
      names.push_back(c == 0 ? "rotation" : c == 1 ? "target" : "p" + std::to_string(c - 1));
    for (std::uint32_t c = 0; c < channels; ++c) {
      coil_channel_def& d = ch[c];
      coil_channel_def_init(&d, sizeof d);
      d.name = names[c].c_str();
      if (c == 0) {
        d.labels = kTri, d.label_count = 3;
        value[c] = 1;  // rest: 0
      } else {
        d.kind = COIL_KIND_PERCEPTION;
        d.labels = c == 1 ? kTarget : kBinary;
        d.label_count = c == 1 ? 3 : 2;
        if (c == 1) d.scale = COIL_SCALE_NOMINAL;
      }
    }
    if (coil_memory_estimate(nullptr, ch.data(), channels, &bytes) != COIL_OK ||
        coil_create(nullptr, ch.data(), channels, &h) != COIL_OK) {
      std::fprintf(stderr, "coil_create: %s\n", coil_error_get(nullptr));
      std::abort();
    }
  }
  ~Bot() { coil_destroy(h); }
  Bot(const Bot&) = delete;
  Bot& operator=(const Bot&) = delete;

  void set(std::uint32_t c, std::uint32_t v) {
    if (value[c] == v) return;
    value[c] = v;
    coil_channel_push(h, c, ch[c].labels[v]);
  }
  void flip(std::uint32_t c) { set(c, value[c] ^ 1u); }
  void step() {
    if (coil_step(h, t, nullptr) != COIL_OK) {
      std::fprintf(stderr, "coil_step: %s\n", coil_error_get(h));
      std::abort();
    }
    t += 0.1;
  }
  // The perception channels that change in a typical A-event: the target
  // and up to three binary channels.
  std::uint32_t busy() const { return std::min<std::uint32_t>(3, perceptions - 1); }

  // A typical A-event: the target appears on a side, the expert turns
  // toward it for four ticks while the busy channels change one by one;
  // the tick that returns to rest is left to the caller.  Now and then one
  // of the quiet channels flips between A-events.
  void typical_a_event() {
    const std::uint32_t side = uniform(&rng, 1, 2);
    set(1, side);
    set(0, side == 1 ? 0u : 2u);
    step();
    for (std::uint32_t b = 0; b < 3; ++b) {
      if (b < busy()) flip(2 + b);
      step();
    }
  }
  void typical_rest(std::uint32_t ticks) {
    set(1, 0);
    for (std::uint32_t k = 0; k < ticks; ++k) {
      if (k == 1 && channels > 5 && uniform(&rng, 0, 3) == 0) flip(uniform(&rng, 5, channels - 1));
      step();
    }
  }
  // Every perception channel changes: the target cycles left, right, none
  // (never staying none on an acting tick), every binary channel flips.
  void all_change(bool acting) {
    set(1, (value[1] + 1) % 3);
    if (acting && value[1] == 0) set(1, 1);
    for (std::uint32_t c = 2; c < channels; ++c) flip(c);
  }
  // Four acting ticks on which every perception channel changes; the
  // expert turns one way for the whole A-event (a one-tick action would be
  // shorter than min_a_subevent_seconds and make no candidate), the other
  // way the next time.
  void all_change_a_event() {
    turn_ = turn_ == 0 ? 2u : 0u;
    for (int k = 0; k < 4; ++k) {
      all_change(true);
      set(0, turn_);
      step();
    }
  }
  std::uint32_t turn_ = 0;

  coil_stats stats() const {
    coil_stats st{};
    st.struct_size = sizeof st;
    coil_stats_get(h, &st);
    return st;
  }
};

void warm_typical(Bot& b) {
  for (int e = 0; e < 60; ++e) {  // about a minute of demonstration
    b.typical_a_event();
    b.set(0, 1);
    b.typical_rest(2 + e % 5);
  }
}

void warm_all_change(Bot& b) {
  for (int e = 0; e < 60; ++e) {
    b.all_change_a_event();
    b.all_change(false);
    b.set(0, 1);
    b.step();
    b.all_change(false);
    b.step();
  }
}

// Times `timed` (one tick) after `setup` (unmeasured ticks) per iteration.
template <class Setup, class Timed>
void timed_ticks(benchmark::State& state, Bot& b, Setup setup, Timed timed) {
  std::vector<double> us, cpu;
  us.reserve(state.max_iterations);
  cpu.reserve(state.max_iterations);
  const coil_stats before = b.stats();
  for (auto _ : state) {
    state.PauseTiming();
    setup();
    state.ResumeTiming();
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    timed();
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_us();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    cpu.push_back(c1 - c0);
  }
  const coil_stats after = b.stats();
  percentiles(state, us, "p50_us", "p99_us");
  percentiles(state, cpu, "p50_cpu_us", "p99_cpu_us");
  const double n = static_cast<double>(us.size());
  state.counters["instance_KiB"] = static_cast<double>(b.bytes) / 1024.0;
  state.counters["stm_full"] = after.ap_events >= 25 ? 1 : 0;
  state.counters["candidates_per_tick"] =
      static_cast<double>(after.candidates - before.candidates) / n;
  state.counters["mi_runs_per_tick"] = static_cast<double>(after.mi_runs - before.mi_runs) / n;
  state.counters["items_made"] = static_cast<double>(after.items);
}

void BM_Baseline_CoilVersion(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(coil_version_get());
}
BENCHMARK(BM_Baseline_CoilVersion);

void BM_ClosingTick(benchmark::State& state) {
  Bot b(static_cast<std::uint32_t>(state.range(0)));
  warm_typical(b);
  std::uint32_t k = 0;
  timed_ticks(
      state, b,
      [&] {
        b.typical_rest(1 + k++ % 3);
        b.typical_a_event();
        b.set(0, 1);  // the closing tick: rotation back to rest
      },
      [&] { b.step(); });
}
BENCHMARK(BM_ClosingTick)->Arg(2)->Arg(8)->Arg(16)->Arg(32)->Arg(63)->Iterations(300);

void BM_ClosingTick_AllChange(benchmark::State& state) {
  Bot b(static_cast<std::uint32_t>(state.range(0)));
  warm_all_change(b);
  timed_ticks(
      state, b,
      [&] {
        b.all_change(false);
        b.step();
        b.all_change_a_event();
        b.all_change(false);  // the closing tick changes every perception too
        b.set(0, 1);
      },
      [&] { b.step(); });
}
BENCHMARK(BM_ClosingTick_AllChange)->Arg(2)->Arg(8)->Arg(16)->Arg(32)->Arg(63)->Iterations(300);

// The mean is the plain loop's; the percentiles come from as many ticks
// again, each timed on its own (wall time only: an idle tick is shorter
// than the resolution of the thread's CPU clock).
void BM_IdleTick(benchmark::State& state) {
  Bot b(static_cast<std::uint32_t>(state.range(0)));
  warm_typical(b);
  b.set(0, 1);
  b.step();  // closes the last A-event
  b.step();
  const coil_stats before = b.stats();
  for (auto _ : state) b.step();
  std::vector<double> us;
  us.reserve(state.max_iterations);
  for (benchmark::IterationCount i = 0; i < state.max_iterations; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    b.step();
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  const coil_stats after = b.stats();
  percentiles(state, us, "p50_us", "p99_us");
  state.counters["instance_KiB"] = static_cast<double>(b.bytes) / 1024.0;
  state.counters["candidates_per_tick"] = static_cast<double>(after.candidates - before.candidates);
}
BENCHMARK(BM_IdleTick)->Arg(2)->Arg(8)->Arg(16)->Arg(32)->Arg(63)->Iterations(20000);

// coil_memory_estimate at each size (the instance's one allocation), with
// nothing stepped: instance_KiB, and the bytes per perception channel
// beyond the first.
void BM_Memory(benchmark::State& state) {
  const std::uint32_t n = static_cast<std::uint32_t>(state.range(0));
  Bot b(n), one(1);
  coil_stats st = b.stats();
  for (auto _ : state) benchmark::DoNotOptimize(coil_stats_get(b.h, &st));
  state.counters["instance_KiB"] = static_cast<double>(b.bytes) / 1024.0;
  state.counters["arena_KiB"] = static_cast<double>(st.arena_bytes) / 1024.0;
  state.counters["bytes_per_extra_channel"] =
      n > 1 ? static_cast<double>(b.bytes - one.bytes) / double(n - 1) : 0.0;
}
BENCHMARK(BM_Memory)->Arg(2)->Arg(8)->Arg(16)->Arg(32)->Arg(63);

}  // namespace

BENCHMARK_MAIN();
