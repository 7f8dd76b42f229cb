// The mutual-information filter, fast against the literal oracle, on MTM
// contents like Task 1's: two ordinal action channels (labels -1, 0, 1),
// one ordinal perception channel (bearing: -1, 0, 1, 100 = nothing
// visible), values mostly pure labels with some time-weighted mixtures.
//
// Read the ratio off MiFilter/fast/N against MiFilter/oracle/N (the
// paper's measure, bits) and MiFilterDefaults/* (the library's default
// measure, I normalised by the smaller entropy).  Every
// configuration is checked before it is timed: the program aborts when the
// two answers differ in any item, radius, score bit or absorbed candidate.
//
//   build/tests/bench/bench_mi --benchmark_filter='MiFilter/.*/500'
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "coil/coil.h"
#include "coil/coil_experimental.h"  // COIL_SMOOTHING_*
#include "mi_oracle.hpp"
#include "model/space.hpp"
#include "mutual_information/filter.hpp"
#include "mutual_information/mtm.hpp"
#include "support/arena.hpp"
#include "support/rng.hpp"

namespace {

using namespace coil;

const double kTurn[] = {-1.0, 0.0, 1.0};
const double kBearing[] = {-1.0, 0.0, 1.0, 100.0};

struct Task1Spaces {
  // Positions in label units (lowest 0, half range 0.5: label_at is the identity).
  ChannelSlot a_slots[2] = {ChannelSlot{0, 1, Scale::ordinal, 1.0, 3, kTurn, 1, kTurn, 0.0, 0.5},
                            ChannelSlot{1, 1, Scale::ordinal, 1.0, 3, kTurn, 1, kTurn, 0.0, 0.5}};
  ChannelSlot p_slot = ChannelSlot{0, 1, Scale::ordinal, 1.0, 4, kBearing, 3, kBearing, 0.0, 0.5};
  SideSpace a{2, 2, a_slots};
  SideSpace p{1, 1, &p_slot};
};

const Task1Spaces& spaces() {
  static const Task1Spaces s;
  return s;
}

double uniform(std::uint64_t& st) { return double(splitmix64(st) >> 11) * 0x1p-53; }

// An active action value: mostly pure, sometimes a turn with a pause in it
// (a few typical shares, or any share when `continuous`).
double action_value(std::uint64_t& st, double label, bool continuous) {
  static const double kShares[] = {0.5, 0.75, 0.8};
  if (uniform(st) < 0.8) return label;
  return label * (continuous ? 0.05 + 0.9 * uniform(st) : kShares[random_below(st, 3)]);
}

struct Candidate {
  Span a_span;
  double a[2];
  double p[1];
  bool perception_first;
};

// The expert's policy (turn toward a visible vial, clockwise when none is
// visible, strafe now and then) plus noise, as candidates would record it.
// `continuous` makes every mixture distinct: the worst case, many radii.
std::vector<Candidate> task1_candidates(std::uint32_t n, std::uint64_t seed,
                                        bool continuous = false) {
  std::uint64_t st = seed;
  std::vector<Candidate> out(n);
  for (Candidate& c : out) {
    const double u = uniform(st);
    const double bearing = u < 0.25 ? -1.0 : u < 0.45 ? 0.0 : u < 0.7 ? 1.0 : 100.0;
    double turn = bearing == 100.0 ? 1.0 : bearing;
    if (uniform(st) < 0.15) turn = kTurn[random_below(st, 3)];
    const double strafe = uniform(st) < 0.5 ? -1.0 : 1.0;
    c.a[0] = c.a[1] = 0.0;
    if (turn == 0.0 || uniform(st) < 0.15) {
      c.a_span = 2;
      c.a[1] = action_value(st, strafe, continuous);
    } else if (uniform(st) < 0.15) {
      c.a_span = 3;
      c.a[0] = action_value(st, turn, continuous);
      c.a[1] = action_value(st, strafe, continuous);
    } else {
      c.a_span = 1;
      c.a[0] = action_value(st, turn, continuous);
    }
    c.p[0] = bearing;
    // A bearing that changed inside the subevent: a time-weighted mixture.
    if (uniform(st) < 0.08) {
      const double share = continuous ? uniform(st) : 0.5;
      c.p[0] = share * bearing + (1.0 - share) * kBearing[random_below(st, 3)];
    }
    c.perception_first = uniform(st) < 0.7;
  }
  return out;
}

// An MTM filled with the candidates, with a pristine copy of its storage so
// that every iteration starts from nothing absorbed.
struct Fixture {
  std::vector<double> storage, pristine;
  Mtm mtm;
  std::vector<double> scratch_block;
  MiParams params;

  Fixture(const std::vector<Candidate>& cands, const MiParams& p) : params(p) {
    const auto n = std::uint32_t(cands.size());
    Arena measure = Arena::measuring();
    Mtm probe;
    probe.init(measure, n, 2, 1);
    storage.resize(measure.used() / sizeof(double) + 8);
    Arena arena(storage.data(), storage.size() * sizeof(double));
    if (!mtm.init(arena, n, 2, 1)) std::abort();
    for (const Candidate& c : cands) mtm.push(c.a_span, c.a, 1, c.p, c.perception_first, true);
    pristine = storage;
    scratch_block.resize(mi_filter_scratch_bytes(n) / sizeof(double) + 1);
  }
  Fixture(const Fixture&) = delete;
  Fixture& operator=(const Fixture&) = delete;

  void reset() { std::memcpy(storage.data(), pristine.data(), storage.size() * sizeof(double)); }

