// Tick costs through the public API: an idle tick with six channels, a tick
// that closes an A-event with a full STM (25), allocator calls per tick after
// warm-up, and the default memory per instance.  Every figure is reported
// next to a baseline measured in the same run (a call to coil_version()
// through the same library), since these machines are shared and noisy.
//
//   build/bench/bench_tick --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "coil/coil.h"

namespace {

struct CountingAllocator {
  std::uint64_t calls = 0;
  static void* alloc(void* user, size_t size, size_t align) {
    ++static_cast<CountingAllocator*>(user)->calls;
    return std::aligned_alloc(align, (size + align - 1) / align * align);
  }
  static void release(void*, void* p, size_t, size_t) { std::free(p); }
};

const double kTri[] = {-1, 0, 1};
const double kBearing[] = {-1, 0, 1, 100};
const double kAffiliation[] = {0, 1, 2};

// Six channels: rotation, motion, firing (actions); bearing, affiliation,
// distance band (perceptions).
coil_t* six_channel_instance(CountingAllocator* counter) {
  coil_channel_def ch[6];
  for (auto& c : ch) coil_channel_def_init(&c, sizeof c);
  const char* names[6] = {"rotation", "motion", "firing", "bearing", "affiliation", "band"};
  for (int i = 0; i < 6; ++i) ch[i].name = names[i];
  ch[0].labels = kTri, ch[0].label_count = 3;
  ch[1].labels = kTri, ch[1].label_count = 3;
  ch[2].labels = kTri + 1, ch[2].label_count = 2;
  ch[3].kind = COIL_KIND_PERCEPTION, ch[3].labels = kBearing, ch[3].label_count = 4,
  ch[3].rest = 100, ch[3].role = COIL_ROLE_SEGMENT, ch[3].scale = COIL_SCALE_NOMINAL;
  ch[4].kind = COIL_KIND_PERCEPTION, ch[4].labels = kAffiliation, ch[4].label_count = 3,
  ch[4].scale = COIL_SCALE_NOMINAL;
  ch[5].kind = COIL_KIND_PERCEPTION, ch[5].labels = kTri, ch[5].label_count = 3, ch[5].rest = 0;
  coil_config cfg;
  coil_config_init(&cfg, sizeof cfg);
  cfg.allocator.alloc = CountingAllocator::alloc;
  cfg.allocator.free = CountingAllocator::release;
  cfg.allocator.user = counter;
  coil_t* h = nullptr;
  if (coil_create(&cfg, ch, 6, &h) != COIL_OK) {
    std::fprintf(stderr, "coil_create: %s\n", coil_last_error(nullptr));
    std::abort();
  }
  return h;
}

// One scripted search-and-collect episode (rotation, motion, firing,
// bearing, affiliation, band, ticks), repeated with variations.
struct Phase {
  double rot, mot, fire, bearing, aff, band;
  int ticks;
};
const Phase kEpisode[] = {
    {1, 0, 0, 100, 0, 0, 6}, {1, 0, 0, 1, 2, 1, 3},   {0, 1, 0, 0, 2, 1, 5},
    {0, 0, 1, 0, 2, 1, 2},   {0, 0, 0, 100, 0, 0, 2}, {-1, 0, 0, 100, 0, 0, 5},
    {-1, 0, 0, -1, 1, 1, 3}, {0, 1, 0, 0, 1, -1, 4},  {0, 0, 0, 100, 0, 0, 2},
};

double g_t = 0.0;

void push_phase(coil_t* h, const Phase& p) {
  coil_push_sensor(h, 0, p.rot);
  coil_push_sensor(h, 1, p.mot);
  coil_push_sensor(h, 2, p.fire);
  coil_push_sensor(h, 3, p.bearing);
  coil_push_sensor(h, 4, p.aff);
  coil_push_sensor(h, 5, p.band);
}

void play(coil_t* h, int episodes) {
  for (int e = 0; e < episodes; ++e)
    for (const Phase& p : kEpisode) {
      push_phase(h, p);
      for (int k = 0; k < p.ticks + (e % 3); ++k) {
        coil_step(h, g_t, nullptr);
        g_t += 0.1;
      }
    }
}

void BM_Baseline_CoilVersion(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(coil_version());
}
BENCHMARK(BM_Baseline_CoilVersion);

// A tick with no boundary: nothing changed since the last one.
void BM_IdleTick_SixChannels(benchmark::State& state) {
  CountingAllocator counter;
  coil_t* h = six_channel_instance(&counter);
  play(h, 30);  // warm-up: STM, MTM and LTM filled
  push_phase(h, Phase{0, 0, 0, 100, 0, 0, 1});
  coil_step(h, g_t, nullptr), g_t += 0.1;
  std::uint64_t before = counter.calls;
  for (auto _ : state) {
    coil_step(h, g_t, nullptr);
    g_t += 0.1;
  }
  state.counters["allocator_calls"] = static_cast<double>(counter.calls - before);
  coil_destroy(h);
}
BENCHMARK(BM_IdleTick_SixChannels);

// Ticks that close an A-event, with STM full (25 AP-events) and MTM warm.
// Each closing tick is timed on its own; p50/p99 are reported as counters
// (microseconds), the iteration time is the mean.
void BM_ClosingTick_Stm25(benchmark::State& state) {
  CountingAllocator counter;
  coil_t* h = six_channel_instance(&counter);
  play(h, 40);
  coil_stats st{};
  st.struct_size = sizeof st;
  coil_stats_get(h, &st);
  std::vector<double> us;
  std::uint64_t before = counter.calls;
  std::size_t phase = 0;
  for (auto _ : state) {
    // Act for a few ticks (unmeasured), then the tick that returns to rest.
    state.PauseTiming();
    const Phase& p = kEpisode[phase % 4];
    push_phase(h, p);
    for (int k = 0; k < 3; ++k) coil_step(h, g_t, nullptr), g_t += 0.1;
    push_phase(h, Phase{0, 0, 0, p.bearing, p.aff, p.band, 1});
    state.ResumeTiming();
    auto t0 = std::chrono::steady_clock::now();
    coil_step(h, g_t, nullptr);
    auto t1 = std::chrono::steady_clock::now();
    g_t += 0.1;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    ++phase;
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["p50_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  }
  coil_stats_get(h, &st);
  state.counters["stm_full"] = st.ap_events >= 25 ? 1 : 0;
  state.counters["allocator_calls"] = static_cast<double>(counter.calls - before);
  coil_destroy(h);
}
BENCHMARK(BM_ClosingTick_Stm25)->Iterations(2000);

// Default memory per instance, Task 1 and the six-channel set.
void BM_DefaultMemory(benchmark::State& state) {
  CountingAllocator counter;
  coil_t* h = six_channel_instance(&counter);
  coil_stats st{};
  st.struct_size = sizeof st;
  for (auto _ : state) benchmark::DoNotOptimize(coil_stats_get(h, &st));
  state.counters["instance_KiB"] = static_cast<double>(st.arena_bytes) / 1024.0;
  coil_destroy(h);
}
BENCHMARK(BM_DefaultMemory);

}  // namespace

BENCHMARK_MAIN();
