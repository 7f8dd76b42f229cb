/* The C baseline of the bindings' overhead benchmarks: the Task 1 channels,
 * observe mode and then act mode, each tick three coil_channel_push and one
 * coil_step with a decision, as bindings/python/bench/overhead.py and
 * bindings/node/bench/overhead.js do through their bindings.  Prints one
 * line per mode: "<mode> <ns per tick of the fastest round>".
 *
 *   cc -O2 -I include bindings/bench/c_tick.c -L <libdir> -lcoil -o c_tick
 *   ./c_tick examples/demo/task1_demo.txt [ticks] [rounds] */
#include <coil/coil.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

enum { kMaxDemo = 4096, kMaxRounds = 1001 };

static double demo[kMaxDemo][4];
static int demo_count;

static double now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int compare(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static coil_t* task1(void) {
  static const double moves[] = {-1, 0, 1}, bearings[] = {-1, 0, 1, 100};
  static const char* const names[] = {"rotation", "motion", "bearing"};
  coil_channel_def ch[3];
  for (int i = 0; i < 3; i++) {
    coil_channel_def_init(&ch[i], sizeof ch[i]);
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = names[i];
    ch[i].labels = i < 2 ? moves : bearings;
    ch[i].label_count = i < 2 ? 3 : 4;
    ch[i].rest = i < 2 ? 0 : 100;
  }
  coil_t* coil = NULL;
  if (coil_create(NULL, ch, 3, &coil) != COIL_OK) {
    fprintf(stderr, "%s\n", coil_error_get(NULL));
    exit(1);
  }
  return coil;
}

static void check(coil_t* coil, coil_status status) {
  if (status != COIL_OK) {
    fprintf(stderr, "%s\n", coil_error_get(coil));
    exit(1);
  }
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: c_tick DEMO [ticks] [rounds]\n");
    return 2;
  }
  int ticks = argc > 2 ? atoi(argv[2]) : 600, rounds = argc > 3 ? atoi(argv[3]) : 41;
  if (ticks < 1 || rounds < 1 || rounds > kMaxRounds) return 2;
  FILE* f = fopen(argv[1], "r");
  if (!f) return 1;
  char line[256];
  while (demo_count < kMaxDemo && fgets(line, sizeof line, f)) {
    double* d = demo[demo_count];
    if (line[0] != '#' && sscanf(line, "%lf %lf %lf %lf", &d[0], &d[1], &d[2], &d[3]) == 4)
      demo_count++;
  }
  fclose(f);
  if (demo_count == 0) return 1;
  static double samples[kMaxRounds];
  for (int mode = COIL_MODE_OBSERVE; mode <= COIL_MODE_ACT; mode++) {
    coil_t* coil = task1();
    if (mode == COIL_MODE_ACT) {
      for (int i = 0; i < demo_count; i++) {
        for (uint32_t c = 0; c < 3; c++) check(coil, coil_channel_push(coil, c, demo[i][c + 1]));
        check(coil, coil_step(coil, demo[i][0], NULL));
      }
      check(coil, coil_mode_set(coil, mode));
    }
    double actions[2], t = 1000.0;
    coil_decision decision = {
        .struct_size = sizeof decision, .actions = actions, .actions_capacity = 2};
    for (int r = 0; r < rounds; r++) {
      double start = now_ns();
      for (int i = 0; i < ticks; i++) {
        const double* d = demo[i % demo_count];
        t += 0.1;
        for (uint32_t c = 0; c < 3; c++) check(coil, coil_channel_push(coil, c, d[c + 1]));
        check(coil, coil_step(coil, t, &decision));
      }
      samples[r] = (now_ns() - start) / ticks;
    }
    qsort(samples, (size_t)rounds, sizeof samples[0], compare);
    printf("%s %.0f\n", mode == COIL_MODE_OBSERVE ? "observe" : "act", samples[0]);
    coil_destroy(coil);
  }
  return 0;
}
