// One model, many actors (docs/ACTORS.md): 10,000 actors stepping at 10 Hz
// from one shared model on one core.  A program with its own main, not a
// Google Benchmark: it simulates 60 s of game time (600 rounds of 10,000
// actor steps, one perception push each), measures the thread's CPU time
// of every round, and reports the share of one core that 10 Hz takes
// (CPU time per round / 0.1 s), the bytes per actor (from a counting host
// allocator), and, measured in the same run, one full instance's bytes and
// its act-mode step cost on the same states, with the ratios.
//
// The model is the README's (examples/readme: 60 s of the scripted Task 1
// expert).  Two workloads: "typical", where a bot's bearing changes on one
// step in four (the other steps repeat the last decision, as act mode
// does), and "every step", where it changes on every step (a full
// decision each time: the worst case).
//
//   build/tests/bench/bench_actors [actors] [rounds]     (10000 600)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "coil/coil.h"

namespace {

const double kMoves[] = {-1, 0, 1}, kBearings[] = {-1, 0, 1, 100};

// Exits with the sentence of `h` (NULL: the thread's) when s is not COIL_OK.
void check(coil_status s, const char* what, const coil_t* h = nullptr) {
  if (s == COIL_OK) return;
  std::fprintf(stderr, "%s: %s\n", what, coil_error_get(h));
  std::exit(1);
}

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

// A host allocator that counts the bytes it holds.
struct Counting {
  std::size_t bytes = 0, calls = 0;
};
void* count_alloc(void* user, size_t size, size_t align) {
  Counting* c = static_cast<Counting*>(user);
  c->bytes += size;
  c->calls += 1;
  return std::aligned_alloc(align, (size + align - 1) / align * align);
}
void count_free(void* user, void* p, size_t size, size_t) {
  static_cast<Counting*>(user)->bytes -= size;
  std::free(p);
}

// The README's learner (examples/readme/main.c), left in act mode.
struct Demo {
  coil_t* coil;
  int tick = 0;
  std::uint32_t random = 1;
  int between(int lo, int hi) {
    random = random * 1664525u + 1013904223u;
    return lo + int((random >> 16) % std::uint32_t(hi - lo + 1));
  }
  void hold(int n, double rotation, double motion, double bearing) {
    const double v[3] = {rotation, motion, bearing};
    for (; n > 0 && tick < 600; n--, tick++) {
      for (std::uint32_t c = 0; c < 3; c++) check(coil_channel_push(coil, c, v[c]), "push", coil);
      check(coil_step(coil, tick / 10.0, nullptr), "step", coil);
    }
  }
};

coil_t* readme_learner(Counting* counting) {
  static const char* const names[] = {"rotation", "motion", "bearing"};
  coil_channel_def ch[3];
  for (int i = 0; i < 3; i++) {
    coil_channel_def_init(&ch[i], sizeof ch[i]);
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = names[i];
    ch[i].labels = i < 2 ? kMoves : kBearings;
    ch[i].label_count = i < 2 ? 3 : 4;
    ch[i].rest = i < 2 ? 0 : 100;
    ch[i].role = COIL_ROLE_EVENT;
  }
  coil_config cfg;
  coil_config_init(&cfg, sizeof cfg);
  cfg.allocator = coil_allocator{count_alloc, count_free, counting};
  Demo d;
  check(coil_create(&cfg, ch, 3, &d.coil), "coil_create");
  while (d.tick < 600) {
    d.hold(d.between(2, 4), 0, 0, 100);
    d.hold(d.between(4, 10), 1, 0, 100);
    int side = d.between(0, 1) ? 1 : -1;
    d.hold(d.between(0, 1), 1, 0, side);
    d.hold(d.between(1, 3), 0, 0, side);
    d.hold(d.between(4, 8), side, 0, side);
    d.hold(d.between(0, 1), side, 0, 0);
    d.hold(d.between(1, 3), 0, 0, 0);
    d.hold(d.between(5, 15), 0, 1, 0);
    d.hold(d.between(0, 1), 0, 1, 100);
  }
  check(coil_mode_set(d.coil, COIL_MODE_ACT), "coil_mode_set");
  return d.coil;
}

// Each bot's bearing: changes on a step with probability 1 / change_every.
struct States {
  std::vector<std::uint64_t> rng;
  std::vector<std::uint8_t> bearing;
  std::uint32_t change_every;
  States(std::size_t n, std::uint32_t every) : rng(n), bearing(n, 3), change_every(every) {
    for (std::size_t i = 0; i < n; i++) rng[i] = 0x9E3779B97F4A7C15ull * (i + 1);
  }
  double next(std::size_t i) {
    std::uint64_t& s = rng[i];
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    const std::uint32_t r = std::uint32_t(s >> 33);
    if (r % change_every == 0) bearing[i] = std::uint8_t((bearing[i] + 1 + (r >> 8) % 3) % 4);
    return kBearings[bearing[i]];
  }
};

struct RoundCost {
  double mean, p50, p99, max;
};
RoundCost summarise(std::vector<double> t) {
  double sum = 0;
  for (double v : t) sum += v;
  std::sort(t.begin(), t.end());
  return RoundCost{sum / double(t.size()), t[t.size() / 2],
                   t[std::min(t.size() - 1, t.size() * 99 / 100)], t.back()};
}

// Rounds of every actor pushing its bearing and stepping.
RoundCost run_actors(const std::vector<coil_actor*>& actors, States& states, int rounds,
                     double t0) {
  std::vector<double> per_round;
  double actions[2];
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions;
  d.actions_capacity = 2;
  for (int r = 0; r < rounds; r++) {
    const double start = cpu_seconds();
    for (std::size_t i = 0; i < actors.size(); i++) {
      check(coil_actor_channel_push(actors[i], 2, states.next(i)), "coil_actor_channel_push");
      check(coil_actor_step(actors[i], t0 + r / 10.0, &d), "coil_actor_step");
    }
    per_round.push_back(cpu_seconds() - start);
  }
  return summarise(per_round);
}

// The same states through one act-mode instance, step after step: its
// cost of one act-mode step.
double instance_step_seconds(coil_t* h, States& states, std::size_t steps, double* clock) {
  double actions[2];
  coil_decision d{};
  d.struct_size = sizeof d;
  d.actions = actions;
  d.actions_capacity = 2;
  const double start = cpu_seconds();
  for (std::size_t i = 0; i < steps; i++) {
    check(coil_channel_push(h, 2, states.next(i % states.rng.size())), "coil_channel_push", h);
    *clock += 0.1;
    check(coil_step(h, *clock, &d), "coil_step", h);
  }
  return (cpu_seconds() - start) / double(steps);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10000;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 600;
  Counting instance_mem, actor_mem;
  coil_t* learner = readme_learner(&instance_mem);
  const std::size_t instance_only = instance_mem.bytes;
  coil_model* model = nullptr;
  check(coil_model_create(learner, &model), "coil_model_create");
  // The model's allocator is the instance's: a second model's bytes are
  // what it adds.
  const std::size_t instance_bytes = instance_only;
  coil_model* measured = nullptr;
  const std::size_t before = instance_mem.bytes;
  check(coil_model_create(learner, &measured), "coil_model_create");
  const std::size_t model_bytes = instance_mem.bytes - before;
  check(coil_model_destroy(measured), "coil_model_destroy");
  uint32_t items = 0;
  check(coil_model_item_count(model, &items), "coil_model_item_count");

  coil_actor_options o;
  check(coil_actor_options_init(&o, sizeof o), "coil_actor_options_init");
  o.allocator = coil_allocator{count_alloc, count_free, &actor_mem};
  std::vector<coil_actor*> actors(n);
  for (std::size_t i = 0; i < n; i++) {
    o.seed = i;
    check(coil_actor_create(model, &o, &actors[i]), "coil_actor_create");
  }
  uint64_t actor_bytes = 0;
  check(coil_model_get_actor_bytes(model, &actor_bytes), "coil_model_get_actor_bytes");

  std::printf(
      "model: the README's (%u items); %zu actors, %d rounds at 10 Hz (%.0f s of game "
      "time), one thread\n",
      items, n, rounds, rounds / 10.0);
  std::printf(
      "memory: one instance %zu bytes; the model %zu bytes; one actor %llu bytes "
      "(allocator: %zu bytes for %zu actors); instance / actor = %.0fx\n",
      instance_bytes, model_bytes, (unsigned long long)actor_bytes, actor_mem.bytes, n,
      double(instance_bytes) / double(actor_bytes));
  std::printf("          %zu actors + the model: %.2f MiB; %zu instances would be %.1f MiB\n", n,
              double(actor_mem.bytes + model_bytes) / 1048576.0, n,
              double(n) * double(instance_bytes) / 1048576.0);

  const struct {
    const char* name;
    std::uint32_t every;
  } loads[] = {{"typical (bearing changes 1 step in 4)", 4}, {"every step (always decides)", 1}};
  double t0 = 0, instance_clock = 10000.0;
  for (const auto& load : loads) {
    States states(n, load.every);
    run_actors(actors, states, 10, t0);  // warm caches
    t0 += 1.0 + rounds / 10.0;
    const RoundCost c = run_actors(actors, states, rounds, t0);
    t0 += 1.0 + rounds / 10.0;
    States same(n, load.every);
    const double inst = instance_step_seconds(learner, same, std::max<std::size_t>(n * 20, 100000),
                                              &instance_clock);
    const double per_actor = c.mean / double(n);
    std::printf("%s:\n", load.name);
    std::printf("  CPU per round of %zu steps: mean %.3f ms, p50 %.3f, p99 %.3f, max %.3f ms\n", n,
                c.mean * 1e3, c.p50 * 1e3, c.p99 * 1e3, c.max * 1e3);
    std::printf("  share of one core at 10 Hz: %.1f%% (mean), %.1f%% (p99)\n", c.mean / 0.1 * 100,
                c.p99 / 0.1 * 100);
    std::printf("  per step: actor %.0f ns, act-mode instance %.0f ns (actor / instance = %.2f)\n",
                per_actor * 1e9, inst * 1e9, per_actor / inst);
  }
  for (coil_actor* a : actors) check(coil_actor_destroy(a), "coil_actor_destroy");
  check(coil_model_destroy(model), "coil_model_destroy");
  check(coil_destroy(learner), "coil_destroy");
  return 0;
}
