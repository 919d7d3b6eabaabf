#include "output/network_svg.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "io/atomic_file.hpp"
#include "io/svg_writer.hpp"

namespace vac::output {

void write_network_svg(const std::filesystem::path& file, const dem::Snapshot& s) {
  io::BoundingBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  double r_mean = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    box = {std::min(box.x_min, s.position[i].x - s.radius[i]), std::min(box.y_min, s.position[i].y - s.radius[i]),
           std::max(box.x_max, s.position[i].x + s.radius[i]), std::max(box.y_max, s.position[i].y + s.radius[i])};
    r_mean += s.radius[i] / static_cast<double>(s.size());
  }
  box = {box.x_min - r_mean, box.y_min - r_mean, box.x_max + r_mean, box.y_max + r_mean};
  io::SvgWriter svg(box, 900);
  for (std::size_t i = 0; i < s.size(); ++i) svg.circle(s.position[i].x, s.position[i].y, s.radius[i], "#bbb", "none", 0.7);
  const std::vector<Vec2> prestress = s.prestress();
  double f_max = 0, p_max = 0;
  for (const dem::SnapshotContact& c : s.contacts) f_max = std::max(f_max, c.normal_force);
  for (const Vec2& p : prestress) p_max = std::max(p_max, norm(p));
  for (const dem::SnapshotContact& c : s.contacts)
    if (c.normal_force > 0)
      svg.line(s.position[c.i].x, s.position[c.i].y, s.position[c.j].x, s.position[c.j].y, "black",
               0.5 + 7.5 * c.normal_force / f_max);
  for (std::size_t i = 0; i < prestress.size(); ++i)
    if (p_max > 0 && norm(prestress[i]) > 0)
      svg.arrow(s.position[i].x, s.position[i].y, 1.5 * r_mean / p_max * prestress[i].x, 1.5 * r_mean / p_max * prestress[i].y,
                "red", 1.5);
  svg.text_px(10, 18, "contact forces (width ~ F_n, max " + std::to_string(f_max) + " N/mm); red: prestress");
  io::write_file_atomically(file, [&](std::ostream& out) { svg.write(out); });
}

}  // namespace vac::output
