/* Makes the coil tool's test inputs in the directory given (argv[1]), through
 * the public API: a scripted expert (the README's Task 1, with a second,
 * named perception channel) watched by an instance that records what it
 * hears, then saved.
 *
 *   one.coil / one.demo    rotation, motion; bearing                (1 perception channel)
 *   two.coil / two.demo    rotation, motion; bearing, affiliation   (2, affiliation named)
 *   empty.coil             the two-channel schema, nothing learned
 *   blocked.coil           rotation, fire; target, blocked: the expert fires
 *                          at a target ahead unless a friend blocks the
 *                          line (docs/DESIGN.md "Withheld actions")
 */
#include <coil/coil.h>
#include <stdio.h>
#include <string.h>

static const double kMoves[] = {-1, 0, 1}, kBearings[] = {-1, 0, 1, 100}, kSides[] = {0, 1, 2};
static const char* const kSideNames[] = {"none", "friend", "enemy"};

typedef struct {
  coil_t* coil;
  int tick, ticks, with_affiliation;
  unsigned random;
  coil_status status;
} expert;

static int between(expert* e, int lo, int hi) {
  e->random = e->random * 1664525u + 1013904223u;
  return lo + (int)((e->random >> 16) % (unsigned)(hi - lo + 1));
}

static void hold(expert* e, int n, double rotation, double motion, double bearing, double side) {
  const double v[4] = {rotation, motion, bearing, side};
  const unsigned channels = e->with_affiliation ? 4 : 3;
  for (; n > 0 && e->tick < e->ticks && e->status == COIL_OK; n--, e->tick++) {
    for (unsigned c = 0; c < channels && e->status == COIL_OK; c++)
      e->status = coil_channel_push(e->coil, c, v[c]);
    if (e->status == COIL_OK) e->status = coil_step(e->coil, e->tick / 10.0, NULL);
  }
}

static void play(expert* e) {
  while (e->tick < e->ticks && e->status == COIL_OK) {
    double who = between(e, 1, 2); /* a friend or an enemy comes into view */
    hold(e, between(e, 2, 4), 0, 0, 100, 0);
    hold(e, between(e, 4, 10), 1, 0, 100, 0);
    int side = between(e, 0, 1) ? 1 : -1;
    hold(e, between(e, 0, 1), 1, 0, side, who);
    hold(e, between(e, 1, 3), 0, 0, side, who);
    hold(e, between(e, 4, 8), side, 0, side, who);
    hold(e, between(e, 0, 1), side, 0, 0, who);
    hold(e, between(e, 1, 3), 0, 0, 0, who);
    hold(e, between(e, 5, 15), 0, 1, 0, who);
    hold(e, between(e, 0, 1), 0, 1, 100, 0);
  }
}

static int to_file(void* user, const void* data, uint64_t size) {
  return fwrite(data, 1, (size_t)size, (FILE*)user) == size ? 0 : 1;
}

static int make(const char* dir, const char* name, int with_affiliation, int ticks) {
  static const char* const names[] = {"rotation", "motion", "bearing", "affiliation"};
  coil_channel_def ch[4];
  unsigned channels = with_affiliation ? 4 : 3;
  for (unsigned i = 0; i < channels; i++) {
    coil_channel_def_init(&ch[i], sizeof ch[i]);
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = names[i];
    ch[i].labels = i < 2 ? kMoves : i == 2 ? kBearings : kSides;
    ch[i].label_count = i < 2 ? 3 : i == 2 ? 4 : 3;
    ch[i].rest = i == 2 ? 100 : 0;
    if (i == 3) {
      ch[i].label_names = kSideNames;
      ch[i].scale = COIL_SCALE_NOMINAL;
      ch[i].role = COIL_ROLE_SEGMENT;
    }
  }
  char path[4096];
  expert e = {0};
  e.random = 1;
  e.ticks = ticks;
  e.with_affiliation = with_affiliation;
  if (coil_create(NULL, ch, channels, &e.coil) != COIL_OK) {
    fprintf(stderr, "make_fixtures: %s\n", coil_error_get(NULL));
    return 1;
  }
  FILE* demo = NULL;
  if (ticks > 0) {
    snprintf(path, sizeof path, "%s/%s.demo", dir, name);
    demo = fopen(path, "wb");
    if (!demo) {
      perror(path);
      coil_destroy(e.coil);
      return 1;
    }
    e.status = coil_recording_start(e.coil, to_file, demo);
    play(&e);
    if (e.status == COIL_OK) e.status = coil_mode_set(e.coil, COIL_MODE_ACT);
    if (e.status == COIL_OK) e.status = coil_recording_stop(e.coil);
    if (fclose(demo) != 0 && e.status == COIL_OK) e.status = COIL_ERR_IO;
  }
  snprintf(path, sizeof path, "%s/%s.coil", dir, name);
  if (e.status == COIL_OK) e.status = coil_save_file(e.coil, path);
  if (e.status != COIL_OK) fprintf(stderr, "make_fixtures: %s: %s\n", name, coil_error_get(e.coil));
  coil_destroy(e.coil);
  return e.status == COIL_OK ? 0 : 1;
}

