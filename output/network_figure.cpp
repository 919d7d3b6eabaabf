#include "output/network_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/number_format.hpp"
#include "dem/figure_keys.hpp"
#include "dem/membrane_view.hpp"
#include "io/atomic_file.hpp"
#include "io/svg_plot.hpp"
#include "output/network_raster.hpp"
#include "skin/outline.hpp"

namespace vac::output {
namespace {

// A sequential scale for compressive forces, light to dark (viridis' stops): 0 -> the smallest, 1 ->
// the largest force.
std::string colour_at(double t) {
  static const double stops[][3] = {{253, 231, 37}, {94, 201, 98}, {33, 145, 140}, {59, 82, 139}, {68, 1, 84}};
  t = (t >= 0 ? std::min(t, 1.0) : 0.0) * 4;  // NaN -> 0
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
  if (!(v > 0) || !std::isfinite(v)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= v) return m * decade;
  return decade;
}

struct Canvas {
  double x_min, y_max, scale, margin;  // mm, mm, px per mm, px
  // Halves: p.x - x_min overflows for coordinates near +-1.8e308.
  double px(Vec2 p) const { return margin + (0.5 * p.x - 0.5 * x_min) * (2 * scale); }
  double py(Vec2 p) const { return margin + (0.5 * y_max - 0.5 * p.y) * (2 * scale); }
};

void arrow(std::ostream& out, const Canvas& c, Vec2 at, Vec2 v, double mm_per_unit, const std::string& colour,
           double width) {
  const Vec2 tip = at + mm_per_unit * v;
  const double x0 = c.px(at), y0 = c.py(at), x1 = c.px(tip), y1 = c.py(tip);
  const double len = std::hypot(x1 - x0, y1 - y0);
  if (len < 0.5) return;
  const double ux = (x1 - x0) / len, uy = (y1 - y0) / len, head = std::min(7.0, 0.4 * len);
  out << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x1 << "\" y2=\"" << y1 << "\" stroke=\"" << colour
      << "\" stroke-width=\"" << width << "\"/>\n<polygon fill=\"" << colour << "\" points=\"" << x1 << ',' << y1 << ' '
      << x1 - head * ux + 0.5 * head * uy << ',' << y1 - head * uy - 0.5 * head * ux << ' '
      << x1 - head * ux - 0.5 * head * uy << ',' << y1 - head * uy + 0.5 * head * ux << "\"/>\n";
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

NetworkFigure network_of(const dem::Snapshot& s, const std::string& title, const dem::Snapshot* reference,
                         double magnification) {
  NetworkFigure f;
  f.title = title;
  auto shown = [&](std::size_t i) {
    return reference && i < reference->size()
               ? reference->position[i] + magnification * (s.position[i] - reference->position[i])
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
  f.held.assign(s.held.begin(), s.held.end());
  for (const dem::ModelFigures& m : s.models) {
    for (const auto& [name, line] : m.polylines)
      if (name == dem::figure::skin_outline_mm) {
        std::vector<Vec2> points;
        for (Vec2 p : line) points.push_back(moved(p));
        f.outline.push_back(points);
      }
    for (const auto& [name, arrows] : m.arrows) {
      std::vector<NetworkArrow>* to = name == dem::figure::direct_force_N_per_mm ? &f.direct
                                      : name == dem::figure::skin_force_N_per_mm ? &f.skin
                                                                                 : nullptr;
      if (to)
        for (const dem::FigureArrow& a : arrows) to->push_back({moved(a.at), a.vector});
    }
  }
  if (const auto m = dem::membrane_view(s)) {
    for (Vec2 p : m->beads) f.membrane.push_back(moved(p));
    f.membrane_tension = m->tension;
    f.bead_first = m->first, f.bead_count = m->beads.size();
  }
  const std::vector<Vec2> loads = s.particle_vector_sum(dem::figure::point_load_N_per_mm), reactions = s.reactions();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (norm(loads[i]) > 0) f.loads.push_back({shown(i), loads[i]});
    if (norm(reactions[i]) > 0) f.reactions.push_back({shown(i), reactions[i]});
  }
  return f;
}

namespace {

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool drawable(const Disk& d) { return finite(d.centre) && std::isfinite(d.radius) && d.radius > 0; }

// The contact forces' one scale for colour and width, over the finite compressive forces drawn.
struct ForceScale {
  double lo = INFINITY, hi = 0;  // N/mm
  std::size_t drawn = 0, not_finite = 0;
  bool uniform() const { return drawn > 0 && hi - lo <= uniform_force_width * hi; }
  // 0 at the smallest force, 1 at the largest; every force of a uniform network mid-scale. NaN -> 0.
  double t(double force) const {
    if (uniform()) return 0.5;
    const double u = (force - lo) / (hi - lo);
    return u >= 0 ? std::min(u, 1.0) : 0.0;
  }
};

ForceScale force_scale(const NetworkFigure& f) {
  ForceScale s;
  for (const NetworkContact& k : f.contacts) {
    if (k.tension) continue;
    if (!std::isfinite(k.force)) {
      ++s.not_finite;
      continue;
    }
    if (k.force > 0) s.lo = std::min(s.lo, k.force), s.hi = std::max(s.hi, k.force), ++s.drawn;
  }
  if (s.drawn == 0) s.lo = 0, s.hi = 1;
  return s;
}

// A round length for the scale bar: the largest 1, 2 or 5 x 10^k mm at or below `v`.
double round_length(double v) { return v > 0 && std::isfinite(v) ? round_down(v) : 1.0; }

// The largest finite arrow (0 if none): arrows with a non-finite end or force are not drawn.
double largest_arrow(std::initializer_list<const std::vector<NetworkArrow>*> lists) {
  double m = 0;
  for (const auto* list : lists)
    for (const NetworkArrow& a : *list)
      if (finite(a.at) && finite(a.force) && std::isfinite(norm(a.force))) m = std::max(m, norm(a.force));
  return m;
}

std::string escaped(const std::string& text) {
  std::string o;
  for (char ch : text) o += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
  return o;
}

}  // namespace

namespace {

// Where the drawing goes: its extent over what can be drawn, the canvas, the force scale.
struct NetworkLayout {
  double half_w = 0, half_h = 0, r_mean = 1, drawing_h = 0;
  std::size_t drawn_particles = 0;
  Canvas canvas{0, 0, 1, 0};
  ForceScale forces;
  bool raster = false;  // above max_vector_particles the drawing is pixels (output/network_raster.hpp)
};

constexpr double figure_width = 960, figure_margin = 20, figure_max_height = 1600;

NetworkLayout layout_of(const NetworkFigure& f) {
  NetworkLayout l;
  // The drawing's extent, over what can be drawn (non-finite particles are counted and named below).
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, r_sum = 0;
  for (const Disk& d : f.particles) {
    if (!drawable(d)) continue;
    x0 = std::min(x0, d.centre.x - d.radius), x1 = std::max(x1, d.centre.x + d.radius);
    y0 = std::min(y0, d.centre.y - d.radius), y1 = std::max(y1, d.centre.y + d.radius);
    r_sum += d.radius, ++l.drawn_particles;
  }
  l.r_mean = l.drawn_particles ? r_sum / static_cast<double>(l.drawn_particles) : 1.0;
  for (const auto& line : f.outline)
    for (Vec2 p : line)
      if (finite(p)) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 > y0)) y0 = 0, y1 = 1;
  // Room for the arrows; halves wherever a span could overflow (coordinates near 1.8e308).
  x0 -= 2 * l.r_mean, x1 += 2 * l.r_mean, y0 -= 2 * l.r_mean, y1 += 2 * l.r_mean;
  l.half_w = 0.5 * x1 - 0.5 * x0, l.half_h = 0.5 * y1 - 0.5 * y0;
  const double scale = std::min((figure_width - 2 * figure_margin) / (2 * l.half_w),
                                (figure_max_height - 2 * figure_margin) / (2 * l.half_h));  // px per mm
  l.canvas = Canvas{x0, y1, scale, figure_margin};
  l.drawing_h = 2 * l.half_h * scale + 2 * figure_margin;
  l.forces = force_scale(f);
  l.raster = l.drawn_particles > max_vector_particles;
  return l;
}

// What the legend shows: which holds and marks occur, and the arrows' scales (mm per N/mm).
struct LegendNeeds {
  bool any_tension = false, any_support = false, any_roller_x = false, any_roller_y = false, any_rotation = false;
  double p_max = 0, l_max = 0, p_mm = 0, l_mm = 0;  // prestress and load arrows: largest (N/mm), mm per N/mm
  double t_max = 0;                                 // the membrane's largest tension (N/mm): its scale of widths
  int keys = 0;
};

bool is_bead(const NetworkFigure& f, std::size_t i) { return i >= f.bead_first && i < f.bead_first + f.bead_count; }

LegendNeeds legend_needs(const NetworkFigure& f, const NetworkLayout& l) {
  LegendNeeds n;
  n.any_tension = std::any_of(f.contacts.begin(), f.contacts.end(), [](const NetworkContact& k) { return k.tension; });
  for (std::size_t i = 0; i < f.held.size() && i < f.particles.size(); ++i) {
    if (is_bead(f, i)) continue;
    const std::uint8_t h = f.held[i];
    n.any_support |= (h & 3) == 3, n.any_roller_x |= (h & 3) == 1, n.any_roller_y |= (h & 3) == 2,
        n.any_rotation |= (h & 4) != 0;
  }
  n.p_max = largest_arrow({&f.direct, &f.skin}), n.l_max = largest_arrow({&f.loads, &f.reactions});
  n.p_mm = n.p_max > 0 ? 1.5 * l.r_mean / n.p_max : 0, n.l_mm = n.l_max > 0 ? 3 * l.r_mean / n.l_max : 0;
  n.keys = 2 * (n.p_mm > 0) + !f.loads.empty() + !f.reactions.empty() + !f.membrane.empty() + !f.opened.empty() +
           n.any_tension + n.any_support + n.any_roller_x + n.any_roller_y + n.any_rotation + (f.bead_count > 0) +
           (l.forces.not_finite > 0);
  for (double t : f.membrane_tension)
    if (std::isfinite(t)) n.t_max = std::max(n.t_max, t);
  return n;
}

// The figure written in the paper's style, one part after another: the drawing (pixels, or particles,
// contacts, openings, outline, membrane, arrows and numbers as vectors), the scale bar, the legend's
// colour bar and keys, and the notes on what was left out.
class NetworkSvg {
public:
  NetworkSvg(const NetworkFigure& f, std::ostream& out)
      : f_(f), out_(out), l_(layout_of(f)), c_(l_.canvas), n_(legend_needs(f, l_)) {}
  void render();

private:
  bool both_drawable(const NetworkContact& k) const {
    return k.i < f_.particles.size() && k.j < f_.particles.size() && drawable(f_.particles[k.i]) &&
           drawable(f_.particles[k.j]);
  }
  void raster_drawing();
  void particles();
  void contacts();
  void openings();
  void outline();
  void membrane();
  void arrows();
  void numbers();
  void scale_bar();
  void colour_bar(double ly);
  void keys(double ly);
  void notes(double H, std::size_t not_drawn);

