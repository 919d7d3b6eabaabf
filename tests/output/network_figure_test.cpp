// The network figure says what the numbers say: forces equal to round-off are one colour with a legend
// that says so, a spread of forces gets distinct labels at its ends, holds are drawn as what they hold,
// and a figure of non-finite data renders with what could not be drawn counted.
#include "output/network_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>

namespace vac::output {
namespace {

NetworkFigure triangle(double f01, double f12, double f02) {
  NetworkFigure f;
  f.title = "triangle";
  f.particles = {{{0, 0}, 50}, {{100, 0}, 50}, {{50, 86.60254037844386}, 50}};
  f.contacts = {{0, 1, f01, false}, {1, 2, f12, false}, {0, 2, f02, false}};
  return f;
}

std::string svg_of(const NetworkFigure& f) {
  std::ostringstream out;
  render_network_svg(f, out);
  return out.str();
}

// Every text between `before` and the next `after` (no std::regex: GCC 12 warns inside <regex> at -O1).
std::vector<std::string> between(const std::string& svg, const std::string& before, const std::string& after) {
  std::vector<std::string> found;
  for (std::size_t at = svg.find(before); at != std::string::npos; at = svg.find(before, at + 1)) {
    const std::size_t start = at + before.size(), end = svg.find(after, start);
    if (end != std::string::npos) found.push_back(svg.substr(start, end - start));
  }
  return found;
}

// The stroke colours of the contact lines (lines with stroke-linecap round).
std::set<std::string> contact_colours(const std::string& svg) {
  std::set<std::string> colours;
  for (const std::string& line : between(svg, "<line ", "/>")) {
    if (line.find("stroke-linecap=\"round\"") == std::string::npos) continue;
    const std::size_t at = line.find("stroke=\"#");
    if (at != std::string::npos) colours.insert(line.substr(at + 8, 7));
  }
  return colours;
}

// The colour bar's labels (text anchored at the middle, under the bar).
std::vector<std::string> bar_labels(const std::string& svg) {
  return between(svg, "text-anchor=\"middle\">", "</text>");
}

TEST(NetworkFigure, ForcesEqualToRoundOffAreOneColourAndTheLegendSaysSo) {
  const double f = 20 / std::sqrt(3.0);
  const std::string svg = svg_of(triangle(f, std::nextafter(f, 100.0), f * (1 + 2e-12)));
  EXPECT_EQ(contact_colours(svg).size(), 1u);
  EXPECT_NE(svg.find("all 3 contacts: 11.547 N/mm (equal to within 0.1 %: one colour)"), std::string::npos);
  EXPECT_TRUE(bar_labels(svg).empty()) << "no colour-bar ticks for a single value";
  // Just beyond the stated width, the scale is a scale again.
  const std::string spread = svg_of(triangle(f, f * (1 + 2 * uniform_force_width), f));
  EXPECT_EQ(contact_colours(spread).size(), 2u);
}

TEST(NetworkFigure, AColourBarsLabelsAreDistinctAndItsEndsReadTheExtremes) {
  for (const auto& [lo, hi] :
       {std::pair{5.2, 32.5}, std::pair{11.5, 11.54}, std::pair{1e-3, 1e6}, std::pair{100.0, 100.2}}) {
    const std::string svg = svg_of(triangle(lo, 0.5 * (lo + hi), hi));
    const std::vector<std::string> labels = bar_labels(svg);
    ASSERT_GE(labels.size(), 2u) << lo << " " << hi;
    EXPECT_EQ(std::set<std::string>(labels.begin(), labels.end()).size(), labels.size())
        << lo << " " << hi << ": " << svg;
    EXPECT_NEAR(std::stod(labels[0]), lo, 0.05 * (hi - lo)) << "the first label is the smallest force";
    EXPECT_NEAR(std::stod(labels[1]), hi, 0.05 * (hi - lo)) << "the second the largest";
    EXPECT_EQ(contact_colours(svg).size(), 3u);
  }
}

TEST(NetworkFigure, HoldsAreDrawnAsWhatTheyHoldAndBeadsAsBeads) {
  NetworkFigure f = triangle(10, 11, 12);
  f.particles.push_back({{-100, 0}, 5});  // a bead, held in rotation only
  f.bead_first = 3, f.bead_count = 1;
  f.held = {3, 1, 4, 4};  // support (x and y), x only (roller), rotation only, the bead
  const std::string svg = svg_of(f);
  EXPECT_NE(svg.find("support (x and y held)"), std::string::npos);
  EXPECT_NE(svg.find("roller (x held, y free)"), std::string::npos);
  EXPECT_NE(svg.find("rotation held (square)"), std::string::npos);
  EXPECT_NE(svg.find("membrane bead"), std::string::npos);
  EXPECT_EQ(svg.find("roller (y held"), std::string::npos);
  // One ground triangle (the support), one guide line, one rotation square for particle 2 only (the
  // bead's rotation hold is no support mark), and the bead in the membrane's colours.
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(what); at != std::string::npos; at = svg.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<polygon points="), 1u);
  EXPECT_EQ(count("fill=\"#555\"/>\n<text"), 1u);  // the legend's square
  EXPECT_EQ(count("<rect x="),
            1u + 1u + 1u);  // background is width=100%: particle 2's square, the legend's, and the bar
  EXPECT_NE(svg.find("fill=\"#fde3c8\" stroke=\"#e6770b\""), std::string::npos);
}

TEST(NetworkFigure, NonFiniteDataRendersWithWhatWasLeftOutCounted) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  NetworkFigure f = triangle(nan, inf, 3);
  f.particles.push_back({{nan, 0}, 1});
  f.contacts.push_back({0, 3, 1, false});
  f.direct = {{{0, 0}, {inf, 0}}, {{0, 0}, {1, 1}}};
  f.membrane = {{0, 0}, {1, 0}, {nan, 1}};
  f.membrane_tension = {inf, 1, nan};
  const std::string svg = svg_of(f);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_NE(svg.find("2 contact force(s) not finite"), std::string::npos);
  EXPECT_NE(svg.find("not drawn: 1 particle(s)"), std::string::npos);
}

TEST(NetworkFigure, EveryFigureHasALengthScaleBarOfARoundLength) {
  for (double r : {1e-3, 1.0, 50.0, 1e6}) {
    NetworkFigure f = triangle(1, 2, 3);
    for (Disk& d : f.particles) d.centre = r / 50 * d.centre, d.radius *= r / 50;
    const std::string svg = svg_of(f);
    const std::size_t end = svg.find(" mm</text>"), start = svg.rfind('>', end) + 1;
    ASSERT_NE(end, std::string::npos) << r;
    const double bar = std::stod(svg.substr(start, end - start));
    const double mantissa = bar / std::pow(10.0, std::floor(std::log10(bar)));
    EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 || std::fabs(mantissa - 5) < 1e-9)
        << bar;
    EXPECT_GT(bar, 0.05 * 4 * r);  // about a fifth of the drawing (the packing and its margins: ~8 r)
    EXPECT_LT(bar, 0.4 * 8 * r);
  }
}

}  // namespace
}  // namespace vac::output

