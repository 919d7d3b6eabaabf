#include "io/sphere_csv.hpp"

#include <cmath>
#include <fstream>

#include "core/input_error.hpp"
#include "io/csv_reader.hpp"

namespace vac {

std::vector<Sphere> read_spheres_csv(std::istream& in, const std::string& source) {
  const io::CsvTable table = io::read_csv(in, source);
  if (table.header.fields != std::vector<std::string>{"x", "y", "z", "r"})
    throw InputError(table.where(table.header) + "the header must be x,y,z,r (mm)");
  std::vector<Sphere> spheres;
  for (const io::CsvRow& row : table.rows) {
    if (row.fields.size() != 4)
      throw InputError(table.where(row) + "expected 4 fields x,y,z,r, found " + std::to_string(row.fields.size()));
    double v[4];
    const char* names[4] = {"x", "y", "z", "r"};
    for (std::size_t k = 0; k < 4; ++k) {
      v[k] = io::csv_number(table, row, k, names[k]);
      if (!std::isfinite(v[k]))
        throw InputError(table.where(row) + names[k] + " = " + format_number(v[k]) + ": must be finite");
    }
    if (!(v[3] > 0)) throw InputError(table.where(row) + "r = " + format_number(v[3]) + " mm: must be positive");
    spheres.push_back({{v[0], v[1], v[2]}, v[3]});
  }
  if (spheres.empty()) throw InputError(source + ": no spheres after the header");
  return spheres;
}

std::vector<Sphere> read_spheres_csv(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw MissingFileError(file.string() + ": no such file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open for reading");
  return read_spheres_csv(in, file.string());
}

void write_spheres_csv(std::ostream& out, const std::vector<Sphere>& spheres) {
  out << "x,y,z,r\n";
  for (const Sphere& b : spheres)
    out << format_number(b.centre.x) << ',' << format_number(b.centre.y) << ',' << format_number(b.centre.z) << ','
        << format_number(b.radius) << '\n';
}

}  // namespace vac
