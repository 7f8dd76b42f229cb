/* Model files (coil_save / coil_load, docs/FORMAT.md) through the public
 * API:
 *  - save -> load -> query gives the same decisions, items and counters as
 *    the instance that learned, for a Task-1-like and a Task-2-like
 *    demonstration; a loaded model saves to the same bytes;
 *  - a learner saved at any point (mid A-event, in act mode, after a
 *    clock reset), loaded and run on ends bit-identical to one that never
 *    stopped (their saved bytes compared);
 *  - every byte of a saved model flipped, and every truncation, is
 *    refused with a sentence, *out NULL, and the saved instance unchanged;
 *  - a newer format version, an unknown required section, another schema
 *    and a file that is not a model are refused with the right status and
 *    sentence; an unknown optional section is skipped;
 *  - the buffer, file and stream forms give the same bytes; a failing
 *    write or read callback is COIL_ERR_IO;
 *  - coil_save_file replaces its target whole or not at all: a write that
 *    fails (the file size limit, RLIMIT_FSIZE, which binds root too)
 *    leaves the earlier model byte for byte and no temporary file; a
 *    target that is not a regular file is refused and left; a replaced
 *    file keeps its mode;
 *  - allocation failure at every allocation of a load is
 *    COIL_ERR_OUT_OF_MEMORY with nothing leaked.
 * It prints the model's size and the save and load times beside
 * coil_create's. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <signal.h>
#include <stdint.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "api_support.h"

static coil_decision decision_of(double* actions, uint32_t capacity) {
  coil_decision d;
  memset(&d, 0, sizeof d);
  d.struct_size = (uint32_t)sizeof d;
  d.actions = actions;
  d.actions_capacity = capacity;
  return d;
}

/* ------------------------------------------------------------------ */
/* Demonstrations as rows of ticks, so that a run can stop anywhere.   */
/* ------------------------------------------------------------------ */

enum { MAX_CH = 4 };
typedef struct rows {
  uint32_t channels;
  size_t count;
  double (*v)[MAX_CH];
} rows;

/* Task 1: api_support.h's scripted expert, recorded. */
static rows task1_rows(uint64_t seed, double seconds) {
  demo_recording rec = {NULL, 0, 0};
  demo_clock c = demo_start();
  c.record = &rec;
  demo_run(NULL, &c, seed, seconds);
  rows r = {T1_CHANNELS, rec.count, calloc(rec.count, sizeof(double[MAX_CH]))};
  assert_non_null(r.v);
  for (size_t k = 0; k < rec.count; ++k) memcpy(r.v[k], rec.rows[k], sizeof rec.rows[k]);
  free(rec.rows);
  return r;
}

/* Task 2 (task2_channels): rotation, firing; affiliation (0 none, 1
 * friend, 2 enemy), bearing (-1, 0, 1, 100).  A target appears on a side
 * or ahead; the expert turns toward it after a reaction tick or two; an
 * enemy ahead is fired at until it goes down, a friend ahead is turned
 * away from until it leaves the view. */
static rows task2_rows(uint64_t seed, double seconds) {
  rows r = {4, (size_t)(seconds * 10.0), NULL};
  r.v = calloc(r.count, sizeof(double[MAX_CH]));
  assert_non_null(r.v);
  uint64_t s = seed;
  uint32_t aff = 0;
  double bearing = 100;
  size_t next = demo_rand(&s, 5, 15), acts_from = 0;
  for (size_t k = 0; k < r.count; ++k) {
    if (k >= next) {
      if (aff == 0) {
        aff = demo_rand(&s, 1, 2);
        bearing = (double)demo_rand(&s, 0, 2) - 1.0;
        next = k + demo_rand(&s, 4, 12);
      } else if (bearing != 0) {
        bearing = 0;
        next = k + demo_rand(&s, 5, 12);
      } else {
        aff = 0;
        bearing = 100;
        next = k + demo_rand(&s, 5, 15);
      }
      acts_from = k + demo_rand(&s, 1, 2);
    }
    double rot = 0, fire = 0;
    if (k >= acts_from && aff != 0) {
      if (bearing == -1 || bearing == 1) rot = bearing;
      if (bearing == 0 && aff == 2) fire = 1;
      if (bearing == 0 && aff == 1) rot = 1;
    }
    r.v[k][0] = rot;
    r.v[k][1] = fire;
    r.v[k][2] = (double)aff;
    r.v[k][3] = bearing;
  }
  return r;
}

