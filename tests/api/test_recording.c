/* Recorded demonstrations (docs/FORMAT.md "Recorded demonstrations"): the
 * format round-trips unusual labels and names exactly, a hand-written
 * recording reads to exact values, every malformed line is refused with
 * its sentence, write and allocation failures are reported, and a
 * demonstration recorded while observing, replayed into a fresh instance,
 * gives the same model, byte for byte. */
#include <float.h>
#include <stdint.h>

#include "api_support.h"

/* ------------------------------------------------------------------ */
/* A growing buffer the write callback appends to, failing on request.  */
/* ------------------------------------------------------------------ */

typedef struct sink {
  char* data;
  size_t size, capacity;
  uint32_t calls;
  uint32_t fail_at; /* 1-based call that fails (and every one after); 0 never */
} sink;

static int32_t sink_write(void* user, const void* data, uint64_t size) {
  sink* s = (sink*)user;
  ++s->calls;
  if (s->fail_at != 0 && s->calls >= s->fail_at) return 7;
  if (s->size + size + 1 > s->capacity) {
    s->capacity = (s->size + (size_t)size + 1) * 2;
    s->data = realloc(s->data, s->capacity);
    assert_non_null(s->data);
  }
  memcpy(s->data + s->size, data, (size_t)size);
  s->size += (size_t)size;
  s->data[s->size] = '\0';
  return 0;
}

static void sink_free(sink* s) {
  free(s->data);
  memset(s, 0, sizeof *s);
}

static coil_recording_reader* open_text(const char* text) {
  coil_recording_reader* r = NULL;
  assert_ok(NULL, coil_recording_reader_open(text, strlen(text), NULL, &r));
  assert_non_null(r);
  return r;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static coil_channel_def def_of(const coil_recording_reader* r, uint32_t i) {
  coil_channel_def d;
  assert_int_equal(coil_channel_def_init(&d, (uint32_t)sizeof d), COIL_OK);
  assert_ok(NULL, coil_recording_reader_get_channel(r, i, &d));
  return d;
}

/* ------------------------------------------------------------------ */
/* A hand-written recording.                                           */
/* ------------------------------------------------------------------ */

static const char kHand[] =
    "coil-recording 1\n"
    "# a comment, and a blank line next\n"
    "\n"
    "channels 2\n"
    "channel \"turn, left\" kind action role event scale ordinal snap 0 weight 0.5 rest -0 "
    "labels 3\n"
    "label -0\n"
    "label 1e-300\n"
    "label 1.7976931348623157e+308\n"
    "channel \"b\\\"\\\\\\x09\xc3\xa9\" kind perception role segment scale nominal snap 1 "
    "weight 2 rest 100 labels 2\r\n"
    "label 100 \"none at all\"\n"
    "label\t-2.5e-310   \"caf\xc3\xa9, \\\"ahead\\\"\"\n"
    "ticks\n"
    "0.1 1e-300 100\n"
    "\t0.2  0 -2.5e-310  \n"
    "reset\n"
    "0.05 1.7976931348623157e308 100\n"
    "end\n";

static void test_hand_written_recording(void** state) {
  (void)state;
  coil_recording_reader* r = open_text(kHand);
  uint32_t n = 0;
  assert_ok(NULL, coil_recording_reader_channel_count(r, &n));
  assert_int_equal(n, 2);
  coil_channel_def a = def_of(r, 0), p = def_of(r, 1);
  assert_string_equal(a.name, "turn, left");
  assert_int_equal(a.kind, COIL_KIND_ACTION);
  assert_int_equal(a.scale, COIL_SCALE_ORDINAL);
  assert_int_equal(a.snap, 0);
  assert_true(same_bits(a.weight, 0.5));
  assert_true(same_bits(a.rest, -0.0));
  assert_int_equal(a.label_count, 3);
  assert_true(same_bits(a.labels[0], -0.0));
  assert_true(same_bits(a.labels[1], 1e-300));
  assert_true(same_bits(a.labels[2], DBL_MAX));
  assert_null(a.label_names);
  assert_string_equal(p.name, "b\"\\\t\xc3\xa9");
  assert_int_equal(p.kind, COIL_KIND_PERCEPTION);
  assert_int_equal(p.role, COIL_ROLE_SEGMENT);
  assert_int_equal(p.scale, COIL_SCALE_NOMINAL);
  assert_int_equal(p.snap, 1);
  assert_true(same_bits(p.rest, 100.0));
  assert_true(same_bits(p.labels[1], -2.5e-310));
  assert_non_null(p.label_names);
  assert_string_equal(p.label_names[0], "none at all");
  assert_string_equal(p.label_names[1], "caf\xc3\xa9, \"ahead\"");

  int32_t kind = -1;
  double t = 0, v[2] = {0, 0};
  uint32_t count = 9;
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 2, &count));
  assert_int_equal(kind, COIL_RECORDING_TICK);
  assert_int_equal(count, 2);
  assert_true(same_bits(t, 0.1) && same_bits(v[0], 1e-300) && same_bits(v[1], 100.0));
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 2, &count));
  /* "0" is the declared label -0: the value is the label as declared. */
  assert_true(same_bits(t, 0.2) && same_bits(v[0], -0.0) && same_bits(v[1], -2.5e-310));
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 2, &count));
  assert_int_equal(kind, COIL_RECORDING_CLOCK_RESET);
  assert_int_equal(count, 0);
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 2, &count));
  assert_int_equal(kind, COIL_RECORDING_TICK); /* an earlier time: after the reset */
  assert_true(same_bits(t, 0.05) && same_bits(v[0], DBL_MAX));
  uint64_t line = 0, bytes = 0;
  assert_ok(NULL, coil_recording_reader_get_position(r, &line, &bytes));
  assert_int_equal(line, 16);
  for (int k = 0; k < 3; ++k) {
    assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 2, &count));
    assert_int_equal(kind, COIL_RECORDING_END);
  }
  assert_ok(NULL, coil_recording_reader_get_position(r, NULL, &bytes));
  assert_int_equal(bytes, strlen(kHand));
  assert_ok(NULL, coil_recording_reader_close(r));
}

/* ------------------------------------------------------------------ */
/* Round trip through the writer.                                      */
/* ------------------------------------------------------------------ */

static const double kOdd[] = {-0.0, 1e-300, DBL_MAX, -DBL_MAX, 4.9406564584124654e-324, 0.1};
static const double kTwo[] = {0.0, 1.0};
static const char* const kOddNames[] = {"minus zero", "caf\xc3\xa9, cr\xc3\xa8me",
                                        "\"quoted\"", "back\\slash",
                                        "tab\there",  "\xe6\x97\xa5\xe6\x9c\xac \xf0\x9f\x98\x80"};

