// Reads a recording (docs/FORMAT.md "Recorded demonstrations") one line at
// a time: the header into channel definitions, then one entry (a tick, a
// clock reset, the end) per call.  Everything it holds is in this object,
// whose size is fixed, so reading a recording of any length takes the
// same memory.  A malformed line leaves the reader failed: every later
// call reports the same sentence.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coil/coil.h"
#include "model/channels.hpp"
#include "recording/line_source.hpp"
#include "support/error.hpp"

namespace coil::recording {

class Parser {
 public:
  LineSource& source() { return source_; }
  const LineSource& source() const { return source_; }

  // Reads the header, up to and including its "ticks" line.  On failure
  // `err` holds "<fn>: line N: ...".
  coil_status read_header(ErrorText& err, const char* fn);

  std::uint32_t channel_count() const { return count_; }
  const coil_channel_def& channel(std::uint32_t i) const { return defs_[i]; }

  // The next entry: *kind COIL_RECORDING_*, and for a tick *t and
  // channel_count() labels in values (each the declared label it equals).
  coil_status next(std::int32_t* kind, double* t, double* values, ErrorText& err, const char* fn);

  // The line of the entry last read.
  std::uint64_t line() const { return source_.line_number(); }

 private:
  enum class Content { line, end, failed };
  Content content_line();
  Content check_line(LineSource::Got got);
  template <class... Args>
  void fail(fmt::format_string<Args...> format, Args&&... args) {
    status_ = COIL_ERR_BAD_RECORDING;
    failure_.set(COIL_ERR_BAD_RECORDING, format, std::forward<Args>(args)...);
  }
  coil_status report(ErrorText& err, const char* fn) const;
  bool read_magic();
  bool read_channel(std::uint32_t g);
  bool read_labels(std::uint32_t g, std::uint64_t channel_line);
  bool read_tick(double* t, double* values);
  bool read_end();

  LineSource source_;
  coil_status status_ = COIL_OK;
  ErrorText failure_;
  bool ended_ = false;
  bool has_time_ = false;
  double last_t_ = 0.0;
  std::uint64_t last_tick_line_ = 0;

  std::uint32_t count_ = 0;
  coil_channel_def defs_[kMaxChannels];
  double labels_[kMaxChannels * kMaxLabels];
  const char* label_names_[kMaxChannels * kMaxLabels];
  std::size_t labels_used_ = 0;
  char names_[kMaxChannels * (COIL_MAX_NAME_BYTES + 1)];
  std::size_t names_used_ = 0;
  char label_text_[COIL_MAX_LABEL_NAMES_BYTES];
  std::size_t label_text_used_ = 0;
};

}  // namespace coil::recording