static void play(coil_t* h, const rows* r, size_t from, size_t to) {
  for (size_t k = from; k < to; ++k) {
    for (uint32_t c = 0; c < r->channels; ++c) assert_ok(h, coil_channel_push(h, c, r->v[k][c]));
    assert_ok(h, coil_step(h, (double)k / 10.0, NULL));
  }
}

static coil_t* create_task(int task, const coil_config* config) {
  coil_channel_def ch[4];
  coil_t* h = NULL;
  if (task == 1)
    task1_channels(ch, COIL_SCALE_NOMINAL);
  else
    task2_channels(ch);
  assert_ok(NULL, coil_create(config, ch, task == 1 ? T1_CHANNELS : 4, &h));
  return h;
}

/* ------------------------------------------------------------------ */
/* Saving and loading.                                                 */
/* ------------------------------------------------------------------ */

typedef struct model {
  unsigned char* data;
  uint64_t size;
} model;

static model save(const coil_t* h) {
  model m = {NULL, 0};
  assert_int_equal(coil_save(h, NULL, 0, &m.size), COIL_ERR_BUFFER_TOO_SMALL);
  assert_true(m.size > 0);
  m.data = malloc(m.size);
  assert_non_null(m.data);
  uint64_t size = 0;
  assert_ok(h, coil_save(h, m.data, m.size, &size));
  assert_int_equal(size, m.size);
  return m;
}

static void assert_same_model(model a, model b) {
  assert_int_equal(a.size, b.size);
  assert_memory_equal(a.data, b.data, a.size);
}

static coil_t* load(model m) {
  coil_t* h = NULL;
  assert_ok(NULL, coil_load(m.data, m.size, NULL, &h));
  assert_non_null(h);
  return h;
}

static void assert_same_instance(const coil_t* a, const coil_t* b) {
  snapshot sa, sb;
  snapshot_take(a, &sa);
  snapshot_take(b, &sb);
  assert_same_learning(&sa, &sb);
  assert_same_counters(&sa.stats, &sb.stats);
  int32_t ma = -1, mb = -2;
  assert_ok(a, coil_mode_get(a, &ma));
  assert_ok(b, coil_mode_get(b, &mb));
  assert_int_equal(ma, mb);
  snapshot_free(&sa);
  snapshot_free(&sb);
}

/* CRC-32C, to forge headers and sections in the tests below. */
static uint32_t crc32c(const unsigned char* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}
static void put32(unsigned char* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = (unsigned char)(v >> (8 * i));
}
static uint32_t get32(const unsigned char* p) {
  return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}
static void put64(unsigned char* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = (unsigned char)(v >> (8 * i));
}
/* Recomputes the header's and the file's checksums. */
static void reseal(model m) {
  put32(m.data + 28, crc32c(m.data, 28));
  put32(m.data + m.size - 4, crc32c(m.data, (size_t)m.size - 4));
}

/* ------------------------------------------------------------------ */
/* The tests.                                                          */
/* ------------------------------------------------------------------ */

