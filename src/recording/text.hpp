// The lexical layer of the recording format: numbers that round-trip
// exactly and quoted strings, written with fmt and read with
// std::from_chars, neither of which depends on the C locale.
#pragma once

#include <cstddef>

namespace coil::recording {

// A whole field as a double (from_chars' general form, which no locale
// changes); false when it is no number, out of range or not finite.
bool parse_number(const char* text, std::size_t size, double* out);

// Appends to a line buffer of fixed capacity; once anything does not fit,
// the line is marked overflowed and nothing more is appended.
class LineBuilder {
 public:
  LineBuilder(char* buffer, std::size_t capacity) : at_(buffer), capacity_(capacity) {}
  void text(const char* s);
  void text(const char* s, std::size_t n);
  void space() { text(" ", 1); }
  // The shortest decimal form that reads back as the same double
  // ("-0", "1e-300", "1.7976931348623157e+308").
  void number(double v);
  void integer(unsigned long long v);
  // A string in double quotes: '"' and '\' escaped with a backslash, bytes
  // below 0x20 and 0x7F as \xHH, every other byte (UTF-8) as it is.
  void quoted(const char* s);
  // Ends the line with '\n'; false if it did not fit.
  bool finish();
  std::size_t size() const { return size_; }
  bool overflowed() const { return overflowed_; }

 private:
  char* at_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool overflowed_ = false;
};

// Reads the fields of one line (without its newline), separated by runs of
// spaces or tabs.
class FieldCursor {
 public:
  FieldCursor(const char* line, std::size_t size) : at_(line), end_(line + size) {}
  // True when only spaces and tabs are left.
  bool at_end();
  // The next unquoted field (up to a space, a tab or the end).
  bool word(const char** out, std::size_t* size);
  // True if the next field is exactly `w` (it is then consumed).
  bool word_is(const char* w);
  // The next field as a double (from_chars' general form); false when it
  // is no number, out of range, not finite, or the line has ended.
  bool number(double* out);
  // The next field as an unsigned integer of at most `most`.
  bool integer(unsigned long long most, unsigned long long* out);
  // The next field as a quoted string, unescaped into out (capacity cap,
  // NUL-terminated).  Returns false with `why` set when it is not one.
  bool quoted(char* out, std::size_t cap, std::size_t* size, const char** why);
  // True if the next field begins with a double quote.
  bool next_is_quoted();

 private:
  void skip_blanks();
  const char* at_;
  const char* end_;
};

}  // namespace coil::recording
