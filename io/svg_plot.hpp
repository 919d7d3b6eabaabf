#pragma once
// Line and scatter plots as SVG, for the reports: a figure is data (so the JSON report can hold every
// number behind it) rendered by render_svg_plot.
//
// Rendering: ticks at 1-2-5 steps (decades, or 1-2-5 within them, on a log axis), the axis range
// widened to the outer ticks; the legend under the plot, inside the canvas; one colour per series, or
// per `group` (a curve and the printed dots of the same quantity); a second y axis on the right for
// series marked `right_axis`; and a note under the legend naming every point that could not be drawn
// (not finite, or not positive on a log axis), so nothing is dropped silently.
#include <ostream>
#include <string>
#include <vector>

namespace vac::io {

struct PlotSeries {
  PlotSeries() = default;
  PlotSeries(std::string label_, std::vector<double> x_, std::vector<double> y_, bool lines_ = true,
             bool markers_ = true, std::string group_ = {}, bool right_axis_ = false)
      : label(std::move(label_)),
        x(std::move(x_)),
        y(std::move(y_)),
        lines(lines_),
        markers(markers_),
        group(std::move(group_)),
        right_axis(right_axis_) {}
  std::string label;
  std::vector<double> x, y;
  bool lines = true;        // join the points
  bool markers = true;      // draw the points
  std::string group;        // series of one group share a colour (empty: a colour of its own)
  bool right_axis = false;  // against the second y axis (the figure's y2_label)
};

struct PlotFigure {
  PlotFigure() = default;
  PlotFigure(std::string name_, std::string title_, std::string x_label_, std::string y_label_, bool log_x_,
             bool log_y_, std::vector<PlotSeries> series_)
      : name(std::move(name_)),
        title(std::move(title_)),
        x_label(std::move(x_label_)),
        y_label(std::move(y_label_)),
        log_x(log_x_),
        log_y(log_y_),
        series(std::move(series_)) {}
  std::string name;  // file stem, e.g. "table1_fit_residuals"
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<PlotSeries> series;
  bool timing = false;   // its values are wall times, or chosen by them: a baseline reports them, never fails on them
  std::string y2_label;  // the second y axis, for right_axis series (linear)
};

void render_svg_plot(const PlotFigure& figure, std::ostream& out);

// Tick values for [lo, hi]: multiples of a 1-2-5 step, about `count` of them (1 to max_tick_count), at
// least two, covering the range. Any input terminates: non-finite ends stand for the finite one, and a
// range narrower than min_relative_span of its magnitude (equal values, a span of one ulp) is widened
// about its middle to that width, whose ticks are still distinct in a label's 17 digits.
constexpr int max_tick_count = 100;
constexpr double min_relative_span = 1e-9;
std::vector<double> nice_ticks(double lo, double hi, int count = 5);
// Decades, every k-th over more than ten of them, or 1-2-5 when under two; ends clamped into the positive
// doubles, so any input terminates.
std::vector<double> log_ticks(double lo, double hi);
// The label of tick v on an axis of the given step (exposed for tests): the digits the step needs.
std::string tick_label(double v, double step);

}  // namespace vac::io