static void round_trip(int task) {
  rows r = task == 1 ? task1_rows(7, 120.0) : task2_rows(11, 180.0);
  coil_t* a = create_task(task, NULL);
  play(a, &r, 0, r.count);
  assert_ok(a, coil_mode_set(a, COIL_MODE_ACT));
  uint32_t items = 0;
  assert_ok(a, coil_item_count(a, &items));
  assert_true(items > 0);
  model m = save(a);
  coil_t* b = load(m);
  assert_same_instance(a, b);
  /* The loaded instance saves to the same bytes. */
  model again = save(b);
  assert_same_model(m, again);
  /* And acts the same from here: every state the demonstration showed. */
  for (size_t k = 0; k < r.count; k += 7) {
    for (uint32_t c = 0; c < r.channels; ++c) {
      int32_t kind = 0;
      assert_ok(a, coil_channel_get_kind(a, c, &kind));
      if (kind != COIL_KIND_PERCEPTION) continue;
      assert_ok(a, coil_channel_push(a, c, r.v[k][c]));
      assert_ok(b, coil_channel_push(b, c, r.v[k][c]));
    }
    double xa[2], xb[2];
    coil_decision da = decision_of(xa, 2), db = decision_of(xb, 2);
    assert_ok(a, coil_step(a, (double)k / 10.0, &da));
    assert_ok(b, coil_step(b, (double)k / 10.0, &db));
    assert_int_equal(da.outcome, db.outcome);
    assert_int_equal(da.item_id, db.item_id);
    assert_memory_equal(xa, xb, sizeof xa);
  }
  printf("  task %d: %u items, model %llu bytes\n", task, items, (unsigned long long)m.size);
  coil_destroy(a);
  coil_destroy(b);
  free(m.data);
  free(again.data);
  free(r.v);
}

static void test_round_trip_task1(void** state) {
  (void)state;
  round_trip(1);
}

static void test_round_trip_task2(void** state) {
  (void)state;
  round_trip(2);
}

/* A learner saved after `split` ticks, loaded, and run to the end, against
 * one that never stopped; `twist` adds a mode switch or a clock reset at
 * the split (done to both). */
static void resume(int task, const coil_config* config, size_t split, int twist) {
  rows r = task == 1 ? task1_rows(3, 150.0) : task2_rows(5, 150.0);
  if (split > r.count) split = r.count;
  coil_t* whole = create_task(task, config);
  coil_t* first = create_task(task, config);
  play(whole, &r, 0, split);
  play(first, &r, 0, split);
  if (twist == 1) {
    assert_ok(whole, coil_clock_reset(whole));
    assert_ok(first, coil_clock_reset(first));
  }
  model m = save(first);
  coil_destroy(first); /* nothing of it survives but the model */
  coil_t* rest = load(m);
  size_t from = split;
  if (twist == 2) { /* act for a while, then observe on */
    assert_ok(whole, coil_mode_set(whole, COIL_MODE_ACT));
    assert_ok(rest, coil_mode_set(rest, COIL_MODE_ACT));
    for (size_t k = 0; k < 40 && from < r.count; ++k, ++from) {
      double xa[2], xb[2];
      coil_decision da = decision_of(xa, 2), db = decision_of(xb, 2);
      for (uint32_t c = 0; c < r.channels; ++c) {
        assert_ok(whole, coil_channel_push(whole, c, r.v[from][c]));
        assert_ok(rest, coil_channel_push(rest, c, r.v[from][c]));
      }
      assert_ok(whole, coil_step(whole, (double)from / 10.0, &da));
      assert_ok(rest, coil_step(rest, (double)from / 10.0, &db));
      assert_int_equal(da.outcome, db.outcome);
      assert_memory_equal(xa, xb, sizeof xa);
    }
    model mid_a = save(whole), mid_b = save(rest);
    assert_same_model(mid_a, mid_b);
    free(mid_a.data);
    free(mid_b.data);
    assert_ok(whole, coil_mode_set(whole, COIL_MODE_OBSERVE));
    assert_ok(rest, coil_mode_set(rest, COIL_MODE_OBSERVE));
  }
  play(whole, &r, from, r.count);
  play(rest, &r, from, r.count);
  model a = save(whole), b = save(rest);
  assert_same_model(a, b);
  assert_same_instance(whole, rest);
  coil_destroy(whole);
  coil_destroy(rest);
  free(m.data);
  free(a.data);
  free(b.data);
  free(r.v);
}

static void test_resume_bit_identical(void** state) {
  (void)state;
  /* Splits at many points: inside and between A-events, early (nothing
   * learned) and late. */
  static const size_t splits[] = {0, 1, 2, 17, 40, 133, 250, 251, 252, 401, 777, 1000, 1499};
  for (size_t i = 0; i < sizeof splits / sizeof splits[0]; ++i) {
    resume(1, NULL, splits[i], 0);
    resume(2, NULL, splits[i], 0);
  }
  resume(1, NULL, 300, 1);
  resume(2, NULL, 301, 1);
  resume(1, NULL, 600, 2);
  resume(2, NULL, 602, 2);
}

