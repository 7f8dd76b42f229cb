#include "persist/model.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/engine.hpp"
#include "engine/params.hpp"
#include "model/channels.hpp"
#include "persist/crc32c.hpp"
#include "persist/format.hpp"

namespace coil::persist {

namespace {

constexpr std::size_t kAlign = 64;

// The four ASCII bytes of a tag, for sentences.
struct TagName {
  char text[5];
};
TagName tag_name(std::uint32_t t) {
  TagName n{};
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((t >> (8 * i)) & 0xFF);
    n.text[i] = c >= 0x20 && c < 0x7F ? c : '?';
  }
  n.text[4] = '\0';
  return n;
}

// --- CONF: every stable field of coil_config but the pointers ----------

template <class Archive>
void persist_config(Archive& ar, coil_config& c) {
  std::uint32_t* counts[] = {
      &c.stm_capacity,         &c.mtm_capacity,           &c.mtm_min,
      &c.ltm_capacity,         &c.timeline_capacity,      &c.max_segments_per_subevent,
      &c.max_span_channels,    &c.max_pairs_per_ap_event, &c.max_subevents_per_event,
      &c.max_relevant_channels};
  for (std::uint32_t* v : counts) ar.u32(*v);
  std::int32_t* enums[] = {&c.expectation_fallback, &c.no_match_policy, &c.mi_measure,
                           &c.conflict_rule, &c.log_level};
  for (std::int32_t* v : enums) ar.i32(*v);
  double* reals[] = {&c.t_a,
                     &c.t_p,
                     &c.mi_threshold,
                     &c.max_a_event_seconds,
                     &c.min_a_subevent_seconds,
                     &c.relevance_alpha};
  for (double* v : reals) ar.f64(*v);
  ar.u64(c.seed);
  ar.u64(c.memory_budget);
  ar.f64s(c.experimental, sizeof c.experimental / sizeof c.experimental[0]);
}

// --- CNF2: the fields appended to coil_config's first layout -------------

template <class Archive>
void persist_config_appended(Archive& ar, coil_config& c) {
  ar.f64(c.handback_below);
}

// --- SCHM: the channels -------------------------------------------------

void write_string(Writer& w, const char* s) {
  const std::uint32_t n = static_cast<std::uint32_t>(std::strlen(s));
  w.u32(n);
  w.bytes(s, n);
  w.u8(0);
}

void write_schema(Writer& w, const ChannelSet& ch) {
  w.u32(ch.count());
  for (std::uint32_t g = 0; g < ch.count(); ++g) {
    const Channel& c = ch.at(g);
    const ChannelSlot& s = ch.slot(g);
    w.i32(c.kind);
    w.i32(c.role);
    w.i32(s.scale == Scale::nominal ? COIL_SCALE_NOMINAL : COIL_SCALE_ORDINAL);
    w.i32(c.snap ? 1 : 0);
    w.f64(s.weight);
    w.f64(s.labels[s.rest_index]);
    w.u32(s.label_count);
    w.f64s(s.labels, s.label_count);
    write_string(w, c.name);
    w.flag(c.label_names != nullptr);
    if (c.label_names != nullptr)
      for (std::uint32_t k = 0; k < s.label_count; ++k) write_string(w, c.label_names[k]);
  }
}

// A string of the file: its length, its bytes and a NUL, pointed to in
// place (the file buffer outlives coil_create, which copies it).
const char* read_string(Reader& r) {
  std::uint32_t n = 0;
  r.u32(n);
  if (!r.check(n <= COIL_MAX_NAME_BYTES, "a name is {} bytes long (at most {})", n,
               static_cast<int>(COIL_MAX_NAME_BYTES)))
    return nullptr;
  const unsigned char* at = r.take(std::size_t(n) + 1);
  if (at == nullptr) return nullptr;
  if (!r.check(at[n] == 0 && std::memchr(at, 0, n) == nullptr,
               "a name of {} bytes is not followed by its NUL, or holds one", n))
    return nullptr;
  return reinterpret_cast<const char*>(at);
}

// The schema's definitions into defs[]: two passes, the first counting
// the labels and label names, whose copies go into one block allocated
// from `a` (*scratch, *scratch_bytes) before the second.
bool read_schema(Reader& r, coil_channel_def* defs, std::uint32_t* count, const coil_allocator& a,
                 void** scratch, std::size_t* scratch_bytes, bool* out_of_memory) {
  r.u32(*count);
  if (!r.check(*count >= 1 && *count <= kMaxChannels, "the model declares {} channels (1..{})",
               *count, kMaxChannels))
    return false;
  const Reader start = r;
  std::size_t total_labels = 0, total_names = 0;
  double* labels = nullptr;
  const char** names = nullptr;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      *scratch_bytes = total_labels * sizeof(double) + total_names * sizeof(const char*);
      *scratch = load_alloc(a, *scratch_bytes);
      if (*scratch == nullptr) {
        *out_of_memory = true;
        return false;
      }
      labels = static_cast<double*>(*scratch);
      names = reinterpret_cast<const char**>(labels + total_labels);
      r = start;
    }
    std::size_t at_label = 0, at_name = 0;
    for (std::uint32_t g = 0; g < *count && r.ok(); ++g) {
      coil_channel_def& d = defs[g];
      std::memset(&d, 0, sizeof d);
      d.struct_size = sizeof d;
      r.i32(d.kind);
      r.i32(d.role);
      r.i32(d.scale);
      r.i32(d.snap);
      r.f64(d.weight);
      r.f64(d.rest);
      r.u32(d.label_count);
      if (!r.check(d.label_count >= 1 && d.label_count <= kMaxLabels,
                   "channel {} has {} labels (1..{})", g, d.label_count, kMaxLabels))
        return false;
      if (pass == 1) {
        r.f64s(labels + at_label, d.label_count);
        d.labels = labels + at_label;
      } else if (r.take(sizeof(double) * d.label_count) == nullptr) {
        return false;
      }
      at_label += d.label_count;
      d.name = read_string(r);
      bool has_names = false;
      r.flag(has_names);
      if (has_names) {
        if (pass == 1) d.label_names = names + at_name;
        for (std::uint32_t k = 0; k < d.label_count && r.ok(); ++k) {
          const char* s = read_string(r);
          if (pass == 1) names[at_name] = s;
          ++at_name;
        }
      }
    }
    if (!r.ok()) return false;
    total_labels = at_label;
    total_names = at_name;
  }
  return true;
}

