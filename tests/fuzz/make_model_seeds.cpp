// Writes the seed corpus of fuzz_load (corpus/fuzz_load/): real model
// files, small (capacities lowered), from a scripted Task-1 expert and a
// Task-2-like one, saved mid-A-event, after the rings wrapped, in act mode
// and fresh.  Usage: coil_fuzz_model_seeds <corpus dir>.  The files change
// whenever the format or the learner does; regenerate and commit them then
// (docs/FUZZING.md).
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "coil/coil.h"
#define COIL_EXPERIMENTAL_API  // the episodic memory's seed
#include "coil/coil_experimental.h"

namespace {

const double kMoves[] = {-1, 0, 1}, kBearings[] = {-1, 0, 1, 100}, kFiring[] = {0, 1},
             kAffiliation[] = {0, 1, 2};
const char* const kAffNames[] = {"none", "friend", "enemy"};

coil_channel_def def(int32_t kind, const char* name, const double* labels, uint32_t n,
                     double rest) {
  coil_channel_def d;
  coil_channel_def_init(&d, sizeof d);
  d.kind = kind;
  d.name = name;
  d.labels = labels;
  d.label_count = n;
  d.rest = rest;
  return d;
}

uint32_t next(uint64_t* s, uint32_t lo, uint32_t hi) {
  *s = *s * 6364136223846793005ull + 1442695040888963407ull;
  return lo + static_cast<uint32_t>((*s >> 33) % (hi - lo + 1));
}

bool write(const std::string& dir, const char* name, const coil_t* h) {
  std::string path = dir + "/" + name;
  if (coil_save_file(h, path.c_str()) != COIL_OK) {
    std::fprintf(stderr, "%s\n", coil_error_get(h));
    return false;
  }
  std::printf("%s\n", path.c_str());
  return true;
}

// Task 1: search clockwise, see an item on a side, turn to it, walk onto it.
void task1(coil_t* h, uint64_t seed, int ticks) {
  uint64_t s = seed;
  int k = 0;
  auto hold = [&](double r, double m, double b, uint32_t n) {
    for (uint32_t i = 0; i < n && k < ticks; ++i, ++k) {
      coil_channel_push(h, 0, r);
      coil_channel_push(h, 1, m);
      coil_channel_push(h, 2, b);
      coil_step(h, k / 10.0, nullptr);
    }
  };
  while (k < ticks) {
    double side = next(&s, 0, 1) ? 1 : -1;
    hold(1, 0, 100, next(&s, 4, 10));
    hold(1, 0, side, next(&s, 0, 1));
    hold(side, 0, side, next(&s, 3, 6));
    hold(0, 1, 0, next(&s, 5, 10));
  }
}

// Task 2: turn toward an enemy and fire, turn away from a friend.
void task2(coil_t* h, uint64_t seed, int ticks) {
  uint64_t s = seed;
  for (int k = 0; k < ticks;) {
    uint32_t aff = next(&s, 1, 2);
    double bearing = static_cast<double>(next(&s, 0, 2)) - 1.0;
    for (int phase = 0; phase < 2 && k < ticks; ++phase) {
      uint32_t n = next(&s, 4, 9);
      for (uint32_t i = 0; i < n && k < ticks; ++i, ++k) {
        double rot = bearing != 0 ? bearing : (aff == 1 ? 1 : 0);
        double fire = bearing == 0 && aff == 2 ? 1 : 0;
        coil_channel_push(h, 0, i == 0 ? 0 : rot);
        coil_channel_push(h, 1, i == 0 ? 0 : fire);
        coil_channel_push(h, 2, kAffiliation[aff]);
        coil_channel_push(h, 3, bearing);
        coil_step(h, k / 10.0, nullptr);
      }
      bearing = 0;
    }
    for (int i = 0; i < 4 && k < ticks; ++i, ++k) {
      coil_channel_push(h, 0, 0);
      coil_channel_push(h, 1, 0);
      coil_channel_push(h, 2, 0);
      coil_channel_push(h, 3, 100);
      coil_step(h, k / 10.0, nullptr);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus dir>\n", argv[0]);
    return 2;
  }
  const std::string dir = std::string(argv[1]) + "/fuzz_load";
  std::string mk = "mkdir -p '" + dir + "'";
  if (std::system(mk.c_str()) != 0) return 1;
  coil_config c;
  coil_config_init(&c, sizeof c);
  c.stm_capacity = 6;
  c.mtm_capacity = 24;
  c.mtm_min = 6;
  c.ltm_capacity = 8;
  c.timeline_capacity = 24;
  c.max_subevents_per_event = 16;
  c.max_pairs_per_ap_event = 8;
  c.no_match_policy = COIL_NO_MATCH_RANDOM;
  coil_channel_def t1[3] = {def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0),
                            def(COIL_KIND_ACTION, "motion", kMoves, 3, 0),
                            def(COIL_KIND_PERCEPTION, "bearing", kBearings, 4, 100)};
  t1[2].scale = COIL_SCALE_NOMINAL;
  coil_channel_def t2[4] = {def(COIL_KIND_ACTION, "rotation", kMoves, 3, 0),
                            def(COIL_KIND_ACTION, "firing", kFiring, 2, 0),
                            def(COIL_KIND_PERCEPTION, "affiliation", kAffiliation, 3, 0),
                            def(COIL_KIND_PERCEPTION, "bearing", kBearings, 4, 100)};
  t2[2].scale = COIL_SCALE_NOMINAL;
  t2[2].label_names = kAffNames;
  t2[3].role = COIL_ROLE_SEGMENT;
  bool ok = true;
  coil_t* h = nullptr;
  ok = ok && coil_create(&c, t1, 3, &h) == COIL_OK && write(dir, "task1_fresh.coil", h);
  coil_destroy(h);
  ok = ok && coil_create(&c, t1, 3, &h) == COIL_OK;
  task1(h, 1, 437);  // stops inside an A-event, after the rings wrapped
  ok = ok && write(dir, "task1_mid_event.coil", h);
  ok = ok && coil_mode_set(h, COIL_MODE_ACT) == COIL_OK && write(dir, "task1_act.coil", h);
  coil_destroy(h);
  ok = ok && coil_create(&c, t2, 4, &h) == COIL_OK;
  task2(h, 2, 600);
  ok = ok && write(dir, "task2_label_names.coil", h);
  coil_destroy(h);
  // The episodic memory (section EPIS), full: it has forgotten pairs.
  coil_config e = c;
  e.stm_capacity = 1;  // room for 8 pairs
  coil_config_set_experimental(&e, COIL_EXPERIMENTAL_RECURRENCE, COIL_RECURRENCE_EPISODIC);
  ok = ok && coil_create(&e, t2, 4, &h) == COIL_OK;
  task2(h, 3, 600);
  ok = ok && write(dir, "task2_episodic.coil", h);
  coil_destroy(h);
  return ok ? 0 : 1;
}
