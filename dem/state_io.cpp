#include "dem/state_io.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/concat.hpp"
#include "core/input_error.hpp"

namespace vac::dem {

StateWriter& StateWriter::record(const std::string& tag) {
  if (open_) out_ << '\n';
  out_ << tag;
  open_ = true;
  return *this;
}

StateWriter& StateWriter::real(double v) {
  char b[40];
  std::snprintf(b, sizeof b, " %a", v);
  out_ << b;
  return *this;
}

StateWriter& StateWriter::count(std::uint64_t v) {
  out_ << ' ' << v;
  return *this;
}

StateWriter& StateWriter::word(const std::string& w) {
  out_ << ' ' << w;
  return *this;
}

void StateWriter::reals(const std::string& tag, const std::vector<double>& values) {
  record(tag).count(values.size());
  for (double v : values) real(v);
}

void StateWriter::vecs(const std::string& tag, const std::vector<Vec2>& values) {
  record(tag).count(values.size());
  for (Vec2 v : values) vec(v);
}

StateReader& StateReader::record(const std::string& tag) {
  std::string l;
  if (!std::getline(in_, l)) fail("ended early, expected '" + tag + "'");
  ++number_;
  line_.clear();
  line_.str(l);
  std::string first;
  line_ >> first;
  if (first != tag) fail("expected '" + tag + "', found '" + first.substr(0, 40) + "'");
  return *this;
}

double StateReader::real() {
  std::string w;
  if (!(line_ >> w)) fail("a value is missing");
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (end != w.c_str() + w.size()) fail(concat("'", w.substr(0, 40), "' is not a number"));
  return v;
}

double StateReader::finite() {
  const double v = real();
  if (!std::isfinite(v)) fail("a state value is " + format_number(v) + ": must be finite");
  return v;
}

std::uint64_t StateReader::count() {
  std::string w;
  if (!(line_ >> w)) fail("a count is missing");
  if (w.empty() || w.find_first_not_of("0123456789") != std::string::npos || w.size() > 19)
    fail(concat("'", w.substr(0, 40), "' is not a count"));
  return std::strtoull(w.c_str(), nullptr, 10);
}

std::string StateReader::word() {
  std::string w;
  if (!(line_ >> w)) fail("a word is missing");
  return w;
}

std::vector<double> StateReader::reals(const std::string& tag) {
  record(tag);
  const std::uint64_t n = count();
  if (n > 1u << 28) fail("a list of " + std::to_string(n) + " values is implausibly long");
  std::vector<double> v(n);
  for (double& x : v) x = real();
  return v;
}

std::vector<Vec2> StateReader::vecs(const std::string& tag) {
  record(tag);
  const std::uint64_t n = count();
  if (n > 1u << 28) fail("a list of " + std::to_string(n) + " vectors is implausibly long");
  std::vector<Vec2> v(n);
  for (Vec2& x : v) x = vec();
  return v;
}

void StateReader::fail(const std::string& what) const {
  throw InputError(source_ + ":" + std::to_string(number_) + ": " + what);
}

}  // namespace vac::dem