// The first way the caller's expected channels differ from the file's, in
// a sentence; false when they agree.
bool schema_differs(const coil_channel_def* want, std::uint32_t want_count,
                    const coil_channel_def* have, std::uint32_t have_count, ErrorText& err,
                    const char* fn) {
  if (want_count != have_count) {
    err.set(COIL_ERR_MODEL_SCHEMA,
            "{}: the model is of another schema: it declares {} channels, options->channels {}", fn,
            have_count, want_count);
    return true;
  }
  for (std::uint32_t g = 0; g < have_count; ++g) {
    const coil_channel_def& w = want[g];
    const coil_channel_def& h = have[g];
    if (w.name == nullptr || std::strcmp(w.name, h.name) != 0) {
      err.set(COIL_ERR_MODEL_SCHEMA,
              "{}: the model is of another schema: its channel {} is \"{:.64}\", "
              "options->channels[{}] is \"{:.64}\"",
              fn, g, h.name, g, w.name ? w.name : "(NULL)");
      return true;
    }
    const char* field = nullptr;
    if (w.kind != h.kind)
      field = "kind";
    else if (w.label_count != h.label_count)
      field = "label_count";
    else if (w.labels == nullptr ||
             std::memcmp(w.labels, h.labels, sizeof(double) * h.label_count) != 0)
      field = "labels";
    else if (std::memcmp(&w.rest, &h.rest, sizeof(double)) != 0)
      field = "rest";
    else if (h.kind == COIL_KIND_PERCEPTION && w.role != h.role)
      field = "role";
    else if (w.scale != h.scale)
      field = "scale";
    else if ((w.snap != 0) != (h.snap != 0))
      field = "snap";
    else if (std::memcmp(&w.weight, &h.weight, sizeof(double)) != 0)
      field = "weight";
    else if (w.label_names != nullptr) {
      if (h.label_names == nullptr) field = "label_names";
      for (std::uint32_t k = 0; field == nullptr && k < h.label_count; ++k)
        if (w.label_names[k] == nullptr || std::strcmp(w.label_names[k], h.label_names[k]) != 0)
          field = "label_names";
    }
    if (field != nullptr) {
      err.set(COIL_ERR_MODEL_SCHEMA,
              "{}: the model is of another schema: its channel {} (\"{:.64}\") differs from "
              "options->channels[{}] in {}",
              fn, g, h.name, g, field);
      return true;
    }
  }
  return false;
}

