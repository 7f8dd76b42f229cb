#include "recording/line_source.hpp"

namespace coil::recording {

void LineSource::open_buffer(const unsigned char* data, std::size_t size) {
  buffer_source_ = true;
  data_ = data;
  have_ = size;
  at_ = 0;
}

void LineSource::open_file(std::FILE* f) {
  file_ = f;
  data_ = chunk_;
}

void LineSource::open_stream(coil_read_fn read, void* user) {
  read_ = read;
  user_ = user;
  data_ = chunk_;
}

void LineSource::close() {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

bool LineSource::fill() {
  if (buffer_source_ || input_done_ || io_) {
    input_done_ = true;
    return false;
  }
  at_ = 0;
  have_ = 0;
  if (file_ != nullptr) {
    have_ = std::fread(chunk_, 1, kChunk, file_);
    if (have_ < kChunk && std::ferror(file_)) io_ = true;
  } else {
    std::uint64_t got = 0;
    stream_result_ = read_(user_, chunk_, kChunk, &got);
    if (stream_result_ != 0 || got > kChunk)
      io_ = true;
    else
      have_ = static_cast<std::size_t>(got);
  }
  if (io_) {
    have_ = 0;
    return false;
  }
  if (have_ == 0) input_done_ = true;
  return have_ != 0;
}

LineSource::Got LineSource::next() {
  size_ = 0;
  bool any = false;
  for (;;) {
    if (at_ == have_ && !fill()) {
      if (io_) return Got::io_error;
      line_[size_] = '\0';
      if (!any) return Got::end;
      ++line_number_;
      return Got::no_newline;
    }
    any = true;
    const unsigned char c = data_[at_++];
    ++consumed_;
    if (c == '\n') break;
    if (size_ == kMaxLine + 1) {
      ++line_number_;
      return Got::too_long;
    }
    line_[size_++] = static_cast<char>(c);
  }
  ++line_number_;
  if (size_ > 0 && line_[size_ - 1] == '\r') --size_;
  if (size_ > kMaxLine) return Got::too_long;
  line_[size_] = '\0';
  return Got::line;
}

}  // namespace coil::recording