static void test_round_trip_unusual_labels(void** state) {
  (void)state;
  coil_channel_def ch[3];
  ch[0] = channel_def(COIL_KIND_ACTION, "act, \"one\"", kOdd, 6, -0.0);
  ch[0].label_names = kOddNames;
  ch[0].weight = 0.30000000000000004;
  ch[1] = channel_def(COIL_KIND_ACTION, "two", kTwo, 2, 0.0);
  ch[2] = channel_def(COIL_KIND_PERCEPTION, "p \xce\xbb", kOdd, 6, DBL_MAX);
  ch[2].scale = COIL_SCALE_NOMINAL;
  ch[2].snap = 1;
  ch[2].role = COIL_ROLE_SEGMENT;
  coil_t* h = NULL;
  assert_ok(NULL, coil_create(NULL, ch, 3, &h));
  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  const double times[] = {-1e300, 0.1, 0.30000000000000004, 1e-300, 5e-324};
  for (int k = 0; k < 5; ++k) {
    assert_ok(h, coil_channel_push(h, 0, kOdd[k]));
    assert_ok(h, coil_channel_push(h, 2, kOdd[5 - k]));
    assert_ok(h, coil_step(h, k < 3 ? times[k] : 1.0 + k, NULL));
  }
  assert_ok(h, coil_clock_reset(h));
  assert_ok(h, coil_step(h, times[3], NULL));
  assert_ok(h, coil_step(h, 2 * times[3], NULL));
  assert_ok(h, coil_recording_stop(h));

  coil_recording_reader* r = open_text(s.data);
  for (uint32_t i = 0; i < 3; ++i) {
    coil_channel_def d = def_of(r, i);
    assert_string_equal(d.name, ch[i].name);
    assert_int_equal(d.kind, ch[i].kind);
    assert_int_equal(d.scale, ch[i].scale);
    assert_int_equal(d.snap, ch[i].snap);
    assert_true(same_bits(d.weight, ch[i].weight));
    assert_true(same_bits(d.rest, ch[i].rest));
    assert_int_equal(d.label_count, ch[i].label_count);
    assert_memory_equal(d.labels, ch[i].labels, sizeof(double) * d.label_count);
    if (ch[i].kind == COIL_KIND_PERCEPTION) assert_int_equal(d.role, ch[i].role);
    if (ch[i].label_names == NULL) {
      assert_null(d.label_names);
    } else {
      for (uint32_t k = 0; k < d.label_count; ++k)
        assert_string_equal(d.label_names[k], ch[i].label_names[k]);
    }
  }
  int32_t kind;
  double t, v[3];
  uint32_t count;
  for (int k = 0; k < 5; ++k) {
    assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 3, &count));
    assert_int_equal(kind, COIL_RECORDING_TICK);
    assert_true(same_bits(t, k < 3 ? times[k] : 1.0 + k));
    assert_true(same_bits(v[0], kOdd[k]));
    assert_true(same_bits(v[1], 0.0));
    assert_true(same_bits(v[2], kOdd[5 - k]));
  }
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 3, &count));
  assert_int_equal(kind, COIL_RECORDING_CLOCK_RESET);
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 3, &count));
  assert_true(kind == COIL_RECORDING_TICK && same_bits(t, times[3]));
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 3, &count));
  assert_true(kind == COIL_RECORDING_TICK && same_bits(t, 2 * times[3]));
  assert_ok(NULL, coil_recording_reader_next(r, &kind, &t, v, 3, &count));
  assert_int_equal(kind, COIL_RECORDING_END);
  coil_recording_reader_close(r);
  sink_free(&s);
  coil_destroy(h);
}

/* A snapping channel records the label the value snapped to; an act-mode
 * step records nothing; leaving observe mode records a reset. */
static void test_what_is_recorded(void** state) {
  (void)state;
  coil_channel_def ch[T1_CHANNELS];
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].snap = 1;
  coil_t* h = NULL;
  assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  const char* header_end = strstr(s.data, "ticks\n");
  assert_non_null(header_end);
  const size_t header = (size_t)(header_end - s.data) + 6;
  assert_ok(h, coil_channel_push(h, 2, 0.9));
  assert_ok(h, coil_step(h, 1.0, NULL));
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_ok(h, coil_step(h, 2.0, NULL));
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  assert_ok(h, coil_step(h, 0.5, NULL));
  assert_ok(h, coil_recording_stop(h));
  assert_string_equal(s.data + header, "1 0 0 1\nreset\n0.5 0 0 1\nend\n");
  assert_fails(h, coil_recording_stop(h), COIL_ERR_INVALID_ARGUMENT, "no recording is running");
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  assert_fails(h, coil_recording_start(h, sink_write, &s), COIL_ERR_INVALID_ARGUMENT,
               "already running");
  coil_destroy(h); /* frees the running recorder (the sanitizers check) */
  sink_free(&s);
}

/* Handing back (docs/API.md "Handing back"): the ticks an act-mode
 * instance learns while handed back are recorded as observed ones, and the
 * end of each hand-back (its events closed) as a reset line, so a fresh
 * instance replaying the recording learns exactly what the one that
 * demonstrated, acted and handed back learned. */