void write_section(Engine& e, std::uint32_t t, Writer& w) {
  if (t == kSchema) {
    write_schema(w, e.channels());
  } else if (t == kConfig) {
    coil_config c = e.config();
    persist_config(w, c);
  } else if (t == kConfigAppended) {
    coil_config c = e.config();
    persist_config_appended(w, c);
  } else {
    e.persist(t, w);
  }
}

void put_le(unsigned char* p, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
std::uint64_t get_le(const unsigned char* p, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t(p[i]) << (8 * i);
  return v;
}

}  // namespace

void* load_alloc(const coil_allocator& a, std::size_t size) {
  if (size == 0) size = 1;
  if (a.alloc != nullptr) return a.alloc(a.user, size, kAlign);
  return std::aligned_alloc(kAlign, (size + kAlign - 1) / kAlign * kAlign);
}

void load_free(const coil_allocator& a, void* p, std::size_t size) {
  if (p == nullptr) return;
  if (size == 0) size = 1;
  if (a.free != nullptr)
    a.free(a.user, p, size, kAlign);
  else
    std::free(p);
}

std::uint64_t write_model(const Engine& engine, Writer& w) {
  // The visitor functions take the state by reference for both
  // directions; a Writer only reads it.
  Engine& e = const_cast<Engine&>(engine);
  // The required sections of version 1, then the optional ones.
  constexpr std::size_t kAll = kSectionCount + kOptionalSectionCount;
  auto tag_at = [](std::size_t i) {
    return i < kSectionCount ? kSections[i] : kOptionalSections[i - kSectionCount];
  };
  std::uint64_t sizes[kAll];
  std::uint64_t file_bytes = kHeaderBytes + kTrailerBytes;
  for (std::size_t i = 0; i < kAll; ++i) {
    Writer count(nullptr, nullptr);
    write_section(e, tag_at(i), count);
    sizes[i] = count.count();
    file_bytes += kSectionHeaderBytes + sizes[i];
  }
  unsigned char header[kHeaderBytes];
  std::memcpy(header, kMagic, sizeof kMagic);
  put_le(header + 8, kFormatVersion, 4);
  put_le(header + 12, kHeaderBytes, 4);
  put_le(header + 16, file_bytes, 8);
  put_le(header + 24, kAll, 4);
  put_le(header + 28, crc32c(header, 28), 4);
  w.bytes(header, sizeof header);
  for (std::size_t i = 0; i < kAll; ++i) {
    w.u32(tag_at(i));
    w.u32(i < kSectionCount ? 0 : kOptional);
    w.u64(sizes[i]);
    write_section(e, tag_at(i), w);
  }
  const std::uint32_t crc = crc32c_end(w.crc_state());
  w.u32(crc);
  w.flush();
  return w.count();
}

std::uint64_t model_bytes(const Engine& e) {
  Writer count(nullptr, nullptr);
  return write_model(e, count);
}

