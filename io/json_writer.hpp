#pragma once
// A minimal streaming JSON writer. Numbers are written with 17 significant digits (%.17g), which
// round-trips every double; nlohmann_json's shortest form is also exact, but users asked for a fixed,
// predictable digit count. Non-finite numbers have no JSON form and are written as null.
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace vac::io {

class JsonWriter {
public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object() {
    value_prefix();
    out_ << '{';
    stack_.push_back(true);
    return *this;
  }
  JsonWriter& end_object() {
    close('}');
    return *this;
  }
  JsonWriter& begin_array() {
    value_prefix();
    out_ << '[';
    stack_.push_back(true);
    return *this;
  }
  JsonWriter& end_array() {
    close(']');
    return *this;
  }

  JsonWriter& key(std::string_view name) {
    separator();
    write_string(name);
    out_ << ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(double v) {
    value_prefix();
    if (!std::isfinite(v)) {
      out_ << "null";
      return *this;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    out_ << buffer;
    return *this;
  }
  JsonWriter& value(long long v) {
    value_prefix();
    out_ << v;
    return *this;
  }
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(std::size_t v) {
    value_prefix();
    out_ << v;
    return *this;
  }
  JsonWriter& value(bool v) {
    value_prefix();
    out_ << (v ? "true" : "false");
    return *this;
  }
  JsonWriter& value(std::string_view v) {
    value_prefix();
    write_string(v);
    return *this;
  }
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  template <class T>
  JsonWriter& field(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

private:
  void separator() {
    if (stack_.empty()) return;
    if (!stack_.back()) out_ << ',';
    stack_.back() = false;
  }
  void value_prefix() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    separator();
  }
  void close(char c) {
    out_ << c;
    stack_.pop_back();
  }
  void write_string(std::string_view s) {
    out_ << '"';
    for (char c : s) {
      switch (c) {
        case '"':
          out_ << "\\\"";
          break;
        case '\\':
          out_ << "\\\\";
          break;
        case '\n':
          out_ << "\\n";
          break;
        case '\t':
          out_ << "\\t";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out_ << buffer;
          } else {
            out_ << c;
          }
      }
    }
    out_ << '"';
  }

  std::ostream& out_;
  std::vector<bool> stack_;  // per open container: true while it has no element yet
  bool after_key_ = false;
};

}  // namespace vac::io
