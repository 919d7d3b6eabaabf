#pragma once
// A verification scenario: one TOML file in data/, naming the case, what to compute, the tabulated
// values and the checks. Errors name the file, the line and the key (io::TomlError, from the same
// reader the DEM scenes use); a check's own complaints are ScenarioErrors.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/toml_reader.hpp"

namespace vac::verify {

class ScenarioError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

class Scenario {
public:
  explicit Scenario(const std::filesystem::path& file);
  Scenario(const Scenario&) = delete;  // `document` refers into `reader`
  Scenario& operator=(const Scenario&) = delete;

  std::filesystem::path file;
  io::TomlReader reader;
  const toml::table& document;
  std::string name, title, source;

  // Required values; `path` is the key as the user reads it ("case.R_p_mm").
  double number(const toml::table& t, const std::string& key, const std::string& path) const { return reader.number(t, key, path); }
  std::string string(const toml::table& t, const std::string& key, const std::string& path) const { return reader.string(t, key, path); }
  const toml::table& table(const toml::table& parent, const std::string& key, const std::string& path) const {
    return *reader.table(parent, key, path, true);
  }
  [[noreturn]] void fail(const toml::node& at, const std::string& path, const std::string& what) const { reader.fail(at, path, what); }
};

// Every *.toml directly in `directory`, sorted by name.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& directory);

}  // namespace vac::verify
