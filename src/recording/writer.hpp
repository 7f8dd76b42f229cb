// The recorder an observing instance writes its demonstration through
// (coil_recording_start): one line per call of the host's write callback,
// formatted in a buffer that lives in the recorder, so a tick allocates
// nothing.  After a write fails the recorder writes nothing more.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coil/coil.h"
#include "model/channels.hpp"
#include "recording/format.hpp"
#include "support/error.hpp"

namespace coil::recording {

// One channel of a ChannelSet as the coil_channel_def that declares it
// (pointers into the set).
coil_channel_def channel_def(const ChannelSet& channels, std::uint32_t g);

class Recorder {
 public:
  Recorder(coil_write_fn write, void* user) : write_(write), user_(user) {}

  // Each returns COIL_OK, or COIL_ERR_IO with a sentence in `err` (naming
  // `fn` and what the call still did: `done`) when this write failed, in
  // which case the recorder has stopped.  A stopped recorder writes
  // nothing and returns COIL_OK.
  coil_status header(const ChannelSet& channels, ErrorText& err, const char* fn);
  coil_status tick(double t, const std::uint8_t* held, const ChannelSet& channels, ErrorText& err,
                   const char* fn, const char* done);
  coil_status reset(ErrorText& err, const char* fn, const char* done);
  coil_status end(ErrorText& err, const char* fn);

  bool failed() const { return failed_; }
  // The failure, for coil_recording_stop: "line N: the write callback returned R".
  coil_status report_failure(ErrorText& err, const char* fn) const;

 private:
  coil_status emit(std::size_t size, bool fits, ErrorText& err, const char* fn, const char* done);

  coil_write_fn write_;
  void* user_;
  bool failed_ = false;
  std::int32_t result_ = 0;
  std::uint64_t lines_ = 0;
  char buffer_[kMaxLine + 1];
};

}  // namespace coil::recording
