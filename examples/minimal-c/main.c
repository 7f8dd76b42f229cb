/* Minimal libcoil: watch the Task 1 demonstration (../demo/task1_demo.txt, or the file named
   by the first argument) with the defaults, print the learned policy: expected.txt, exactly. */
#include <coil/coil.h>
#include <stdio.h>

#define CHECK(call)                                           \
  if ((call) != COIL_OK) {                                    \
    fprintf(stderr, "%s: %s\n", #call, coil_error_get(coil)); \
    return 1;                                                 \
  }

static const char* const kOutcome[] = {"none",   "matched", "repeated",    "no match",
                                       "random", "held",    "handed back", "tree"};
static const double kMoves[] = {-1, 0, 1}, kBearings[] = {-1, 0, 1, 100};

static coil_channel_def channel(int32_t kind, const char* name, const double* labels,
                                uint32_t count, double rest) {
  coil_channel_def def;
  coil_channel_def_init(&def, sizeof def);
  def.kind = kind;
  def.name = name;
  def.labels = labels;
  def.label_count = count;
  def.rest = rest; /* perception: the value before the first tick */
  def.role = COIL_ROLE_EVENT;
  return def;
}

int main(int argc, char** argv) {
  coil_channel_def ch[3] = {channel(COIL_KIND_ACTION, "rotation", kMoves, 3, 0),
                            channel(COIL_KIND_ACTION, "motion", kMoves, 3, 0),
                            channel(COIL_KIND_PERCEPTION, "bearing", kBearings, 4, 100)};
  coil_t* coil = NULL;
  CHECK(coil_create(NULL, ch, 3, &coil));
  FILE* demo = fopen(argc > 1 ? argv[1] : TASK1_DEMO, "r");
  char line[256];
  double t, v[3];
  while (demo && fgets(line, sizeof line, demo)) {
    if (sscanf(line, "%lf %lf %lf %lf", &t, &v[0], &v[1], &v[2]) != 4) continue; /* # */
    for (uint32_t c = 0; c < 3; ++c) CHECK(coil_channel_push(coil, c, v[c]));
    CHECK(coil_step(coil, t, NULL));
  }
  if (demo == NULL) return perror("demonstration"), 1;
  fclose(demo);
  CHECK(coil_mode_set(coil, COIL_MODE_ACT));
  double perception[4], actions[4 * 2], mi[4];
  int32_t outcome[4];
  uint32_t item[4]; /* COIL_NO_ITEM (0) when none */
  coil_policy_table table = {.struct_size = sizeof table,
                             .row_capacity = 4,
                             .perception = perception,
                             .actions = actions,
                             .outcome = outcome,
                             .item_id = item,
                             .mutual_information = mi};
  CHECK(coil_policy_get(coil, &table));
  for (uint32_t r = 0; r < table.row_count; ++r)
    printf("bearing=%g -> rotation=%g motion=%g (%s, item %u, I=%.2f)\n", perception[r],
           actions[2 * r], actions[2 * r + 1], kOutcome[outcome[r]], (unsigned)item[r], mi[r]);
  return coil_destroy(coil) == COIL_OK ? 0 : 1;
}
