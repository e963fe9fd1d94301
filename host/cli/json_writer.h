// A minimal JSON object writer for --json output (one object, flat or with nested objects).
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

namespace hs {

class JsonWriter {
 public:
  JsonWriter& key(const std::string& k) {
    comma();
    out_ << '"' << escape(k) << "\":";
    fresh_ = true;
    return *this;
  }
  JsonWriter& value(const std::string& s) { return raw('"' + escape(s) + '"'); }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(bool b) { return raw(b ? "true" : "false"); }
  JsonWriter& value(std::int64_t i) { return raw(std::to_string(i)); }
  JsonWriter& value(int i) { return raw(std::to_string(i)); }
  JsonWriter& value(double d) {
    if (!std::isfinite(d)) return raw("null");
    std::ostringstream s;
    s.precision(10);
    s << d;
    return raw(s.str());
  }
  template <class T>
  JsonWriter& field(const std::string& k, const T& v) { return key(k).value(v); }
  JsonWriter& begin() { comma(); out_ << '{'; fresh_ = true; return *this; }
  JsonWriter& end() { out_ << '}'; fresh_ = false; return *this; }
  // An already serialized JSON value (an array of objects, say).
  JsonWriter& raw_value(const std::string& json) { return raw(json); }
  std::string str() const { return out_.str(); }

 private:
  JsonWriter& raw(const std::string& s) {
    comma();
    out_ << s;
    fresh_ = false;
    return *this;
  }
  void comma() {
    if (!fresh_ && out_.tellp() > 0) out_ << ',';
    fresh_ = false;
  }
  static std::string escape(const std::string& s) {
    std::string r;
    for (char ch : s) {
      if (ch == '"' || ch == '\\') r += '\\', r += ch;
      else if (static_cast<unsigned char>(ch) < 0x20) r += ' ';
      else r += ch;
    }
    return r;
  }
  std::ostringstream out_;
  bool fresh_ = true;
};

}  // namespace hs
