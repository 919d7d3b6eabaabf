#include "verify/scenario.hpp"

#include <algorithm>

namespace vac::verify {

namespace {

const io::TomlReader& tiered(io::TomlReader& reader, Tier tier) {
  if (tier == Tier::long_tier) reader.overlay("long");
  return reader;
}

}  // namespace

Scenario::Scenario(const std::filesystem::path& f, Tier tier) : file(f), reader(f), root(tiered(reader, tier).root()) {
  name = root.string("name");
  title = root.string("title");
  source = root.string("source", "");
}

Scenario::Scenario(std::string_view text, const std::filesystem::path& f, Tier tier)
    : file(f), reader(text, f), root(tiered(reader, tier).root()) {
  name = root.string("name");
  title = root.string("title");
  source = root.string("source", "");
}

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace vac::verify
