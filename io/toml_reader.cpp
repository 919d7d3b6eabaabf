#include "io/toml_reader.hpp"

namespace vac::io {

TomlReader::TomlReader(const std::filesystem::path& file) : file_(file) {
  if (!std::filesystem::is_regular_file(file)) throw TomlError(file.string() + ": no such file");
  try {
    root_ = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw TomlError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
}

void TomlReader::fail(const toml::node& at, const std::string& key, const std::string& what) const {
  throw TomlError(file_.string() + ":" + std::to_string(at.source().begin.line) + ": key '" + key + "': " + what);
}

const toml::table* TomlReader::table(const toml::table& parent, const std::string& key, const std::string& path,
                                     bool required) const {
  const toml::node* n = parent.get(key);
  if (!n) {
    if (required) fail(parent, path, "missing (a table is required)");
    return nullptr;
  }
  if (const toml::table* t = n->as_table()) return t;
  fail(*n, path, "must be a table");
}

double TomlReader::number(const toml::table& t, const std::string& key, const std::string& path, double fallback) const {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (auto v = n->value<double>()) return *v;
  fail(*n, path, "must be a number");
}

double TomlReader::number(const toml::table& t, const std::string& key, const std::string& path) const {
  if (!t.get(key)) fail(t, path, "missing (a number is required)");
  return number(t, key, path, 0.0);
}

long long TomlReader::integer(const toml::table& t, const std::string& key, const std::string& path, long long fallback) const {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<long long>()) return *v;
  fail(*n, path, "must be an integer");
}

bool TomlReader::boolean(const toml::table& t, const std::string& key, const std::string& path, bool fallback) const {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<bool>()) return *v;
  fail(*n, path, "must be true or false");
}

std::string TomlReader::string(const toml::table& t, const std::string& key, const std::string& path,
                               const std::string& fallback) const {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<std::string>()) return *v;
  fail(*n, path, "must be a string");
}

std::string TomlReader::string(const toml::table& t, const std::string& key, const std::string& path) const {
  if (!t.get(key)) fail(t, path, "missing (a string is required)");
  return string(t, key, path, "");
}

std::string TomlReader::choice(const toml::table& t, const std::string& key, const std::string& path,
                               const std::string& fallback, std::initializer_list<const char*> allowed) const {
  const std::string v = string(t, key, path, fallback);
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return v;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  fail(*t.get(key), path, "'" + v + "' is not one of " + list);
}

void TomlReader::only_keys(const toml::table& t, const std::string& path, std::initializer_list<const char*> known) const {
  for (const auto& [k, node] : t) {
    bool ok = false;
    std::string list;
    for (const char* name : known) {
      ok = ok || k.str() == name;
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (!ok) fail(node, (path.empty() ? "" : path + ".") + std::string(k.str()), "unknown key (known here: " + list + ")");
  }
}

}  // namespace vac::io
