#pragma once
// Spheres as CSV with the header "x,y,z,r" (mm); the row order is the particle index, from 0. The 3D
// counterpart of io/disk_csv.hpp: a 3D scene's particles.source = "csv" reads it, and
// `vacuumatics simulate` writes its frames' particles so.
#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace vac {

std::vector<Sphere> read_spheres_csv(std::istream& in, const std::string& source_name);
std::vector<Sphere> read_spheres_csv(const std::filesystem::path& file);
void write_spheres_csv(std::ostream& out, const std::vector<Sphere>& spheres);  // shortest round-trip forms

}  // namespace vac