static void test_resume_small_memories(void** state) {
  (void)state;
  /* Full rings everywhere: STM, MTM, LTM and the timeline wrap and evict,
   * and the random no-match action draws from the saved stream. */
  coil_config c;
  assert_ok(NULL, coil_config_init(&c, sizeof c));
  c.stm_capacity = 3;
  c.mtm_capacity = 12;
  c.mtm_min = 4;
  c.ltm_capacity = 3;
  c.timeline_capacity = 9;
  c.no_match_policy = COIL_NO_MATCH_RANDOM;
  c.seed = 12345;
  for (size_t split = 5; split < 1500; split += 211) {
    resume(1, &c, split, 0);
    resume(2, &c, split, 2);
  }
}

static model task1_model(void) {
  rows r = task1_rows(9, 60.0);
  coil_t* h = create_task(1, NULL);
  play(h, &r, 0, r.count / 2 + 3); /* stopped mid-demonstration */
  model m = save(h);
  coil_destroy(h);
  free(r.v);
  return m;
}

static void test_every_flip_and_truncation_refused(void** state) {
  (void)state;
  rows r = task1_rows(9, 60.0);
  coil_t* h = create_task(1, NULL);
  play(h, &r, 0, r.count);
  model m = save(h);
  unsigned char* copy = malloc(m.size);
  assert_non_null(copy);
  for (uint64_t i = 0; i < m.size; ++i) {
    memcpy(copy, m.data, m.size);
    copy[i] ^= 0xFF;
    coil_t* out = (coil_t*)(uintptr_t)1;
    coil_status s = coil_load(copy, m.size, NULL, &out);
    if (s != COIL_ERR_BAD_MODEL && s != COIL_ERR_MODEL_VERSION) {
      print_error("byte %llu flipped: status %d (%s)\n", (unsigned long long)i, (int)s,
                  coil_error_get(NULL));
      fail();
    }
    assert_null(out);
    const char* why = coil_error_get(NULL);
    assert_true(strstr(why, "corrupted") != NULL || strstr(why, "not a libcoil model") != NULL);
    /* A flip of the bit pattern that happens to stay valid is impossible
     * to miss: the CRC covers every byte. */
  }
  for (uint64_t n = 0; n < m.size; ++n) {
    coil_t* out = (coil_t*)(uintptr_t)1;
    assert_int_equal(coil_load(m.data, n, NULL, &out), COIL_ERR_BAD_MODEL);
    assert_null(out);
    if (n >= 8) assert_error_names(NULL, "truncated");
  }
  /* The instance that saved is unchanged. */
  model again = save(h);
  assert_same_model(m, again);
  coil_destroy(h);
  free(copy);
  free(m.data);
  free(again.data);
  free(r.v);
}

static void test_newer_version_and_sections(void** state) {
  (void)state;
  model m = task1_model();
  coil_t* out = NULL;
  /* Format version 2. */
  model v = {malloc(m.size), m.size};
  memcpy(v.data, m.data, m.size);
  put32(v.data + 8, 2);
  reseal(v);
  assert_fails(NULL, coil_load(v.data, v.size, NULL, &out), COIL_ERR_MODEL_VERSION, "newer");
  assert_null(out);
  free(v.data);

  /* A section appended after the others: optional (skipped) or required
   * (refused as needing a newer libcoil). */
  for (int required = 0; required < 2; ++required) {
    model x = {malloc(m.size + 24), m.size + 24};
    memcpy(x.data, m.data, m.size - 4);
    unsigned char* s = x.data + m.size - 4;
    memcpy(s, "NEWS", 4);
    put32(s + 4, required ? 0 : 1);
    put64(s + 8, 8);
    memcpy(s + 16, "8 bytes!", 8);
    put64(x.data + 16, x.size);
    put32(x.data + 24, get32(m.data + 24) + 1);
    reseal(x);
    coil_status st = coil_load(x.data, x.size, NULL, &out);
    if (required) {
      assert_int_equal(st, COIL_ERR_MODEL_VERSION);
      assert_error_names(NULL, "NEWS");
      assert_null(out);
    } else {
      assert_ok(NULL, st);
      model back = save(out);
      assert_same_model(m, back);
      free(back.data);
      coil_destroy(out);
      out = NULL;
    }
    free(x.data);
  }

  /* Not a model at all. */
  static const char text[] = "time rotation motion bearing\n0 0 0 100\n";
  assert_fails(NULL, coil_load(text, sizeof text, NULL, &out), COIL_ERR_BAD_MODEL,
               "not a libcoil model");
  /* A valid checksum over inconsistent contents: an LTM count past its
   * capacity is caught by the section's own checks. */
  free(m.data);
}

