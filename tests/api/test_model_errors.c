/* Model files refused through the public API: load options that are not
 * well formed, a model whose channels differ from the expected ones in one
 * field (the sentence names the first difference), bytes after a model,
 * well-sealed models whose sections are wrong; and label names kept across
 * a save. */
#include "api_support.h"
#define COIL_EXPERIMENTAL_API /* the episodic memory's section */
#include "coil/coil_experimental.h"

typedef struct model {
  unsigned char* data;
  uint64_t size;
} model;

static model save_of(const coil_t* h) {
  model m = {NULL, 0};
  assert_int_equal(coil_save(h, NULL, 0, &m.size), COIL_ERR_BUFFER_TOO_SMALL);
  m.data = (unsigned char*)malloc(m.size + 1);
  assert_non_null(m.data);
  assert_ok(h, coil_save(h, m.data, m.size, &m.size));
  return m;
}

/* A fresh Task 2 instance's model: two actions, a nominal perception and a
 * segment-role one. */
static model task2_model(void) {
  coil_channel_def ch[4];
  coil_t* h = NULL;
  model m;
  task2_channels(ch);
  assert_ok(NULL, coil_create(NULL, ch, 4, &h));
  m = save_of(h);
  assert_ok(h, coil_destroy(h));
  return m;
}

static coil_load_options options_for(const coil_channel_def* ch, uint32_t count) {
  coil_load_options o;
  memset(&o, 0xAB, sizeof o);
  assert_ok(NULL, coil_load_options_init(&o, (uint32_t)sizeof o));
  o.channels = ch;
  o.channel_count = count;
  return o;
}

/* coil_load refuses with `status`, a sentence naming `word`, *out NULL. */
#define assert_load_fails(m, o, status, word)                                             \
  do {                                                                                    \
    coil_t* load_out_ = (coil_t*)&load_out_;                                              \
    assert_fails(NULL, coil_load((m).data, (m).size, (o), &load_out_), (status), (word)); \
    assert_null(load_out_);                                                               \
  } while (0)

static void* only_alloc(void* user, size_t size, size_t align) {
  (void)user;
  (void)align;
  return malloc(size);
}

static void test_load_options_refused(void** state) {
  model m = task2_model();
  coil_channel_def ch[4];
  coil_load_options o;
  (void)state;
  assert_int_equal(coil_load_options_init(&o, 4), COIL_ERR_STRUCT_SIZE);
  assert_error_names(NULL, "struct_size is 4");
  assert_int_equal(coil_load_options_init(&o, COIL_MAX_STRUCT_SIZE + 1), COIL_ERR_STRUCT_SIZE);
  assert_error_names(NULL, "coil_load_options_init");

  task2_channels(ch);
  o = options_for(ch, 4);
  o.allocator.alloc = only_alloc;
  assert_load_fails(m, &o, COIL_ERR_INVALID_ARGUMENT, "options->allocator");
  o = options_for(NULL, 4);
  assert_load_fails(m, &o, COIL_ERR_NULL_ARGUMENT, "options->channels is NULL");
  o = options_for(ch, 0);
  assert_load_fails(m, &o, COIL_ERR_INVALID_ARGUMENT, "options->channel_count is 0");
  o = options_for(ch, 65);
  assert_load_fails(m, &o, COIL_ERR_INVALID_ARGUMENT, "options->channel_count is 65");
  /* The stride is channels[0].struct_size: one array, one size. */
  o = options_for(ch, 4);
  ch[2].struct_size -= 8;
  assert_load_fails(m, &o, COIL_ERR_STRUCT_SIZE, "options->channels[2].struct_size");
  for (int i = 0; i < 4; ++i) ch[i].struct_size = 8;
  assert_load_fails(m, &o, COIL_ERR_STRUCT_SIZE, "options->channels[0].struct_size");
  /* The options as given load. */
  task2_channels(ch);
  {
    coil_t* h = NULL;
    assert_ok(NULL, coil_load(m.data, m.size, &o, &h));
    assert_ok(h, coil_destroy(h));
  }
  free(m.data);
}

/* One field of one expected channel differs from the model's: refused,
 * the sentence naming that field. */
