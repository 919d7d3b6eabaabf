#pragma once
// The contact network of a Snapshot as SVG: particles, contact lines with width by F_n, prestress arrows.
#include <filesystem>

#include "dem/snapshot.hpp"

namespace vac::output {

void write_network_svg(const std::filesystem::path& file, const dem::Snapshot& s);

}  // namespace vac::output