coil_status read_header(const unsigned char* data, std::size_t size, Header* out, ErrorText& err,
                        const char* fn) {
  const std::size_t magic = size < sizeof kMagic ? size : sizeof kMagic;
  if (std::memcmp(data, kMagic, magic) != 0)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: not a libcoil model file (it does not start with \"COILMODL\")", fn);
  if (size < kHeaderBytes)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is truncated: {} bytes, shorter than its {}-byte header", fn,
                   size, kHeaderBytes);
  const std::uint32_t stored = static_cast<std::uint32_t>(get_le(data + 28, 4));
  if (crc32c(data, 28) != stored)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is corrupted: its header's checksum does not match", fn);
  out->version = static_cast<std::uint32_t>(get_le(data + 8, 4));
  const std::uint32_t header_bytes = static_cast<std::uint32_t>(get_le(data + 12, 4));
  out->file_bytes = get_le(data + 16, 8);
  out->sections = static_cast<std::uint32_t>(get_le(data + 24, 4));
  if (out->version > kFormatVersion)
    return err.set(COIL_ERR_MODEL_VERSION,
                   "{}: the model is format version {}, newer than this libcoil ({}) reads "
                   "(version {}): load it with a newer libcoil",
                   fn, out->version, coil_version_get_string(), kFormatVersion);
  if (out->version == 0 || header_bytes != kHeaderBytes ||
      out->file_bytes < std::uint64_t(kHeaderBytes) + kTrailerBytes)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is corrupted: its header says version {}, {} header bytes and "
                   "{} file bytes",
                   fn, out->version, header_bytes, out->file_bytes);
  return COIL_OK;
}