static void test_schema_first_difference(void** state) {
  static const double other_bearings[] = {-1.0, 0.0, 1.0, 99.0};
  static const char* const turn_names[] = {"left", "none", "right"};
  model m = task2_model();
  coil_channel_def ch[4];
  coil_load_options o = options_for(ch, 4);
  (void)state;

  task2_channels(ch);
  ch[1].name = "shooting";
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "\"shooting\"");
  assert_error_names(NULL, "\"firing\"");

  task2_channels(ch);
  ch[3].kind = COIL_KIND_ACTION; /* bearing as an action */
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "kind");

  task2_channels(ch);
  ch[3].labels = other_bearings; /* the same count, one label other */
  ch[3].rest = 99.0;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "labels");

  task2_channels(ch);
  ch[0].rest = 1.0;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "rest");

  task2_channels(ch);
  ch[2].role = COIL_ROLE_SEGMENT;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "role");

  task2_channels(ch);
  ch[0].snap = 1;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "snap");

  task2_channels(ch);
  ch[1].weight = 2.0;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "weight");

  task2_channels(ch); /* names expected, the model has none */
  ch[0].label_names = turn_names;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "label_names");
  free(m.data);
}

/* Label names are part of the model: loaded back as they were, and an
 * expected set whose names differ is another schema. */
static void test_label_names_saved(void** state) {
  static const char* const turn_names[] = {"left", "none", "right"};
  static const char* const other_names[] = {"left", "none", "clockwise"};
  coil_channel_def ch[4];
  coil_t *h = NULL, *loaded = NULL;
  model m;
  coil_load_options o;
  const char* name = NULL;
  (void)state;
  task2_channels(ch);
  ch[0].label_names = turn_names;
  assert_ok(NULL, coil_create(NULL, ch, 4, &h));
  m = save_of(h);
  assert_ok(h, coil_destroy(h));

  assert_ok(NULL, coil_load(m.data, m.size, NULL, &loaded));
  for (int k = 0; k < 3; ++k) {
    assert_ok(loaded, coil_channel_get_label_name(loaded, 0, (uint32_t)k, &name));
    assert_string_equal(name, turn_names[k]);
  }
  assert_ok(loaded, coil_channel_get_label_name(loaded, 1, 0, &name));
  assert_null(name); /* firing was declared without names */
  assert_ok(loaded, coil_destroy(loaded));

  o = options_for(ch, 4);
  ch[0].label_names = other_names;
  assert_load_fails(m, &o, COIL_ERR_MODEL_SCHEMA, "label_names");
  ch[0].label_names = turn_names;
  assert_ok(NULL, coil_load(m.data, m.size, &o, &loaded));
  assert_ok(loaded, coil_destroy(loaded));
  free(m.data);
}

/* A model followed by anything is not a model file alone. */
static void test_bytes_after_the_model(void** state) {
  model m = task2_model();
  (void)state;
  m.data[m.size] = 0;
  m.size += 1;
  assert_load_fails(m, NULL, COIL_ERR_BAD_MODEL, "1 follow it");
  free(m.data);
}

/* ---------------------------------------------------------------- */
/* Forged models: well sealed (docs/FORMAT.md: the header's CRC-32C of  */
/* bytes 0..27, the trailer's of every byte before it), wrong inside.   */
/* ---------------------------------------------------------------- */

enum { kHeader = 32, kTrailer = 4, kSectionHead = 16 };

static uint32_t crc32c(const unsigned char* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}
static uint64_t get_le(const unsigned char* p, int bytes) {
  uint64_t v = 0;
  for (int k = bytes - 1; k >= 0; --k) v = v << 8 | p[k];
  return v;
}
static void put_le(unsigned char* p, uint64_t v, int bytes) {
  for (int k = 0; k < bytes; ++k, v >>= 8) p[k] = (unsigned char)(v & 0xFFu);
}

/* The file's size, its section count and both CRCs made right again. */
static void reseal(model* m, uint32_t sections) {
  put_le(m->data + 16, m->size, 8);
  put_le(m->data + 24, sections, 4);
  put_le(m->data + 28, crc32c(m->data, 28), 4);
  put_le(m->data + m->size - kTrailer, crc32c(m->data, (size_t)m->size - kTrailer), 4);
}

