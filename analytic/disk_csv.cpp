#include "analytic/disk_csv.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "analytic/input_error.hpp"

namespace vac {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto a = f.find_first_not_of(" \t\r"), b = f.find_last_not_of(" \t\r");
    fields.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

Packing read_disks_csv(std::istream& in, const std::string& source) {
  Packing disks;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    const auto fields = split(line);
    if (!header) {
      if (fields != std::vector<std::string>{"x", "y", "r"})
        throw InputError(where + "the header must be x,y,r (mm), found '" + line + "'");
      header = true;
      continue;
    }
    if (fields.size() != 3)
      throw InputError(where + "expected 3 fields x,y,r, found " + std::to_string(fields.size()));
    double v[3];
    const char* names[3] = {"x", "y", "r"};
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(fields[k].c_str(), &end);
      if (fields[k].empty() || end != fields[k].c_str() + fields[k].size())
        throw InputError(where + names[k] + " = '" + fields[k] + "' is not a number");
      if (!std::isfinite(v[k])) throw InputError(where + names[k] + " = " + format_number(v[k]) + ": must be finite");
    }
    if (!(v[2] > 0)) throw InputError(where + "r = " + format_number(v[2]) + " mm: must be positive");
    disks.push_back({{v[0], v[1]}, v[2]});
  }
  if (!header) throw InputError(source + ": empty file, expected the header x,y,r");
  if (disks.empty()) throw InputError(source + ": no disks after the header");
  return disks;
}

Packing read_disks_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open for reading");
  return read_disks_csv(in, file.string());
}

void write_disks_csv(std::ostream& out, const Packing& disks) {
  out << "x,y,r\n";
  char buffer[96];
  for (const Disk& d : disks) {
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g\n", d.centre.x, d.centre.y, d.radius);
    out << buffer;
  }
}

}  // namespace vac
