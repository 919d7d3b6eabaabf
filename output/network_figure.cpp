#include "output/network_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/number_format.hpp"
#include "dem/membrane_view.hpp"
#include "io/atomic_file.hpp"
#include "io/svg_plot.hpp"

namespace vac::output {
namespace {

// A sequential scale for compressive forces, light to dark (viridis' stops): 0 -> the smallest, 1 ->
// the largest force.
std::string colour_at(double t) {
  static const double stops[][3] = {{253, 231, 37}, {94, 201, 98}, {33, 145, 140}, {59, 82, 139}, {68, 1, 84}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int k = std::min(3, static_cast<int>(t));
  const double u = t - k;
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", static_cast<int>(stops[k][0] + u * (stops[k + 1][0] - stops[k][0])),
                static_cast<int>(stops[k][1] + u * (stops[k + 1][1] - stops[k][1])),
                static_cast<int>(stops[k][2] + u * (stops[k + 1][2] - stops[k][2])));
  return b;
}

// A round number for a scale arrow: the largest of 1, 2, 5 x 10^k not above `v`.
double round_down(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= v) return m * decade;
  return decade;
}

struct Canvas {
  double x_min, y_max, scale, margin;
  double px(Vec2 p) const { return margin + (p.x - x_min) * scale; }
  double py(Vec2 p) const { return margin + (y_max - p.y) * scale; }
};

void arrow(std::ostream& out, const Canvas& c, Vec2 at, Vec2 v, double mm_per_unit, const std::string& colour, double width) {
  const Vec2 tip = at + mm_per_unit * v;
  const double x0 = c.px(at), y0 = c.py(at), x1 = c.px(tip), y1 = c.py(tip);
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (len < 0.5) return;
  const double ux = (x1 - x0) / len, uy = (y1 - y0) / len, head = std::min(7.0, 0.4 * len);
  out << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x1 << "\" y2=\"" << y1 << "\" stroke=\"" << colour
      << "\" stroke-width=\"" << width << "\"/>\n<polygon fill=\"" << colour << "\" points=\"" << x1 << ',' << y1 << ' '
      << x1 - head * ux + 0.5 * head * uy << ',' << y1 - head * uy - 0.5 * head * ux << ' ' << x1 - head * ux - 0.5 * head * uy
      << ',' << y1 - head * uy + 0.5 * head * ux << "\"/>\n";
}

}  // namespace

void add_skin(NetworkFigure& f, const Skin& skin, const Packing& disks) {
  f.outline.push_back(skin_outline(skin, disks));
  for (const CoveredArc& a : skin.covered) {
    const Disk& d = disks[a.particle];
    f.direct.push_back({d.centre + d.radius * unit_at_angle(a.theta_start + 0.5 * a.alpha), a.prestress.direct});
    f.skin.push_back({a.start_point, a.prestress.skin_start});
    f.skin.push_back({a.end_point, a.prestress.skin_end});
  }
}

NetworkFigure network_of(const dem::Snapshot& s, const std::string& title, const dem::Snapshot* reference, double magnification) {
  NetworkFigure f;
  f.title = title;
  auto shown = [&](std::size_t i) {
    return reference && i < reference->size() ? reference->position[i] + magnification * (s.position[i] - reference->position[i])
                                              : s.position[i];
  };
  auto moved = [&](Vec2 p) {  // a point near particle i moves with it: done by the nearest particle (cheap enough)
    if (!reference || magnification == 1.0) return p;
    std::size_t best = 0;
    double d_best = INFINITY;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (const double d = norm(p - s.position[i]) - s.radius[i]; d < d_best) d_best = d, best = i;
    return p + (shown(best) - s.position[best]);
  };
  for (std::size_t i = 0; i < s.size(); ++i) f.particles.push_back({shown(i), s.radius[i]});
  for (const dem::SnapshotContact& c : s.contacts) f.contacts.push_back({c.i, c.j, c.normal_force, false});
  if (reference) {
    std::set<std::pair<std::size_t, std::size_t>> now;
    for (const dem::SnapshotContact& c : s.contacts) now.insert({c.i, c.j});
    for (const dem::SnapshotContact& c : reference->contacts)
      if (!now.count({c.i, c.j})) f.opened.push_back({c.i, c.j});
  }
  f.held.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) f.held[i] = s.held[i] != 0;
  for (const dem::ModelFigures& m : s.models) {
    for (const auto& [name, line] : m.polylines)
      if (name == "skin_outline_mm") {
        std::vector<Vec2> points;
        for (Vec2 p : line) points.push_back(moved(p));
        f.outline.push_back(points);
      }
    for (const auto& [name, arrows] : m.arrows) {
      std::vector<NetworkArrow>* to = name == "direct_force_N_per_mm" ? &f.direct : name == "skin_force_N_per_mm" ? &f.skin : nullptr;
      if (to)
        for (const dem::FigureArrow& a : arrows) to->push_back({moved(a.at), a.vector});
    }
  }
  if (const auto m = dem::membrane_view(s)) {
    for (Vec2 p : m->beads) f.membrane.push_back(moved(p));
    f.membrane_tension = m->tension;
  }
  const std::vector<Vec2> loads = s.particle_vector_sum("point_load_N_per_mm"), reactions = s.reactions();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (norm(loads[i]) > 0) f.loads.push_back({shown(i), loads[i]});
    if (norm(reactions[i]) > 0) f.reactions.push_back({shown(i), reactions[i]});
  }
  return f;
}