/* Where section i starts, and how many bytes it has with its head. */
static size_t section_at(const model* m, uint32_t i, size_t* bytes) {
  size_t at = kHeader;
  for (uint32_t k = 0;; ++k) {
    const size_t n = kSectionHead + (size_t)get_le(m->data + at + 8, 8);
    if (k == i) {
      *bytes = n;
      return at;
    }
    at += n;
  }
}

/* `m` with `extra` bytes of room at `at` (moved up from there), or with
 * `-extra` bytes from `at` cut out. */
static model spliced(const model* m, size_t at, long extra) {
  model out;
  out.size = (uint64_t)((long)m->size + extra);
  out.data = (unsigned char*)calloc((size_t)out.size + 1, 1);
  assert_non_null(out.data);
  memcpy(out.data, m->data, at);
  if (extra >= 0)
    memcpy(out.data + at + extra, m->data + at, (size_t)m->size - at);
  else
    memcpy(out.data + at, m->data + at - extra, (size_t)m->size - at + extra);
  return out;
}

/* Section `index` of `m` (of `count`) one byte longer than it reads: the
 * load fails, naming the section. */
static void assert_byte_more_fails(const model* m, uint32_t index, uint32_t count) {
  size_t bytes = 0;
  const size_t at = section_at(m, index, &bytes);
  char word[40];
  snprintf(word, sizeof word, "section \"%.4s\": bytes left over", (const char*)m->data + at);
  model longer = spliced(m, at + bytes, 1);
  put_le(longer.data + at + 8, bytes - kSectionHead + 1, 8);
  reseal(&longer, count);
  assert_load_fails(longer, NULL, COIL_ERR_BAD_MODEL, word);
  free(longer.data);
}

