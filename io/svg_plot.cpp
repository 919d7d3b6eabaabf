#include "io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/number_format.hpp"

namespace vac::io {
namespace {

const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf", "#7f7f7f"};

std::string label(double v) { return significant(v, 3); }

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

}  // namespace

void render_svg_plot(const PlotFigure& f, std::ostream& out) {
  const double W = 720, H = 440, left = 80, right = 170, top = 40, bottom = 60;
  auto tx = [&](double v) { return f.log_x ? std::log10(v) : v; };
  auto ty = [&](double v) { return f.log_y ? std::log10(v) : v; };
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : f.series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if ((f.log_x && !(s.x[k] > 0)) || (f.log_y && !(s.y[k] > 0)) || !std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x0 = std::min(x0, tx(s.x[k])), x1 = std::max(x1, tx(s.x[k]));
      y0 = std::min(y0, ty(s.y[k])), y1 = std::max(y1, ty(s.y[k]));
    }
  if (!(x1 >= x0)) x0 = 0, x1 = 1;
  if (!(y1 >= y0)) y0 = 0, y1 = 1;
  if (x1 == x0) x0 -= 0.5, x1 += 0.5;
  if (y1 == y0) y0 -= 0.5, y1 += 0.5;
  const double px = (W - left - right) / (x1 - x0), py = (H - top - bottom) / (y1 - y0);
  auto X = [&](double v) { return left + (tx(v) - x0) * px; };
  auto Y = [&](double v) { return H - bottom - (ty(v) - y0) * py; };
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W
      << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << escape(f.title) << "</text>\n"
      << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\"" << H - top - bottom
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double gx = x0 + (x1 - x0) * k / 4, gy = y0 + (y1 - y0) * k / 4;
    const double sx = left + (gx - x0) * px, sy = H - bottom - (gy - y0) * py;
    out << "<line x1=\"" << sx << "\" y1=\"" << top << "\" x2=\"" << sx << "\" y2=\"" << H - bottom
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << sx << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">"
        << label(f.log_x ? std::pow(10, gx) : gx) << "</text>\n";
    out << "<line x1=\"" << left << "\" y1=\"" << sy << "\" x2=\"" << W - right << "\" y2=\"" << sy
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << left - 6 << "\" y=\"" << sy + 4 << "\" text-anchor=\"end\">"
        << label(f.log_y ? std::pow(10, gy) : gy) << "</text>\n";
  }
  out << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 20 << "\" text-anchor=\"middle\">" << escape(f.x_label)
      << "</text>\n<text x=\"18\" y=\"" << (top + H - bottom) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
      << (top + H - bottom) / 2 << ")\">" << escape(f.y_label) << "</text>\n";
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const auto& ser = f.series[s];
    const char* c = colours[s % 8];
    std::string points;
    for (std::size_t k = 0; k < ser.x.size(); ++k) {
      if ((f.log_x && !(ser.x[k] > 0)) || (f.log_y && !(ser.y[k] > 0)) || !std::isfinite(ser.y[k])) continue;
      points += std::to_string(X(ser.x[k])) + "," + std::to_string(Y(ser.y[k])) + " ";
      if (ser.markers)
        out << "<circle cx=\"" << X(ser.x[k]) << "\" cy=\"" << Y(ser.y[k]) << "\" r=\"3\" fill=\"" << c << "\"/>\n";
    }
    if (ser.lines) out << "<polyline fill=\"none\" stroke=\"" << c << "\" stroke-width=\"1.5\" points=\"" << points << "\"/>\n";
    out << "<rect x=\"" << W - right + 12 << "\" y=\"" << top + 18.0 * static_cast<double>(s) << "\" width=\"10\" height=\"10\" fill=\"" << c
        << "\"/>\n<text x=\"" << W - right + 28 << "\" y=\"" << top + 18.0 * static_cast<double>(s) + 9 << "\">" << escape(ser.label) << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace vac::io