/* Episodes of 120 s at 10 Hz: nothing in view for 0.5-1.5 s (the expert
 * turns clockwise), then a target ahead for 1-2 s, blocked for its first
 * 0.5-1 s in half of them; the expert reacts 0.1-0.2 s after each change,
 * fires while the line is clear and holds fire while it is blocked. */
static int make_blocked(const char* dir) {
  static const double two[] = {0, 1}, fire[] = {0, 1};
  static const char* const names[] = {"rotation", "fire", "target", "blocked"};
  coil_channel_def ch[4];
  for (unsigned i = 0; i < 4; i++) {
    coil_channel_def_init(&ch[i], sizeof ch[i]);
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = names[i];
    ch[i].labels = i == 0 ? kMoves : i == 1 ? fire : two;
    ch[i].label_count = i == 0 ? 3 : 2;
    if (i >= 2) ch[i].scale = COIL_SCALE_NOMINAL;
  }
  expert e = {0};
  e.random = 7;
  if (coil_create(NULL, ch, 4, &e.coil) != COIL_OK) {
    fprintf(stderr, "make_fixtures: %s\n", coil_error_get(NULL));
    return 1;
  }
  int target = 0, blocked = 0, next = between(&e, 5, 15), clears = 0, acts_from = 0;
  for (int k = 0; k < 1200 && e.status == COIL_OK; k++) {
    if (k >= next) {
      target = !target;
      next = k + (target ? between(&e, 10, 20) : between(&e, 5, 15));
      blocked = target && between(&e, 0, 1);
      clears = k + between(&e, 5, 10);
      acts_from = k + between(&e, 1, 2);
    } else if (blocked && k >= clears) {
      blocked = 0;
      acts_from = k + between(&e, 1, 2);
    }
    const int acting = k >= acts_from;
    const double v[4] = {acting && !target ? 1.0 : 0.0, acting && target && !blocked ? 1.0 : 0.0,
                         target, blocked};
    for (unsigned c = 0; c < 4 && e.status == COIL_OK; c++)
      e.status = coil_channel_push(e.coil, c, v[c]);
    if (e.status == COIL_OK) e.status = coil_step(e.coil, k / 10.0, NULL);
  }
  char path[4096];
  snprintf(path, sizeof path, "%s/blocked.coil", dir);
  if (e.status == COIL_OK) e.status = coil_mode_set(e.coil, COIL_MODE_ACT);
  if (e.status == COIL_OK) e.status = coil_save_file(e.coil, path);
  if (e.status != COIL_OK) fprintf(stderr, "make_fixtures: blocked: %s\n", coil_error_get(e.coil));
  coil_destroy(e.coil);
  return e.status == COIL_OK ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: make_fixtures DIR\n");
    return 2;
  }
  return make(argv[1], "one", 0, 600) || make(argv[1], "two", 1, 1200) ||
         make(argv[1], "empty", 1, 0) || make_blocked(argv[1]);
}
