#include "verify/scenario.hpp"

#include <algorithm>

namespace vac::verify {

void Scenario::fail(const toml::node& at, const std::string& path, const std::string& what) const {
  throw ScenarioError(file.string() + ":" + std::to_string(at.source().begin.line) + ": key '" + path + "': " + what);
}

double Scenario::number(const toml::table& t, const std::string& key, const std::string& path) const {
  const toml::node* n = t.get(key);
  if (!n) fail(t, path, "missing (a number is required)");
  if (auto v = n->value<double>()) return *v;
  fail(*n, path, "must be a number");
}

std::string Scenario::string(const toml::table& t, const std::string& key, const std::string& path) const {
  const toml::node* n = t.get(key);
  if (!n) fail(t, path, "missing (a string is required)");
  if (auto v = n->value<std::string>()) return *v;
  fail(*n, path, "must be a string");
}

const toml::table& Scenario::table(const toml::table& parent, const std::string& key, const std::string& path) const {
  const toml::node* n = parent.get(key);
  if (!n) fail(parent, path, "missing (a table is required)");
  if (const toml::table* t = n->as_table()) return *t;
  fail(*n, path, "must be a table");
}

Scenario load_scenario(const std::filesystem::path& file) {
  Scenario s;
  s.file = file;
  try {
    s.document = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                        std::string(e.description()));
  }
  s.name = s.string(s.document, "name", "name");
  s.title = s.string(s.document, "title", "title");
  s.source = s.document.get("source") ? s.string(s.document, "source", "source") : "";
  return s;
}

std::vector<std::filesystem::path> scenario_files(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace vac::verify
