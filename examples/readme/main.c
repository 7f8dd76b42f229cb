/* The README's example: watch a scripted Task 1 expert for 60 s at 10 Hz, print the policy. */
#include <coil/coil.h>
#include <stdio.h>

enum { kTicks = 600 }; /* 60 s of ticks of 0.1 s */
static const double kMoves[] = {-1, 0, 1}, kBearings[] = {-1, 0, 1, 100};
static const char* const kNames[] = {"rotation", "motion", "bearing"};
static const char* const kOutcome[] = {"none",   "matched", "repeated",    "no match",
                                       "random", "held",    "handed back", "tree"};

typedef struct {
  coil_t* coil;
  int tick;        /* ticks pushed so far */
  uint32_t random; /* a linear congruential generator's state: a fixed seed, the same run */
  coil_status status;
} demo;

/* A number in [lo, hi]: the length of a hold, or a side. */
static int between(demo* d, int lo, int hi) {
  d->random = d->random * 1664525u + 1013904223u;
  return lo + (int)((d->random >> 16) % (uint32_t)(hi - lo + 1));
}

/* The expert holds rotation and motion for n ticks while the item's bearing is `bearing`. */
static void hold(demo* d, int n, double rotation, double motion, double bearing) {
  const double tick[3] = {rotation, motion, bearing};
  for (; n > 0 && d->tick < kTicks && d->status == COIL_OK; n--, d->tick++) {
    for (uint32_t c = 0; c < 3 && d->status == COIL_OK; c++)
      d->status = coil_channel_push(d->coil, c, tick[c]);
    if (d->status == COIL_OK) d->status = coil_step(d->coil, d->tick / 10.0, NULL);
  }
}

int main(void) {
  coil_channel_def ch[3];
  for (int i = 0; i < 3; i++) {
    coil_channel_def_init(&ch[i], sizeof ch[i]);
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = kNames[i];
    ch[i].labels = i < 2 ? kMoves : kBearings;
    ch[i].label_count = i < 2 ? 3 : 4;
    ch[i].rest = i < 2 ? 0 : 100; /* perception: the value before the first push */
    ch[i].role = COIL_ROLE_EVENT;
  }
  demo d = {.random = 1};
  if (coil_create(NULL, ch, 3, &d.coil) != COIL_OK) {
    fprintf(stderr, "%s\n", coil_error_get(NULL));
    return 1;
  }
  while (d.tick < kTicks && d.status == COIL_OK) { /* one item: find it, turn to it, walk onto it */
    hold(&d, between(&d, 2, 4), 0, 0, 100);        /* nothing in view: a look round */
    hold(&d, between(&d, 4, 10), 1, 0, 100);       /* search, turning clockwise */
    int side = between(&d, 0, 1) ? 1 : -1;         /* an item comes into view on one side */
    hold(&d, between(&d, 0, 1), 1, 0, side);       /* still turning: the reaction time */
    hold(&d, between(&d, 1, 3), 0, 0, side);       /* stop */
    hold(&d, between(&d, 4, 8), side, 0, side);    /* turn toward it */
    hold(&d, between(&d, 0, 1), side, 0, 0);       /* it is ahead: the reaction time */
    hold(&d, between(&d, 1, 3), 0, 0, 0);          /* stop */
    hold(&d, between(&d, 5, 15), 0, 1, 0);         /* walk onto it */
    hold(&d, between(&d, 0, 1), 0, 1, 100);        /* reached: it is gone */
  }
  if (d.status == COIL_OK) d.status = coil_mode_set(d.coil, COIL_MODE_ACT);
  for (int b = 0; b < 4 && d.status == COIL_OK; b++) { /* what would it do for each bearing? */
    double actions[2];
    coil_decision dec = {.struct_size = sizeof dec, .actions = actions, .actions_capacity = 2};
    d.status = coil_query(d.coil, &kBearings[b], 1, &dec);
    if (d.status == COIL_OK)
      printf("bearing=%g -> rotation=%g motion=%g (%s, item %u, I=%.2f)\n", kBearings[b],
             actions[0], actions[1], kOutcome[dec.outcome], (unsigned)dec.item_id,
             dec.mutual_information);
  }
  if (d.status != COIL_OK) fprintf(stderr, "%s\n", coil_error_get(d.coil));
  return coil_destroy(d.coil) == COIL_OK && d.status == COIL_OK ? 0 : 1;
}
