// Fuzz target: the figure writers over numbers of any value. The input's bytes are read as doubles
// (every bit pattern: NaN, infinities, subnormals, +-1.8e308 and a range of one ulp all come up), which
// become tick ranges, a chart's series and a contact network's forces. Every call must return, with
// no exception at all: a figure is drawn from any finite or non-finite data.
#include <cstdint>
#include <cstring>
#include <sstream>
#include <vector>

#include "io/svg_plot.hpp"
#include "output/network_figure.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<double> v(size / 8);
  if (!v.empty()) std::memcpy(v.data(), data, 8 * v.size());
  auto at = [&](std::size_t k) { return v.empty() ? 0.0 : v[k % v.size()]; };
  const int count = size > 0 ? static_cast<int>(data[0] % 12) : 5;
  vac::io::nice_ticks(at(0), at(1), count);
  vac::io::log_ticks(at(0), at(1));
  vac::io::tick_label(at(0), at(1));
  // A chart of every number as a point, linear and log.
  std::vector<double> x, y;
  for (std::size_t k = 0; k + 1 < v.size() && k < 64; k += 2) x.push_back(v[k]), y.push_back(v[k + 1]);
  for (bool log : {false, true}) {
    vac::io::PlotFigure f("fuzz", "fuzz", "x (mm)", "y (N/mm)", log, log, {vac::io::PlotSeries("s", x, y)});
    std::ostringstream out;
    vac::io::render_svg_plot(f, out);
  }
  // A triangle of unit disks whose three contacts carry the numbers as forces (the colour scale's
  // range), with loads and prestress arrows of the same sizes.
  vac::output::NetworkFigure n;
  n.title = "fuzz";
  n.particles = {{{0, 0}, 1}, {{2, 0}, 1}, {{1, 1.7320508075688772}, 1}};
  n.contacts = {{0, 1, at(2), false}, {1, 2, at(3), false}, {0, 2, at(4), at(5) < 0}};
  n.direct = {{{0, 0}, {at(6), at(7)}}};
  n.loads = {{{1, 1}, {at(8), at(9)}}};
  n.membrane = {{0, -1}, {2, -1}, {1, 2.8}};
  n.membrane_tension = {at(10), at(11), at(12)};
  std::ostringstream out;
  vac::output::render_network_svg(n, out);
  return 0;
}
