#include "io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/concat.hpp"
#include "core/number_format.hpp"

namespace vac::io {
namespace {

const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf", "#7f7f7f"};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

// A tick label: as short as the value allows: 0.05, 200, 1500, 1e6, 2.5e-7, never 6 digits of rounding.
std::string tick_label(double v, double step) {
  if (std::fabs(v) < 1e-12 * std::fabs(step)) return "0";
  const double a = std::fabs(v);
  char b[48];
  if (a >= 1e-4 && a < 1e6) {
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(std::fabs(step)) + 1e-9)), 0, 10);
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
  }
  // Mantissa digits down to the step's, so the labels of one axis read alike: 1.8e8, 1.9e8, 2.0e8.
  const int e = static_cast<int>(std::floor(std::log10(a) + 1e-12));
  const int decimals = std::clamp(e - static_cast<int>(std::floor(std::log10(std::fabs(step)) + 1e-9)), 0, 6);
  std::snprintf(b, sizeof b, "%.*fe%d", decimals, v / std::pow(10.0, e), e);
  return b;
}

double text_width(const std::string& s, double size_px) {  // sans-serif, about 0.58 em a character
  std::size_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return 0.58 * size_px * static_cast<double>(n);
}

struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;
  double map(double v, double from, double to) const {  // value -> pixel, from (at lo) to (at hi)
    const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    return from + t * (to - from);
  }
};

bool drawable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

Axis axis_of(double lo, double hi, bool log) {
  Axis a;
  a.log = log;
  if (!(hi >= lo)) lo = log ? 1 : 0, hi = log ? 10 : 1;
  if (log) {
    if (hi == lo) lo /= 2, hi *= 2;
    a.ticks = log_ticks(lo, hi);
  } else {
    if (hi == lo) lo -= std::max(0.5, 0.1 * std::fabs(lo)), hi += std::max(0.5, 0.1 * std::fabs(hi));
    a.ticks = nice_ticks(lo, hi);
  }
  a.lo = std::min(lo, a.ticks.front());
  a.hi = std::max(hi, a.ticks.back());
  return a;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  const double raw = (hi - lo) / std::max(count, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::floor(lo / step) * step; t <= hi + 1e-9 * step || ticks.size() < 2; t += step)
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  if (ticks.back() < hi) ticks.push_back(ticks.back() + step);
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> ticks;
  const int first = static_cast<int>(std::floor(std::log10(lo))), last = static_cast<int>(std::ceil(std::log10(hi)));
  const bool few = last - first < 2;
  for (int e = first; e <= last; ++e)
    for (double m : few ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double t = m * std::pow(10.0, e);
      if (t >= lo / (few ? 5.0 : 10.0) && t <= hi * (few ? 5.0 : 10.0)) ticks.push_back(t);
    }
  // Only those needed to cover [lo, hi] with one tick at or beyond each end.
  while (ticks.size() > 2 && ticks[1] <= lo) ticks.erase(ticks.begin());
  while (ticks.size() > 2 && ticks[ticks.size() - 2] >= hi) ticks.pop_back();
  return ticks;
}

