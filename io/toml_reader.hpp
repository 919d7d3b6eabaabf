#pragma once
// Typed, checked access to a parsed TOML file. Every error names the file, the line and the dotted key:
// "scene.toml:12: key 'material.density_kg_m3': must be a number". A TomlTable is a cursor on one table
// that knows its dotted path, so a caller names a key once. A missing required key is reported at the
// line of the table that lacks it. Unknown keys are errors too (only_keys), so a key with the wrong unit
// in its name (radius_m for radius_mm) is caught, not ignored.
#include <toml++/toml.h>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"

namespace vac::io {

class TomlError : public InputError {
public:
  using InputError::InputError;
};

class TomlReader;

// The name a scene given as a Python dict (python/scene_dict.cpp) is read under: its errors name the key
// as the dict is indexed, scene['particles']['radius_mm'], not a line of a file that does not exist.
inline constexpr std::string_view dict_source_name = "<scene dict>";

class TomlTable {
public:
  TomlTable(const TomlReader& reader, const toml::table& table, std::string path);

  const std::string& path() const { return path_; }
  std::string key_path(std::string_view key) const;  // "material" + "density_kg_m3" -> "material.density_kg_m3"
  const toml::table& raw() const { return *table_; }
  const TomlReader& reader() const { return *reader_; }
  bool has(std::string_view key) const { return table_->get(key) != nullptr; }
  const toml::node* node(std::string_view key) const { return table_->get(key); }

  // Errors: at the key's line when it is present, else at this table's line.
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;  // the table itself
  [[noreturn]] void fail_at(const toml::node& at, const std::string& dotted_key, const std::string& what) const;
  void only_keys(std::initializer_list<std::string_view> known) const {
    only_keys(std::vector<std::string_view>(known));
  }
  void only_keys(const std::vector<std::string_view>& known) const;

  std::optional<TomlTable> table(std::string_view key) const;  // absent: nullopt; not a table: error
  TomlTable required_table(std::string_view key) const;
  // An array of tables ([[key]]); absent: empty. Paths "key[0]", "key[1]", ...
  std::vector<TomlTable> tables(std::string_view key) const;

  double number(std::string_view key, double fallback) const;
  double number(std::string_view key) const;  // required
  // Finite and > 0 (or >= 0 with allow_zero).
  double positive(std::string_view key, double fallback) const;
  double positive(std::string_view key) const;
  long long integer(std::string_view key, long long fallback) const;
  long long integer(std::string_view key) const;
  // An integer within [lo, hi]; the message states the range.
  long long integer_in(std::string_view key, long long fallback, long long lo, long long hi) const;
  long long integer_in(std::string_view key, long long lo, long long hi) const;  // required
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  std::string string(std::string_view key) const;  // required
  // A string that must be one of `allowed`.
  std::string choice(std::string_view key, const std::string& fallback,
                     std::initializer_list<const char*> allowed) const;
  std::string choice(std::string_view key, std::initializer_list<const char*> allowed) const;  // required
  // An array of finite numbers; absent: nullopt.
  std::optional<std::vector<double>> numbers(std::string_view key) const;
  std::vector<std::string> strings(std::string_view key) const;  // absent: empty

private:
  const TomlReader* reader_;
  const toml::table* table_;
  std::string path_;
};

class TomlReader {
public:
  explicit TomlReader(const std::filesystem::path& file);
  // Parses `text` as if it were the file `name` (tests, fuzzing).
  TomlReader(std::string_view text, const std::filesystem::path& name);
  TomlReader(const TomlReader&) = delete;
  TomlReader& operator=(const TomlReader&) = delete;

  TomlTable root() const { return TomlTable(*this, root_, ""); }
  // Moves every key of each sub-table of [name] (e.g. [long.case]) into the root's table of the same name
  // ([case]), replacing the key there, then drops [name]: a tier of settings laid over the defaults. The
  // moved keys keep their lines for messages. Call before taking root(). A sub-table that is not a table,
  // or names no table of the root, is an error.
  void overlay(std::string_view name);
  const std::filesystem::path& file() const { return file_; }
  [[noreturn]] void fail(const toml::node& at, const std::string& dotted_key, const std::string& what) const;

private:
  std::filesystem::path file_;
  toml::table root_;
};

}  // namespace vac::io
