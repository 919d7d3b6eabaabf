#include "output/network_svg.hpp"

#include "output/network_figure.hpp"

namespace vac::output {

void write_network_svg(const std::filesystem::path& file, const dem::Snapshot& s, const std::string& title) {
  write_network_svg(file, network_of(s, title));
}

}  // namespace vac::output
