#pragma once
// The restart file's records: one line each, a tag word, then values. Doubles are written in hexadecimal
// floating point, which reads back to the same bits, so a restarted run continues bit-identically.
// A reader names the file and the line of anything unexpected (InputError).
#include <cstdint>
#include <filesystem>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "core/vec3.hpp"

namespace vac::dem {

class StateWriter {
public:
  explicit StateWriter(std::ostream& out) : out_(out) {}
  StateWriter& record(const std::string& tag);  // starts a line
  StateWriter& real(double v);
  StateWriter& vec(Vec2 v) { return real(v.x).real(v.y); }
  StateWriter& vec(Vec3 v) { return real(v.x).real(v.y).real(v.z); }
  StateWriter& count(std::uint64_t v);
  StateWriter& word(const std::string& w);
  void reals(const std::string& tag, const std::vector<double>& values);  // a counted list, one line
  void vecs(const std::string& tag, const std::vector<Vec2>& values);

private:
  std::ostream& out_;
  bool open_ = false;
};

class StateReader {
public:
  StateReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  StateReader& record(const std::string& tag);  // reads the next line, which must start with `tag`
  double real();
  double finite();  // a real that must be finite (a position, a velocity, a force)
  Vec2 vec() {
    const double x = finite();
    return {x, finite()};
  }
  Vec3 vec3() {
    const double x = finite();
    const double y = finite();
    return {x, y, finite()};
  }
  std::uint64_t count();
  std::string word();
  std::vector<double> reals(const std::string& tag);
  std::vector<Vec2> vecs(const std::string& tag);
  [[noreturn]] void fail(const std::string& what) const;

private:
  std::istream& in_;
  std::string source_;
  std::istringstream line_;
  int number_ = 0;
};

}  // namespace vac::dem
