#include "recording/parser.hpp"

#include <cstring>

#include "recording/format.hpp"
#include "recording/text.hpp"

namespace coil::recording {

namespace {
bool blank_or_comment(const char* line, std::size_t size) {
  std::size_t i = 0;
  while (i < size && (line[i] == ' ' || line[i] == '\t')) ++i;
  return i == size || line[i] == '#';
}
}  // namespace

coil_status Parser::report(ErrorText& err, const char* fn) const {
  return err.set(status_, "{}: {}", fn, failure_.c_str());
}

Parser::Content Parser::check_line(LineSource::Got got) {
  switch (got) {
    case LineSource::Got::end:
      return Content::end;
    case LineSource::Got::too_long:
      fail("line {}: longer than COIL_MAX_RECORDING_LINE_BYTES ({} bytes)", source_.line_number(),
           kMaxLine);
      return Content::failed;
    case LineSource::Got::no_newline:
      fail("line {}: the last line has no newline (the recording is cut short)",
           source_.line_number());
      return Content::failed;
    case LineSource::Got::io_error:
      fail("after line {}: reading the recording failed{}", source_.line_number(),
           source_.stream_result() != 0 ? " (the read callback returned non-zero)" : "");
      status_ = COIL_ERR_IO;
      return Content::failed;
    case LineSource::Got::line:
      break;
  }
  if (std::memchr(source_.line(), 0, source_.size()) != nullptr) {
    fail("line {}: holds a NUL byte", source_.line_number());
    return Content::failed;
  }
  return Content::line;
}

Parser::Content Parser::content_line() {
  for (;;) {
    const Content c = check_line(source_.next());
    if (c != Content::line || !blank_or_comment(source_.line(), source_.size())) return c;
  }
}

bool Parser::read_magic() {
  const Content c = check_line(source_.next());
  if (c == Content::failed) return false;
  if (c == Content::end) {
    fail("line 1: the recording is empty");
    return false;
  }
  FieldCursor f(source_.line(), source_.size());
  unsigned long long version = 0;
  if (!f.word_is(kMagic)) {
    fail("line 1: not a recording (a recording begins with \"{} {}\")", kMagic, kVersion);
    return false;
  }
  if (!f.integer(~0ULL, &version) || version == 0) {
    fail("line 1: the format version is not a whole number from 1");
    return false;
  }
  if (version > kVersion) {
    fail("line 1: format version {} is newer than this libcoil reads ({})", version, kVersion);
    return false;
  }
  if (!f.at_end()) {
    fail("line 1: more than the format name and version");
    return false;
  }
  return true;
}

bool Parser::read_channel(std::uint32_t g) {
  const Content c = content_line();
  if (c == Content::failed) return false;
  const std::uint64_t n = source_.line_number();
  if (c == Content::end) {
    fail("after line {}: the recording ends inside its header (channel {} of {})", n, g, count_);
    return false;
  }
  FieldCursor f(source_.line(), source_.size());
  if (!f.word_is("channel")) {
    fail("line {}: expected channel {} of {} (\"channel \\\"NAME\\\" kind ...\")", n, g, count_);
    return false;
  }
  char* name = names_ + names_used_;
  std::size_t name_size = 0;
  const char* why = nullptr;
  if (!f.quoted(name, COIL_MAX_NAME_BYTES + 1, &name_size, &why)) {
    fail("line {}: channel {}'s name: {}", n, g, why);
    return false;
  }
  names_used_ += name_size + 1;
  coil_channel_def& d = defs_[g];
  std::memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.name = name;
  const auto key = [&](const char* k) {
    if (f.word_is(k)) return true;
    fail(
        "line {}: channel {} (\"{:.64}\"): \"{}\" is missing where it belongs (the fields are "
        "kind, role, scale, snap, weight, rest, labels)",
        n, g, name, k);
    return false;
  };
  const auto choice = [&](const char* field, const char* a, const char* b, std::int32_t va,
                          std::int32_t vb, std::int32_t* out) {
    if (f.word_is(a)) {
      *out = va;
    } else if (f.word_is(b)) {
      *out = vb;
    } else {
      fail("line {}: channel {} (\"{:.64}\"): {} is neither {} nor {}", n, g, name, field, a, b);
      return false;
    }
    return true;
  };
  unsigned long long snap = 0, labels = 0;
  if (!key("kind") ||
      !choice("kind", "action", "perception", COIL_KIND_ACTION, COIL_KIND_PERCEPTION, &d.kind) ||
      !key("role") ||
      !choice("role", "event", "segment", COIL_ROLE_EVENT, COIL_ROLE_SEGMENT, &d.role) ||
      !key("scale") ||
      !choice("scale", "ordinal", "nominal", COIL_SCALE_ORDINAL, COIL_SCALE_NOMINAL, &d.scale) ||
      !key("snap"))
    return false;
  if (!f.integer(1, &snap)) {
    fail("line {}: channel {} (\"{:.64}\"): snap is neither 0 nor 1", n, g, name);
    return false;
  }
  d.snap = static_cast<std::int32_t>(snap);
  if (!key("weight")) return false;
  if (!f.number(&d.weight)) {
    fail("line {}: channel {} (\"{:.64}\"): weight is not a finite number", n, g, name);
    return false;
  }
  if (!key("rest")) return false;
  if (!f.number(&d.rest)) {
    fail("line {}: channel {} (\"{:.64}\"): rest is not a finite number", n, g, name);
    return false;
  }
  if (!key("labels")) return false;
  if (!f.integer(kMaxLabels, &labels) || labels == 0) {
    fail("line {}: channel {} (\"{:.64}\"): labels is not a count from 1 to {}", n, g, name,
         kMaxLabels);
    return false;
  }
  if (!f.at_end()) {
    fail("line {}: channel {} (\"{:.64}\"): more than its fields", n, g, name);
    return false;
  }
  d.label_count = static_cast<std::uint32_t>(labels);
  return read_labels(g, n);
}

bool Parser::read_labels(std::uint32_t g, std::uint64_t channel_line) {
  coil_channel_def& d = defs_[g];
  double* labels = labels_ + labels_used_;
  const char** names = label_names_ + labels_used_;
  labels_used_ += d.label_count;
  bool named = false;
  for (std::uint32_t k = 0; k < d.label_count; ++k) {
    const Content c = content_line();
    if (c == Content::failed) return false;
    const std::uint64_t n = source_.line_number();
    if (c == Content::end) {
      fail("after line {}: the recording ends inside its header (label {} of channel {})", n, k, g);
      return false;
    }
    FieldCursor f(source_.line(), source_.size());
    if (!f.word_is("label")) {
      fail("line {}: expected label {} of the {} of channel {} (\"{:.64}\", line {})", n, k,
           d.label_count, g, d.name, channel_line);
      return false;
    }
    if (!f.number(&labels[k])) {
      fail("line {}: label {} of channel {} (\"{:.64}\") is not a finite number", n, k, g, d.name);
      return false;
    }
    const bool has_name = f.next_is_quoted();
    if (k == 0) named = has_name;
    if (has_name != named) {
      fail(
          "line {}: label {} of channel {} (\"{:.64}\") has {} name but label 0 has {} (all or "
          "none)",
          n, k, g, d.name, has_name ? "a" : "no", named ? "one" : "none");
      return false;
    }
    if (has_name) {
      char name[COIL_MAX_NAME_BYTES + 1];
      std::size_t size = 0;
      const char* why = nullptr;
      if (!f.quoted(name, sizeof name, &size, &why)) {
        fail("line {}: label {} of channel {} (\"{:.64}\"): {}", n, k, g, d.name, why);
        return false;
      }
      if (size + 1 > sizeof label_text_ - label_text_used_) {
        fail("line {}: the label names together take more than COIL_MAX_LABEL_NAMES_BYTES ({})", n,
             sizeof label_text_);
        return false;
      }
      char* kept = label_text_ + label_text_used_;
      std::memcpy(kept, name, size + 1);
      label_text_used_ += size + 1;
      names[k] = kept;
    }
    if (!f.at_end()) {
      fail("line {}: label {} of channel {} (\"{:.64}\"): more than a value and a name", n, k, g,
           d.name);
      return false;
    }
  }
  d.labels = labels;
  d.label_names = named ? names : nullptr;
  return true;
}

coil_status Parser::read_header(ErrorText& err, const char* fn) {
  if (!read_magic()) return report(err, fn);
  Content c = content_line();
  if (c == Content::failed) return report(err, fn);
  {
    unsigned long long count = 0;
    FieldCursor f(source_.line(), source_.size());
    if (c == Content::end || !f.word_is("channels") || !f.integer(kMaxChannels, &count) ||
        count == 0 || !f.at_end()) {
      fail("line {}: expected \"channels N\" (N from 1 to COIL_MAX_CHANNELS, {})",
           source_.line_number() + (c == Content::end), kMaxChannels);
      return report(err, fn);
    }
    count_ = static_cast<std::uint32_t>(count);
  }
  const std::uint64_t first = source_.line_number() + 1;
  for (std::uint32_t g = 0; g < count_; ++g)
    if (!read_channel(g)) return report(err, fn);
  c = content_line();
  if (c == Content::failed) return report(err, fn);
  {
    FieldCursor f(source_.line(), source_.size());
    if (c == Content::end || !f.word_is("ticks") || !f.at_end()) {
      fail("line {}: expected \"ticks\" after the {} channels' definitions",
           source_.line_number() + (c == Content::end), count_);
      return report(err, fn);
    }
  }
  // The definitions as coil_create checks them; its sentence names the
  // channel and the field, prefixed with where the header is.
  char where[64];
  const std::uint64_t last = source_.line_number() - 1;
  format_into(where, sizeof where, "the header (lines {} to {})",
              fmt::make_format_args(first, last));
  if (ChannelSet::validate(defs_, count_, failure_, where) != COIL_OK) {
    status_ = COIL_ERR_BAD_RECORDING;
    return report(err, fn);
  }
  return COIL_OK;
}

bool Parser::read_end() {
  const LineSource::Got got = source_.next();
  if (got == LineSource::Got::end) return true;
  if (got == LineSource::Got::io_error) return check_line(got) == Content::line;
  fail("line {}: text after the end line", source_.line_number());
  return false;
}

bool Parser::read_tick(double* t, double* values) {
  const std::uint64_t n = source_.line_number();
  FieldCursor f(source_.line(), source_.size());
  double read[kMaxChannels + 1];
  std::uint32_t fields = 0;
  const char* w = nullptr;
  std::size_t size = 0;
  while (f.word(&w, &size)) {
    double v = 0.0;
    if (!parse_number(w, size, &v)) {
      if (fields == 0)
        fail(
            "line {}: \"{:.32}\" begins neither a tick (a timestamp and {} labels), \"reset\" nor "
            "\"end\"",
            n, fmt::string_view(w, size), count_);
      else
        fail("line {}: field {} (\"{:.32}\") is not a finite number", n, fields + 1,
             fmt::string_view(w, size));
      return false;
    }
    if (fields <= kMaxChannels) read[fields] = v;
    ++fields;
  }
  if (fields - 1 != count_) {
    fail("line {}: {} values, the header declares {} channels", n, fields - 1, count_);
    return false;
  }
  if (has_time_ && !(read[0] > last_t_)) {
    fail(
        "line {}: timestamp {} is not after the previous tick's, {} (line {}); a reset line "
        "restarts the clock",
        n, read[0], last_t_, last_tick_line_);
    return false;
  }
  for (std::uint32_t g = 0; g < count_; ++g) {
    const coil_channel_def& d = defs_[g];
    const double v = read[g + 1];
    std::uint32_t k = 0;
    while (k < d.label_count && !(d.labels[k] == v)) ++k;
    if (k == d.label_count) {
      fail("line {}: value {} of channel {} (\"{:.64}\") is not one of its labels", n, v, g,
           d.name);
      return false;
    }
    values[g] = d.labels[k];
  }
  has_time_ = true;
  last_t_ = read[0];
  last_tick_line_ = n;
  *t = read[0];
  return true;
}

coil_status Parser::next(std::int32_t* kind, double* t, double* values, ErrorText& err,
                         const char* fn) {
  if (status_ != COIL_OK) return report(err, fn);
  *kind = COIL_RECORDING_END;
  if (ended_) return COIL_OK;
  const Content c = content_line();
  if (c == Content::failed) return report(err, fn);
  if (c == Content::end) {
    fail("after line {}: the recording ends without its \"end\" line (cut short?)",
         source_.line_number());
    return report(err, fn);
  }
  FieldCursor f(source_.line(), source_.size());
  if (f.word_is("reset")) {
    if (!f.at_end()) {
      fail("line {}: more than \"reset\"", source_.line_number());
      return report(err, fn);
    }
    has_time_ = false;
    *kind = COIL_RECORDING_CLOCK_RESET;
    return COIL_OK;
  }
  if (f.word_is("end")) {
    if (!f.at_end()) {
      fail("line {}: more than \"end\"", source_.line_number());
      return report(err, fn);
    }
    if (!read_end()) return report(err, fn);
    ended_ = true;
    return COIL_OK;
  }
  if (!read_tick(t, values)) return report(err, fn);
  *kind = COIL_RECORDING_TICK;
  return COIL_OK;
}

}  // namespace coil::recording
