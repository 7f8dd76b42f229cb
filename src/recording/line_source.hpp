// A recording's bytes, one line at a time, from a buffer, a file or a read
// callback, in bounded memory: a chunk of input and one line, both fixed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "coil/coil.h"
#include "recording/format.hpp"

namespace coil::recording {

class LineSource {
 public:
  static constexpr std::size_t kChunk = 4096;
  enum class Got { line, end, too_long, no_newline, io_error };

  void open_buffer(const unsigned char* data, std::size_t size);
  void open_file(std::FILE* f);
  void open_stream(coil_read_fn read, void* user);
  // Closes the file, if any.
  void close();

  // The next line, without its "\n" or "\r\n", in line()/size().
  Got next();
  const char* line() const { return line_; }
  std::size_t size() const { return size_; }
  std::uint64_t line_number() const { return line_number_; }
  std::uint64_t bytes_read() const { return consumed_; }
  // The callback's last non-zero result, for a sentence.
  std::int32_t stream_result() const { return stream_result_; }

 private:
  // Refills the chunk; false at the end of input or on an error (io_).
  bool fill();

  const unsigned char* data_ = nullptr;  // the chunk being read
  std::size_t have_ = 0;                 // its bytes
  std::size_t at_ = 0;                   // the next unread one
  bool buffer_source_ = false;
  bool input_done_ = false;
  bool io_ = false;
  std::FILE* file_ = nullptr;
  coil_read_fn read_ = nullptr;
  void* user_ = nullptr;
  std::int32_t stream_result_ = 0;
  std::uint64_t consumed_ = 0;
  std::uint64_t line_number_ = 0;
  std::size_t size_ = 0;
  unsigned char chunk_[kChunk];
  char line_[kMaxLine + 2];  // the line, a '\r' before its '\n', a NUL
};

}  // namespace coil::recording
