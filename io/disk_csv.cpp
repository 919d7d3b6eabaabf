#include "io/disk_csv.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "io/csv_reader.hpp"

namespace vac {

Packing read_disks_csv(std::istream& in, const std::string& source) {
  const io::CsvTable table = io::read_csv(in, source);
  if (table.header.fields != std::vector<std::string>{"x", "y", "r"})
    throw InputError(table.where(table.header) + "the header must be x,y,r (mm)");
  Packing disks;
  for (const io::CsvRow& row : table.rows) {
    if (row.fields.size() != 3)
      throw InputError(table.where(row) + "expected 3 fields x,y,r, found " + std::to_string(row.fields.size()));
    double v[3];
    const char* names[3] = {"x", "y", "r"};
    for (std::size_t k = 0; k < 3; ++k) {
      v[k] = io::csv_number(table, row, k, names[k]);
      if (!std::isfinite(v[k]))
        throw InputError(table.where(row) + names[k] + " = " + format_number(v[k]) + ": must be finite");
    }
    if (!(v[2] > 0)) throw InputError(table.where(row) + "r = " + format_number(v[2]) + " mm: must be positive");
    disks.push_back({{v[0], v[1]}, v[2]});
  }
  if (disks.empty()) throw InputError(source + ": no disks after the header");
  return disks;
}

Packing read_disks_csv(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw MissingFileError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open for reading");
  return read_disks_csv(in, file.string());
}

void write_disks_csv(std::ostream& out, const Packing& disks) {
  out << "x,y,r\n";
  char buffer[96];
  for (const Disk& d : disks) {
    std::snprintf(buffer, sizeof buffer, "%s,%s,%s\n", format_number(d.centre.x).c_str(),
                  format_number(d.centre.y).c_str(),
                  format_number(d.radius).c_str());  // shortest forms that read back the same
    out << buffer;
  }
}

}  // namespace vac
