/* Instructions per tick, counted by callgrind: deterministic where wall
 * time on a shared machine is not, so two builds (today's and a baseline)
 * compare as a ratio of counts.  Run by scripts/tick-instructions.sh, which
 * builds this against a libcoil build and summarises callgrind's dumps.
 *
 *   tick_instructions PERCEPTIONS idle|closing TICKS
 *
 * The bot of bench_channels.cpp: one action (rotation -1/0/1), perception 0
 * "target" (none/left/right, nominal) and binary channels; a minute of
 * typical A-events to warm up (the target appears on a side, the expert
 * turns for four ticks while up to three binary channels change), then
 * TICKS timed ticks, each counted alone (CALLGRIND_ZERO_STATS before it,
 * CALLGRIND_DUMP_STATS after): "closing", the tick that ends a typical
 * A-event; "idle", a tick on which nothing changed.  Build with
 * -DCOIL_PRE_1_0_API against a libcoil from before the 1.0 names
 * (coil_push_sensor). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <valgrind/callgrind.h>

#include "coil/coil.h"

#ifdef COIL_PRE_1_0_API
#define PUSH coil_push_sensor
#else
#define PUSH coil_channel_push
#endif

enum { kMaxChannels = 64 };
static const double kTri[] = {-1, 0, 1}, kTarget[] = {0, 1, 2}, kBinary[] = {0, 1};

static coil_t* coil;
static coil_channel_def defs[kMaxChannels];
static char names[kMaxChannels][16];
static unsigned value[kMaxChannels], channels;
static double now;
static unsigned long long rng = 0x1234;

static unsigned uniform(unsigned lo, unsigned hi) {
  rng = rng * 6364136223846793005ull + 1442695040888963407ull;
  return lo + (unsigned)((rng >> 33) % (hi - lo + 1));
}
static void set(unsigned c, unsigned v) {
  if (value[c] == v) return;
  value[c] = v;
  PUSH(coil, c, defs[c].labels[v]);
}
static void step(void) {
  if (coil_step(coil, now, NULL) != COIL_OK) {
    fprintf(stderr, "coil_step failed\n");
    exit(1);
  }
  now += 0.1;
}
static void typical_a_event(void) {
  const unsigned side = uniform(1, 2), busy = channels - 2 < 3 ? channels - 2 : 3;
  set(1, side);
  set(0, side == 1 ? 0 : 2);
  step();
  for (unsigned b = 0; b < 3; ++b) {
    if (b < busy) set(2 + b, value[2 + b] ^ 1u);
    step();
  }
}
static void typical_rest(unsigned ticks) {
  set(1, 0);
  for (unsigned k = 0; k < ticks; ++k) {
    if (k == 1 && channels > 5 && uniform(0, 3) == 0) {
      const unsigned c = uniform(5, channels - 1);
      set(c, value[c] ^ 1u);
    }
    step();
  }
}

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: tick_instructions PERCEPTIONS idle|closing TICKS\n");
    return 2;
  }
  const unsigned perceptions = (unsigned)atoi(argv[1]);
  const int closing = strcmp(argv[2], "closing") == 0;
  const int ticks = atoi(argv[3]);
  if (perceptions < 1 || perceptions >= kMaxChannels || (!closing && strcmp(argv[2], "idle"))) {
    fprintf(stderr, "tick_instructions: PERCEPTIONS is 1..63, the mode idle or closing\n");
    return 2;
  }
  channels = perceptions + 1;
  for (unsigned c = 0; c < channels; ++c) {
    coil_channel_def* d = &defs[c];
    coil_channel_def_init(d, sizeof *d);
    snprintf(names[c], sizeof names[c], c == 0 ? "rotation" : c == 1 ? "target" : "p%u", c - 1);
    d->name = names[c];
    if (c == 0) {
      d->labels = kTri, d->label_count = 3;
      value[c] = 1; /* rest: 0 */
    } else {
      d->kind = COIL_KIND_PERCEPTION;
      d->labels = c == 1 ? kTarget : kBinary;
      d->label_count = c == 1 ? 3 : 2;
      if (c == 1) d->scale = COIL_SCALE_NOMINAL;
    }
  }
  if (coil_create(NULL, defs, channels, &coil) != COIL_OK) {
    fprintf(stderr, "coil_create failed\n");
    return 1;
  }
  for (int e = 0; e < 60; ++e) { /* about a minute of demonstration */
    typical_a_event();
    set(0, 1);
    typical_rest(2 + (unsigned)e % 5);
  }
  for (int k = 0; k < ticks; ++k) {
    if (closing) {
      typical_rest(1 + (unsigned)k % 3);
      typical_a_event();
      set(0, 1); /* the closing tick: rotation back to rest */
    }
    CALLGRIND_ZERO_STATS;
    step();
    CALLGRIND_DUMP_STATS;
  }
  coil_destroy(coil);
  return 0;
}
