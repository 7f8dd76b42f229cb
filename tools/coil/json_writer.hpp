// A small JSON writer: objects, arrays, strings (escaped), numbers (the
// shortest text that reads back as the same double; NaN and infinities as
// null, which JSON has no other word for).  Commas are its business.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace coil_tool {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // The key of the next value inside an object.
  JsonWriter& key(const std::string& k);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s);
  JsonWriter& value(double d);
  JsonWriter& value(std::int64_t i);
  JsonWriter& value(std::uint64_t u);
  JsonWriter& value(std::uint32_t u) { return value(static_cast<std::uint64_t>(u)); }
  JsonWriter& value(std::int32_t i) { return value(static_cast<std::int64_t>(i)); }
  JsonWriter& boolean(bool b);
  JsonWriter& null();
  // key(k) then value(v).
  template <typename T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }

  const std::string& text() const { return out_; }

  // s as a JSON string literal, quotes included.
  static std::string quote(const std::string& s);

 private:
  void before_value();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace coil_tool
