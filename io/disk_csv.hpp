#pragma once
// Disks as CSV with the header "x,y,r" (mm); the row order is the particle index, from 0. The same
// format is written by `vacuumatics packing --csv` and read by `vacuumatics skin`.
#include <filesystem>
#include <istream>
#include <ostream>

#include "core/disk.hpp"

namespace vac {

// Throws InputError naming the source and line: a wrong header, a missing or extra field, a value that
// is not a number, a non-finite coordinate, a radius that is not positive.
Packing read_disks_csv(std::istream& in, const std::string& source_name);
Packing read_disks_csv(const std::filesystem::path& file);

void write_disks_csv(std::ostream& out, const Packing& disks);  // 17 significant digits

}  // namespace vac
