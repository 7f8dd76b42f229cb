#include "recording/writer.hpp"

#include <cstring>

#include "recording/text.hpp"

namespace coil::recording {

coil_channel_def channel_def(const ChannelSet& channels, std::uint32_t g) {
  const Channel& c = channels.at(g);
  const ChannelSlot& s = channels.slot(g);
  coil_channel_def d;
  std::memset(&d, 0, sizeof d);
  d.struct_size = sizeof d;
  d.kind = c.kind;
  d.name = c.name;
  d.labels = s.labels;
  d.label_names = c.label_names;
  d.label_count = s.label_count;
  d.role = c.role;
  d.rest = s.labels[s.rest_index];
  d.scale = s.scale == Scale::nominal ? COIL_SCALE_NOMINAL : COIL_SCALE_ORDINAL;
  d.snap = c.snap ? 1 : 0;
  d.weight = s.weight;
  return d;
}

coil_status Recorder::emit(std::size_t size, bool fits, ErrorText& err, const char* fn,
                           const char* done) {
  ++lines_;
  if (!fits) {
    // Every line the recorder makes fits (docs/FORMAT.md bounds them); a
    // line that did not would be a bug, reported rather than cut short.
    failed_ = true;
    result_ = 0;
    return err.set(COIL_ERR_INTERNAL, "{}: {}line {} of the recording did not fit its buffer", fn,
                   done, lines_);
  }
  result_ = write_(user_, buffer_, size);
  if (result_ == 0) return COIL_OK;
  failed_ = true;
  return err.set(COIL_ERR_IO,
                 "{}: {}the recording's write callback returned {} for line {}; recording has "
                 "stopped",
                 fn, done, result_, lines_);
}

coil_status Recorder::report_failure(ErrorText& err, const char* fn) const {
  return err.set(COIL_ERR_IO,
                 "{}: the recording is incomplete: the write callback returned {} for line {}", fn,
                 result_, lines_);
}

coil_status Recorder::header(const ChannelSet& channels, ErrorText& err, const char* fn) {
  {
    LineBuilder b(buffer_, sizeof buffer_);
    b.text(kMagic);
    b.space();
    b.integer(kVersion);
    const bool fits = b.finish();
    if (coil_status s = emit(b.size(), fits, err, fn, "")) return s;
  }
  {
    LineBuilder b(buffer_, sizeof buffer_);
    b.text("channels ");
    b.integer(channels.count());
    const bool fits = b.finish();
    if (coil_status s = emit(b.size(), fits, err, fn, "")) return s;
  }
  for (std::uint32_t g = 0; g < channels.count(); ++g) {
    const coil_channel_def d = channel_def(channels, g);
    LineBuilder b(buffer_, sizeof buffer_);
    b.text("channel ");
    b.quoted(d.name);
    b.text(" kind ");
    b.text(kind_word(d.kind));
    b.text(" role ");
    b.text(role_word(d.role));
    b.text(" scale ");
    b.text(scale_word(d.scale));
    b.text(d.snap ? " snap 1 weight " : " snap 0 weight ");
    b.number(d.weight);
    b.text(" rest ");
    b.number(d.rest);
    b.text(" labels ");
    b.integer(d.label_count);
    const bool fits = b.finish();
    if (coil_status s = emit(b.size(), fits, err, fn, "")) return s;
    for (std::uint32_t k = 0; k < d.label_count; ++k) {
      LineBuilder l(buffer_, sizeof buffer_);
      l.text("label ");
      l.number(d.labels[k]);
      if (d.label_names != nullptr) {
        l.space();
        l.quoted(d.label_names[k]);
      }
      const bool label_fits = l.finish();
      if (coil_status s = emit(l.size(), label_fits, err, fn, "")) return s;
    }
  }
  LineBuilder b(buffer_, sizeof buffer_);
  b.text("ticks");
  const bool fits = b.finish();
  return emit(b.size(), fits, err, fn, "");
}

coil_status Recorder::tick(double t, const std::uint8_t* held, const ChannelSet& channels,
                           ErrorText& err, const char* fn, const char* done) {
  if (failed_) return COIL_OK;
  LineBuilder b(buffer_, sizeof buffer_);
  b.number(t);
  for (std::uint32_t g = 0; g < channels.count(); ++g) {
    b.space();
    b.number(channels.slot(g).labels[held[g]]);
  }
  const bool fits = b.finish();
  return emit(b.size(), fits, err, fn, done);
}

coil_status Recorder::reset(ErrorText& err, const char* fn, const char* done) {
  if (failed_) return COIL_OK;
  std::memcpy(buffer_, "reset\n", 6);
  return emit(6, true, err, fn, done);
}

coil_status Recorder::end(ErrorText& err, const char* fn) {
  if (failed_) return report_failure(err, fn);
  std::memcpy(buffer_, "end\n", 4);
  return emit(4, true, err, fn, "");
}

}  // namespace coil::recording
