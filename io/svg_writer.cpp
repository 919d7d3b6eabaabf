#include "io/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vac::io {

SvgWriter::SvgWriter(BoundingBox world, double width_px, double margin_fraction) : world_(world) {
  const double w = std::max(world.x_max - world.x_min, 1e-300);
  const double h = std::max(world.y_max - world.y_min, 1e-300);
  margin_ = margin_fraction * width_px;
  scale_ = (width_px - 2 * margin_) / w;
  width_px_ = width_px;
  height_px_ = h * scale_ + 2 * margin_;
  body_.precision(6);
}

void SvgWriter::circle(double cx, double cy, double r, const std::string& stroke, const std::string& fill,
                       double stroke_px) {
  body_ << "<circle cx=\"" << px_x(cx) << "\" cy=\"" << px_y(cy) << "\" r=\"" << r * scale_ << "\" stroke=\""
        << stroke << "\" fill=\"" << fill << "\" stroke-width=\"" << stroke_px << "\"/>\n";
}

void SvgWriter::line(double x1, double y1, double x2, double y2, const std::string& stroke, double stroke_px) {
  body_ << "<line x1=\"" << px_x(x1) << "\" y1=\"" << px_y(y1) << "\" x2=\"" << px_x(x2) << "\" y2=\"" << px_y(y2)
        << "\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_px << "\" stroke-linecap=\"round\"/>\n";
}

void SvgWriter::arrow(double x, double y, double dx, double dy, const std::string& stroke, double stroke_px) {
  const double x2 = x + dx, y2 = y + dy;
  line(x, y, x2, y2, stroke, stroke_px);
  const double length_px = std::hypot(dx, dy) * scale_;
  if (length_px < 1e-9) return;
  const double head_px = std::min(8.0, 0.4 * length_px);
  // Direction in pixel space (y flipped).
  const double ux = dx * scale_ / length_px, uy = -dy * scale_ / length_px;
  const double hx = px_x(x2), hy = px_y(y2);
  const double c = std::cos(0.45), s = std::sin(0.45);
  const double ax = hx - head_px * (ux * c - uy * s), ay = hy - head_px * (uy * c + ux * s);
  const double bx = hx - head_px * (ux * c + uy * s), by = hy - head_px * (uy * c - ux * s);
  body_ << "<polygon points=\"" << hx << ',' << hy << ' ' << ax << ',' << ay << ' ' << bx << ',' << by
        << "\" fill=\"" << stroke << "\"/>\n";
}

void SvgWriter::arc(double cx, double cy, double r, double a0, double a1, const std::string& stroke,
                    double stroke_px) {
  const double sweep = a1 - a0;
  if (std::fabs(sweep) >= 2 * std::numbers::pi - 1e-12) {
    circle(cx, cy, r, stroke, "none", stroke_px);
    return;
  }
  const double x0 = cx + r * std::cos(a0), y0 = cy + r * std::sin(a0);
  const double x1 = cx + r * std::cos(a1), y1 = cy + r * std::sin(a1);
  const int large = std::fabs(sweep) > std::numbers::pi ? 1 : 0;
  // World counter-clockwise is clockwise on screen (y flipped): sweep-flag 0.
  const int flag = sweep > 0 ? 0 : 1;
  body_ << "<path d=\"M " << px_x(x0) << ' ' << px_y(y0) << " A " << r * scale_ << ' ' << r * scale_ << " 0 "
        << large << ' ' << flag << ' ' << px_x(x1) << ' ' << px_y(y1) << "\" stroke=\"" << stroke
        << "\" fill=\"none\" stroke-width=\"" << stroke_px << "\"/>\n";
}

void SvgWriter::text_px(double px, double py, const std::string& content, double size_px, const std::string& anchor) {
  body_ << "<text x=\"" << px << "\" y=\"" << py << "\" font-family=\"sans-serif\" font-size=\"" << size_px
        << "\" text-anchor=\"" << anchor << "\">";
  for (char c : content) {
    if (c == '<') body_ << "&lt;";
    else if (c == '>') body_ << "&gt;";
    else if (c == '&') body_ << "&amp;";
    else body_ << c;
  }
  body_ << "</text>\n";
}

void SvgWriter::write(std::ostream& out) const {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px_ << "\" height=\"" << height_px_
      << "\" viewBox=\"0 0 " << width_px_ << ' ' << height_px_ << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
}

}  // namespace vac::io
