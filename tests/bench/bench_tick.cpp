// Tick costs through the public API: an idle tick with six channels, a tick
// that closes an A-event with a full STM (25), allocator calls per tick after
// warm-up, and the default memory per instance.  Every figure is reported
// next to a baseline measured in the same run (a call to coil_version_get()
// through the same library), since these machines are shared and noisy.
//
// The closing tick is also measured with the paper's measure (bits,
// kappa 10, threshold 0.1, three segments per subevent, no minimum
// A-subevent: the former defaults), and with the Task 1 channels
// (defaults), and each again with the episodic memory in place of STM
// (COIL_EXPERIMENTAL_RECURRENCE = COIL_RECURRENCE_EPISODIC, "_Episodic")
// and with the SVII-A tree deciding the states no item matches
// (no_match_policy = COIL_NO_MATCH_TREE, "_Tree": it is refitted at the
// first decision after a closing tick, so a closing tick costs the same):
// compare each with its twin of the same run.  BM_FirstQuery* time that
// first decision, after a closing A-event and a switch to act mode: where
// no item matches, with the tree it pays the refit, its twin without the
// tree does not; where an item matches, neither does.  Its
// percentiles come in wall time (p50_us, p99_us) and in the thread's CPU
// time (p50_cpu_us, p99_cpu_us), which another process on the machine
// does not inflate.
//
//   build/bench/bench_tick --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "coil/coil.h"
#include "coil/coil_experimental.h"  // kappa for the bits settings, the recurrence knob