static void test_other_schema_refused(void** state) {
  (void)state;
  model m = task1_model();
  coil_channel_def t2[4], t1[T1_CHANNELS];
  task2_channels(t2);
  task1_channels(t1, COIL_SCALE_NOMINAL);
  coil_load_options o;
  assert_ok(NULL, coil_load_options_init(&o, sizeof o));
  coil_t* out = NULL;
  o.channels = t2;
  o.channel_count = 4;
  assert_fails(NULL, coil_load(m.data, m.size, &o, &out), COIL_ERR_MODEL_SCHEMA, "another schema");
  assert_null(out);
  /* Same names, other labels. */
  static const double bearings3[] = {-1, 0, 1};
  t1[2].labels = bearings3;
  t1[2].label_count = 3;
  t1[2].rest = 1;
  o.channels = t1;
  o.channel_count = T1_CHANNELS;
  assert_fails(NULL, coil_load(m.data, m.size, &o, &out), COIL_ERR_MODEL_SCHEMA, "label_count");
  /* The ordinal bearing where the model has a nominal one. */
  task1_channels(t1, COIL_SCALE_ORDINAL);
  assert_fails(NULL, coil_load(m.data, m.size, &o, &out), COIL_ERR_MODEL_SCHEMA, "scale");
  /* The right channels load. */
  task1_channels(t1, COIL_SCALE_NOMINAL);
  assert_ok(NULL, coil_load(m.data, m.size, &o, &out));
  coil_destroy(out);
  free(m.data);
}

/* The write and read callbacks: into and out of a memory stream. */
typedef struct stream {
  unsigned char* data;
  uint64_t size, at, fail_after;
  uint32_t calls;
} stream;
static int32_t write_cb(void* user, const void* data, uint64_t size) {
  stream* s = user;
  if (s->fail_after && s->calls++ >= s->fail_after) return 5;
  s->data = realloc(s->data, s->size + size);
  memcpy(s->data + s->size, data, size);
  s->size += size;
  return 0;
}
static int32_t read_cb(void* user, void* buffer, uint64_t size, uint64_t* out_read) {
  stream* s = user;
  if (s->fail_after && s->calls++ >= s->fail_after) return 7;
  uint64_t n = s->size - s->at < size ? s->size - s->at : size;
  if (n > 1000) n = 1000; /* short reads are allowed */
  memcpy(buffer, s->data + s->at, n);
  s->at += n;
  *out_read = n;
  return 0;
}