void render_network_svg(const NetworkFigure& f, std::ostream& out) {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, r_mean = 0;
  for (const Disk& d : f.particles) {
    x0 = std::min(x0, d.centre.x - d.radius), x1 = std::max(x1, d.centre.x + d.radius);
    y0 = std::min(y0, d.centre.y - d.radius), y1 = std::max(y1, d.centre.y + d.radius);
    r_mean += d.radius / static_cast<double>(f.particles.size());
  }
  for (const auto& line : f.outline)
    for (Vec2 p : line) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 > y0)) y0 = 0, y1 = 1;
  x0 -= 2 * r_mean, x1 += 2 * r_mean, y0 -= 2 * r_mean, y1 += 2 * r_mean;  // room for the arrows
  const double width = 960, margin = 20;
  const Canvas c{x0, y1, (width - 2 * margin) / (x1 - x0), margin};
  const double drawing_h = (y1 - y0) * c.scale + 2 * margin;
  // The legend's second column holds up to six keys (loads, reactions, their scale, opened, tension, held).
  const bool any_tension = std::any_of(f.contacts.begin(), f.contacts.end(), [](const NetworkContact& k) { return k.tension; });
  const bool any_held = std::find(f.held.begin(), f.held.end(), true) != f.held.end();
  const int keys = !f.loads.empty() + !f.reactions.empty() + 2 * !(f.loads.empty() && f.reactions.empty()) + !f.opened.empty() +
                   any_tension + any_held + !f.membrane.empty();
  const double legend_h = std::max(96.0, 44.0 + 16.0 * keys), H = drawing_h + legend_h;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << width << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Particles.
  for (std::size_t i = 0; i < f.particles.size(); ++i) {
    const Disk& d = f.particles[i];
    const bool held = i < f.held.size() && f.held[i];
    out << "<circle cx=\"" << c.px(d.centre) << "\" cy=\"" << c.py(d.centre) << "\" r=\"" << d.radius * c.scale << "\" fill=\""
        << (held ? "#9a9a9a" : "#f2f2f2") << "\" stroke=\"#999\" stroke-width=\"0.7\"/>\n";
  }
  // Contacts: width and colour by F_n on one scale.
  double f_min = INFINITY, f_max = 0;
  for (const NetworkContact& k : f.contacts)
    if (!k.tension && k.force > 0) f_min = std::min(f_min, k.force), f_max = std::max(f_max, k.force);
  if (!(f_max > 0)) f_min = 0, f_max = 1;
  if (!(f_max > f_min)) f_min = 0;
  const double max_px = std::clamp(0.35 * r_mean * c.scale, 2.0, 12.0);
  auto t_of = [&](double force) { return (force - f_min) / (f_max - f_min); };
  for (const NetworkContact& k : f.contacts) {
    const Vec2 a = f.particles[k.i].centre, b = f.particles[k.j].centre;
    if (k.tension) {
      out << "<line x1=\"" << c.px(a) << "\" y1=\"" << c.py(a) << "\" x2=\"" << c.px(b) << "\" y2=\"" << c.py(b)
          << "\" stroke=\"#d62728\" stroke-width=\"2\" stroke-dasharray=\"5 3\"/>\n";
      continue;
    }
    if (!(k.force > 0)) continue;
    const double t = t_of(k.force);
    out << "<line x1=\"" << c.px(a) << "\" y1=\"" << c.py(a) << "\" x2=\"" << c.px(b) << "\" y2=\"" << c.py(b) << "\" stroke=\""
        << colour_at(t) << "\" stroke-width=\"" << 0.8 + (max_px - 0.8) * t << "\" stroke-linecap=\"round\"/>\n";
  }
  for (const auto& [i, j] : f.opened) {
    const Vec2 a = f.particles[i].centre, b = f.particles[j].centre, m = 0.5 * (a + b);
    out << "<line x1=\"" << c.px(a) << "\" y1=\"" << c.py(a) << "\" x2=\"" << c.px(b) << "\" y2=\"" << c.py(b)
        << "\" stroke=\"#d62728\" stroke-width=\"1.2\" stroke-dasharray=\"2 3\"/>\n<text x=\"" << c.px(m) << "\" y=\"" << c.py(m) + 5
        << "\" text-anchor=\"middle\" fill=\"#d62728\" font-size=\"14\" font-weight=\"bold\">×</text>\n";
  }
  for (const auto& line : f.outline) {
    out << "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"1.4\" points=\"";
    for (Vec2 p : line) out << c.px(p) << ',' << c.py(p) << ' ';
    out << "\"/>\n";
  }
  // The membrane: each segment's width by its tension, on a scale of its own.
  double t_max = 0;
  for (double t : f.membrane_tension) t_max = std::max(t_max, t);
  for (std::size_t k = 0; k < f.membrane.size(); ++k) {
    const Vec2 a = f.membrane[k], b = f.membrane[(k + 1) % f.membrane.size()];
    const double t = k < f.membrane_tension.size() && t_max > 0 ? f.membrane_tension[k] / t_max : 0.0;
    out << "<line x1=\"" << c.px(a) << "\" y1=\"" << c.py(a) << "\" x2=\"" << c.px(b) << "\" y2=\"" << c.py(b)
        << "\" stroke=\"#e6770b\" stroke-width=\"" << 0.6 + 3.4 * t << "\" stroke-linecap=\"round\"/>\n";
  }
  // Prestress arrows, one scale: the largest force drawn 1.5 mean radii long.
  double p_max = 0, l_max = 0;
  for (const auto* list : {&f.direct, &f.skin})
    for (const NetworkArrow& a : *list) p_max = std::max(p_max, norm(a.force));
  for (const auto* list : {&f.loads, &f.reactions})
    for (const NetworkArrow& a : *list) l_max = std::max(l_max, norm(a.force));
  const double p_mm = p_max > 0 ? 1.5 * r_mean / p_max : 0, l_mm = l_max > 0 ? 3 * r_mean / l_max : 0;
  for (const NetworkArrow& a : f.direct) arrow(out, c, a.at, a.force, p_mm, "#d62728", 1.6);
  for (const NetworkArrow& a : f.skin) arrow(out, c, a.at, a.force, p_mm, "#1f77b4", 1.6);
  for (const NetworkArrow& a : f.loads) arrow(out, c, a.at - l_mm * a.force, a.force, l_mm, "#2ca02c", 2.4);
  for (const NetworkArrow& a : f.reactions) arrow(out, c, a.at - l_mm * a.force, a.force, l_mm, "#9467bd", 2.4);
  // Particle numbers on top of everything, with a white halo so lines do not hide them.
  if (f.numbers)
    for (std::size_t i = 0; i < f.particles.size(); ++i)
      out << "<text x=\"" << c.px(f.particles[i].centre) << "\" y=\"" << c.py(f.particles[i].centre) + 5
          << "\" text-anchor=\"middle\" font-size=\"" << std::clamp(0.6 * f.particles[i].radius * c.scale, 8.0, 15.0)
          << "\" font-weight=\"bold\" fill=\"#111\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" << i << "</text>\n";
  // Legend: the title, the colour bar of F_n with its ticks, the scale arrows, the key.
  const double ly = drawing_h + 8;
  std::string title;
  for (char ch : f.title) title += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
  out << "<text x=\"" << margin << "\" y=\"" << ly + 12 << "\" font-size=\"14\">" << title << "</text>\n";
  const double bar_x = margin, bar_y = ly + 34, bar_w = f.contacts.empty() ? 0 : 260, bar_h = 10;
  if (!f.contacts.empty()) {
  out << "<defs><linearGradient id=\"fn\">";
  for (int k = 0; k <= 8; ++k) out << "<stop offset=\"" << k / 8.0 << "\" stop-color=\"" << colour_at(k / 8.0) << "\"/>";
  out << "</linearGradient></defs>\n<rect x=\"" << bar_x << "\" y=\"" << bar_y << "\" width=\"" << bar_w << "\" height=\"" << bar_h
      << "\" fill=\"url(#fn)\" stroke=\"#666\" stroke-width=\"0.5\"/>\n";
  for (double t : io::nice_ticks(f_min, f_max, 4)) {
    if (t < f_min - 1e-9 * f_max || t > f_max + 1e-9 * f_max) continue;
    const double x = bar_x + bar_w * t_of(t);
    out << "<line x1=\"" << x << "\" y1=\"" << bar_y + bar_h << "\" x2=\"" << x << "\" y2=\"" << bar_y + bar_h + 4
        << "\" stroke=\"#333\"/>\n<text x=\"" << x << "\" y=\"" << bar_y + bar_h + 16 << "\" text-anchor=\"middle\">"
        << significant(t, 3) << "</text>\n";
  }
  out << "<text x=\"" << bar_x << "\" y=\"" << bar_y - 4 << "\">contact force F_n (N/mm): line width and colour</text>\n";
  }
  double kx = bar_x + bar_w + 40, ky = ly + 30;
  auto key = [&](const std::string& colour, const std::string& text, bool dashed) {
    out << "<line x1=\"" << kx << "\" y1=\"" << ky - 4 << "\" x2=\"" << kx + 22 << "\" y2=\"" << ky - 4 << "\" stroke=\"" << colour
        << "\" stroke-width=\"2\"" << (dashed ? " stroke-dasharray=\"4 2\"" : "") << "/>\n<text x=\"" << kx + 28 << "\" y=\"" << ky
        << "\">" << text << "</text>\n";
    ky += 16;
  };
  if (p_mm > 0) {
    const double s = round_down(p_max);
    key("#d62728", "direct force (eq. 2)", false);
    key("#1f77b4", "skin force (eq. 1)", false);
    arrow(out, Canvas{0, 0, 1, 0}, {kx, -(ky + 2)}, {1, 0}, s * p_mm * c.scale, "#444", 1.6);
    out << "<text x=\"" << kx + s * p_mm * c.scale + 8 << "\" y=\"" << ky + 6 << "\">" << significant(s) << " N/mm</text>\n";
    ky += 18;
  }
  kx += 230, ky = ly + 30;
  if (!f.loads.empty()) key("#2ca02c", "point load", false);
  if (!f.reactions.empty()) key("#9467bd", "support reaction", false);
  if (l_mm > 0) {
    const double s = round_down(l_max);
    arrow(out, Canvas{0, 0, 1, 0}, {kx, -(ky + 2)}, {1, 0}, s * l_mm * c.scale, "#444", 2.0);
    out << "<text x=\"" << kx + s * l_mm * c.scale + 8 << "\" y=\"" << ky + 6 << "\">" << significant(s) << " N/mm</text>\n";
    ky += 18;
  }
  if (!f.membrane.empty()) key("#e6770b", "membrane, width by tension (max " + significant(t_max, 3) + " N/mm)", false);
  if (!f.opened.empty()) key("#d62728", "opened contact (×)", true);
  if (any_tension) key("#d62728", "would pull (tension)", true);
  if (any_held) {
    out << "<circle cx=\"" << kx + 11 << "\" cy=\"" << ky - 4 << "\" r=\"6\" fill=\"#9a9a9a\" stroke=\"#999\"/>\n<text x=\"" << kx + 28
        << "\" y=\"" << ky << "\">held (support)</text>\n";
  }
  out << "</svg>\n";
}

void write_network_svg(const std::filesystem::path& file, const NetworkFigure& figure) {
  io::write_file_atomically(file, [&](std::ostream& out) { render_network_svg(figure, out); });
}

}  // namespace vac::output
