#pragma once
// The contact network of a Snapshot as SVG, in the paper's style (output/network_figure.hpp).
#include <filesystem>
#include <string>

#include "dem/snapshot.hpp"

namespace vac::output {

void write_network_svg(const std::filesystem::path& file, const dem::Snapshot& s, const std::string& title);

}  // namespace vac::output