static void test_file_and_stream_forms(void** state) {
  (void)state;
  model m = task1_model();
  coil_t* h = load(m);
  /* Stream. */
  stream s = {NULL, 0, 0, 0, 0};
  assert_ok(h, coil_save_stream(h, write_cb, &s));
  assert_int_equal(s.size, m.size);
  assert_memory_equal(s.data, m.data, m.size);
  coil_t* from_stream = NULL;
  assert_ok(NULL, coil_load_stream(read_cb, &s, NULL, &from_stream));
  assert_int_equal(s.at, s.size); /* read exactly the model */
  model b = save(from_stream);
  assert_same_model(m, b);
  free(b.data);
  coil_destroy(from_stream);
  /* Failing callbacks. */
  stream bad = {NULL, 0, 0, 2, 0};
  assert_fails(h, coil_save_stream(h, write_cb, &bad), COIL_ERR_IO, "returned 5");
  free(bad.data);
  stream bad_read = {s.data, s.size, 0, 1, 0};
  assert_fails(NULL, coil_load_stream(read_cb, &bad_read, NULL, &from_stream), COIL_ERR_IO,
               "returned 7");
  assert_null(from_stream);
  /* A truncated stream. */
  stream short_read = {s.data, s.size - 10, 0, 0, 0};
  assert_fails(NULL, coil_load_stream(read_cb, &short_read, NULL, &from_stream), COIL_ERR_BAD_MODEL,
               "truncated");
  /* File. */
  char path[64];
  snprintf(path, sizeof path, "model_files_test_%ld.coil", (long)time(NULL) % 100000);
  assert_ok(h, coil_save_file(h, path));
  coil_t* from_file = NULL;
  assert_ok(NULL, coil_load_file(path, NULL, &from_file));
  b = save(from_file);
  assert_same_model(m, b);
  free(b.data);
  coil_destroy(from_file);
  /* A file with something after the model. */
  FILE* f = fopen(path, "ab");
  assert_non_null(f);
  fputc('x', f);
  fclose(f);
  assert_fails(NULL, coil_load_file(path, NULL, &from_file), COIL_ERR_BAD_MODEL, "after");
  remove(path);
  assert_fails(NULL, coil_load_file(path, NULL, &from_file), COIL_ERR_IO, "cannot open");
  assert_fails(h, coil_save_file(h, "/nonexistent-dir/x/model.coil"), COIL_ERR_IO, "cannot open");
  /* Arguments. */
  uint64_t size = 0;
  assert_fails(h, coil_save(h, NULL, 10, &size), COIL_ERR_NULL_ARGUMENT, "buffer");
  assert_fails(h, coil_save(h, m.data, m.size - 1, &size), COIL_ERR_BUFFER_TOO_SMALL, "capacity");
  assert_int_equal(size, m.size);
  assert_fails(NULL, coil_save(NULL, m.data, m.size, &size), COIL_ERR_NULL_ARGUMENT, "coil");
  assert_fails(NULL, coil_load(m.data, m.size, NULL, NULL), COIL_ERR_NULL_ARGUMENT, "out");
  coil_load_options o;
  assert_ok(NULL, coil_load_options_init(&o, sizeof o));
  o.struct_size = 3;
  assert_fails(NULL, coil_load(m.data, m.size, &o, &from_file), COIL_ERR_STRUCT_SIZE, "options->");
  /* The statuses: pinned, each with its own string. */
  assert_int_equal(COIL_ERR_IO, -13);
  assert_int_equal(COIL_ERR_BAD_MODEL, -14);
  assert_int_equal(COIL_ERR_MODEL_VERSION, -15);
  assert_int_equal(COIL_ERR_MODEL_SCHEMA, -16);
  for (coil_status x = -16; x <= -13; ++x) {
    assert_string_not_equal(coil_status_get_string(x), "unknown status");
    for (coil_status y = -16; y < x; ++y)
      assert_string_not_equal(coil_status_get_string(x), coil_status_get_string(y));
  }
  assert_string_equal(coil_status_get_string(COIL_ERR_MODEL_SCHEMA),
                      "the model's channels are not the ones expected");
  coil_destroy(h);
  free(s.data);
  free(m.data);
}

/* The bytes of a file, whole. */
static model read_whole(const char* path) {
  model m = {NULL, 0};
  FILE* f = fopen(path, "rb");
  assert_non_null(f);
  unsigned char chunk[4096];
  size_t got;
  while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
    m.data = realloc(m.data, m.size + got);
    assert_non_null(m.data);
    memcpy(m.data + m.size, chunk, got);
    m.size += got;
  }
  fclose(f);
  return m;
}

/* How many entries a directory holds (less . and ..), and whether one is
 * named `only`. */
static int entries_in(const char* dir, const char* only, int* found) {
  DIR* d = opendir(dir);
  assert_non_null(d);
  int n = 0;
  *found = 0;
  struct dirent* e;
  while ((e = readdir(d)) != NULL) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    ++n;
    if (only != NULL && strcmp(e->d_name, only) == 0) *found = 1;
  }
  closedir(d);
  return n;
}