  std::uint32_t fast(NewItem* out, std::uint32_t cap) {
    Arena scratch(scratch_block.data(), scratch_block.size() * sizeof(double));
    return mi_filter_run(mtm, spaces().a, spaces().p, params, scratch, out, cap);
  }
  std::uint32_t slow(NewItem* out, std::uint32_t cap) {
    return oracle::mi_filter_run(mtm, spaces().a, spaces().p, params, out, cap);
  }
};

MiParams task1_params() {
  MiParams p;
  p.kappa = 10.0;
  p.threshold = 0.05;
  p.smoothing = COIL_SMOOTHING_GLOBAL;
  p.measure = COIL_MI_BITS;
  return p;
}

// The library's defaults (docs/PARAMETERS.md): I normalised by the
// smaller entropy, kappa 1, threshold 0.05, universal P-categories skipped.
MiParams default_params() {
  MiParams p;
  p.kappa = 1.0;
  p.threshold = 0.05;
  p.smoothing = COIL_SMOOTHING_GLOBAL;
  p.measure = COIL_MI_NORMALISED_MIN;
  p.skip_universal_categories = true;
  return p;
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// Runs both once and aborts unless they agree exactly; returns the items.
std::uint32_t check_agreement(Fixture& f) {
  constexpr std::uint32_t kCap = 64;
  NewItem x[kCap], y[kCap];
  f.reset();
  const std::uint32_t nx = f.fast(x, kCap);
  std::vector<bool> absorbed_x(f.mtm.size());
  for (std::uint32_t j = 0; j < f.mtm.size(); ++j) absorbed_x[j] = f.mtm.at(j).absorbed;
  f.reset();
  const std::uint32_t ny = f.slow(y, kCap);
  bool same = nx == ny;
  for (std::uint32_t i = 0; same && i < nx; ++i)
    same = x[i].seed == y[i].seed && same_bits(x[i].radius_a, y[i].radius_a) &&
           same_bits(x[i].radius_p, y[i].radius_p) && same_bits(x[i].score, y[i].score) &&
           x[i].support == y[i].support && x[i].perception_first == y[i].perception_first;
  for (std::uint32_t j = 0; same && j < f.mtm.size(); ++j)
    same = absorbed_x[j] == f.mtm.at(j).absorbed;
  if (!same) {
    std::fprintf(stderr, "bench_mi: fast and oracle differ at N = %u\n", f.mtm.size());
    std::abort();
  }
  f.reset();
  return nx;
}

Fixture& fixture(std::uint32_t n, bool defaults = false) {
  // One per size and parameter set, checked once, kept for the process.
  static std::vector<std::pair<std::uint32_t, Fixture*>> made;
  const std::uint32_t key = 2 * n + (defaults ? 1 : 0);
  for (auto& m : made)
    if (m.first == key) return *m.second;
  auto* f =
      new Fixture(task1_candidates(n, 0x7A5C1u + n), defaults ? default_params() : task1_params());
  made.emplace_back(key, f);
  return *f;
}

void set_counters(benchmark::State& state, Fixture& f, std::uint32_t items) {
  state.counters["candidates"] = double(f.mtm.size());
  state.counters["items"] = double(items);
}

void fast(benchmark::State& state, std::uint32_t n, bool defaults = false) {
  Fixture& f = fixture(n, defaults);
  const std::uint32_t items = check_agreement(f);
  NewItem out[64];
  for (auto _ : state) {
    state.PauseTiming();
    f.reset();
    state.ResumeTiming();
    benchmark::DoNotOptimize(f.fast(out, 64));
  }
  set_counters(state, f, items);
}

void oracle_run(benchmark::State& state, std::uint32_t n, bool defaults = false) {
  Fixture& f = fixture(n, defaults);
  const std::uint32_t items = check_agreement(f);
  NewItem out[64];
  for (auto _ : state) {
    state.PauseTiming();
    f.reset();
    state.ResumeTiming();
    benchmark::DoNotOptimize(f.slow(out, 64));
  }
  set_counters(state, f, items);
}

// Fast only, at sizes the oracle cannot reach (a Task 2 trial makes
// thousands of candidates).
void fast_large(benchmark::State& state, std::uint32_t n, bool continuous) {
  Fixture f(task1_candidates(n, 0xB16u + n, continuous), task1_params());
  NewItem out[64];
  std::uint32_t items = 0;
  for (auto _ : state) {
    state.PauseTiming();
    f.reset();
    state.ResumeTiming();
    items = f.fast(out, 64);
    benchmark::DoNotOptimize(items);
  }
  set_counters(state, f, items);
}

}  // namespace

int main(int argc, char** argv) {
  for (std::uint32_t n : {100u, 200u, 500u}) {
    benchmark::RegisterBenchmark(("MiFilter/fast/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& s) { fast(s, n); })
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("MiFilter/oracle/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& s) { oracle_run(s, n); })
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(n >= 500 ? 1 : 3);
  }
  // The same contents scored with the library's default measure.
  benchmark::RegisterBenchmark("MiFilterDefaults/fast/500", [](benchmark::State& s) {
    fast(s, 500, true);
  })->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("MiFilterDefaults/oracle/500",
                               [](benchmark::State& s) { oracle_run(s, 500, true); })
      ->Unit(benchmark::kMicrosecond)
      ->Iterations(1);
  for (std::uint32_t n : {2000u, 10000u})
    benchmark::RegisterBenchmark(("MiFilterLarge/fast/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& s) { fast_large(s, n, false); })
        ->Unit(benchmark::kMicrosecond);
  for (std::uint32_t n : {500u, 2000u})
    benchmark::RegisterBenchmark(("MiFilterLarge/fast_continuous/" + std::to_string(n)).c_str(),
                                 [n](benchmark::State& s) { fast_large(s, n, true); })
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
