#include "io/svg_plot.hpp"

#include <algorithm>
#include <cfloat>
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
    // Halves on a linear axis: hi - lo overflows for a range of +-1.8e308.
    const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                         : (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo);
    return from + t * (to - from);
  }
};

bool drawable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// A point's marker: one of six shapes, by the series' index among those with markers, so that series
// that coincide (a closed form and the DEM on top of it) still show both.
void marker(std::ostream& out, int shape, double x, double y, const char* colour) {
  const double r = 3.6;
  switch (shape % 6) {
    case 0:
      out << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << r << "\" fill=\"" << colour << "\"/>\n";
      return;
    case 1:
      out << "<rect x=\"" << x - r << "\" y=\"" << y - r << "\" width=\"" << 2 * r << "\" height=\"" << 2 * r
          << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\"/>\n";
      return;
    case 2:
      out << "<polygon points=\"" << x << ',' << y - 1.2 * r << ' ' << x - 1.1 * r << ',' << y + 0.8 * r << ' '
          << x + 1.1 * r << ',' << y + 0.8 * r << "\" fill=\"" << colour << "\"/>\n";
      return;
    case 3:
      out << "<polygon points=\"" << x << ',' << y - 1.3 * r << ' ' << x + 1.3 * r << ',' << y << ' ' << x << ','
          << y + 1.3 * r << ' ' << x - 1.3 * r << ',' << y << "\" fill=\"none\" stroke=\"" << colour
          << "\" stroke-width=\"1.5\"/>\n";
      return;
    case 4:
      out << "<path d=\"M" << x - r << ',' << y - r << "L" << x + r << ',' << y + r << "M" << x - r << ',' << y + r
          << "L" << x + r << ',' << y - r << "\" stroke=\"" << colour << "\" stroke-width=\"1.6\"/>\n";
      return;
    default:
      out << "<polygon points=\"" << x << ',' << y + 1.2 * r << ' ' << x - 1.1 * r << ',' << y - 0.8 * r << ' '
          << x + 1.1 * r << ',' << y - 0.8 * r << "\" fill=\"none\" stroke=\"" << colour
          << "\" stroke-width=\"1.5\"/>\n";
  }
}

Axis axis_of(double lo, double hi, bool log) {
  Axis a;
  a.log = log;
  if (!(hi >= lo)) lo = log ? 1 : 0, hi = log ? 10 : 1;  // nothing drawable
  if (log) {
    lo = std::clamp(lo, DBL_TRUE_MIN, DBL_MAX), hi = std::clamp(hi, DBL_TRUE_MIN, DBL_MAX);
    if (hi == lo) lo = std::max(lo / 2, DBL_TRUE_MIN), hi = std::min(hi * 2, DBL_MAX);
    a.ticks = log_ticks(lo, hi);
  } else {
    if (hi == lo)
      lo = std::max(lo - std::max(0.5, 0.1 * std::fabs(lo)), -DBL_MAX),
      hi = std::min(hi + std::max(0.5, 0.1 * std::fabs(hi)), DBL_MAX);
    a.ticks = nice_ticks(lo, hi);
  }
  a.lo = std::min(lo, a.ticks.front());
  a.hi = std::max(hi, a.ticks.back());
  return a;
}

}  // namespace

