#pragma once
// A verification scenario: one TOML file in data/, naming the case, the tabulated values and the
// checks. Errors name the file, the line and the key (io::TomlError). The driver validates every key
// against what the scenario's checks declare (verify/checks.hpp) before any check runs.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/toml_reader.hpp"

namespace vac::verify {

// Which settings a scenario runs with: its defaults, or its [long] settings laid over them.
enum class Tier { standard, long_tier };

class Scenario {
public:
  // Tier::long_tier: the scenario's [long] settings replace its defaults ([long.case] keys those of
  // [case], and so on): the long tier of `verify --long`. Otherwise [long] is only validated.
  explicit Scenario(const std::filesystem::path& file, Tier tier = Tier::standard);
  // The same from text, as if read from `file` (tests, fuzzing).
  Scenario(std::string_view text, const std::filesystem::path& file, Tier tier = Tier::standard);
  Scenario(const Scenario&) = delete;
  Scenario& operator=(const Scenario&) = delete;

  std::filesystem::path file;
  io::TomlReader reader;
  io::TomlTable root;
  std::string name, title, source;

  // A file the scenario names, relative to the scenario's own directory.
  std::filesystem::path relative(const std::string& file_name) const { return file.parent_path() / file_name; }
  io::TomlTable case_table() const { return root.required_table("case"); }
};

// Every *.toml directly in `directory`, sorted by name.
std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& directory);

}  // namespace vac::verify
