#pragma once
// A small SVG builder for the figures (Figs. 4, 5 and 7 of the paper, report plots). World
// coordinates are mm with y up; the writer flips y and scales to a fixed pixel width.
#include <ostream>
#include <sstream>
#include <string>

namespace vac::io {

struct BoundingBox {
  double x_min = 0, y_min = 0, x_max = 1, y_max = 1;
};

class SvgWriter {
public:
  SvgWriter(BoundingBox world, double width_px = 800.0, double margin_fraction = 0.05);

  void circle(double cx, double cy, double r, const std::string& stroke, const std::string& fill,
              double stroke_px = 1.0);
  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double stroke_px);
  // An arrow from (x, y) along (dx, dy) in world units, head size in px.
  void arrow(double x, double y, double dx, double dy, const std::string& stroke, double stroke_px);
  // Circular arc of radius r around (cx, cy) from angle a0 to a1 (rad); counter-clockwise if a1 > a0.
  void arc(double cx, double cy, double r, double a0, double a1, const std::string& stroke, double stroke_px);
  // Text at a pixel position (for axis labels of plots).
  void text_px(double px, double py, const std::string& content, double size_px = 12.0,
               const std::string& anchor = "start");

  double scale() const { return scale_; }
  double px_x(double x) const { return margin_ + (x - world_.x_min) * scale_; }
  double px_y(double y) const { return margin_ + (world_.y_max - y) * scale_; }
  void write(std::ostream& out) const;

private:
  BoundingBox world_;
  double scale_ = 1, margin_ = 0, width_px_ = 0, height_px_ = 0;
  std::ostringstream body_;
};

}  // namespace vac::io