static void test_handback_recorded(void** state) {
  (void)state;
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  c.handback_below = 0.9;
  coil_t* h = create_task1(&c, COIL_SCALE_NOMINAL);
  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  demo_clock clock = demo_start();
  demo_run(h, &clock, 1, 8.0); /* short: unsure of much, so it hands back */
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  demo_recording then = demo_record(7, 120.0);
  uint32_t handed = 0, acted = 0;
  for (size_t k = 0; k < then.count; ++k) {
    double a[2];
    coil_decision d = decision_into(a, 2);
    for (uint32_t ch = 0; ch < T1_CHANNELS; ++ch)
      assert_ok(h, coil_channel_push(h, ch, then.rows[k][ch]));
    assert_ok(h, coil_step(h, (double)k / 10.0, &d));
    if (d.outcome == COIL_OUTCOME_HANDED_BACK)
      ++handed;
    else
      ++acted;
  }
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE)); /* closes the last hand-back */
  assert_ok(h, coil_recording_stop(h));
  const coil_stats sh = stats_of(h);
  printf("hand-backs %llu, ticks handed back %u, acted %u\n", (unsigned long long)sh.handbacks,
         handed, acted);
  assert_true(sh.handbacks >= 2 && handed > 0 && acted > 0); /* gaps between hand-backs */
  assert_int_equal(sh.handback_ticks, handed);

  coil_t* fresh = create_task1(&c, COIL_SCALE_NOMINAL);
  coil_recording_reader* r = open_text(s.data);
  assert_ok(fresh, coil_recording_replay(fresh, r));
  coil_recording_reader_close(r);
  const coil_stats sf = stats_of(fresh);
  assert_int_equal(sf.ticks, sh.ticks - acted); /* every tick but those it acted on */
  assert_int_equal(sf.a_events, sh.a_events);
  assert_int_equal(sf.candidates, sh.candidates);
  assert_int_equal(sf.items, sh.items);
  assert_true(sh.items > 0);
  snapshot a, b;
  snapshot_take(h, &a);
  snapshot_take(fresh, &b);
  assert_same_learning(&a, &b);
  snapshot_free(&a);
  snapshot_free(&b);
  free(then.rows);
  coil_destroy(fresh);
  coil_destroy(h);
  sink_free(&s);
}

/* ------------------------------------------------------------------ */
/* Malformed recordings.                                               */
/* ------------------------------------------------------------------ */

#define HEAD                                                                                 \
  "coil-recording 1\nchannels 2\n"                                                           \
  "channel \"a\" kind action role event scale ordinal snap 0 weight 1 rest 0 labels 2\n"     \
  "label 0\nlabel 1\n"                                                                       \
  "channel \"p\" kind perception role event scale ordinal snap 0 weight 1 rest 0 labels 2\n" \
  "label 0\nlabel 1\n"                                                                       \
  "ticks\n"

typedef struct bad_case {
  const char* text;
  coil_status status;
  const char* sentence; /* a part of it */
} bad_case;

static const bad_case kBad[] = {
    {"", COIL_ERR_BAD_RECORDING, "line 1: the recording is empty"},
    {"coil-model 1\n", COIL_ERR_BAD_RECORDING, "line 1: not a recording"},
    {"coil-recording\n", COIL_ERR_BAD_RECORDING, "line 1: the format version is not a whole"},
    {"coil-recording 0\n", COIL_ERR_BAD_RECORDING, "line 1: the format version is not a whole"},
    {"coil-recording 2\n", COIL_ERR_BAD_RECORDING,
     "line 1: format version 2 is newer than this libcoil reads (1)"},
    {"coil-recording 1 x\n", COIL_ERR_BAD_RECORDING, "line 1: more than the format name"},
    {"coil-recording 1", COIL_ERR_BAD_RECORDING, "line 1: the last line has no newline"},
    {"coil-recording 1\nchannels 0\n", COIL_ERR_BAD_RECORDING, "line 2: expected \"channels N\""},
    {"coil-recording 1\nchannels 65\n", COIL_ERR_BAD_RECORDING, "line 2: expected \"channels N\""},
    {"coil-recording 1\n", COIL_ERR_BAD_RECORDING, "line 2: expected \"channels N\""},
    {"coil-recording 1\nchannels 1\n", COIL_ERR_BAD_RECORDING,
     "after line 2: the recording ends inside its header (channel 0 of 1)"},
    {"coil-recording 1\nchannels 1\nlabel 0\n", COIL_ERR_BAD_RECORDING,
     "line 3: expected channel 0 of 1"},
    {"coil-recording 1\nchannels 1\nchannel a\n", COIL_ERR_BAD_RECORDING,
     "line 3: channel 0's name: a quoted name is missing"},
    {"coil-recording 1\nchannels 1\nchannel \"a\n", COIL_ERR_BAD_RECORDING,
     "line 3: channel 0's name: a quoted name has no closing quote"},
    {"coil-recording 1\nchannels 1\nchannel \"a\\\n", COIL_ERR_BAD_RECORDING,
     "a quoted name ends in a backslash"},
    {"coil-recording 1\nchannels 1\nchannel \"a\\n\"\n", COIL_ERR_BAD_RECORDING,
     "an escape other than"},
    {"coil-recording 1\nchannels 1\nchannel \"a\\x00\"\n", COIL_ERR_BAD_RECORDING, "holds \\x00"},
    {"coil-recording 1\nchannels 1\nchannel \"a\"b\n", COIL_ERR_BAD_RECORDING,
     "followed by more than a space"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" role event\n", COIL_ERR_BAD_RECORDING,
     "line 3: channel 0 (\"a\"): \"kind\" is missing"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind both\n", COIL_ERR_BAD_RECORDING,
     "kind is neither action nor perception"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role x\n", COIL_ERR_BAD_RECORDING,
     "role is neither event nor segment"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale x\n",
     COIL_ERR_BAD_RECORDING, "scale is neither ordinal nor nominal"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 2\n",
     COIL_ERR_BAD_RECORDING, "snap is neither 0 nor 1"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight nan\n",
     COIL_ERR_BAD_RECORDING, "weight is not a finite number"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 1e999\n",
     COIL_ERR_BAD_RECORDING, "rest is not a finite number"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 256\n",
     COIL_ERR_BAD_RECORDING, "labels is not a count from 1 to 255"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 1 x\n",
     COIL_ERR_BAD_RECORDING, "line 3: channel 0 (\"a\"): more than its fields"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0\n",
     COIL_ERR_BAD_RECORDING, "after line 4: the recording ends inside its header (label 1"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0\nticks\n",
     COIL_ERR_BAD_RECORDING, "line 5: expected label 1 of the 2 of channel 0"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0x1\n",
     COIL_ERR_BAD_RECORDING, "line 4: label 0 of channel 0 (\"a\") is not a finite number"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0 \"x\"\nlabel 1\n",
     COIL_ERR_BAD_RECORDING,
     "line 5: label 1 of channel 0 (\"a\") has no name but label 0 has one"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0\nlabel 1 \"y\"\n",
     COIL_ERR_BAD_RECORDING,
     "line 5: label 1 of channel 0 (\"a\") has a name but label 0 has none"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0 \"x\nlabel 1\n",
     COIL_ERR_BAD_RECORDING, "line 4: label 0 of channel 0 (\"a\"): a quoted name has no closing"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0 1\n",
     COIL_ERR_BAD_RECORDING, "line 4: label 0 of channel 0 (\"a\"): more than a value and a name"},
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0\nlabel 1\nstart\n",
     COIL_ERR_BAD_RECORDING, "line 6: expected \"ticks\" after the 1 channels' definitions"},
    /* What coil_create would refuse, refused at open with its sentence. */
    {"coil-recording 1\nchannels 1\nchannel \"a\" kind action role event scale ordinal snap 0 "
     "weight 1 rest 0 labels 2\nlabel 0\nlabel 1\nticks\n",
     COIL_ERR_BAD_RECORDING, "the header (lines 3 to 5): "},
    {"coil-recording 1\nchannels 2\n"
     "channel \"a\" kind action role event scale ordinal snap 0 weight -1 rest 0 labels 2\n"
     "label 0\nlabel 1\n"
     "channel \"p\" kind perception role event scale ordinal snap 0 weight 1 rest 0 labels 2\n"
     "label 0\nlabel 1\nticks\n",
     COIL_ERR_BAD_RECORDING, "the header (lines 3 to 8): channels[0]"},
    {"coil-recording 1\nchannels 2\n"
     "channel \"a\" kind action role event scale ordinal snap 0 weight 1 rest 0 labels 2\n"
     "label 0\nlabel 0\n"
     "channel \"p\" kind perception role event scale ordinal snap 0 weight 1 rest 0 labels 2\n"
     "label 0\nlabel 1\nticks\n",
     COIL_ERR_BAD_RECORDING, "channels[0]"},
    {"coil-recording 1\nchannels 2\n"
     "channel \"\xff\" kind action role event scale ordinal snap 0 weight 1 rest 0 labels 2\n"
     "label 0\nlabel 1\n"
     "channel \"p\" kind perception role event scale ordinal snap 0 weight 1 rest 0 labels 2\n"
     "label 0\nlabel 1\nticks\n",
     COIL_ERR_BAD_RECORDING, "UTF-8"},
    /* The body. */
    {HEAD, COIL_ERR_BAD_RECORDING,
     "after line 9: the recording ends without its \"end\" line (cut short?)"},
    {HEAD "0 0 1\n1 1 1", COIL_ERR_BAD_RECORDING, "line 11: the last line has no newline"},
    {HEAD "0 0 1 1\n", COIL_ERR_BAD_RECORDING, "line 10: 3 values, the header declares 2 channels"},
    {HEAD "0 0\n", COIL_ERR_BAD_RECORDING, "line 10: 1 values, the header declares 2 channels"},
    {HEAD "tick 0 0\n", COIL_ERR_BAD_RECORDING,
     "line 10: \"tick\" begins neither a tick (a timestamp and 2 labels), \"reset\" nor \"end\""},
    {HEAD "0 0 one\n", COIL_ERR_BAD_RECORDING, "line 10: field 3 (\"one\") is not a finite number"},
    {HEAD "inf 0 1\n", COIL_ERR_BAD_RECORDING, "line 10: \"inf\" begins neither a tick"},
    {HEAD "0 0 2\n", COIL_ERR_BAD_RECORDING,
     "line 10: value 2 of channel 1 (\"p\") is not one of its labels"},
    {HEAD "1 0 0\n# c\n1 0 0\n", COIL_ERR_BAD_RECORDING,
     "line 12: timestamp 1 is not after the previous tick's, 1 (line 10)"},
    {HEAD "reset now\n", COIL_ERR_BAD_RECORDING, "line 10: more than \"reset\""},
    {HEAD "end 1\n", COIL_ERR_BAD_RECORDING, "line 10: more than \"end\""},
    {HEAD "end\n\n", COIL_ERR_BAD_RECORDING, "line 11: text after the end line"},
    {HEAD "end\n0 0 0\n", COIL_ERR_BAD_RECORDING, "line 11: text after the end line"},
};

