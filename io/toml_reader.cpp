#include "io/toml_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace vac::io {
namespace {

std::string list_of(std::initializer_list<const char*> names) {
  std::string list;
  for (const char* a : names) list += (list.empty() ? "" : ", ") + std::string(a);
  return list;
}

}  // namespace

TomlReader::TomlReader(const std::filesystem::path& file) : file_(file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) throw MissingFileError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw TomlError(file.string() + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  try {
    root_ = toml::parse(s, file.string());
  } catch (const toml::parse_error& e) {
    throw TomlError(file.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
}

TomlReader::TomlReader(std::string_view text, const std::filesystem::path& name) : file_(name) {
  try {
    root_ = toml::parse(text, name.string());
  } catch (const toml::parse_error& e) {
    throw TomlError(name.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
}

void TomlReader::overlay(std::string_view name) {
  toml::table* over = root_[name].as_table();
  if (!over) {
    if (const toml::node* n = root_.get(name))
      fail(*n, std::string(name), "must be a table of tables ([" + std::string(name) + ".case], ...)");
    return;
  }
  for (auto& [key, sub] : *over) {
    const std::string dotted = std::string(name) + "." + std::string(key.str());
    toml::table* from = sub.as_table();
    if (!from) fail(sub, dotted, "must be a table: its keys replace those of [" + std::string(key.str()) + "]");
    toml::table* to = root_[key.str()].as_table();
    if (!to) fail(sub, dotted, "there is no [" + std::string(key.str()) + "] for it to replace keys of");
    for (auto& [k, v] : *from) v.visit([&, &k = k](auto& typed) { to->insert_or_assign(k, std::move(typed)); });
  }
  root_.erase(name);
}

namespace {

// "models[1].pressure_MPa" as Python indexes it: "['models'][1]['pressure_MPa']".
std::string python_path(const std::string& dotted_key) {
  std::string out, part;
  auto flush = [&] {
    if (!part.empty()) out += "['" + part + "']";
    part.clear();
  };
  for (char c : dotted_key) {
    if (c == '.') {
      flush();
    } else if (c == '[') {
      flush();
      out += '[';
    } else if (c == ']') {
      out += part + ']';
      part.clear();
    } else {
      part += c;
    }
  }
  flush();
  return out;
}

}  // namespace

void TomlReader::fail(const toml::node& at, const std::string& dotted_key, const std::string& what) const {
  // A scene given as a Python dict has no file and no lines: name the key as the dict is indexed.
  if (file_.filename() == dict_source_name) throw TomlError("scene" + python_path(dotted_key) + ": " + what);
  const auto line = at.source().begin.line;
  throw TomlError(file_.string() + ":" + std::to_string(line > 0 ? line : 1) + ": key '" + dotted_key + "': " + what);
}

TomlTable::TomlTable(const TomlReader& reader, const toml::table& table, std::string path)
    : reader_(&reader), table_(&table), path_(std::move(path)) {}

std::string TomlTable::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlTable::fail(std::string_view key, const std::string& what) const {
  const toml::node* n = table_->get(key);
  reader_->fail(n ? *n : static_cast<const toml::node&>(*table_), key_path(key), what);
}

void TomlTable::fail_here(const std::string& what) const {
  reader_->fail(*table_, path_.empty() ? "(top level)" : path_, what);
}

void TomlTable::fail_at(const toml::node& at, const std::string& dotted_key, const std::string& what) const {
  reader_->fail(at, dotted_key, what);
}

void TomlTable::only_keys(const std::vector<std::string_view>& known) const {
  for (const auto& [k, node] : *table_) {
    bool ok = false;
    std::string list;
    for (std::string_view name : known) {
      ok = ok || k.str() == name;
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    if (!ok) reader_->fail(node, key_path(k.str()), "unknown key (known here: " + list + ")");
  }
}

std::optional<TomlTable> TomlTable::table(std::string_view key) const {
  const toml::node* n = table_->get(key);
  if (!n) return std::nullopt;
  if (const toml::table* t = n->as_table()) return TomlTable(*reader_, *t, key_path(key));
  fail(key, "must be a table");
}

TomlTable TomlTable::required_table(std::string_view key) const {
  if (auto t = table(key)) return *t;
  fail(key, "missing (a table is required)");
}

std::vector<TomlTable> TomlTable::tables(std::string_view key) const {
  std::vector<TomlTable> out;
  const toml::node* n = table_->get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of tables ([[" + std::string(key) + "]])");
  std::size_t index = 0;
  for (const toml::node& e : *a) {
    const std::string path = key_path(key) + "[" + std::to_string(index++) + "]";
    const toml::table* t = e.as_table();
    if (!t) reader_->fail(e, path, "must be a table");
    out.emplace_back(*reader_, *t, path);
  }
  return out;
}

double TomlTable::number(std::string_view key, double fallback) const {
  const toml::node* n = table_->get(key);
  if (!n) return fallback;
  if (auto v = n->value<double>()) return *v;
  fail(key, "must be a number");
}

double TomlTable::number(std::string_view key) const {
  if (!has(key)) fail(key, "missing (a number is required)");
  return number(key, 0.0);
}

double TomlTable::positive(std::string_view key, double fallback) const {
  const double v = number(key, fallback);
  if (!(v > 0) || !std::isfinite(v)) fail(key, "must be positive and finite, got " + format_number(v));
  return v;
}

double TomlTable::positive(std::string_view key) const {
  if (!has(key)) fail(key, "missing (a positive number is required)");
  return positive(key, 0.0);
}

long long TomlTable::integer(std::string_view key, long long fallback) const {
  const toml::node* n = table_->get(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<long long>()) return *v;
  fail(key, "must be an integer");
}

long long TomlTable::integer(std::string_view key) const {
  if (!has(key)) fail(key, "missing (an integer is required)");
  return integer(key, 0);
}

long long TomlTable::integer_in(std::string_view key, long long fallback, long long lo, long long hi) const {
  const long long v = integer(key, fallback);
  if (v < lo || v > hi)
    fail(key, std::to_string(v) + " is out of range: it must lie in [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
  return v;
}

long long TomlTable::integer_in(std::string_view key, long long lo, long long hi) const {
  if (!has(key))
    fail(key, "missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] is required)");
  return integer_in(key, 0, lo, hi);
}

bool TomlTable::boolean(std::string_view key, bool fallback) const {
  const toml::node* n = table_->get(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<bool>()) return *v;
  fail(key, "must be true or false");
}

std::string TomlTable::string(std::string_view key, const std::string& fallback) const {
  const toml::node* n = table_->get(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<std::string>()) return *v;
  fail(key, "must be a string");
}

std::string TomlTable::string(std::string_view key) const {
  if (!has(key)) fail(key, "missing (a string is required)");
  return string(key, "");
}

std::string TomlTable::choice(std::string_view key, const std::string& fallback,
                              std::initializer_list<const char*> allowed) const {
  const std::string v = string(key, fallback);
  for (const char* a : allowed)
    if (v == a) return v;
  fail(key, "'" + v + "' is not one of " + list_of(allowed));
}

std::string TomlTable::choice(std::string_view key, std::initializer_list<const char*> allowed) const {
  if (!has(key)) fail(key, "missing (one of " + list_of(allowed) + " is required)");
  return choice(key, "", allowed);
}

std::optional<std::vector<double>> TomlTable::numbers(std::string_view key) const {
  const toml::node* n = table_->get(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of numbers");
  std::vector<double> v;
  for (const toml::node& e : *a) {
    const auto x = e.value<double>();
    if (!x || !std::isfinite(*x)) reader_->fail(e, key_path(key), "must hold finite numbers");
    v.push_back(*x);
  }
  return v;
}

std::vector<std::string> TomlTable::strings(std::string_view key) const {
  std::vector<std::string> v;
  const toml::node* n = table_->get(key);
  if (!n) return v;
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of strings");
  for (const toml::node& e : *a) {
    const auto x = e.value_exact<std::string>();
    if (!x) reader_->fail(e, key_path(key), "must hold strings");
    v.push_back(*x);
  }
  return v;
}

}  // namespace vac::io
