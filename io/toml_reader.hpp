#pragma once
// Typed, checked access to a parsed TOML file. Every error names the file, the line and the key:
// "scene.toml:12: key 'material.density_kg_m3': must be a number". Unknown keys are errors too, so a
// key with the wrong unit in its name (radius_m for radius_mm) is caught, not ignored.
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <toml++/toml.h>
#include <vector>

namespace vac::io {

class TomlError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class TomlReader {
public:
  explicit TomlReader(const std::filesystem::path& file);

  const toml::table& root() const { return root_; }
  const std::filesystem::path& file() const { return file_; }

  [[noreturn]] void fail(const toml::node& at, const std::string& key, const std::string& what) const;

  // `path` is the key as the user reads it ("material.density_kg_m3"), used in messages.
  const toml::table* table(const toml::table& parent, const std::string& key, const std::string& path, bool required) const;
  double number(const toml::table& t, const std::string& key, const std::string& path, double fallback) const;
  double number(const toml::table& t, const std::string& key, const std::string& path) const;  // required
  long long integer(const toml::table& t, const std::string& key, const std::string& path, long long fallback) const;
  bool boolean(const toml::table& t, const std::string& key, const std::string& path, bool fallback) const;
  std::string string(const toml::table& t, const std::string& key, const std::string& path, const std::string& fallback) const;
  std::string string(const toml::table& t, const std::string& key, const std::string& path) const;  // required
  // A string that must be one of `allowed`.
  std::string choice(const toml::table& t, const std::string& key, const std::string& path, const std::string& fallback,
                     std::initializer_list<const char*> allowed) const;
  // Refuses any key of `t` not in `known`.
  void only_keys(const toml::table& t, const std::string& path, std::initializer_list<const char*> known) const;

private:
  std::filesystem::path file_;
  toml::table root_;
};

}  // namespace vac::io