static void test_forged_sections(void** state) {
  model m = task2_model();
  const uint32_t count = (uint32_t)get_le(m.data + 24, 4);
  size_t bytes0 = 0, bytes_last = 0, bytes3 = 0;
  const size_t at0 = section_at(&m, 0, &bytes0);
  /* The 8 required sections of version 1, then the optional CNF2, LRN2,
   * EPIS, MTMB, LRN3, WHLD. */
  const uint32_t required = 8;
  const size_t at_last = section_at(&m, required - 1, &bytes_last);
  const size_t at3 = section_at(&m, 3, &bytes3);
  size_t bytes_cnf2 = 0, bytes_lrn2 = 0, bytes_epis = 0, bytes_mtmb = 0, bytes_lrn3 = 0,
         bytes_whld = 0;
  const size_t at_cnf2 = section_at(&m, required, &bytes_cnf2);
  const size_t at_lrn2 = section_at(&m, required + 1, &bytes_lrn2);
  const size_t at_epis = section_at(&m, required + 2, &bytes_epis);
  const size_t at_mtmb = section_at(&m, required + 3, &bytes_mtmb);
  const size_t at_lrn3 = section_at(&m, required + 4, &bytes_lrn3);
  const size_t at_whld = section_at(&m, required + 5, &bytes_whld);
  (void)state;
  assert_int_equal(count, 14);
  assert_memory_equal(m.data + at_cnf2, "CNF2", 4);
  assert_memory_equal(m.data + at_lrn2, "LRN2", 4);
  assert_memory_equal(m.data + at_epis, "EPIS", 4);
  assert_memory_equal(m.data + at_mtmb, "MTMB", 4);
  assert_true(at_lrn2 == at_cnf2 + bytes_cnf2);
  assert_true(at_epis == at_lrn2 + bytes_lrn2);
  assert_true(at_mtmb == at_epis + bytes_epis);
  assert_memory_equal(m.data + at_lrn3, "LRN3", 4);
  assert_true(at_lrn3 == at_mtmb + bytes_mtmb);
  assert_memory_equal(m.data + at_whld, "WHLD", 4);
  assert_true(at_whld == at_lrn3 + bytes_lrn3);
  assert_memory_equal(m.data + at0, "SCHM", 4);
  { /* The resealed model itself loads: the forging is sound. */
    model same = spliced(&m, 0, 0);
    coil_t* h = NULL;
    reseal(&same, count);
    assert_ok(NULL, coil_load(same.data, same.size, NULL, &h));
    assert_ok(h, coil_destroy(h));
    free(same.data);
  }
  { /* SCHM twice. */
    model twice = spliced(&m, at_last + bytes_last, (long)bytes0);
    memcpy(twice.data + at_last + bytes_last, m.data + at0, bytes0);
    reseal(&twice, count + 1);
    assert_load_fails(twice, NULL, COIL_ERR_BAD_MODEL, "section \"SCHM\" appears twice");
    free(twice.data);
  }
  { /* A file from before the optional sections (all left out) loads,
     * with their defaults. */
    model older = spliced(
        &m, at_cnf2,
        -(long)(bytes_cnf2 + bytes_lrn2 + bytes_epis + bytes_mtmb + bytes_lrn3 + bytes_whld));
    coil_t* h = NULL;
    coil_stats st;
    reseal(&older, required);
    assert_ok(NULL, coil_load(older.data, older.size, NULL, &h));
    memset(&st, 0, sizeof st);
    st.struct_size = (uint32_t)sizeof st;
    assert_ok(h, coil_stats_get(h, &st));
    assert_true(st.handbacks == 0 && st.handback_ticks == 0);
    assert_ok(h, coil_destroy(h));
    free(older.data);
  }
  { /* A byte more in SCHM and in CONF than they read; a CONF whose
     * configuration coil_create refuses (stm_capacity 0); header version 0. */
    for (uint32_t k = 0; k < 2; ++k) assert_byte_more_fails(&m, k, count);
    size_t bytes1 = 0;
    const size_t at1 = section_at(&m, 1, &bytes1);
    model refused = spliced(&m, 0, 0);
    put_le(refused.data + at1 + kSectionHead, 0, 4); /* CONF's first field: stm_capacity */
    reseal(&refused, count);
    assert_load_fails(refused, NULL, COIL_ERR_BAD_MODEL, "configuration are refused");
    assert_error_names(NULL, "stm_capacity");
    free(refused.data);
    model v0 = spliced(&m, 0, 0);
    put_le(v0.data + 8, 0, 4);
    reseal(&v0, count);
    assert_load_fails(v0, NULL, COIL_ERR_BAD_MODEL, "its header says version 0");
    free(v0.data);
  }
  /* A byte more in an optional section than it reads. */
  for (uint32_t k = required; k < count; ++k) assert_byte_more_fails(&m, k, count);
  { /* LRN3: agreeing cases above the cases; cases without a leaf; a leaf
     * past the largest tree. */
    const size_t body = at_lrn3 + kSectionHead; /* u32 leaf, f64 cases, f64 agreeing */
    const double one = 1.0;
    uint64_t bits = 0;
    memcpy(&bits, &one, sizeof bits);
    model forged = spliced(&m, 0, 0);
    put_le(forged.data + body + 0, 1, 4);
    put_le(forged.data + body + 12, bits, 8); /* agreeing 1, cases 0 */
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "agreeing cases");
    free(forged.data);
    forged = spliced(&m, 0, 0);
    put_le(forged.data + body + 4, bits, 8); /* cases 1, leaf 0 */
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "tree leaf is 0");
    free(forged.data);
    forged = spliced(&m, 0, 0);
    put_le(forged.data + body + 0, 0xFFFFFFFFu, 4);
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "tree leaf is 4294967295");
    free(forged.data);
  }
  { /* WHLD: a cell neither 0 nor 1; a cell count these channels do not
     * make. */
    const size_t body = at_whld + kSectionHead; /* u64 cells, then one byte each */
    const uint64_t cells = get_le(m.data + body, 8);
    model forged = spliced(&m, 0, 0);
    assert_true(cells > 0 && kSectionHead + 8 + cells == bytes_whld);
    forged.data[body + 8] = 2;
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "withheld-action cell 0 is 2");
    free(forged.data);
    forged = spliced(&m, 0, 0);
    put_le(forged.data + body, cells + 1, 8);
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "withheld-action cells (these channels");
    free(forged.data);
  }
  { /* The last required section left out. */
    model fewer = spliced(&m, at_last, -(long)bytes_last);
    char tag[5] = {0};
    memcpy(tag, m.data + at_last, 4);
    reseal(&fewer, count - 1);
    assert_load_fails(fewer, NULL, COIL_ERR_BAD_MODEL, "it has no section");
    assert_error_names(NULL, tag);
    free(fewer.data);
  }
  { /* One section fewer counted than there are. */
    model uncounted = spliced(&m, 0, 0);
    reseal(&uncounted, count - 1);
    assert_load_fails(uncounted, NULL, COIL_ERR_BAD_MODEL, "after its 13 sections");
    free(uncounted.data);
  }
  { /* The first section's size past the end of the file. */
    model past = spliced(&m, 0, 0);
    put_le(past.data + at0 + 8, past.size, 8);
    reseal(&past, count);
    assert_load_fails(past, NULL, COIL_ERR_BAD_MODEL, "section 1 of 14 runs past the end");
    free(past.data);
  }
  { /* A byte more in a state section than its state reads. */
    model longer = spliced(&m, at3 + bytes3, 1);
    char tag[5] = {0};
    memcpy(tag, m.data + at3, 4);
    put_le(longer.data + at3 + 8, bytes3 - kSectionHead + 1, 8);
    reseal(&longer, count);
    assert_load_fails(longer, NULL, COIL_ERR_BAD_MODEL, "bytes left over");
    assert_error_names(NULL, tag);
    free(longer.data);
  }
  free(m.data);
}