void render_svg_plot(const PlotFigure& f, std::ostream& out) {
  const double W = 760, plot_h = 340, top = 44, font = 12;
  bool has_right = false;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, r0 = INFINITY, r1 = -INFINITY;
  std::vector<std::string> missing;
  for (const PlotSeries& s : f.series) {
    has_right = has_right || s.right_axis;
    std::vector<std::string> skipped;
    for (std::size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      const bool log_y = s.right_axis ? false : f.log_y;
      if (!drawable(s.x[k], f.log_x) || !drawable(s.y[k], log_y)) {
        skipped.push_back(std::isfinite(s.x[k]) ? significant(s.x[k], 4) : concat("point ", k));
        continue;
      }
      x0 = std::min(x0, s.x[k]), x1 = std::max(x1, s.x[k]);
      (s.right_axis ? r0 : y0) = std::min(s.right_axis ? r0 : y0, s.y[k]);
      (s.right_axis ? r1 : y1) = std::max(s.right_axis ? r1 : y1, s.y[k]);
    }
    if (!skipped.empty()) {
      std::string list;
      for (const std::string& x : skipped) list += (list.empty() ? "" : ", ") + x;
      missing.push_back(s.label + " at x = " + list);
    }
  }
  const Axis ax = axis_of(x0, x1, f.log_x), ay = axis_of(y0, y1, f.log_y), ar = axis_of(r0, r1, false);
  double tick_w = 0, right_tick_w = 0;
  for (double t : ay.ticks) tick_w = std::max(tick_w, text_width(tick_label(t, f.log_y ? t : ay.ticks[1] - ay.ticks[0]), font));
  if (has_right)
    for (double t : ar.ticks) right_tick_w = std::max(right_tick_w, text_width(tick_label(t, ar.ticks[1] - ar.ticks[0]), font));
  const double left = tick_w + 40, right = has_right ? right_tick_w + 40 : 24;
  const double plot_w = W - left - right;
  // Colours: one per group (a series without a group is a group of its own).
  std::map<std::string, const char*> colour_of;
  std::vector<const char*> series_colour;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const std::string key = f.series[s].group.empty() ? concat("#", s) : f.series[s].group;
    if (!colour_of.count(key)) colour_of[key] = colours[colour_of.size() % 8];
    series_colour.push_back(colour_of[key]);
  }
  // The legend under the plot, in rows that fit the canvas.
  std::vector<std::vector<std::size_t>> legend_rows(1);
  double row_w = 0;
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const double w = 22 + text_width(f.series[s].label + (f.series[s].right_axis ? " (right axis)" : ""), font) + 18;
    if (row_w + w > W - 40 && !legend_rows.back().empty()) legend_rows.emplace_back(), row_w = 0;
    legend_rows.back().push_back(s);
    row_w += w;
  }
  const double legend_top = top + plot_h + 52;
  const double notes_top = legend_top + 18.0 * static_cast<double>(legend_rows.size());
  const double H = notes_top + 16.0 * static_cast<double>(missing.size()) + 12;
  auto X = [&](double v) { return ax.map(v, left, left + plot_w); };
  auto Y = [&](double v) { return ay.map(v, top + plot_h, top); };
  auto R = [&](double v) { return ar.map(v, top + plot_h, top); };
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << W << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"" << font
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" << W / 2
      << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">" << escape(f.title) << "</text>\n";
  for (double t : ax.ticks) {
    const double sx = X(t);
    out << "<line x1=\"" << sx << "\" y1=\"" << top << "\" x2=\"" << sx << "\" y2=\"" << top + plot_h << "\" stroke=\"#e4e4e4\"/>\n"
        << "<text x=\"" << sx << "\" y=\"" << top + plot_h + 16 << "\" text-anchor=\"middle\">"
        << tick_label(t, f.log_x ? t : ax.ticks[1] - ax.ticks[0]) << "</text>\n";
  }
  for (double t : ay.ticks) {
    const double sy = Y(t);
    out << "<line x1=\"" << left << "\" y1=\"" << sy << "\" x2=\"" << left + plot_w << "\" y2=\"" << sy << "\" stroke=\"#e4e4e4\"/>\n"
        << "<text x=\"" << left - 6 << "\" y=\"" << sy + 4 << "\" text-anchor=\"end\">"
        << tick_label(t, f.log_y ? t : ay.ticks[1] - ay.ticks[0]) << "</text>\n";
  }
  if (has_right)
    for (double t : ar.ticks)
      out << "<text x=\"" << left + plot_w + 6 << "\" y=\"" << R(t) + 4 << "\">" << tick_label(t, ar.ticks[1] - ar.ticks[0]) << "</text>\n";
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\"" << plot_h
      << "\" fill=\"none\" stroke=\"black\"/>\n<text x=\"" << left + plot_w / 2 << "\" y=\"" << top + plot_h + 36
      << "\" text-anchor=\"middle\">" << escape(f.x_label) << "</text>\n";
  const double label_x = left - tick_w - 20, mid_y = top + plot_h / 2;
  out << "<text x=\"" << label_x << "\" y=\"" << mid_y << "\" text-anchor=\"middle\" transform=\"rotate(-90 " << label_x << ' '
      << mid_y << ")\">" << escape(f.y_label) << "</text>\n";
  if (has_right) {
    const double rx = left + plot_w + right_tick_w + 26;
    out << "<text x=\"" << rx << "\" y=\"" << mid_y << "\" text-anchor=\"middle\" transform=\"rotate(90 " << rx << ' ' << mid_y
        << ")\">" << escape(f.y2_label) << "</text>\n";
  }
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const PlotSeries& ser = f.series[s];
    const bool log_y = ser.right_axis ? false : f.log_y;
    std::ostringstream points;
    for (std::size_t k = 0; k < ser.x.size() && k < ser.y.size(); ++k) {
      if (!drawable(ser.x[k], f.log_x) || !drawable(ser.y[k], log_y)) continue;
      const double px = X(ser.x[k]), py = ser.right_axis ? R(ser.y[k]) : Y(ser.y[k]);
      points << px << ',' << py << ' ';
      if (ser.markers) out << "<circle cx=\"" << px << "\" cy=\"" << py << "\" r=\"3.5\" fill=\"" << series_colour[s] << "\"/>\n";
    }
    if (ser.lines)
      out << "<polyline fill=\"none\" stroke=\"" << series_colour[s] << "\" stroke-width=\"1.6\"" << (ser.right_axis ? " stroke-dasharray=\"6 3\"" : "")
          << " points=\"" << points.str() << "\"/>\n";
  }
  for (std::size_t row = 0; row < legend_rows.size(); ++row) {
    double x = 20;
    const double y = legend_top + 18.0 * static_cast<double>(row);
    for (std::size_t s : legend_rows[row]) {
      const PlotSeries& ser = f.series[s];
      if (ser.lines)
        out << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 16 << "\" y2=\"" << y - 4 << "\" stroke=\"" << series_colour[s]
            << "\" stroke-width=\"2\"" << (ser.right_axis ? " stroke-dasharray=\"4 2\"" : "") << "/>\n";
      if (ser.markers) out << "<circle cx=\"" << x + 8 << "\" cy=\"" << y - 4 << "\" r=\"3.5\" fill=\"" << series_colour[s] << "\"/>\n";
      const std::string label = ser.label + (ser.right_axis ? " (right axis)" : "");
      out << "<text x=\"" << x + 22 << "\" y=\"" << y << "\">" << escape(label) << "</text>\n";
      x += 22 + text_width(label, font) + 18;
    }
  }
  for (std::size_t k = 0; k < missing.size(); ++k)
    out << "<text x=\"20\" y=\"" << notes_top + 16.0 * static_cast<double>(k) + 4 << "\" font-size=\"11\" fill=\"#555\">not drawn: "
        << escape(missing[k]) << "</text>\n";
  out << "</svg>\n";
}

}  // namespace vac::io
