#pragma once
// A scene spec written out canonically: one "key = value" line per setting, doubles in hexadecimal so
// every bit counts. Two specs that describe the same run write the same text, which is what the restart
// fingerprint and the verify run cache compare.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace vac::dem {

class SpecWriter {
public:
  void section(const std::string& name) { text_ += "[" + name + "]\n"; }
  void value(const std::string& key, double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%a", v);
    line(key, b);
  }
  void value(const std::string& key, std::uint64_t v) { line(key, std::to_string(v)); }
  void value(const std::string& key, int v) { line(key, std::to_string(v)); }
  void value(const std::string& key, bool v) { line(key, v ? "true" : "false"); }
  void value(const std::string& key, const std::string& v) { line(key, "\"" + v + "\""); }
  void value(const std::string& key, const char* v) { value(key, std::string(v)); }
  void indices(const std::string& key, const std::vector<std::size_t>& v) {
    std::string s;
    for (std::size_t i : v) s += std::to_string(i) + " ";
    line(key, s);
  }
  const std::string& text() const { return text_; }

private:
  void line(const std::string& key, const std::string& v) { text_ += key + " = " + v + "\n"; }
  std::string text_;
};

// FNV-1a, 64 bit, as 16 hex digits: a fingerprint, not a cryptographic hash.
inline std::string fingerprint_of(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

}  // namespace vac::dem
