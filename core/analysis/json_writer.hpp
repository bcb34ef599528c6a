#pragma once
// A tiny streaming JSON writer (no JSON library is available on every machine).
// Numbers are printed with %.17g (round-trip for double); non-finite numbers become null.
// Strings are escaped per RFC 8259 (quote, backslash, control characters as \u00XX).
//   JsonWriter w(os); w.begin_object(); w.key("a").value(1.0); w.end_object();
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace rbc::analysis {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& os, bool pretty = true) : os_(os), pretty_(pretty) {}

  JsonWriter& begin_object() { open('{'); return *this; }
  JsonWriter& end_object() { close('}'); return *this; }
  JsonWriter& begin_array() { open('['); return *this; }
  JsonWriter& end_array() { close(']'); return *this; }

  JsonWriter& key(const std::string& k) {
    separate();
    write_string(k);
    os_ << (pretty_ ? ": " : ":");
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(double v) {
    separate();
    if (!std::isfinite(v)) {
      os_ << "null";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      os_ << buf;
    }
    return *this;
  }
  JsonWriter& value(int v) { separate(); os_ << v; return *this; }
  JsonWriter& value(long v) { separate(); os_ << v; return *this; }
  JsonWriter& value(long long v) { separate(); os_ << v; return *this; }
  JsonWriter& value(unsigned long v) { separate(); os_ << v; return *this; }
  JsonWriter& value(unsigned long long v) { separate(); os_ << v; return *this; }
  JsonWriter& value(unsigned v) { separate(); os_ << v; return *this; }
  JsonWriter& value(bool v) { separate(); os_ << (v ? "true" : "false"); return *this; }
  JsonWriter& value(const std::string& s) { separate(); write_string(s); return *this; }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& null() { separate(); os_ << "null"; return *this; }

  template <class T>
  JsonWriter& field(const std::string& k, const T& v) { key(k); return value(v); }
  JsonWriter& field(const std::string& k, const std::vector<std::string>& v) {
    key(k).begin_array();
    for (const auto& s : v) value(s);
    return end_array();
  }

  static std::string escape(const std::string& s) {
    std::string o;
    for (unsigned char c : s) {
      switch (c) {
        case '"': o += "\\\""; break;
        case '\\': o += "\\\\"; break;
        case '\b': o += "\\b"; break;
        case '\f': o += "\\f"; break;
        case '\n': o += "\\n"; break;
        case '\r': o += "\\r"; break;
        case '\t': o += "\\t"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            o += buf;
          } else {
            o += static_cast<char>(c);  // UTF-8 bytes pass through
          }
      }
    }
    return o;
  }

 private:
  void write_string(const std::string& s) { os_ << '"' << escape(s) << '"'; }
  void newline() {
    if (!pretty_) return;
    os_ << '\n';
    for (std::size_t i = 0; i < first_.size(); ++i) os_ << "  ";
  }
  void separate() {
    if (after_key_) { after_key_ = false; return; }
    if (!first_.empty()) {
      if (!first_.back()) os_ << ',';
      first_.back() = false;
      newline();
    }
  }
  void open(char c) {
    separate();
    os_ << c;
    first_.push_back(true);
  }
  void close(char c) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) newline();
    os_ << c;
  }
  std::ostream& os_;
  bool pretty_;
  bool after_key_ = false;
  std::vector<bool> first_;  // per open container: no element written yet
};

}  // namespace rbc::analysis