// A tick label, as short as the value allows (0.05, 200, 1500, 1e6, 2.5e-7), with the digits the step
// needs so that neighbouring ticks never read alike (1.8e8, 1.9e8; 11.546, 11.547). Any finite value
// and step, subnormal or huge, gives a label; snprintf does the powers of ten, so nothing overflows.
std::string tick_label(double v, double step) {
  step = std::fabs(step);
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : v > 0 ? "inf" : "-inf";
  if (v == 0 || std::fabs(v) < 1e-12 * step) return "0";
  const double a = std::fabs(v);
  // Significant digits the step leaves: its decade against the value's (at most 17, a double's).
  const int value_decade = static_cast<int>(std::floor(std::log10(a) + 1e-12));
  const int step_decade =
      step > 0 && std::isfinite(step) ? static_cast<int>(std::floor(std::log10(step) + 1e-9)) : value_decade;
  char b[64];
  if (a >= 1e-4 && a < 1e6) {
    std::snprintf(b, sizeof b, "%.*f", std::clamp(-step_decade, 0, 16), v);
    return b;
  }
  std::snprintf(b, sizeof b, "%.*e", std::clamp(value_decade - step_decade, 0, 16), v);
  // "1.5e+08" -> "1.5e8", "2.5e-07" -> "2.5e-7"
  std::string s = b;
  const std::size_t e = s.find('e');
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent.find_first_not_of("+-0"));
  return s.substr(0, e) + "e" + (negative ? "-" : "") + (exponent.empty() ? "0" : exponent);
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  count = std::clamp(count, 1, max_tick_count);
  // Ends that are not numbers: the finite one (or 0) stands for both, widened below.
  if (!std::isfinite(lo)) lo = std::isfinite(hi) ? hi : 0.0;
  if (!std::isfinite(hi)) hi = lo;
  if (lo > hi) std::swap(lo, hi);
  // A range narrower than min_relative_span of its magnitude is widened about its middle to that width
  // (one of 1 about 0): its values are equal to the digits a label can show. Halves, so that nothing
  // overflows near 1.8e308.
  const double magnitude = std::max(std::fabs(lo), std::fabs(hi));
  const double least_half = magnitude > 0 ? std::max(0.5 * min_relative_span * magnitude, DBL_MIN) : 0.5;
  if (!(0.5 * hi - 0.5 * lo >= least_half)) {
    const double middle = 0.5 * lo + 0.5 * hi;
    lo = std::max(middle - least_half, -DBL_MAX), hi = std::min(middle + least_half, DBL_MAX);
  }
  // The step: the 1-2-5 value at or above (hi - lo) / count (divided first: no overflow).
  const double raw = hi / count - lo / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * decade;
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  if (!std::isfinite(step)) step = DBL_MAX;
  if (!(step > 0)) step = DBL_TRUE_MIN;  // (raw >= DBL_MIN / 50 above: not reached, but never a zero step)
  // Ticks k * step for the integers k from floor(lo / step) to ceil(hi / step): at most count + 2 of them
  // (hi - lo <= count * step), each from its own k, so no tick stalls on the one before it. With the
  // relative span above, |k| <= 2 count / min_relative_span, an integer a double holds exactly.
  const double first = std::floor(lo / step), last = std::ceil(hi / step);
  std::vector<double> ticks;
  for (double k = first; k <= last && ticks.size() < static_cast<std::size_t>(count) + 3; ++k)
    ticks.push_back(std::clamp(k * step, -DBL_MAX, DBL_MAX));
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  // Ends clamped into the positive doubles (0, a negative or NaN end is the smallest, inf the largest):
  // the exponents then run over at most 632 decades, and the loops below over at most 1 + 632 / every.
  lo = std::isnan(lo) ? DBL_TRUE_MIN : std::clamp(lo, DBL_TRUE_MIN, DBL_MAX);
  hi = std::isnan(hi) ? lo : std::clamp(hi, DBL_TRUE_MIN, DBL_MAX);
  if (lo > hi) std::swap(lo, hi);
  const int first = static_cast<int>(std::floor(std::log10(lo))), last = static_cast<int>(std::ceil(std::log10(hi)));
  std::vector<double> ticks;
  if (last - first < 2) {  // under two decades: 1-2-5 within them
    for (int e = first; e <= last; ++e)
      for (double m : {1.0, 2.0, 5.0}) {
        const double t = m * std::pow(10.0, e);
        if (t >= lo / 5.0 && t <= hi * 5.0 && t > 0 && t <= DBL_MAX) ticks.push_back(t);
      }
  } else {  // decades; over more than ten, every k-th, so that an axis keeps about ten labels
    const int every = std::max(1, (last - first + 9) / 10);
    for (int e = first;; e += every) {
      ticks.push_back(std::clamp(std::pow(10.0, e), DBL_TRUE_MIN, DBL_MAX));  // 1e-324 underflows to 0
      if (ticks.back() >= hi) break;
    }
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
  for (double t : ay.ticks)
    tick_w = std::max(tick_w, text_width(tick_label(t, f.log_y ? t : ay.ticks[1] - ay.ticks[0]), font));
  if (has_right)
    for (double t : ar.ticks)
      right_tick_w = std::max(right_tick_w, text_width(tick_label(t, ar.ticks[1] - ar.ticks[0]), font));
  const double left = tick_w + 40, right = has_right ? right_tick_w + 40 : 24;
  const double plot_w = W - left - right;
  // Colours: one per group (a series without a group is a group of its own).
  std::map<std::string, const char*> colour_of;
  std::vector<const char*> series_colour;
  std::vector<int> series_shape;
  int shapes = 0;
  for (const PlotSeries& ser : f.series) series_shape.push_back(ser.markers ? shapes++ : 0);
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
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W
      << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H << "\" font-family=\"sans-serif\" font-size=\""
      << font << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"" << W / 2
      << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">" << escape(f.title) << "</text>\n";
  for (double t : ax.ticks) {
    const double sx = X(t);
    out << "<line x1=\"" << sx << "\" y1=\"" << top << "\" x2=\"" << sx << "\" y2=\"" << top + plot_h
        << "\" stroke=\"#e4e4e4\"/>\n"
        << "<text x=\"" << sx << "\" y=\"" << top + plot_h + 16 << "\" text-anchor=\"middle\">"
        << tick_label(t, f.log_x ? t : ax.ticks[1] - ax.ticks[0]) << "</text>\n";
  }
  for (double t : ay.ticks) {
    const double sy = Y(t);
    out << "<line x1=\"" << left << "\" y1=\"" << sy << "\" x2=\"" << left + plot_w << "\" y2=\"" << sy
        << "\" stroke=\"#e4e4e4\"/>\n"
        << "<text x=\"" << left - 6 << "\" y=\"" << sy + 4 << "\" text-anchor=\"end\">"
        << tick_label(t, f.log_y ? t : ay.ticks[1] - ay.ticks[0]) << "</text>\n";
  }
  if (has_right)
    for (double t : ar.ticks)
      out << "<text x=\"" << left + plot_w + 6 << "\" y=\"" << R(t) + 4 << "\">"
          << tick_label(t, ar.ticks[1] - ar.ticks[0]) << "</text>\n";
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << plot_w << "\" height=\"" << plot_h
      << "\" fill=\"none\" stroke=\"black\"/>\n<text x=\"" << left + plot_w / 2 << "\" y=\"" << top + plot_h + 36
      << "\" text-anchor=\"middle\">" << escape(f.x_label) << "</text>\n";
  const double label_x = left - tick_w - 20, mid_y = top + plot_h / 2;
  out << "<text x=\"" << label_x << "\" y=\"" << mid_y << "\" text-anchor=\"middle\" transform=\"rotate(-90 " << label_x
      << ' ' << mid_y << ")\">" << escape(f.y_label) << "</text>\n";
  if (has_right) {
    const double rx = left + plot_w + right_tick_w + 26;
    out << "<text x=\"" << rx << "\" y=\"" << mid_y << "\" text-anchor=\"middle\" transform=\"rotate(90 " << rx << ' '
        << mid_y << ")\">" << escape(f.y2_label) << "</text>\n";
  }
  for (std::size_t s = 0; s < f.series.size(); ++s) {
    const PlotSeries& ser = f.series[s];
    const bool log_y = ser.right_axis ? false : f.log_y;
    std::ostringstream points;
    for (std::size_t k = 0; k < ser.x.size() && k < ser.y.size(); ++k) {
      if (!drawable(ser.x[k], f.log_x) || !drawable(ser.y[k], log_y)) continue;
      const double px = X(ser.x[k]), py = ser.right_axis ? R(ser.y[k]) : Y(ser.y[k]);
      points << px << ',' << py << ' ';
      if (ser.markers) marker(out, series_shape[s], px, py, series_colour[s]);
    }
    if (ser.lines)
      out << "<polyline fill=\"none\" stroke=\"" << series_colour[s] << "\" stroke-width=\"1.6\""
          << (ser.right_axis ? " stroke-dasharray=\"6 3\"" : "") << " points=\"" << points.str() << "\"/>\n";
  }
  for (std::size_t row = 0; row < legend_rows.size(); ++row) {
    double x = 20;
    const double y = legend_top + 18.0 * static_cast<double>(row);
    for (std::size_t s : legend_rows[row]) {
      const PlotSeries& ser = f.series[s];
      if (ser.lines)
        out << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 16 << "\" y2=\"" << y - 4
            << "\" stroke=\"" << series_colour[s] << "\" stroke-width=\"2\""
            << (ser.right_axis ? " stroke-dasharray=\"4 2\"" : "") << "/>\n";
      if (ser.markers) marker(out, series_shape[s], x + 8, y - 4, series_colour[s]);
      const std::string label = ser.label + (ser.right_axis ? " (right axis)" : "");
      out << "<text x=\"" << x + 22 << "\" y=\"" << y << "\">" << escape(label) << "</text>\n";
      x += 22 + text_width(label, font) + 18;
    }
  }
  for (std::size_t k = 0; k < missing.size(); ++k)
    out << "<text x=\"20\" y=\"" << notes_top + 16.0 * static_cast<double>(k) + 4
        << "\" font-size=\"11\" fill=\"#555\">not drawn: " << escape(missing[k]) << "</text>\n";
  out << "</svg>\n";
}

}  // namespace vac::io