  const NetworkFigure& f_;
  std::ostream& out_;
  const NetworkLayout l_;
  const Canvas& c_;
  const LegendNeeds n_;
  static constexpr double bar_w = 260, bar_h = 10;
};

void NetworkSvg::raster_drawing() {
  std::vector<RasterLine> lines;
  for (const NetworkContact& k : f_.contacts)
    if (both_drawable(k) && !k.tension && std::isfinite(k.force) && k.force > 0) {
      const Vec2 a = f_.particles[k.i].centre, b = f_.particles[k.j].centre;
      lines.push_back({{c_.px(a), c_.py(a)}, {c_.px(b), c_.py(b)}, l_.forces.t(k.force)});
    }
  for (const auto& line : f_.outline)
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
      if (finite(line[k]) && finite(line[k + 1]))
        lines.push_back({{c_.px(line[k]), c_.py(line[k])}, {c_.px(line[k + 1]), c_.py(line[k + 1])}, -1});
  out_ << "<image x=\"0\" y=\"0\" width=\"" << figure_width << "\" height=\"" << std::ceil(l_.drawing_h) << "\" href=\""
       << network_png_data_uri(static_cast<int>(figure_width), static_cast<int>(std::ceil(l_.drawing_h)), lines,
                               colour_at)
       << "\"/>\n";
}

// Particles: a support (x and y held) dark with a ground triangle under it, a roller (one direction held)
// with its guide on the held side, a rotation lock as a small square at the centre; a bead chain's beads
// in the membrane's colour, whatever they hold.
void NetworkSvg::particles() {
  for (std::size_t i = 0; i < f_.particles.size(); ++i) {
    const Disk& d = f_.particles[i];
    if (!drawable(d)) continue;
    const std::uint8_t h = i < f_.held.size() && !is_bead(f_, i) ? f_.held[i] : 0;
    const double cx = c_.px(d.centre), cy = c_.py(d.centre), r = d.radius * c_.scale;
    const bool support = (h & 3) == 3;
    out_ << "<circle cx=\"" << cx << "\" cy=\"" << cy << "\" r=\"" << r << "\" fill=\""
         << (is_bead(f_, i) ? "#fde3c8"
             : support      ? "#9a9a9a"
                            : "#f2f2f2")
         << "\" stroke=\"" << (is_bead(f_, i) ? "#e6770b" : "#999") << "\" stroke-width=\"0.7\"/>\n";
    const double g = std::max(4.0, 0.6 * r);  // the symbols' size (px)
    if (support)
      out_ << "<polygon points=\"" << cx << ',' << cy + r << ' ' << cx - g << ',' << cy + r + g << ' ' << cx + g << ','
           << cy + r + g << "\" fill=\"#555\"/>\n";
    else if ((h & 3) == 1)  // x held: a vertical guide left of the disk
      out_ << "<line x1=\"" << cx - r - 2 << "\" y1=\"" << cy - g << "\" x2=\"" << cx - r - 2 << "\" y2=\"" << cy + g
           << "\" stroke=\"#555\" stroke-width=\"2.5\"/>\n";
    else if ((h & 3) == 2)  // y held: a horizontal guide under it
      out_ << "<line x1=\"" << cx - g << "\" y1=\"" << cy + r + 2 << "\" x2=\"" << cx + g << "\" y2=\"" << cy + r + 2
           << "\" stroke=\"#555\" stroke-width=\"2.5\"/>\n";
    if (h & 4) {
      const double q = std::clamp(0.25 * r, 1.5, 5.0);
      out_ << "<rect x=\"" << cx - q << "\" y=\"" << cy - q << "\" width=\"" << 2 * q << "\" height=\"" << 2 * q
           << "\" fill=\"#555\"/>\n";
    }
  }
}

// Contacts: width and colour by F_n on one scale.
void NetworkSvg::contacts() {
  const double max_px = std::clamp(0.35 * l_.r_mean * c_.scale, 2.0, 12.0);
  for (const NetworkContact& k : f_.contacts) {
    if (!both_drawable(k)) continue;
    const Vec2 a = f_.particles[k.i].centre, b = f_.particles[k.j].centre;
    const std::string line = "<line x1=\"" + std::to_string(c_.px(a)) + "\" y1=\"" + std::to_string(c_.py(a)) +
                             "\" x2=\"" + std::to_string(c_.px(b)) + "\" y2=\"" + std::to_string(c_.py(b)) + "\"";
    if (k.tension) {
      out_ << line << " stroke=\"#d62728\" stroke-width=\"2\" stroke-dasharray=\"5 3\"/>\n";
    } else if (!std::isfinite(k.force)) {
      out_ << line << " stroke=\"#000\" stroke-width=\"1.5\" stroke-dasharray=\"1 2\"/>\n";
    } else if (k.force > 0) {
      const double t = l_.forces.t(k.force);
      out_ << line << " stroke=\"" << colour_at(t) << "\" stroke-width=\"" << 0.8 + (max_px - 0.8) * t
           << "\" stroke-linecap=\"round\"/>\n";
    }
  }
}

void NetworkSvg::openings() {
  for (const auto& [i, j] : f_.opened) {
    if (i >= f_.particles.size() || j >= f_.particles.size() || !drawable(f_.particles[i]) ||
        !drawable(f_.particles[j]))
      continue;
    const Vec2 a = f_.particles[i].centre, b = f_.particles[j].centre, m = 0.5 * (a + b);
    out_ << "<line x1=\"" << c_.px(a) << "\" y1=\"" << c_.py(a) << "\" x2=\"" << c_.px(b) << "\" y2=\"" << c_.py(b)
         << "\" stroke=\"#d62728\" stroke-width=\"1.2\" stroke-dasharray=\"2 3\"/>\n<text x=\"" << c_.px(m) << "\" y=\""
         << c_.py(m) + 5
         << "\" text-anchor=\"middle\" fill=\"#d62728\" font-size=\"14\" font-weight=\"bold\">×</text>\n";
  }
}

void NetworkSvg::outline() {
  for (const auto& line : f_.outline) {
    out_ << "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"1.4\" points=\"";
    for (Vec2 p : line)
      if (finite(p)) out_ << c_.px(p) << ',' << c_.py(p) << ' ';
    out_ << "\"/>\n";
  }
}

// The membrane: each segment's width by its tension, on a scale of its own.
void NetworkSvg::membrane() {
  for (std::size_t k = 0; k < f_.membrane.size(); ++k) {
    const Vec2 a = f_.membrane[k], b = f_.membrane[(k + 1) % f_.membrane.size()];
    if (!finite(a) || !finite(b)) continue;
    const double tension = k < f_.membrane_tension.size() ? f_.membrane_tension[k] : 0.0;
    const double t = n_.t_max > 0 && tension > 0 ? std::min(tension / n_.t_max, 1.0) : 0.0;
    out_ << "<line x1=\"" << c_.px(a) << "\" y1=\"" << c_.py(a) << "\" x2=\"" << c_.px(b) << "\" y2=\"" << c_.py(b)
         << "\" stroke=\"#e6770b\" stroke-width=\"" << 0.6 + 3.4 * t << "\" stroke-linecap=\"round\"/>\n";
  }
}

// Arrows: prestress on one scale (the largest 1.5 mean radii long), loads and reactions on another.
void NetworkSvg::arrows() {
  auto draw = [&](const std::vector<NetworkArrow>& list, double mm, const char* colour, double w, bool ending_at) {
    for (const NetworkArrow& a : list)
      if (finite(a.at) && finite(a.force) && std::isfinite(norm(a.force)))
        arrow(out_, c_, ending_at ? a.at - mm * a.force : a.at, a.force, mm, colour, w);
  };
  draw(f_.direct, n_.p_mm, "#d62728", 1.6, false);
  draw(f_.skin, n_.p_mm, "#1f77b4", 1.6, false);
  draw(f_.loads, n_.l_mm, "#2ca02c", 2.4, true);
  draw(f_.reactions, n_.l_mm, "#9467bd", 2.4, true);
}

// Particle numbers on top of everything, with a white halo so lines do not hide them.
void NetworkSvg::numbers() {
  if (!f_.numbers) return;
  for (std::size_t i = 0; i < f_.particles.size(); ++i)
    if (drawable(f_.particles[i]))
      out_ << "<text x=\"" << c_.px(f_.particles[i].centre) << "\" y=\"" << c_.py(f_.particles[i].centre) + 5
           << "\" text-anchor=\"middle\" font-size=\"" << std::clamp(0.6 * f_.particles[i].radius * c_.scale, 8.0, 15.0)
           << "\" font-weight=\"bold\" fill=\"#111\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" << i
           << "</text>\n";
}

// The length scale bar, bottom left of the drawing: a round length near a fifth of the width.
void NetworkSvg::scale_bar() {
  const double bar_mm = round_length(0.2 * 2 * l_.half_w), bar_px = bar_mm * c_.scale, bx = figure_margin,
               by = l_.drawing_h - 8;
  out_ << "<line x1=\"" << bx << "\" y1=\"" << by << "\" x2=\"" << bx + bar_px << "\" y2=\"" << by
       << "\" stroke=\"#222\" stroke-width=\"2\"/>\n<line x1=\"" << bx << "\" y1=\"" << by - 4 << "\" x2=\"" << bx
       << "\" y2=\"" << by + 4 << "\" stroke=\"#222\"/>\n<line x1=\"" << bx + bar_px << "\" y1=\"" << by - 4
       << "\" x2=\"" << bx + bar_px << "\" y2=\"" << by + 4 << "\" stroke=\"#222\"/>\n<text x=\"" << bx + bar_px + 6
       << "\" y=\"" << by + 4 << "\">" << significant(bar_mm) << " mm</text>\n";
}

// The colour bar of F_n with its ticks (or, for forces equal to within uniform_force_width, one colour
// and one width, said so).
void NetworkSvg::colour_bar(double ly) {
  const ForceScale& forces = l_.forces;
  const double bar_x = figure_margin, bar_y = ly + 34;
  if (forces.drawn > 0 && forces.uniform()) {
    out_ << "<rect x=\"" << bar_x << "\" y=\"" << bar_y << "\" width=\"" << 40 << "\" height=\"" << bar_h
         << "\" fill=\"" << colour_at(0.5) << "\" stroke=\"#666\" stroke-width=\"0.5\"/>\n<text x=\"" << bar_x
         << "\" y=\"" << bar_y - 4 << "\">contact force F_n (" << f_.force_unit << ")</text>\n"
         << "<text x=\"" << bar_x + 48 << "\" y=\"" << bar_y + 9 << "\">all "
         << count_of(forces.drawn, "contact", "contacts") << ": " << significant(0.5 * forces.lo + 0.5 * forces.hi, 6)
         << " " << f_.force_unit << " (equal to within " << significant(100 * uniform_force_width)
         << " %: one colour)</text>\n";
  } else if (forces.drawn > 0) {
    out_ << "<defs><linearGradient id=\"fn\">";
    for (int k = 0; k <= 8; ++k)
      out_ << "<stop offset=\"" << k / 8.0 << "\" stop-color=\"" << colour_at(k / 8.0) << "\"/>";
    out_ << "</linearGradient></defs>\n<rect x=\"" << bar_x << "\" y=\"" << bar_y << "\" width=\"" << bar_w
         << "\" height=\"" << bar_h << "\" fill=\"url(#fn)\" stroke=\"#666\" stroke-width=\"0.5\"/>\n";
    // The ends labelled with the smallest and largest force, the nice ticks between them where they do
    // not crowd an end or each other; every label with the digits its neighbours need to differ.
    const std::vector<double> ticks = io::nice_ticks(forces.lo, forces.hi, 4);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : forces.hi - forces.lo;
    std::vector<std::pair<double, std::string>> labels = {{forces.lo, io::tick_label(forces.lo, step / 10)},
                                                          {forces.hi, io::tick_label(forces.hi, step / 10)}};
    double last_x = bar_x;
    for (double t : ticks) {
      const double x = bar_x + bar_w * forces.t(t);
      if (t <= forces.lo || t >= forces.hi || x - last_x < 44 || bar_x + bar_w - x < 44) continue;
      labels.push_back({t, io::tick_label(t, step)});
      last_x = x;
    }
    for (const auto& [t, text] : labels) {
      const double x = bar_x + bar_w * forces.t(t);
      out_ << "<line x1=\"" << x << "\" y1=\"" << bar_y + bar_h << "\" x2=\"" << x << "\" y2=\"" << bar_y + bar_h + 4
           << "\" stroke=\"#333\"/>\n<text x=\"" << x << "\" y=\"" << bar_y + bar_h + 16 << "\" text-anchor=\"middle\">"
           << text << "</text>\n";
    }
    out_ << "<text x=\"" << bar_x << "\" y=\"" << bar_y - 4 << "\">contact force F_n (" << f_.force_unit
         << "): " << (l_.raster ? "colour" : "line width and colour") << "</text>\n";
  }
}

// Keys: a sample and its text, in two columns right of the colour bar; an arrow key carries its scale.
void NetworkSvg::keys(double ly) {
  const double bar_x = figure_margin;
  int placed = 0;
  auto next_key = [&](double& kx, double& ky) {
    kx = bar_x + bar_w + 36 + (placed % 2) * 320.0, ky = ly + 30 + (placed / 2) * 18.0;
    ++placed;
  };
  auto key = [&](const std::string& colour, const std::string& text, const char* dash) {
    double kx, ky;
    next_key(kx, ky);
    out_ << "<line x1=\"" << kx << "\" y1=\"" << ky - 4 << "\" x2=\"" << kx + 22 << "\" y2=\"" << ky - 4
         << "\" stroke=\"" << colour << "\" stroke-width=\"2\""
         << (dash ? std::string(" stroke-dasharray=\"") + dash + "\"" : "") << "/>\n<text x=\"" << kx + 28 << "\" y=\""
         << ky << "\">" << text << "</text>\n";
  };
  auto arrow_key = [&](const char* colour, const std::string& text, double largest, double mm, double w) {
    double kx, ky;
    next_key(kx, ky);
    const double value = round_down(largest), length_px = std::min(value * mm * c_.scale, 90.0);
    arrow(out_, Canvas{0, 0, 1, 0}, {kx, -(ky - 4)}, {1, 0}, length_px, colour, w);
    out_ << "<text x=\"" << kx + length_px + 6 << "\" y=\"" << ky << "\">" << text << ": "
         << significant(length_px / (mm * c_.scale)) << " " << f_.force_unit << "</text>\n";
  };
  auto symbol_key = [&](const std::string& svg, const std::string& text) {
    double kx, ky;
    next_key(kx, ky);
    std::string shape = svg;
    for (const char* xy : {"@X", "@Y"})
      for (std::size_t at; (at = shape.find(xy)) != std::string::npos;)
        shape.replace(at, 2, std::to_string(xy[1] == 'X' ? kx + 11 : ky - 4));
    out_ << shape << "<text x=\"" << kx + 28 << "\" y=\"" << ky << "\">" << text << "</text>\n";
  };
  const bool raster = l_.raster;
  if (n_.p_mm > 0 && !raster) {
    arrow_key("#d62728", "direct force (eq. 2)", n_.p_max, n_.p_mm, 1.6);
    arrow_key("#1f77b4", "skin force (eq. 1)", n_.p_max, n_.p_mm, 1.6);
  }
  if (!f_.loads.empty() && n_.l_mm > 0 && !raster) arrow_key("#2ca02c", "point load", n_.l_max, n_.l_mm, 2.4);
  if (!f_.reactions.empty() && n_.l_mm > 0 && !raster) arrow_key("#9467bd", "support reaction", n_.l_max, n_.l_mm, 2.4);
  if (!f_.membrane.empty())
    key("#e6770b", "membrane, width by tension (max " + significant(n_.t_max, 3) + " N/mm)", nullptr);
  if (f_.bead_count > 0)
    symbol_key("<circle cx=\"@X\" cy=\"@Y\" r=\"5\" fill=\"#fde3c8\" stroke=\"#e6770b\"/>\n", "membrane bead");
  if (!f_.opened.empty()) key("#d62728", "opened contact (×)", "4 2");
  if (n_.any_tension) key("#d62728", "would pull (tension)", "5 3");
  if (l_.forces.not_finite > 0)
    key("#000", std::to_string(l_.forces.not_finite) + " contact force(s) not finite", "1 2");
  if (n_.any_support)
    symbol_key("<circle cx=\"@X\" cy=\"@Y\" r=\"6\" fill=\"#9a9a9a\" stroke=\"#999\"/>\n", "support (x and y held)");
  if (n_.any_roller_x)
    symbol_key("<circle cx=\"@X\" cy=\"@Y\" r=\"6\" fill=\"#f2f2f2\" stroke=\"#999\"/>\n",
               "roller (x held, y free): guide at its side");
  if (n_.any_roller_y)
    symbol_key("<circle cx=\"@X\" cy=\"@Y\" r=\"6\" fill=\"#f2f2f2\" stroke=\"#999\"/>\n",
               "roller (y held, x free): guide under it");
  if (n_.any_rotation)
    symbol_key("<rect x=\"@X\" y=\"@Y\" width=\"6\" height=\"6\" fill=\"#555\"/>\n", "rotation held (square)");
}

void NetworkSvg::notes(double H, std::size_t not_drawn) {
  if (l_.raster)
    out_ << "<text x=\"" << figure_margin << "\" y=\"" << H - (not_drawn ? 24 : 8)
         << "\" font-size=\"11\" fill=\"#555\">" << l_.drawn_particles << " particles (over " << max_vector_particles
         << "): drawn as pixels, each contact one pixel in its force's colour; particles and arrows left out</text>\n";
  if (not_drawn)
    out_ << "<text x=\"" << figure_margin << "\" y=\"" << H - 8
         << "\" font-size=\"11\" fill=\"#555\">not drawn: " << not_drawn
         << " particle(s) whose position or radius is not finite</text>\n";
}

void NetworkSvg::render() {
  const std::size_t not_drawn = f_.particles.size() - l_.drawn_particles;
  const double legend_h = std::max(110.0, 52.0 + 18.0 * std::ceil(n_.keys / 2.0)) + (not_drawn ? 16 : 0) +
                          (l_.drawn_particles > max_vector_particles ? 16 : 0),
               H = l_.drawing_h + legend_h;
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
       << figure_width << "\" height=\"" << H << "\" viewBox=\"0 0 " << figure_width << ' ' << H
       << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (l_.raster) {
    raster_drawing();
  } else {
    particles();
    contacts();
    openings();
    outline();
    membrane();
    arrows();
    numbers();
  }
  scale_bar();
  // The legend: the title, the colour bar, then the keys in two columns.
  const double ly = l_.drawing_h + 8;
  out_ << "<text x=\"" << figure_margin << "\" y=\"" << ly + 12 << "\" font-size=\"14\">" << escaped(f_.title)
       << "</text>\n";
  colour_bar(ly);
  keys(ly);
  notes(H, not_drawn);
  out_ << "</svg>\n";
}

}  // namespace

void render_network_svg(const NetworkFigure& f, std::ostream& out) { NetworkSvg(f, out).render(); }

void write_network_svg(const std::filesystem::path& file, const NetworkFigure& figure) {
  io::write_file_atomically(file, [&](std::ostream& out) { render_network_svg(figure, out); });
}

}  // namespace vac::output