namespace vac::output {
namespace {

// Above max_vector_particles the network is pixels: the SVG stays small (a PNG and the legend), and says so.
TEST(NetworkFigure, ANetworkTooLargeForVectorsIsDrawnAsPixelsAndSaysSo) {
  NetworkFigure f;
  f.title = "large";
  const std::size_t side = 150;  // 22,500 particles
  for (std::size_t r = 0; r < side; ++r)
    for (std::size_t c = 0; c < side; ++c)
      f.particles.push_back({{2.0 * static_cast<double>(c), 2.0 * static_cast<double>(r)}, 1.0});
  for (std::size_t k = 0; k + 1 < f.particles.size(); ++k)
    if ((k + 1) % side != 0) f.contacts.push_back({k, k + 1, 1.0 + static_cast<double>(k % 7), false});
  ASSERT_GT(f.particles.size(), max_vector_particles);
  const std::string svg = svg_of(f);
  EXPECT_NE(svg.find("<image x=\"0\" y=\"0\""), std::string::npos);
  EXPECT_NE(svg.find("href=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // the PNG signature
  EXPECT_NE(svg.find("22500 particles (over 20000): drawn as pixels"), std::string::npos);
  EXPECT_EQ(svg.find("<circle"), std::string::npos) << "no particle drawn as a vector";
  EXPECT_LT(svg.size(), 2'000'000u);  // the vector drawing would be about 134 bytes a particle and contact
  // One fewer particle than the limit's worth stays vectors.
  f.particles.resize(max_vector_particles);
  f.contacts.clear();
  EXPECT_EQ(svg_of(f).find("<image"), std::string::npos);
}

}  // namespace
}  // namespace vac::output