namespace {

// Which learner a benchmark runs: COIL's items alone (no_match_policy
// none, the paper's), the same with the episodic memory, or with the SVII-A
// tree for the states no item matches (the defaults since session 12).
enum class Learner { coil, episodic, tree };

void apply(coil_config* cfg, Learner l) {
  if (l == Learner::episodic)
    coil_config_set_experimental(cfg, COIL_EXPERIMENTAL_RECURRENCE, COIL_RECURRENCE_EPISODIC);
  cfg->no_match_policy = l == Learner::tree ? COIL_NO_MATCH_TREE : COIL_NO_MATCH_NONE;
}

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

// The paper's measure and the former defaults (see the header comment).
void bits_settings(coil_config* cfg) {
  cfg->mi_measure = COIL_MI_BITS;
  coil_config_set_experimental(cfg, COIL_EXPERIMENTAL_KAPPA, 10.0);
  cfg->mi_threshold = 0.1;
  cfg->max_segments_per_subevent = 3;
  cfg->min_a_subevent_seconds = 0.0;
  cfg->conflict_rule = COIL_CONFLICT_HIGHEST_MI;
}

// Six channels: rotation, motion, firing (actions); bearing, affiliation,
// distance band (perceptions).
coil_t* six_channel_instance(CountingAllocator* counter, bool bits = false,
                             Learner learner = Learner::coil) {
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
  if (bits) bits_settings(&cfg);
  apply(&cfg, learner);
  coil_t* h = nullptr;
  if (coil_create(&cfg, ch, 6, &h) != COIL_OK) {
    std::fprintf(stderr, "coil_create: %s\n", coil_error_get(nullptr));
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
  coil_channel_push(h, 0, p.rot);
  coil_channel_push(h, 1, p.mot);
  coil_channel_push(h, 2, p.fire);
  coil_channel_push(h, 3, p.bearing);
  coil_channel_push(h, 4, p.aff);
  coil_channel_push(h, 5, p.band);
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
  for (auto _ : state) benchmark::DoNotOptimize(coil_version_get());
}
BENCHMARK(BM_Baseline_CoilVersion);

// A tick with no boundary: nothing changed since the last one.
void idle_ticks(benchmark::State& state, Learner learner) {
  CountingAllocator counter;
  coil_t* h = six_channel_instance(&counter, false, learner);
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
void BM_IdleTick_SixChannels(benchmark::State& state) { idle_ticks(state, Learner::coil); }
BENCHMARK(BM_IdleTick_SixChannels);
void BM_IdleTick_SixChannels_Episodic(benchmark::State& state) {
  idle_ticks(state, Learner::episodic);
}
BENCHMARK(BM_IdleTick_SixChannels_Episodic);
void BM_IdleTick_SixChannels_Tree(benchmark::State& state) { idle_ticks(state, Learner::tree); }
BENCHMARK(BM_IdleTick_SixChannels_Tree);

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

// Ticks that close an A-event, with STM full (25 AP-events) and MTM warm.
// Each closing tick is timed on its own; p50/p99 are reported as counters
// (microseconds), the iteration time is the mean.  `act` pushes the values
// of the few (unmeasured) acting ticks before it, `rest` those of the tick
// that returns to rest, for the closing tick number `k`.
template <class Act, class Rest>
void closing_ticks(benchmark::State& state, coil_t* h, CountingAllocator& counter, Act act,
                   Rest rest) {
  coil_stats st{};
  st.struct_size = sizeof st;
  std::vector<double> us, cpu;
  std::uint64_t before = counter.calls;
  std::size_t phase = 0;
  for (auto _ : state) {
    // Act for a few ticks (unmeasured), then the tick that returns to rest.
    state.PauseTiming();
    act(phase);
    for (int k = 0; k < 3; ++k) coil_step(h, g_t, nullptr), g_t += 0.1;
    rest(phase);
    state.ResumeTiming();
    const double c0 = thread_cpu_us();
    auto t0 = std::chrono::steady_clock::now();
    coil_step(h, g_t, nullptr);
    auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_us();
    g_t += 0.1;
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    cpu.push_back(c1 - c0);
    ++phase;
  }
  percentiles(state, us, "p50_us", "p99_us");
  percentiles(state, cpu, "p50_cpu_us", "p99_cpu_us");
  coil_stats_get(h, &st);
  state.counters["stm_full"] = st.ap_events >= 25 ? 1 : 0;
  state.counters["mi_runs"] = static_cast<double>(st.mi_runs);
  state.counters["allocator_calls"] = static_cast<double>(counter.calls - before);
  coil_destroy(h);
}

void six_channel_closing(benchmark::State& state, bool bits, Learner learner = Learner::coil) {
  CountingAllocator counter;
  coil_t* h = six_channel_instance(&counter, bits, learner);
  play(h, 40);
  closing_ticks(
      state, h, counter, [h](std::size_t k) { push_phase(h, kEpisode[k % 4]); },
      [h](std::size_t k) {
        const Phase& p = kEpisode[k % 4];
        push_phase(h, Phase{0, 0, 0, p.bearing, p.aff, p.band, 1});
      });
}

void BM_ClosingTick_Stm25(benchmark::State& state) { six_channel_closing(state, false); }
BENCHMARK(BM_ClosingTick_Stm25)->Iterations(2000);

void BM_ClosingTick_Stm25_Bits(benchmark::State& state) { six_channel_closing(state, true); }
BENCHMARK(BM_ClosingTick_Stm25_Bits)->Iterations(2000);

void BM_ClosingTick_Episodic(benchmark::State& state) {
  six_channel_closing(state, false, Learner::episodic);
}
BENCHMARK(BM_ClosingTick_Episodic)->Iterations(2000);

void BM_ClosingTick_Tree(benchmark::State& state) {
  six_channel_closing(state, false, Learner::tree);
}
BENCHMARK(BM_ClosingTick_Tree)->Iterations(2000);

// The first coil_query after an A-event closed (six channels, MTM warm):
// observe, act for three ticks and return to rest (unmeasured), switch to
// act mode, then the query is timed.
void first_queries(benchmark::State& state, Learner learner, int episodes) {
  CountingAllocator counter;
  coil_t* h = six_channel_instance(&counter, false, learner);
  play(h, episodes);
  std::vector<double> us;
  std::uint64_t before = 0;
  std::size_t k = 0, by_tree = 0;
  double actions[3];
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions;
  d.actions_capacity = 3;
  // A state no item matches (the same for both learners: the tree does not
  // change what is learned), so that the tree decides it.
  double perception[3] = {100, 0, 0};
  coil_mode_set(h, COIL_MODE_ACT);
  bool found = false;
  for (double b : kBearing)
    for (double a : kAffiliation)
      for (double band : kTri) {
        const double x[3] = {b, a, band};
        coil_query(h, x, 3, &d);
        if (!found && (d.outcome == COIL_OUTCOME_NO_MATCH || d.outcome == COIL_OUTCOME_TREE)) {
          perception[0] = b, perception[1] = a, perception[2] = band;
          found = true;
        }
      }
  for (auto _ : state) {
    state.PauseTiming();
    coil_mode_set(h, COIL_MODE_OBSERVE);
    const Phase& p = kEpisode[k++ % 4];
    push_phase(h, p);
    for (int i = 0; i < 3; ++i) coil_step(h, g_t, nullptr), g_t += 0.1;
    push_phase(h, Phase{0, 0, 0, p.bearing, p.aff, p.band, 1});
    coil_step(h, g_t, nullptr), g_t += 0.1;
    coil_mode_set(h, COIL_MODE_ACT);
    if (k == 1) before = counter.calls;
    state.ResumeTiming();
    auto t0 = std::chrono::steady_clock::now();
    coil_query(h, perception, 3, &d);
    auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    by_tree += d.outcome == COIL_OUTCOME_TREE;
  }
  percentiles(state, us, "p50_us", "p99_us");
  state.counters["unmatched_state"] = found ? 1 : 0;
  state.counters["tree_decided"] = us.empty() ? 0.0 : double(by_tree) / double(us.size());
  state.counters["allocator_calls"] = static_cast<double>(counter.calls - before);
  coil_destroy(h);
}
// After 40 episodes every state has an item (the tree is not asked, nor
// fitted); after 1, some state has none, and the query that the tree
// decides pays its refit.
void BM_FirstQuery_Matched(benchmark::State& state) { first_queries(state, Learner::coil, 40); }
BENCHMARK(BM_FirstQuery_Matched)->Iterations(2000);
void BM_FirstQuery_Matched_Tree(benchmark::State& state) {
  first_queries(state, Learner::tree, 40);
}
BENCHMARK(BM_FirstQuery_Matched_Tree)->Iterations(2000);
void BM_FirstQuery_Unmatched(benchmark::State& state) { first_queries(state, Learner::coil, 1); }
BENCHMARK(BM_FirstQuery_Unmatched)->Iterations(2000);
void BM_FirstQuery_Unmatched_Tree(benchmark::State& state) {
  first_queries(state, Learner::tree, 1);
}
BENCHMARK(BM_FirstQuery_Unmatched_Tree)->Iterations(2000);

// Task 1's channels (tests/api/test_task1_demo.c): rotation and motion
// {-1, 0, 1} (actions), bearing {-1, 0, 1, 100} nominal, event role, rest
// 100 = nothing visible (perception).
coil_t* task1_instance(CountingAllocator* counter, Learner learner = Learner::coil) {
  coil_channel_def ch[3];
  for (auto& c : ch) coil_channel_def_init(&c, sizeof c);
  ch[0].name = "rotation", ch[0].labels = kTri, ch[0].label_count = 3;
  ch[1].name = "motion", ch[1].labels = kTri, ch[1].label_count = 3;
  ch[2].name = "bearing", ch[2].kind = COIL_KIND_PERCEPTION, ch[2].labels = kBearing,
  ch[2].label_count = 4, ch[2].rest = 100, ch[2].role = COIL_ROLE_SEGMENT,
  ch[2].scale = COIL_SCALE_NOMINAL;
  coil_config cfg;
  coil_config_init(&cfg, sizeof cfg);
  cfg.allocator.alloc = CountingAllocator::alloc;
  cfg.allocator.free = CountingAllocator::release;
  cfg.allocator.user = counter;
  apply(&cfg, learner);
  coil_t* h = nullptr;
  if (coil_create(&cfg, ch, 3, &h) != COIL_OK) {
    std::fprintf(stderr, "coil_create: %s\n", coil_error_get(nullptr));
    std::abort();
  }
  return h;
}

// A search-and-collect episode: (rotation, motion, bearing, ticks).
struct Task1Phase {
  double rot, mot, bearing;
  int ticks;
};
const Task1Phase kTask1Episode[] = {
    {1, 0, 100, 9}, {1, 0, 1, 4},   {0, 1, 0, 9},  {0, 0, 100, 3}, {1, 0, 100, 12},
    {0, 0, -1, 2},  {-1, 0, -1, 4}, {0, 1, 0, 10}, {1, 0, 100, 7}, {0, 0, 100, 3},
    {0, 0, 1, 2},   {1, 0, 1, 3},   {0, 1, 0, 8},  {1, 0, 100, 5},
};

void push_task1(coil_t* h, double rot, double mot, double bearing) {
  coil_channel_push(h, 0, rot);
  coil_channel_push(h, 1, mot);
  coil_channel_push(h, 2, bearing);
}

void task1_closing(benchmark::State& state, Learner learner) {
  CountingAllocator counter;
  coil_t* h = task1_instance(&counter, learner);
  for (int e = 0; e < 40; ++e)  // warm-up: a few minutes of demonstration
    for (const Task1Phase& p : kTask1Episode) {
      push_task1(h, p.rot, p.mot, p.bearing);
      for (int k = 0; k < p.ticks + (e % 3); ++k) coil_step(h, g_t, nullptr), g_t += 0.1;
    }
  constexpr std::size_t kPhases = sizeof kTask1Episode / sizeof kTask1Episode[0];
  closing_ticks(
      state, h, counter,
      [h](std::size_t k) {
        const Task1Phase& p = kTask1Episode[k % kPhases];
        push_task1(h, p.rot == 0 && p.mot == 0 ? 1 : p.rot, p.mot, p.bearing);
      },
      [h](std::size_t k) { push_task1(h, 0, 0, kTask1Episode[k % kPhases].bearing); });
}

void BM_ClosingTick_Stm25_Task1(benchmark::State& state) { task1_closing(state, Learner::coil); }
BENCHMARK(BM_ClosingTick_Stm25_Task1)->Iterations(2000);

void BM_ClosingTick_Episodic_Task1(benchmark::State& state) {
  task1_closing(state, Learner::episodic);
}
BENCHMARK(BM_ClosingTick_Episodic_Task1)->Iterations(2000);

void BM_ClosingTick_Tree_Task1(benchmark::State& state) { task1_closing(state, Learner::tree); }
BENCHMARK(BM_ClosingTick_Tree_Task1)->Iterations(2000);

// Default memory per instance, Task 1 and the six-channel set.
void BM_DefaultMemory(benchmark::State& state) {
  CountingAllocator counter;
  // The defaults: the tree's storage included.
  coil_t* h = six_channel_instance(&counter, false, Learner::tree);
  coil_t* t1 = task1_instance(&counter, Learner::tree);
  coil_stats st{}, st1{};
  st.struct_size = st1.struct_size = sizeof st;
  for (auto _ : state) benchmark::DoNotOptimize(coil_stats_get(h, &st));
  coil_stats_get(t1, &st1);
  state.counters["instance_KiB"] = static_cast<double>(st.arena_bytes) / 1024.0;
  state.counters["task1_instance_KiB"] = static_cast<double>(st1.arena_bytes) / 1024.0;
  coil_destroy(t1);
  coil_destroy(h);
}
BENCHMARK(BM_DefaultMemory);

}  // namespace

BENCHMARK_MAIN();
