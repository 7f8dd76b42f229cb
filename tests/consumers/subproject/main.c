/* The consumer program: the Task 1 channels, a scripted demonstration, the
 * policy for each bearing, and a feature helper (libm through libcoil).
 * Exits non-zero on any failure. */
#include <coil/coil.h>
#include <stdio.h>

static int fail(const coil_t* coil, const char* what) {
  fprintf(stderr, "consumer: %s: %s\n", what, coil_error_get(coil));
  return 1;
}

int main(void) {
  static const double moves[] = {-1, 0, 1}, bearings[] = {-1, 0, 1, 100};
  static const char* const names[] = {"rotation", "motion", "bearing"};
  static const double demo[][3] = {{0, 0, 100}, {0, 0, 1}, {1, 0, 1},   {1, 0, 1},  {0, 0, 0},
                                   {0, 1, 0},   {0, 1, 0}, {0, 0, 100}, {0, 0, -1}, {-1, 0, -1},
                                   {-1, 0, -1}, {0, 0, 0}, {0, 1, 0},   {0, 1, 0},  {0, 0, 100}};
  coil_channel_def ch[3];
  coil_t* coil = NULL;
  double t = 0, actions[2], label = 0, target[2] = {1.0, 0.0};
  coil_view_cone cone = {.struct_size = sizeof cone, .half_angle = 1.0, .ahead_half_angle = 0.1};
  int i, k, b;
  uint32_t c;
  for (i = 0; i < 3; i++) {
    if (coil_channel_def_init(&ch[i], sizeof ch[i]) != COIL_OK) return fail(NULL, "def_init");
    ch[i].kind = i < 2 ? COIL_KIND_ACTION : COIL_KIND_PERCEPTION;
    ch[i].name = names[i];
    ch[i].labels = i < 2 ? moves : bearings;
    ch[i].label_count = i < 2 ? 3 : 4;
    ch[i].rest = i < 2 ? 0 : 100;
  }
  if (coil_create(NULL, ch, 3, &coil) != COIL_OK) return fail(NULL, "coil_create");
  for (k = 0; k < 20 * 15; k++, t += 0.1) {
    for (c = 0; c < 3; c++)
      if (coil_channel_push(coil, c, demo[k % 15][c]) != COIL_OK) return fail(coil, "push");
    if (coil_step(coil, t, NULL) != COIL_OK) return fail(coil, "step");
  }
  if (coil_mode_set(coil, COIL_MODE_ACT) != COIL_OK) return fail(coil, "set_mode");
  for (b = 0; b < 4; b++) {
    /* Designated: coil_decision grows at the end (docs/ABI.md). */
    coil_decision d = {.struct_size = sizeof d, .actions = actions, .actions_capacity = 2};
    if (coil_query(coil, &bearings[b], 1, &d) != COIL_OK) return fail(coil, "query");
    printf("bearing %3g -> rotation %2g, motion %2g\n", bearings[b], actions[0], actions[1]);
  }
  if (coil_feature_classify_bearing(0, 0, 0, &cone, target, 1, &label, NULL) != COIL_OK)
    return fail(NULL, "coil_feature_classify_bearing");
  printf("libcoil %s; a target straight ahead has bearing label %g\n", coil_version_get_string(),
         label);
  return coil_destroy(coil) == COIL_OK && label == (double)COIL_BEARING_AHEAD ? 0 : 1;
}
