#include "recording/text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>

namespace coil::recording {

void LineBuilder::text(const char* s, std::size_t n) {
  if (overflowed_ || n > capacity_ - size_) {
    overflowed_ = true;
    return;
  }
  std::memcpy(at_ + size_, s, n);
  size_ += n;
}

void LineBuilder::text(const char* s) { text(s, std::strlen(s)); }

void LineBuilder::number(double v) {
  char buf[40];
  const auto r = fmt::format_to_n(buf, sizeof buf, "{}", v);
  text(buf, r.size < sizeof buf ? r.size : sizeof buf);
}

void LineBuilder::integer(unsigned long long v) {
  char buf[24];
  const auto r = fmt::format_to_n(buf, sizeof buf, "{}", v);
  text(buf, r.size);
}

void LineBuilder::quoted(const char* s) {
  static const char hex[] = "0123456789ABCDEF";
  text("\"", 1);
  for (const unsigned char* p = reinterpret_cast<const unsigned char*>(s); *p; ++p) {
    const unsigned c = *p;
    if (c == '"' || c == '\\') {
      const char e[2] = {'\\', static_cast<char>(c)};
      text(e, 2);
    } else if (c < 0x20 || c == 0x7F) {
      const char e[4] = {'\\', 'x', hex[c >> 4], hex[c & 15]};
      text(e, 4);
    } else {
      const char b = static_cast<char>(c);
      text(&b, 1);
    }
  }
  text("\"", 1);
}

bool LineBuilder::finish() {
  text("\n", 1);
  return !overflowed_;
}

void FieldCursor::skip_blanks() {
  while (at_ < end_ && (*at_ == ' ' || *at_ == '\t')) ++at_;
}

bool FieldCursor::at_end() {
  skip_blanks();
  return at_ == end_;
}

bool FieldCursor::word(const char** out, std::size_t* size) {
  skip_blanks();
  const char* start = at_;
  while (at_ < end_ && *at_ != ' ' && *at_ != '\t') ++at_;
  *out = start;
  *size = static_cast<std::size_t>(at_ - start);
  return at_ != start;
}

bool FieldCursor::word_is(const char* w) {
  skip_blanks();
  const std::size_t n = std::strlen(w);
  const std::size_t left = static_cast<std::size_t>(end_ - at_);
  if (left < n || std::memcmp(at_, w, n) != 0) return false;
  if (left > n && at_[n] != ' ' && at_[n] != '\t') return false;
  at_ += n;
  return true;
}

bool parse_number(const char* w, std::size_t n, double* out) {
  double v = 0.0;
  const auto r = std::from_chars(w, w + n, v, std::chars_format::general);
  if (n == 0 || r.ec != std::errc() || r.ptr != w + n || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool FieldCursor::number(double* out) {
  const char* w = nullptr;
  std::size_t n = 0;
  return word(&w, &n) && parse_number(w, n, out);
}

bool FieldCursor::integer(unsigned long long most, unsigned long long* out) {
  const char* w = nullptr;
  std::size_t n = 0;
  if (!word(&w, &n)) return false;
  unsigned long long v = 0;
  const auto r = std::from_chars(w, w + n, v, 10);
  if (r.ec != std::errc() || r.ptr != w + n || v > most) return false;
  *out = v;
  return true;
}

bool FieldCursor::next_is_quoted() {
  skip_blanks();
  return at_ < end_ && *at_ == '"';
}

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}
}  // namespace

bool FieldCursor::quoted(char* out, std::size_t cap, std::size_t* size, const char** why) {
  skip_blanks();
  if (at_ == end_ || *at_ != '"') {
    *why = "a quoted name is missing";
    return false;
  }
  ++at_;
  std::size_t n = 0;
  for (;;) {
    if (at_ == end_) {
      *why = "a quoted name has no closing quote";
      return false;
    }
    char c = *at_++;
    if (c == '"') break;
    if (c == '\\') {
      if (at_ == end_) {
        *why = "a quoted name ends in a backslash";
        return false;
      }
      const char e = *at_++;
      if (e == '"' || e == '\\') {
        c = e;
      } else if (e == 'x' && end_ - at_ >= 2 && hex_digit(at_[0]) >= 0 && hex_digit(at_[1]) >= 0) {
        c = static_cast<char>(hex_digit(at_[0]) * 16 + hex_digit(at_[1]));
        at_ += 2;
        if (c == '\0') {
          *why = "a quoted name holds \\x00 (names have no NUL)";
          return false;
        }
      } else {
        *why = "a quoted name holds an escape other than \\\", \\\\ or \\xHH";
        return false;
      }
    }
    if (n + 1 >= cap) {
      *why = "a quoted name is longer than COIL_MAX_NAME_BYTES (255) bytes";
      return false;
    }
    out[n++] = c;
  }
  if (at_ < end_ && *at_ != ' ' && *at_ != '\t') {
    *why = "a quoted name is followed by more than a space";
    return false;
  }
  out[n] = '\0';
  *size = n;
  return true;
}

}  // namespace coil::recording
