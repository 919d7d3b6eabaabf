#pragma once
// Line and scatter plots as SVG, for the reports: a figure is data (so the JSON report can hold every
// number behind it) rendered by render_svg_plot.
#include <ostream>
#include <string>
#include <vector>

namespace vac::io {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  bool lines = true;    // join the points
  bool markers = true;  // draw the points
};

struct PlotFigure {
  std::string name;  // file stem, e.g. "table1_fit_residuals"
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<PlotSeries> series;
  bool timing = false;  // its values are wall times, or chosen by them: a baseline reports them, never fails on them
};

void render_svg_plot(const PlotFigure& figure, std::ostream& out);

}  // namespace vac::io