coil_status load_model(const unsigned char* data, std::size_t size, const LoadSetup& setup,
                       coil_t** out, ErrorText& err, const char* fn) {
  *out = nullptr;
  Header h{};
  if (coil_status s = read_header(data, size, &h, err, fn)) return s;
  if (size < h.file_bytes)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is truncated: {} bytes of the {} its header says", fn, size,
                   h.file_bytes);
  if (size > h.file_bytes)
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is {} bytes but {} follow it (not a model file alone)", fn,
                   h.file_bytes, size - h.file_bytes);
  const std::size_t body = size - kTrailerBytes;
  if (crc32c(data, body) != static_cast<std::uint32_t>(get_le(data + body, 4)))
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is corrupted: its checksum (CRC-32C) does not match", fn);

  // The sections: each known one exactly once; unknown ones skipped when
  // optional, refused when required.
  struct Found {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
  } found[kSectionCount + kOptionalSectionCount];
  Reader walk(data + kHeaderBytes, body - kHeaderBytes);
  for (std::uint32_t i = 0; i < h.sections; ++i) {
    std::uint32_t t = 0, flags = 0;
    std::uint64_t n = 0;
    walk.u32(t);
    walk.u32(flags);
    walk.u64(n);
    if (!walk.ok() || n > walk.left())
      return err.set(COIL_ERR_BAD_MODEL,
                     "{}: the model is corrupted: section {} of {} runs past the end", fn, i + 1,
                     h.sections);
    const unsigned char* payload = walk.take(static_cast<std::size_t>(n));
    std::size_t k = 0;
    while (k < kSectionCount && kSections[k] != t) ++k;
    if (k == kSectionCount)
      while (k < kSectionCount + kOptionalSectionCount && kOptionalSections[k - kSectionCount] != t)
        ++k;
    if (k == kSectionCount + kOptionalSectionCount) {
      if ((flags & kOptional) != 0) continue;
      return err.set(COIL_ERR_MODEL_VERSION,
                     "{}: the model holds a section \"{}\" that this libcoil ({}) does not know: "
                     "load it with a newer libcoil",
                     fn, tag_name(t).text, coil_version_get_string());
    }
    if (found[k].data != nullptr)
      return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: section \"{}\" appears twice",
                     fn, tag_name(t).text);
    found[k].data = payload;
    found[k].size = static_cast<std::size_t>(n);
  }
  if (walk.left() != 0)
    return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: {} bytes after its {} sections",
                   fn, walk.left(), h.sections);
  for (std::size_t k = 0; k < kSectionCount; ++k)
    if (found[k].data == nullptr)
      return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: it has no section \"{}\"", fn,
                     tag_name(kSections[k]).text);

  // The channels and the configuration: a new instance, as coil_create
  // makes one (and checks them).
  coil_channel_def defs[kMaxChannels];
  std::uint32_t count = 0;
  void* names = nullptr;  // the labels' and label names' copies
  std::size_t names_bytes = 0;
  bool out_of_memory = false;
  Reader schema(found[0].data, found[0].size);
  if (!read_schema(schema, defs, &count, setup.allocator, &names, &names_bytes, &out_of_memory) ||
      schema.left() != 0) {
    load_free(setup.allocator, names, names_bytes);
    if (out_of_memory)
      return err.set(COIL_ERR_OUT_OF_MEMORY,
                     "{}: the allocator returned NULL for the {} bytes of the channels' labels", fn,
                     names_bytes);
    return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: section \"SCHM\": {}", fn,
                   schema.ok() ? "bytes left over" : schema.why());
  }
  if (setup.expected != nullptr &&
      schema_differs(setup.expected, setup.expected_count, defs, count, err, fn)) {
    load_free(setup.allocator, names, names_bytes);
    return COIL_ERR_MODEL_SCHEMA;
  }
  coil_config config;
  coil_config_init(&config, sizeof config);
  Reader conf(found[1].data, found[1].size);
  persist_config(conf, config);
  if (!conf.ok() || conf.left() != 0) {
    load_free(setup.allocator, names, names_bytes);
    return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: section \"CONF\": {}", fn,
                   conf.ok() ? "bytes left over" : conf.why());
  }
  // The fields appended to the first layout: their defaults in a file from
  // before them.
  static_assert(kOptionalSections[0] == kConfigAppended, "CNF2 is the first optional section");
  const Found& conf2 = found[kSectionCount + 0];
  if (conf2.data != nullptr) {
    Reader r(conf2.data, conf2.size);
    persist_config_appended(r, config);
    if (!r.ok() || r.left() != 0) {
      load_free(setup.allocator, names, names_bytes);
      return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: section \"CNF2\": {}", fn,
                     r.ok() ? "bytes left over" : r.why());
    }
  }
  config.allocator = setup.allocator;
  config.log = setup.log;
  config.log_user = setup.log_user;
  coil_t* made = nullptr;
  const coil_status created = coil_create(&config, defs, count, &made);
  load_free(setup.allocator, names, names_bytes);
  if (created != COIL_OK) {
    // coil_create's sentence, kept after ours.
    char why[ErrorText::kCapacity];
    std::snprintf(why, sizeof why, "%s", thread_error().c_str());
    if (created == COIL_ERR_OUT_OF_MEMORY)
      return err.set(COIL_ERR_OUT_OF_MEMORY, "{}: {}", fn, why);
    return err.set(COIL_ERR_BAD_MODEL,
                   "{}: the model is corrupted: its channels or configuration are refused ({})", fn,
                   why);
  }

  // Everything learned, section by section, into the new instance.
  Engine& e = *reinterpret_cast<Engine*>(made);
  for (std::size_t k = 2; k < kSectionCount + kOptionalSectionCount; ++k) {
    const std::uint32_t t = k < kSectionCount ? kSections[k] : kOptionalSections[k - kSectionCount];
    if (t == kConfigAppended || found[k].data == nullptr) continue;  // read above / absent
    Reader r(found[k].data, found[k].size);
    e.persist(t, r);
    if (!r.ok() || r.left() != 0) {
      char why[200];
      std::snprintf(why, sizeof why, "%s", r.ok() ? "bytes left over" : r.why());
      coil_destroy(made);
      return err.set(COIL_ERR_BAD_MODEL, "{}: the model is corrupted: section \"{}\": {}", fn,
                     tag_name(t).text, why);
    }
  }
  e.after_load();
  *out = made;
  return COIL_OK;
}

}  // namespace coil::persist