/* 12 s of Task 2: an enemy ahead, fired at; a friend to the side, turned
 * from; three times. */
static void task2_cycles(coil_t* h) {
  for (int k = 0; k < 120; ++k) {
    const int phase = (k / 10) % 4;
    assert_ok(h, coil_channel_push(h, 0, phase == 2 ? 1.0 : 0.0));
    assert_ok(h, coil_channel_push(h, 1, phase == 0 ? 1.0 : 0.0));
    assert_ok(h, coil_channel_push(h, 2, phase == 0 ? 2.0 : phase == 2 ? 1.0 : 0.0));
    assert_ok(h, coil_channel_push(h, 3, phase == 0 ? 0.0 : phase == 2 ? 1.0 : 100.0));
    assert_ok(h, coil_step(h, k / 10.0, NULL));
  }
}

/* Section MTMB (docs/FORMAT.md) of a Task 2 instance that has learned,
 * forged: a count other than MTM's, a mark other than 0 or 1. */
static void test_forged_batches(void** state) {
  coil_channel_def ch[4];
  coil_t* h = NULL;
  (void)state;
  task2_channels(ch);
  assert_ok(NULL, coil_create(NULL, ch, 4, &h));
  task2_cycles(h);
  model m = save_of(h);
  assert_ok(h, coil_destroy(h));
  const uint32_t count = (uint32_t)get_le(m.data + 24, 4);
  size_t bytes_mtmb = 0;
  const size_t at_mtmb = section_at(&m, 11, &bytes_mtmb);
  assert_memory_equal(m.data + at_mtmb, "MTMB", 4);
  { /* Some A-event brought several candidates (a 0 after the first 1). */
    const uint32_t marks = (uint32_t)get_le(m.data + at_mtmb + kSectionHead, 4);
    uint32_t starts = 0;
    for (uint32_t i = 0; i < marks; ++i) starts += m.data[at_mtmb + kSectionHead + 4 + i];
    assert_true(marks > 0 && m.data[at_mtmb + kSectionHead + 4] == 1);
    assert_true(starts >= 2 && starts < marks);
  }
  { /* The resealed model itself loads. */
    model same = spliced(&m, 0, 0);
    coil_t* loaded = NULL;
    reseal(&same, count);
    assert_ok(NULL, coil_load(same.data, same.size, NULL, &loaded));
    assert_ok(loaded, coil_destroy(loaded));
    free(same.data);
  }
  {
    model forged = spliced(&m, 0, 0);
    const uint64_t marks = get_le(m.data + at_mtmb + kSectionHead, 4);
    assert_true(marks > 0 && bytes_mtmb == kSectionHead + 4 + marks);
    put_le(forged.data + at_mtmb + kSectionHead, marks + 1, 4);
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "MTM holds");
    free(forged.data);
    forged = spliced(&m, 0, 0);
    forged.data[at_mtmb + kSectionHead + 4] = 2;
    reseal(&forged, count);
    assert_load_fails(forged, NULL, COIL_ERR_BAD_MODEL, "not 0 or 1");
    free(forged.data);
  }
  free(m.data);
}

