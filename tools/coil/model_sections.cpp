#include "model_sections.hpp"

#include <cstring>
#include <map>

#include "errors.hpp"

namespace coil_tool {

namespace {

// Little-endian reads within one byte range; any read past its end makes
// the range bad, and the caller says so once.
class Cursor {
 public:
  Cursor(const unsigned char* data, std::size_t size) : p_(data), end_(data + size) {}

  bool ok() const { return ok_; }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

  std::uint64_t uint(int bytes) {
    if (!ok_ || left() < static_cast<std::size_t>(bytes)) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t(p_[i]) << (8 * i);
    p_ += bytes;
    return v;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(uint(1)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(uint(4)); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64() { return uint(8); }
  double f64() {
    std::uint64_t bits = u64();
    double d = 0;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  std::string str() {
    std::uint32_t n = u32();
    if (!ok_ || n > 255 || left() < std::size_t(n) + 1) {
      ok_ = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p_), n);
    p_ += n + 1;  // and its NUL
    return s;
  }
  void skip(std::size_t n) {
    if (left() < n) {
      ok_ = false;
      return;
    }
    p_ += n;
  }

 private:
  const unsigned char* p_;
  const unsigned char* end_;
  bool ok_ = true;
};

struct Section {
  const unsigned char* data;
  std::size_t size;
};

[[noreturn]] void unreadable(const std::string& what, const std::string& why) {
  throw ToolError(kExitBadFile, what +
                                    ": the coil tool cannot read this model's sections (it reads "
                                    "format version 1, docs/FORMAT.md): " +
                                    why);
}

void read_schema(Cursor& c, ModelSections& m) {
  std::uint32_t n = c.u32();
  for (std::uint32_t i = 0; i < n && c.ok() && i < COIL_MAX_CHANNELS; ++i) {
    SchemaChannel ch;
    ch.kind = c.i32();
    ch.role = c.i32();
    ch.scale = c.i32();
    ch.snap = c.i32();
    ch.weight = c.f64();
    ch.rest = c.f64();
    std::uint32_t labels = c.u32();
    if (labels > COIL_MAX_LABELS) {
      c.skip(SIZE_MAX);
      return;
    }
    for (std::uint32_t l = 0; l < labels && c.ok(); ++l) ch.labels.push_back(c.f64());
    ch.name = c.str();
    if (c.u8() != 0) {
      for (std::uint32_t l = 0; l < labels && c.ok(); ++l) c.str();
    }
    m.channels.push_back(std::move(ch));
  }
}

void read_config(Cursor& c, coil_config& k) {
  coil_config_init(&k, sizeof k);
  k.stm_capacity = c.u32();
  k.mtm_capacity = c.u32();
  k.mtm_min = c.u32();
  k.ltm_capacity = c.u32();
  k.timeline_capacity = c.u32();
  k.max_segments_per_subevent = c.u32();
  k.max_span_channels = c.u32();
  k.max_pairs_per_ap_event = c.u32();
  k.max_subevents_per_event = c.u32();
  k.max_relevant_channels = c.u32();
  k.expectation_fallback = c.i32();
  k.no_match_policy = c.i32();
  k.mi_measure = c.i32();
  k.conflict_rule = c.i32();
  k.log_level = c.i32();
  k.t_a = c.f64();
  k.t_p = c.f64();
  k.mi_threshold = c.f64();
  k.max_a_event_seconds = c.f64();
  k.min_a_subevent_seconds = c.f64();
  k.relevance_alpha = c.f64();
  k.seed = c.u64();
  k.memory_budget = c.u64();
  for (double& x : k.experimental) x = c.f64();
}

void read_items(Cursor& c, ModelSections& m) {
  std::size_t ad = 0, pd = 0;
  for (const SchemaChannel& ch : m.channels) {
    std::size_t dims = ch.scale == COIL_SCALE_NOMINAL ? ch.labels.size() : 1;
    (ch.kind == COIL_KIND_ACTION ? ad : pd) += dims;
  }
  std::uint32_t n = c.u32();
  c.u32();  // next_id
  for (std::uint32_t i = 0; i < n && c.ok(); ++i) {
    StoredItem it;
    it.id = c.u32();
    it.motivation = c.u8() != 0;
    it.a_span = c.u64();
    it.p_span = c.u64();
    it.radius_a = c.f64();
    it.radius_p = c.f64();
    it.mutual_information = c.f64();
    it.support = c.u32();
    it.created_at = c.f64();
    for (std::size_t d = 0; d < ad && c.ok(); ++d) it.a.push_back(c.f64());
    for (std::size_t d = 0; d < pd && c.ok(); ++d) it.p.push_back(c.f64());
    m.items.push_back(std::move(it));
  }
}

}  // namespace

ModelSections read_model_sections(const std::vector<unsigned char>& bytes,
                                  const std::string& what) {
  ModelSections m;
  Cursor head(bytes.data(), bytes.size());
  if (bytes.size() < 36 || std::memcmp(bytes.data(), "COILMODL", 8) != 0)
    unreadable(what, "no model header");
  head.skip(8);
  m.format_version = head.u32();
  const std::uint32_t header_bytes = head.u32();
  const std::uint64_t file_bytes = head.u64();
  const std::uint32_t sections = head.u32();
  if (m.format_version != 1) unreadable(what, "it is version " + std::to_string(m.format_version));
  if (file_bytes != bytes.size() || header_bytes < 32 || header_bytes > bytes.size() - 4)
    unreadable(what, "its stated sizes do not match its bytes");
  Cursor body(bytes.data() + header_bytes, bytes.size() - 4 - header_bytes);
  std::map<std::string, Section> found;
  for (std::uint32_t s = 0; s < sections && body.ok(); ++s) {
    char tag[5] = {0};
    for (int i = 0; i < 4; ++i) tag[i] = static_cast<char>(body.u8());
    body.u32();  // flags
    const std::uint64_t size = body.u64();
    if (!body.ok() || size > body.left()) unreadable(what, "a section runs past the end");
    const std::size_t offset = bytes.size() - 4 - body.left();
    found[tag] = Section{bytes.data() + offset, static_cast<std::size_t>(size)};
    body.skip(static_cast<std::size_t>(size));
  }
  for (const char* tag : {"SCHM", "CONF", "LTM_", "RELV"}) {
    if (found.find(tag) == found.end()) unreadable(what, std::string("no section ") + tag);
  }
  Cursor schema(found["SCHM"].data, found["SCHM"].size);
  read_schema(schema, m);
  Cursor conf(found["CONF"].data, found["CONF"].size);
  read_config(conf, m.config);
  // CNF2 (optional): the fields appended to coil_config's first layout.
  if (found.find("CNF2") != found.end()) {
    Cursor conf2(found["CNF2"].data, found["CNF2"].size);
    m.config.handback_below = conf2.f64();
    if (!conf2.ok()) unreadable(what, "section CNF2 is shorter than its layout");
  }
  Cursor ltm(found["LTM_"].data, found["LTM_"].size);
  read_items(ltm, m);
  // RELV ends with u64 relevant, u64 collected, u32 capped.
  const Section relv = found["RELV"];
  Cursor tail(relv.data + (relv.size >= 20 ? relv.size - 20 : 0), relv.size >= 20 ? 20 : 0);
  m.relevant = tail.u64();
  if (!schema.ok() || !conf.ok() || !ltm.ok() || !tail.ok() || relv.size < 20)
    unreadable(what, "a section is shorter than its layout");
  // RELV starts u64 cells, u32 na, np, la_max, strata, and ends i32 anchor,
  // f64 score[np], f64 marginal[np], f64 credit, then the 20 bytes above.
  Cursor relv_head(relv.data, relv.size);
  relv_head.u64();
  relv_head.u32();
  const std::uint32_t np = relv_head.u32();
  relv_head.u32();
  m.strata = relv_head.u32();
  const std::size_t anchor_at = 20 + 8 + 16 * std::size_t(np) + 4;
  Cursor anchor(relv.data + (relv.size >= anchor_at ? relv.size - anchor_at : 0),
                relv.size >= anchor_at ? 4 : 0);
  m.anchor = anchor.i32();
  if (!relv_head.ok() || !anchor.ok()) unreadable(what, "section RELV is shorter than its layout");
  if (found.find("WHLD") != found.end()) {
    Cursor whld(found["WHLD"].data, found["WHLD"].size);
    const std::uint64_t n = whld.u64();
    if (!whld.ok() || n != whld.left()) unreadable(what, "section WHLD is not its layout");
    for (std::uint64_t i = 0; i < n; ++i) m.withheld.push_back(whld.u8());
  }
  return m;
}

ModelSections read_model_sections(const coil_t* coil, const std::string& what) {
  std::uint64_t size = 0;
  coil_status st = coil_save(coil, nullptr, 0, &size);
  if (st != COIL_ERR_BUFFER_TOO_SMALL && st != COIL_OK) fail_with(st, coil, what);
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  st = coil_save(coil, bytes.data(), size, &size);
  if (st != COIL_OK) fail_with(st, coil, what);
  return read_model_sections(bytes, what);
}

}  // namespace coil_tool
