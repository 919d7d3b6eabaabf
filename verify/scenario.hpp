#pragma once
// A verification scenario: one TOML file in data/, naming the case, what to compute, the tabulated
// values and the checks. Errors name the file, the line and the key.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <toml++/toml.h>
#include <vector>

namespace vac::verify {

class ScenarioError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct Scenario {
  std::filesystem::path file;
  std::string name, title, source;
  toml::table document;

  // Typed access that throws ScenarioError("<file>:<line>: key 'a.b': ...").
  double number(const toml::table& table, const std::string& key, const std::string& path) const;
  std::string string(const toml::table& table, const std::string& key, const std::string& path) const;
  const toml::table& table(const toml::table& parent, const std::string& key, const std::string& path) const;
  [[noreturn]] void fail(const toml::node& at, const std::string& path, const std::string& what) const;
};

Scenario load_scenario(const std::filesystem::path& file);

// Every *.toml directly in `directory`, sorted by name.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& directory);

}  // namespace vac::verify