/* Section EPIS (docs/FORMAT.md) of an episodic Task 2 instance, forged:
 * the same pair twice, a pair seen in no AP-event, a span naming no
 * channel, more pairs than room. */
static void test_forged_episode(void** state) {
  coil_channel_def ch[4];
  coil_config c;
  coil_t* h = NULL;
  (void)state;
  task2_channels(ch);
  assert_ok(NULL, coil_config_init(&c, (uint32_t)sizeof c));
  c.stm_capacity = 1; /* 32 pairs */
  assert_ok(NULL, coil_config_set_experimental(&c, COIL_EXPERIMENTAL_RECURRENCE,
                                               COIL_RECURRENCE_EPISODIC));
  assert_ok(NULL, coil_create(&c, ch, 4, &h));
  task2_cycles(h);
  model m = save_of(h);
  assert_ok(h, coil_destroy(h));
  const uint32_t count = (uint32_t)get_le(m.data + 24, 4);
  size_t bytes = 0;
  const size_t at = section_at(&m, 10, &bytes); /* 8 required, CNF2, LRN2, EPIS */
  assert_memory_equal(m.data + at, "EPIS", 4);
  const size_t body = at + kSectionHead;
  const uint32_t pairs = (uint32_t)get_le(m.data + body, 4);
  /* Ad = 2 (two ordinal actions), Pd = 4 (nominal affiliation, ordinal
   * bearing): span, 2 f64, span, 4 f64, u32 count, u64 seen, u64 born. */
  const size_t entry = 8 + 2 * 8 + 8 + 4 * 8 + 4 + 8 + 8, first = body + 4 + 8 + 8;
  assert_true(pairs >= 2);
  assert_int_equal(bytes, kSectionHead + 20 + pairs * entry);
  {
    model twice = spliced(&m, 0, 0);
    memcpy(twice.data + first + entry, twice.data + first, entry);
    reseal(&twice, count);
    assert_load_fails(twice, NULL, COIL_ERR_BAD_MODEL, "the same pair twice");
    free(twice.data);
  }
  {
    model unseen = spliced(&m, 0, 0);
    put_le(unseen.data + first + entry - 20, 0, 4); /* the first pair's count */
    reseal(&unseen, count);
    assert_load_fails(unseen, NULL, COIL_ERR_BAD_MODEL, "was seen in 0 AP-events");
    free(unseen.data);
  }
  {
    model nowhere = spliced(&m, 0, 0);
    put_le(nowhere.data + first, 0, 8); /* the first pair's A-span */
    reseal(&nowhere, count);
    assert_load_fails(nowhere, NULL, COIL_ERR_BAD_MODEL, "name no channel");
    free(nowhere.data);
  }
  {
    model more = spliced(&m, 0, 0);
    put_le(more.data + body, 33, 4);
    reseal(&more, count);
    assert_load_fails(more, NULL, COIL_ERR_BAD_MODEL, "more than its capacity 32");
    free(more.data);
  }
  { /* The model itself loads and saves back to the same bytes. */
    coil_t* back = NULL;
    assert_ok(NULL, coil_load(m.data, m.size, NULL, &back));
    model again = save_of(back);
    assert_int_equal(again.size, m.size);
    assert_memory_equal(again.data, m.data, (size_t)m.size);
    free(again.data);
    assert_ok(back, coil_destroy(back));
  }
  free(m.data);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_load_options_refused), cmocka_unit_test(test_schema_first_difference),
      cmocka_unit_test(test_label_names_saved),    cmocka_unit_test(test_bytes_after_the_model),
      cmocka_unit_test(test_forged_sections),      cmocka_unit_test(test_forged_episode),
      cmocka_unit_test(test_forged_batches),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