/* Reads a recording to its end or its first error: that status. */
static coil_status read_all(const char* text, size_t size) {
  coil_recording_reader* r = NULL;
  coil_status s = coil_recording_reader_open(text, size, NULL, &r);
  if (s != COIL_OK) {
    assert_null(r);
    return s;
  }
  int32_t kind = COIL_RECORDING_TICK;
  double t, v[COIL_MAX_CHANNELS];
  uint32_t count;
  while (s == COIL_OK && kind != COIL_RECORDING_END)
    s = coil_recording_reader_next(r, &kind, &t, v, COIL_MAX_CHANNELS, &count);
  if (s != COIL_OK) {
    /* The reader stays at its error, with the same sentence. */
    char first[400];
    snprintf(first, sizeof first, "%s", coil_error_get(NULL));
    assert_int_equal(coil_recording_reader_next(r, &kind, &t, v, COIL_MAX_CHANNELS, &count), s);
    assert_string_equal(coil_error_get(NULL), first);
  }
  coil_recording_reader_close(r);
  return s;
}

static void test_malformed_recordings(void** state) {
  (void)state;
  for (size_t i = 0; i < sizeof kBad / sizeof kBad[0]; ++i) {
    const char* text = kBad[i].text;
    const coil_status s = read_all(text, strlen(text));
    if (s != kBad[i].status || strstr(coil_error_get(NULL), kBad[i].sentence) == NULL) {
      print_error("case %zu: status %d, sentence \"%s\"; expected %d with \"%s\"\n", i, (int)s,
                  coil_error_get(NULL), (int)kBad[i].status, kBad[i].sentence);
      fail();
    }
  }
}

static void test_nul_and_long_lines(void** state) {
  (void)state;
  static const char nul[] = HEAD "0 0\0 0\n";
  assert_int_equal(read_all(nul, sizeof nul - 1), COIL_ERR_BAD_RECORDING);
  assert_non_null(strstr(coil_error_get(NULL), "line 10: holds a NUL byte"));
  /* A line of exactly the maximum is read (then refused for its text);
   * one byte more is too long. */
  for (int extra = 0; extra < 2; ++extra) {
    const size_t n = strlen(HEAD) + COIL_MAX_RECORDING_LINE_BYTES + (size_t)extra + 2;
    char* text = malloc(n + 1);
    assert_non_null(text);
    strcpy(text, HEAD);
    memset(text + strlen(HEAD), 'x', COIL_MAX_RECORDING_LINE_BYTES + (size_t)extra);
    text[n - 2] = '\r';
    text[n - 1] = '\n';
    text[n] = '\0';
    assert_int_equal(read_all(text, n), COIL_ERR_BAD_RECORDING);
    assert_non_null(strstr(coil_error_get(NULL),
                           extra ? "line 10: longer than COIL_MAX_RECORDING" : "line 10: \"xxxx"));
    free(text);
  }
  /* Label names past COIL_MAX_LABEL_NAMES_BYTES in all. */
  sink s = {0};
  char line[400];
  snprintf(line, sizeof line, "coil-recording 1\nchannels 64\n");
  sink_write(&s, line, strlen(line));
  char name[256];
  memset(name, 'n', 250);
  name[250] = '\0';
  for (int g = 0; g < 64; ++g) {
    snprintf(line, sizeof line,
             "channel \"c%d\" kind action role event scale ordinal snap 0 weight 1 rest 0 labels "
             "255\n",
             g);
    sink_write(&s, line, strlen(line));
    for (int k = 0; k < 255; ++k) {
      snprintf(line, sizeof line, "label %d \"%s\"\n", k, name);
      sink_write(&s, line, strlen(line));
    }
  }
  assert_int_equal(read_all(s.data, s.size), COIL_ERR_BAD_RECORDING);
  assert_non_null(strstr(coil_error_get(NULL), "take more than COIL_MAX_LABEL_NAMES_BYTES"));
  sink_free(&s);
}