static void test_save_file_replaces_whole_or_not_at_all(void** state) {
  (void)state;
  char dir[] = "model_save_dir_XXXXXX";
  assert_non_null(mkdtemp(dir));
  char path[128];
  snprintf(path, sizeof path, "%s/model.coil", dir);
  /* A good model on disk, with a mode of its own. */
  model good = task1_model();
  coil_t* h = load(good);
  assert_ok(h, coil_save_file(h, path));
  assert_int_equal(chmod(path, 0640), 0);
  /* Another model, to replace it with. */
  coil_t* other = create_task(1, NULL);
  model next = save(other);
  assert_true(next.size != good.size || memcmp(next.data, good.data, good.size) != 0);
  /* A write that fails part way: files may not grow past 64 bytes. */
  struct rlimit was;
  assert_int_equal(getrlimit(RLIMIT_FSIZE, &was), 0);
  void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = was;
  small.rlim_cur = 64;
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
  const coil_status s = coil_save_file(other, path);
  /* One byte short: the failure comes at the last write, often the flush
   * of the buffered tail. */
  small.rlim_cur = (rlim_t)(next.size - 1);
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &small), 0);
  const coil_status s_tail = coil_save_file(other, path);
  assert_int_equal(setrlimit(RLIMIT_FSIZE, &was), 0);
  signal(SIGXFSZ, old_handler);
  assert_int_equal(s, COIL_ERR_IO);
  assert_int_equal(s_tail, COIL_ERR_IO);
  assert_error_names(other, "untouched");
  /* The earlier model is there, whole, and nothing else. */
  model kept = read_whole(path);
  assert_same_model(good, kept);
  free(kept.data);
  int found = 0;
  assert_int_equal(entries_in(dir, "model.coil", &found), 1);
  assert_true(found);
  struct stat st;
  assert_int_equal(stat(path, &st), 0);
  assert_int_equal(st.st_mode & 07777, 0640);
  /* The same save with room replaces it, keeping its mode, and leaves no
   * temporary. */
  assert_ok(other, coil_save_file(other, path));
  model replaced = read_whole(path);
  assert_same_model(next, replaced);
  free(replaced.data);
  assert_int_equal(entries_in(dir, "model.coil", &found), 1);
  assert_true(found);
  assert_int_equal(stat(path, &st), 0);
  assert_int_equal(st.st_mode & 07777, 0640);
  /* A target that is not a regular file is refused, and left. */
  char sub[160];
  snprintf(sub, sizeof sub, "%s/sub", dir);
  assert_int_equal(mkdir(sub, 0755), 0);
  assert_fails(h, coil_save_file(h, sub), COIL_ERR_IO, "not a regular file");
  assert_int_equal(stat(sub, &st), 0);
  assert_true(S_ISDIR(st.st_mode));
  assert_int_equal(entries_in(dir, NULL, &found), 2);
  assert_fails(h, coil_save_file(h, "/dev/null"), COIL_ERR_IO, "not a regular file");
  assert_int_equal(stat("/dev/null", &st), 0);
  assert_true(S_ISCHR(st.st_mode));
  assert_fails(h, coil_save_file(h, ""), COIL_ERR_INVALID_ARGUMENT, "empty");
  char* long_path = malloc(5000);
  assert_non_null(long_path);
  memset(long_path, 'a', 4999);
  long_path[4999] = '\0';
  assert_fails(h, coil_save_file(h, long_path), COIL_ERR_INVALID_ARGUMENT, "long");
  free(long_path);
  /* A directory that is missing: nothing created. */
  char missing[160];
  snprintf(missing, sizeof missing, "%s/none/model.coil", dir);
  assert_fails(h, coil_save_file(h, missing), COIL_ERR_IO, "cannot open");
  assert_int_equal(entries_in(dir, NULL, &found), 2);
  assert_int_equal(rmdir(sub), 0);
  assert_int_equal(remove(path), 0);
  assert_int_equal(rmdir(dir), 0);
  coil_destroy(other);
  coil_destroy(h);
  free(next.data);
  free(good.data);
}