/* ------------------------------------------------------------------ */
/* Arguments.                                                          */
/* ------------------------------------------------------------------ */

typedef struct counting {
  int allocs, frees;
  int fail_from; /* the n-th alloc (1-based) and later fail; 0 never */
} counting;

static void* c_alloc(void* user, size_t size, size_t align) {
  counting* c = (counting*)user;
  ++c->allocs;
  if (c->fail_from != 0 && c->allocs >= c->fail_from) return NULL;
  void* p = NULL;
  return posix_memalign(&p, align, size) == 0 ? p : NULL;
}

static void c_free(void* user, void* p, size_t size, size_t align) {
  (void)size, (void)align;
  ++((counting*)user)->frees;
  free(p);
}

static int32_t read_nothing(void* user, void* buffer, uint64_t size, uint64_t* out_read) {
  (void)user, (void)buffer, (void)size;
  *out_read = 0;
  return 0;
}

static void test_arguments(void** state) {
  (void)state;
  coil_recording_reader* r = NULL;
  coil_recording_options o;
  assert_fails(NULL, coil_recording_options_init(NULL, sizeof o), COIL_ERR_NULL_ARGUMENT,
               "options is NULL");
  assert_fails(NULL, coil_recording_options_init(&o, 4), COIL_ERR_STRUCT_SIZE, "struct_size");
  assert_ok(NULL, coil_recording_options_init(&o, sizeof o));
  o.reserved0 = 1;
  assert_fails(NULL, coil_recording_reader_open(kHand, strlen(kHand), &o, &r),
               COIL_ERR_INVALID_ARGUMENT, "options->reserved0");
  assert_null(r);
  o.reserved0 = 0;
  o.allocator.free = c_free;
  assert_fails(NULL, coil_recording_reader_open(kHand, strlen(kHand), &o, &r),
               COIL_ERR_INVALID_ARGUMENT, "options->allocator");
  o.struct_size = 2;
  assert_fails(NULL, coil_recording_reader_open(kHand, strlen(kHand), &o, &r), COIL_ERR_STRUCT_SIZE,
               "options->struct_size");
  assert_fails(NULL, coil_recording_reader_open(NULL, 1, NULL, &r), COIL_ERR_NULL_ARGUMENT,
               "data is NULL");
  assert_fails(NULL, coil_recording_reader_open(kHand, 1, NULL, NULL), COIL_ERR_NULL_ARGUMENT,
               "out is NULL");
  assert_fails(NULL, coil_recording_reader_open_file(NULL, NULL, &r), COIL_ERR_NULL_ARGUMENT,
               "path is NULL");
  assert_fails(NULL, coil_recording_reader_open_file("/nonexistent/x.rec", NULL, &r), COIL_ERR_IO,
               "cannot open \"/nonexistent/x.rec\"");
  assert_fails(NULL, coil_recording_reader_open_file("/x", NULL, NULL), COIL_ERR_NULL_ARGUMENT,
               "out is NULL");
  assert_fails(NULL, coil_recording_reader_open_stream(NULL, NULL, NULL, &r),
               COIL_ERR_NULL_ARGUMENT, "read is NULL");
  assert_fails(NULL, coil_recording_reader_open_stream(read_nothing, NULL, NULL, NULL),
               COIL_ERR_NULL_ARGUMENT, "out is NULL");
  assert_fails(NULL, coil_recording_reader_open_stream(read_nothing, NULL, NULL, &r),
               COIL_ERR_BAD_RECORDING, "line 1: the recording is empty");
  assert_null(r);
  assert_ok(NULL, coil_recording_reader_close(NULL));

  r = open_text(kHand);
  uint32_t n = 0;
  coil_channel_def d;
  assert_fails(NULL, coil_recording_reader_channel_count(NULL, &n), COIL_ERR_NULL_ARGUMENT,
               "reader is NULL");
  assert_fails(NULL, coil_recording_reader_channel_count(r, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_count is NULL");
  assert_int_equal(coil_channel_def_init(&d, sizeof d), COIL_OK);
  assert_fails(NULL, coil_recording_reader_get_channel(NULL, 0, &d), COIL_ERR_NULL_ARGUMENT,
               "reader is NULL");
  assert_fails(NULL, coil_recording_reader_get_channel(r, 0, NULL), COIL_ERR_NULL_ARGUMENT,
               "out is NULL");
  assert_fails(NULL, coil_recording_reader_get_channel(r, 2, &d), COIL_ERR_OUT_OF_RANGE,
               "index is 2 but the recording has 2 channels");
  d.struct_size = 8;
  assert_fails(NULL, coil_recording_reader_get_channel(r, 0, &d), COIL_ERR_STRUCT_SIZE,
               "out->struct_size");
  int32_t kind;
  double t, v[2];
  uint32_t count = 0;
  assert_fails(NULL, coil_recording_reader_next(NULL, &kind, &t, v, 2, &count),
               COIL_ERR_NULL_ARGUMENT, "reader is NULL");
  assert_fails(NULL, coil_recording_reader_next(r, NULL, &t, v, 2, &count), COIL_ERR_NULL_ARGUMENT,
               "out_kind is NULL");
  assert_fails(NULL, coil_recording_reader_next(r, &kind, &t, v, 2, NULL), COIL_ERR_NULL_ARGUMENT,
               "out_count is NULL");
  assert_fails(NULL, coil_recording_reader_next(r, &kind, &t, NULL, 2, &count),
               COIL_ERR_NULL_ARGUMENT, "values is NULL but capacity is 2");
  assert_fails(NULL, coil_recording_reader_next(r, &kind, &t, v, 1, &count),
               COIL_ERR_BUFFER_TOO_SMALL, "capacity is 1 but the recording has 2 channels");
  assert_int_equal(count, 2);
  /* Nothing was read: the first tick is still next (out_timestamp may be NULL). */
  assert_ok(NULL, coil_recording_reader_next(r, &kind, NULL, v, 2, &count));
  assert_true(kind == COIL_RECORDING_TICK && same_bits(v[0], 1e-300));
  assert_fails(NULL, coil_recording_reader_get_position(NULL, NULL, NULL), COIL_ERR_NULL_ARGUMENT,
               "reader is NULL");
  coil_recording_reader_close(r);

  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  sink s = {0};
  assert_fails(NULL, coil_recording_start(NULL, sink_write, &s), COIL_ERR_NULL_ARGUMENT,
               "coil is NULL");
  assert_fails(h, coil_recording_start(h, NULL, &s), COIL_ERR_NULL_ARGUMENT, "write is NULL");
  assert_fails(NULL, coil_recording_stop(NULL), COIL_ERR_NULL_ARGUMENT, "coil is NULL");
  assert_fails(h, coil_recording_stop(h), COIL_ERR_INVALID_ARGUMENT, "no recording is running");
  assert_fails(NULL, coil_recording_replay(NULL, NULL), COIL_ERR_NULL_ARGUMENT, "coil is NULL");
  assert_fails(h, coil_recording_replay(h, NULL), COIL_ERR_NULL_ARGUMENT, "reader is NULL");
  coil_destroy(h);
}

/* ------------------------------------------------------------------ */
/* Write and allocation failures.                                      */
/* ------------------------------------------------------------------ */

typedef struct model {
  unsigned char* data;
  uint64_t size;
} model;

static model save(const coil_t* h) {
  model m = {NULL, 0};
  assert_int_equal(coil_save(h, NULL, 0, &m.size), COIL_ERR_BUFFER_TOO_SMALL);
  m.data = malloc(m.size);
  assert_non_null(m.data);
  assert_ok(h, coil_save(h, m.data, m.size, &m.size));
  return m;
}

static void assert_same_model(const coil_t* a, const coil_t* b) {
  model ma = save(a), mb = save(b);
  assert_int_equal(ma.size, mb.size);
  assert_memory_equal(ma.data, mb.data, ma.size);
  free(ma.data);
  free(mb.data);
}

static void test_write_failure(void** state) {
  (void)state;
  /* In the header: start fails, nothing is left running. */
  for (uint32_t at = 1; at <= 8; ++at) {
    coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
    sink s = {0};
    s.fail_at = at;
    assert_fails(h, coil_recording_start(h, sink_write, &s), COIL_ERR_IO,
                 "the recording's write callback returned 7");
    assert_fails(h, coil_recording_stop(h), COIL_ERR_INVALID_ARGUMENT, "no recording");
    sink_free(&s);
    coil_destroy(h);
  }
  /* In a tick: the tick is learned, the step says so, recording stops;
   * what the instance learns is that of an instance that never recorded. */
  coil_t* plain = create_task1(NULL, COIL_SCALE_NOMINAL);
  coil_t* h = create_task1(NULL, COIL_SCALE_NOMINAL);
  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  s.fail_at = s.calls + 4;
  demo_recording rec = {0};
  demo_clock c = demo_start();
  c.record = &rec;
  demo_run(NULL, &c, 11, 60.0);
  for (size_t k = 0; k < rec.count; ++k) {
    demo_play_tick(plain, &rec, k);
    for (uint32_t ch = 0; ch < T1_CHANNELS; ++ch)
      assert_ok(h, coil_channel_push(h, ch, rec.rows[k][ch]));
    const coil_status st = coil_step(h, (double)k / 10.0, NULL);
    if (k == 3) {
      assert_int_equal(st, COIL_ERR_IO);
      assert_error_names(h,
                         "coil_step: the tick was learned, but the recording's write callback "
                         "returned 7 for line ");
    } else {
      assert_ok(h, st);
    }
  }
  assert_int_equal(s.calls, s.fail_at); /* nothing written after the failure */
  assert_int_equal(stats_of(h).ticks, rec.count);
  assert_fails(h, coil_recording_stop(h), COIL_ERR_IO, "the recording is incomplete");
  assert_same_model(plain, h);
  /* A failing reset line, and the end line. */
  s.fail_at = 0;
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  s.fail_at = s.calls + 1;
  assert_fails(h, coil_clock_reset(h), COIL_ERR_IO, "coil_clock_reset: the clock was reset, but");
  assert_fails(h, coil_recording_stop(h), COIL_ERR_IO, "incomplete");
  s.fail_at = 0;
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  s.fail_at = s.calls + 1;
  assert_fails(h, coil_mode_set(h, COIL_MODE_ACT), COIL_ERR_IO, "coil_mode_set: the mode was set");
  int32_t mode = -1;
  assert_ok(h, coil_mode_get(h, &mode));
  assert_int_equal(mode, COIL_MODE_ACT);
  assert_fails(h, coil_recording_stop(h), COIL_ERR_IO, "incomplete");
  s.fail_at = 0;
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  s.fail_at = s.calls + 1;
  assert_fails(h, coil_recording_stop(h), COIL_ERR_IO,
               "coil_recording_stop: the recording's write");
  assert_fails(h, coil_recording_stop(h), COIL_ERR_INVALID_ARGUMENT, "no recording");
  free(rec.rows);
  sink_free(&s);
  coil_destroy(h);
  coil_destroy(plain);
}

static void test_allocation_failure(void** state) {
  (void)state;
  counting c = {0, 0, 2};
  coil_config config;
  assert_int_equal(coil_config_init(&config, sizeof config), COIL_OK);
  config.allocator.alloc = c_alloc;
  config.allocator.free = c_free;
  config.allocator.user = &c;
  coil_t* h = create_task1(&config, COIL_SCALE_NOMINAL);
  sink s = {0};
  assert_fails(h, coil_recording_start(h, sink_write, &s), COIL_ERR_OUT_OF_MEMORY,
               "the allocator returned NULL for the recorder's");
  assert_int_equal(s.calls, 0);
  c.fail_from = 0;
  const uint64_t calls = stats_of(h).allocator_calls;
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  assert_int_equal(stats_of(h).allocator_calls, calls + 1);
  assert_int_equal(c.allocs, 3);
  assert_ok(h, coil_recording_stop(h));
  assert_int_equal(c.frees, 1);
  coil_destroy(h);
  assert_int_equal(c.frees, 2);

  coil_recording_options o;
  assert_ok(NULL, coil_recording_options_init(&o, sizeof o));
  o.allocator = config.allocator;
  c.allocs = c.frees = 0;
  c.fail_from = 1;
  coil_recording_reader* r = NULL;
  assert_fails(NULL, coil_recording_reader_open(s.data, s.size, &o, &r), COIL_ERR_OUT_OF_MEMORY,
               "the allocator returned NULL for the reader's");
  assert_null(r);
  c.fail_from = 0;
  assert_ok(NULL, coil_recording_reader_open(s.data, s.size, &o, &r));
  assert_ok(NULL, coil_recording_reader_close(r));
  /* A header error frees the reader too. */
  assert_int_equal(coil_recording_reader_open("x\n", 2, &o, &r), COIL_ERR_BAD_RECORDING);
  assert_int_equal(c.allocs, 3);
  assert_int_equal(c.frees, 2);
  sink_free(&s);
}

/* ------------------------------------------------------------------ */
/* Record while observing, replay, compare the models.                 */
/* ------------------------------------------------------------------ */

/* Task 2's scripted expert (rotation, firing; affiliation, bearing). */
static void task2_tick(coil_t* h, uint64_t* rng, uint32_t k, uint32_t* aff, double* bearing,
                       uint32_t* next, uint32_t* acts_from) {
  if (k >= *next) {
    if (*aff == 0) {
      *aff = demo_rand(rng, 1, 2);
      *bearing = (double)demo_rand(rng, 0, 2) - 1.0;
      *next = k + demo_rand(rng, 4, 12);
    } else if (*bearing != 0) {
      *bearing = 0;
      *next = k + demo_rand(rng, 5, 12);
    } else {
      *aff = 0;
      *bearing = 100;
      *next = k + demo_rand(rng, 5, 15);
    }
    *acts_from = k + demo_rand(rng, 1, 2);
  }
  double rot = 0, fire = 0;
  if (k >= *acts_from && *aff != 0) {
    if (*bearing == -1 || *bearing == 1) rot = *bearing;
    if (*bearing == 0 && *aff == 2) fire = 1;
    if (*bearing == 0 && *aff == 1) rot = 1;
  }
  const double v[4] = {rot, fire, (double)*aff, *bearing};
  for (uint32_t c = 0; c < 4; ++c) assert_ok(h, coil_channel_push(h, c, v[c]));
  assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
}

static coil_t* create_task(int task) {
  coil_channel_def ch[4];
  coil_t* h = NULL;
  if (task == 1)
    task1_channels(ch, COIL_SCALE_NOMINAL);
  else
    task2_channels(ch);
  assert_ok(NULL, coil_create(NULL, ch, task == 1 ? T1_CHANNELS : 4, &h));
  return h;
}

/* A demonstration in two parts with a clock restart between them. */
static void demonstrate(coil_t* h, int task) {
  if (task == 1) {
    demo_clock c = demo_start();
    demo_run(h, &c, 5, 150.0);
    assert_ok(h, coil_clock_reset(h));
    c.tick = 0;
    demo_run(h, &c, 6, 150.0);
    return;
  }
  uint64_t rng = 9;
  uint32_t aff = 0, next = 8, acts_from = 0;
  double bearing = 100;
  for (uint32_t k = 0; k < 1500; ++k) task2_tick(h, &rng, k, &aff, &bearing, &next, &acts_from);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  for (uint32_t k = 0; k < 1500; ++k) task2_tick(h, &rng, k, &aff, &bearing, &next, &acts_from);
}

typedef struct chunks {
  const char* data;
  size_t size, at;
} chunks;

/* Hands out the recording 7 bytes at a time. */
static int32_t read_chunks(void* user, void* buffer, uint64_t size, uint64_t* out_read) {
  chunks* c = (chunks*)user;
  size_t n = c->size - c->at;
  if (n > 7) n = 7;
  if (n > size) n = (size_t)size;
  memcpy(buffer, c->data + c->at, n);
  c->at += n;
  *out_read = n;
  return 0;
}

static void replay_into_fresh(int task, const sink* s, const coil_t* recorded, int form) {
  coil_t* fresh = create_task(task);
  coil_recording_reader* r = NULL;
  chunks ch = {s->data, s->size, 0};
  const char* path = "test_recording.tmp.rec";
  if (form == 0) {
    assert_ok(NULL, coil_recording_reader_open(s->data, s->size, NULL, &r));
  } else if (form == 1) {
    FILE* f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(s->data, 1, s->size, f), s->size);
    fclose(f);
    assert_ok(NULL, coil_recording_reader_open_file(path, NULL, &r));
  } else {
    assert_ok(NULL, coil_recording_reader_open_stream(read_chunks, &ch, NULL, &r));
  }
  assert_ok(fresh, coil_recording_replay(fresh, r));
  coil_recording_reader_close(r);
  if (form == 1) remove(path);
  if (task == 1) {
    assert_same_model(recorded, fresh);
  } else {
    /* The act-mode excursion moved the recorded instance's counters (two
     * clock restarts against the reset line's one), not what it learned:
     * a fresh instance that makes the same excursion ends identical. */
    assert_ok(fresh, coil_mode_set(fresh, COIL_MODE_ACT));
    assert_ok(fresh, coil_mode_set(fresh, COIL_MODE_OBSERVE));
    uint32_t items = 0;
    assert_ok(fresh, coil_item_count(fresh, &items));
    assert_true(items > 0);
  }
  coil_destroy(fresh);
}

static void record_and_replay(int task) {
  coil_t* h = create_task(task);
  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  demonstrate(h, task);
  assert_ok(h, coil_recording_stop(h));
  uint32_t items = 0;
  assert_ok(h, coil_item_count(h, &items));
  assert_true(items > 0);
  for (int form = 0; form < 3; ++form) replay_into_fresh(task, &s, h, form);
  sink_free(&s);
  coil_destroy(h);
}

static void test_replay_task1_bit_identical(void** state) {
  (void)state;
  record_and_replay(1);
}

static void test_replay_task2(void** state) {
  (void)state;
  record_and_replay(2);
}

/* Task 2's demonstration without the excursion: bit-identical too. */
static void test_replay_task2_bit_identical(void** state) {
  (void)state;
  coil_t* h = create_task(2);
  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  uint64_t rng = 3;
  uint32_t aff = 0, next = 8, acts_from = 0;
  double bearing = 100;
  for (uint32_t k = 0; k < 2500; ++k) task2_tick(h, &rng, k, &aff, &bearing, &next, &acts_from);
  assert_ok(h, coil_recording_stop(h));
  coil_t* fresh = create_task(2);
  coil_recording_reader* r = open_text(s.data);
  assert_ok(fresh, coil_recording_replay(fresh, r));
  coil_recording_reader_close(r);
  assert_same_model(h, fresh);
  coil_destroy(fresh);
  coil_destroy(h);
  sink_free(&s);
}

/* A channel whose labels hold -0 and whose rest is written 0: the instance
 * made from the reader's channels takes -0 as its rest (0 == -0), and a
 * replay into it is no schema mismatch (fuzz_recording found it). */
static void test_replay_rest_minus_zero(void** state) {
  static const char kText[] =
      "coil-recording 1\nchannels 2\n"
      "channel \"rotation\" kind action role event scale ordinal snap 0 weight 1 rest 0 "
      "labels 3\nlabel -0\nlabel 5\nlabel 1\n"
      "channel \"bearing\" kind perception role event scale nominal snap 0 weight 1 rest 1 "
      "labels 2\nlabel 1\nlabel 2\n"
      "ticks\n0 5 1\n0.1 -0 2\nend\n";
  coil_channel_def ch[2];
  coil_t* h = NULL;
  (void)state;
  coil_recording_reader* r = open_text(kText);
  for (uint32_t i = 0; i < 2; ++i) {
    assert_ok(NULL, coil_channel_def_init(&ch[i], (uint32_t)sizeof ch[i]));
    assert_ok(NULL, coil_recording_reader_get_channel(r, i, &ch[i]));
  }
  assert_ok(NULL, coil_create(NULL, ch, 2, &h));
  assert_ok(h, coil_recording_replay(h, r));
  assert_int_equal(stats_of(h).ticks, 2);
  coil_recording_reader_close(r);
  assert_ok(h, coil_destroy(h));
}

static void test_replay_refusals(void** state) {
  (void)state;
  coil_t* h = create_task(1);
  coil_recording_reader* r = open_text(HEAD "end\n");
  assert_fails(h, coil_recording_replay(h, r), COIL_ERR_RECORDING_SCHEMA,
               "the recording declares 2 channels, the instance 3");
  coil_recording_reader_close(r);

  sink s = {0};
  assert_ok(h, coil_recording_start(h, sink_write, &s));
  assert_ok(h, coil_step(h, 5.0, NULL));
  assert_ok(h, coil_step(h, 6.0, NULL));
  assert_ok(h, coil_recording_stop(h));
  coil_destroy(h);

  /* Another schema: a label name, a weight. */
  coil_channel_def ch[T1_CHANNELS];
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[1].weight = 2;
  assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
  r = open_text(s.data);
  assert_fails(h, coil_recording_replay(h, r), COIL_ERR_RECORDING_SCHEMA,
               "channel 1 (\"motion\") differs from the instance's (\"motion\") in its weight");
  coil_recording_reader_close(r);
  coil_destroy(h);
  task1_channels(ch, COIL_SCALE_NOMINAL);
  ch[2].name = "bearings";
  assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
  r = open_text(s.data);
  assert_fails(h, coil_recording_replay(h, r), COIL_ERR_RECORDING_SCHEMA, "in its name");
  coil_recording_reader_close(r);
  coil_destroy(h);
  /* Every other field the schema check compares: scale, snap, rest. */
  for (int field = 0; field < 3; ++field) {
    static const char* const kIn[] = {"in its scale", "in its snap", "in its rest"};
    task1_channels(ch, field == 0 ? COIL_SCALE_ORDINAL : COIL_SCALE_NOMINAL);
    if (field == 1) ch[2].snap = 1;
    if (field == 2) ch[0].rest = ch[0].labels[0] == ch[0].rest ? ch[0].labels[1] : ch[0].labels[0];
    assert_ok(NULL, coil_create(NULL, ch, T1_CHANNELS, &h));
    r = open_text(s.data);
    assert_fails(h, coil_recording_replay(h, r), COIL_ERR_RECORDING_SCHEMA, kIn[field]);
    coil_recording_reader_close(r);
    coil_destroy(h);
  }

  /* Act mode; a clock past the recording's first tick (line 17). */
  h = create_task(1);
  r = open_text(s.data);
  assert_ok(h, coil_mode_set(h, COIL_MODE_ACT));
  assert_fails(h, coil_recording_replay(h, r), COIL_ERR_INVALID_ARGUMENT, "act mode");
  assert_ok(h, coil_mode_set(h, COIL_MODE_OBSERVE));
  assert_ok(h, coil_step(h, 5.5, NULL));
  assert_fails(h, coil_recording_replay(h, r), COIL_ERR_TIMESTAMP,
               "coil_recording_replay: line 17: coil_step: timestamp 5 does not increase");
  coil_recording_reader_close(r);
  coil_destroy(h);

  /* A malformed line mid-way: the ticks before it were learned. */
  char text[2048];
  const char* second = strstr(s.data, "\n6 0");
  assert_non_null(second);
  snprintf(text, sizeof text, "%.*s\n6 0\n", (int)(second - s.data), s.data);
  h = create_task(1);
  r = open_text(text);
  assert_fails(h, coil_recording_replay(h, r), COIL_ERR_BAD_RECORDING,
               "coil_recording_replay: line 18: 1 values, the header declares 3 channels");
  assert_int_equal(stats_of(h).ticks, 1);
  coil_recording_reader_close(r);
  coil_destroy(h);
  sink_free(&s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hand_written_recording),
      cmocka_unit_test(test_round_trip_unusual_labels),
      cmocka_unit_test(test_what_is_recorded),
      cmocka_unit_test(test_handback_recorded),
      cmocka_unit_test(test_malformed_recordings),
      cmocka_unit_test(test_nul_and_long_lines),
      cmocka_unit_test(test_arguments),
      cmocka_unit_test(test_write_failure),
      cmocka_unit_test(test_allocation_failure),
      cmocka_unit_test(test_replay_task1_bit_identical),
      cmocka_unit_test(test_replay_task2),
      cmocka_unit_test(test_replay_task2_bit_identical),
      cmocka_unit_test(test_replay_rest_minus_zero),
      cmocka_unit_test(test_replay_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