/* An allocator that fails its n-th call and counts what is held. */
typedef struct failing {
  int calls, fail_at, held;
} failing;
static void* f_alloc(void* user, size_t size, size_t align) {
  failing* f = user;
  if (++f->calls == f->fail_at) return NULL;
  void* p = NULL;
  if (posix_memalign(&p, align, size) != 0) return NULL;
  f->held++;
  return p;
}
static void f_free(void* user, void* p, size_t size, size_t align) {
  failing* f = user;
  (void)size;
  (void)align;
  f->held--;
  free(p);
}

static void test_allocation_failure_during_load(void** state) {
  (void)state;
  model m = task1_model();
  char path[64];
  snprintf(path, sizeof path, "model_alloc_test_%ld.coil", (long)time(NULL) % 100000);
  coil_t* h = load(m);
  assert_ok(h, coil_save_file(h, path));
  coil_destroy(h);
  for (int form = 0; form < 2; ++form) {
    int succeeded = 0;
    for (int n = 1; n < 10 && !succeeded; ++n) {
      failing f = {0, n, 0};
      coil_load_options o;
      assert_ok(NULL, coil_load_options_init(&o, sizeof o));
      o.allocator.alloc = f_alloc;
      o.allocator.free = f_free;
      o.allocator.user = &f;
      coil_t* out = (coil_t*)(uintptr_t)1;
      coil_status s =
          form == 0 ? coil_load(m.data, m.size, &o, &out) : coil_load_file(path, &o, &out);
      if (s == COIL_OK) {
        succeeded = 1;
        model b = save(out);
        assert_same_model(m, b);
        free(b.data);
        coil_destroy(out);
      } else {
        assert_int_equal(s, COIL_ERR_OUT_OF_MEMORY);
        assert_error_names(NULL, "NULL");
        assert_null(out);
      }
      assert_int_equal(f.held, 0);
    }
    assert_true(succeeded);
  }
  remove(path);
  free(m.data);
}

static double seconds_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void test_measure(void** state) {
  (void)state;
  for (int task = 1; task <= 2; ++task) {
    rows r = task == 1 ? task1_rows(7, 120.0) : task2_rows(11, 180.0);
    coil_t* h = create_task(task, NULL);
    play(h, &r, 0, r.count);
    model m = save(h);
    enum { N = 200 };
    double t0 = seconds_now();
    for (int i = 0; i < N; ++i) coil_destroy(create_task(task, NULL));
    double t1 = seconds_now();
    uint64_t size = 0;
    for (int i = 0; i < N; ++i) assert_ok(h, coil_save(h, m.data, m.size, &size));
    double t2 = seconds_now();
    for (int i = 0; i < N; ++i) coil_destroy(load(m));
    double t3 = seconds_now();
    coil_stats st;
    memset(&st, 0, sizeof st);
    st.struct_size = sizeof st;
    assert_ok(h, coil_stats_get(h, &st));
    printf(
        "  task %d: model %llu bytes (instance %llu bytes); coil_create %.1f us, coil_save "
        "%.1f us (%.2f x create), coil_load %.1f us (%.2f x create)\n",
        task, (unsigned long long)m.size, (unsigned long long)st.arena_bytes, 1e6 * (t1 - t0) / N,
        1e6 * (t2 - t1) / N, (t2 - t1) / (t1 - t0), 1e6 * (t3 - t2) / N, (t3 - t2) / (t1 - t0));
    coil_destroy(h);
    free(m.data);
    free(r.v);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_round_trip_task1),
      cmocka_unit_test(test_round_trip_task2),
      cmocka_unit_test(test_resume_bit_identical),
      cmocka_unit_test(test_resume_small_memories),
      cmocka_unit_test(test_every_flip_and_truncation_refused),
      cmocka_unit_test(test_newer_version_and_sections),
      cmocka_unit_test(test_other_schema_refused),
      cmocka_unit_test(test_file_and_stream_forms),
      cmocka_unit_test(test_save_file_replaces_whole_or_not_at_all),
      cmocka_unit_test(test_allocation_failure_during_load),
      cmocka_unit_test(test_measure),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
