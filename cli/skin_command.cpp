// `vacuumatics skin DISKS.csv --pv P (--rs R | --length L | --ea EA --rest-length L0)`: the skin of a
// packing, its edge particles and their prestress, as a table, JSON or an SVG like Fig. 4.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "cli/commands.hpp"
#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "core/plausibility.hpp"
#include "io/atomic_file.hpp"
#include "io/disk_csv.hpp"
#include "io/json_writer.hpp"
#include "io/text_table.hpp"
#include "io/text_wrap.hpp"
#include "output/network_figure.hpp"
#include "skin/compute.hpp"
#include "skin/length_solve.hpp"

namespace vac::cli {
namespace {

struct SkinOptions {
  std::string disks_file;
  double pv = NAN, rs = NAN, length = NAN, ea = NAN, rest_length = NAN;
  bool json = false, numbers = false;
  std::string svg;
};

void write_svg(const std::string& file, const Packing& disks, const Skin& skin, bool numbers) {
  output::NetworkFigure f;
  f.numbers = numbers;
  f.title = "skin at R_s = " + significant(skin.arcs.empty() ? 0 : skin.arcs[0].radius) +
            " mm, P_v = " + significant(skin.pressure) +
            " MPa: " + count_of(skin.edge_particles.size(), "edge particle", "edge particles");
  f.particles = disks;
  output::add_skin(f, skin, disks);
  output::write_network_svg(file, f);
}

void run_skin(const SkinOptions& o) {
  const int modes =
      std::isfinite(o.rs) + std::isfinite(o.length) + (std::isfinite(o.ea) || std::isfinite(o.rest_length));
  if (modes != 1) throw InputError("skin: give exactly one of --rs, --length, or --ea with --rest-length");
  require_positive_finite("--pv", o.pv, "MPa");
  warn(vacuum_pressure_warning(o.pv, "--pv"));
  const Packing disks = read_disks_csv(o.disks_file);
  double rs = o.rs;
  std::string how = "given";
  if (std::isfinite(o.length)) {
    const SkinRadiusSolution s = skin_radius_for_length(disks, o.length);
    rs = s.skin_radius;
    how = "from --length " + significant(o.length, 10) + " mm in " + std::to_string(s.iterations) + " Brent steps";
  } else if (std::isfinite(o.ea) || std::isfinite(o.rest_length)) {
    if (!std::isfinite(o.ea) || !std::isfinite(o.rest_length))
      throw InputError("skin: --ea and --rest-length go together");
    const SkinRadiusSolution s = skin_radius_for_elastic_skin(disks, o.ea, o.rest_length, o.pv);
    rs = s.skin_radius;
    how = "elastic skin, T = EA (L - L0)/L0 = R_s P_v, in " + std::to_string(s.iterations) + " Brent steps";
  } else {
    require_positive_finite("--rs", rs, "mm");
  }
  const Skin skin = compute_skin(disks, rs, o.pv);
  if (!o.svg.empty()) write_svg(o.svg, disks, skin, o.numbers);
  if (o.json) {
    io::JsonWriter w(std::cout);
    w.begin_object().field("R_s", rs).field("perimeter", skin.perimeter).field("area", skin.area);
    w.key("edges").begin_array();
    for (const ParticlePrestress& p : skin.edge_particles)
      w.begin_object()
          .field("i", p.particle)
          .field("alpha", p.alpha)
          .field("fx", p.total.x)
          .field("fy", p.total.y)
          .field("torque", p.torque)
          .end_object();
    w.end_array().end_object();
    std::cout << '\n';
    return;
  }
  std::cout << io::wrapped(count_of(disks.size(), "disk", "disks") + ", " +
                           count_of(skin.edge_particles.size(), "edge particle", "edge particles") + ", " +
                           count_of(skin.covered.size(), "covered arc", "covered arcs") +
                           "; R_s = " + significant(rs, 10) + " mm (" + how + "), P_v = " + significant(o.pv) + " MPa");
  io::TextTable t;
  for (auto [h, u] : {std::pair{"i", ""},
                      {"α", "[rad]"},
                      {"F_v;dir", "[N/mm]"},
                      {"F_v;indir", "[N/mm]"},
                      {"|F|", "[N/mm]"},
                      {"M_s", "[N·mm/mm]"}})
    t.add_column(h, u);
  Vec2 sum;
  double magnitude = 0;
  for (const ParticlePrestress& p : skin.edge_particles) {
    t.add_row({std::to_string(p.particle), significant(p.alpha), significant(norm(p.direct)), significant(norm(p.skin)),
               significant(norm(p.total)), significant(p.torque)});
    sum += p.total;
    magnitude += norm(p.total);
  }
  t.print(std::cout);
  std::cout << "totals: sum F = (" << significant(sum.x, 3) << ", " << significant(sum.y, 3)
            << ") N/mm, sum |F| = " << significant(magnitude) << " N/mm\n"
            << "skin: length " << significant(skin.perimeter, 10) << " mm, enclosed area " << significant(skin.area, 10)
            << " mm^2\n";
}

}  // namespace

void add_skin_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SkinOptions>();
  CLI::App* cmd = app.add_subcommand("skin", "The skin of a disk packing (CSV x,y,r in mm) and its prestress forces");
  cmd->add_option("disks", o->disks_file, "CSV file with header x,y,r (mm)")->required();
  cmd->add_option("--pv", o->pv, "vacuum pressure P_v [MPa]")->required();
  cmd->add_option("--rs", o->rs, "uniform skin radius R_s [mm]");
  cmd->add_option("--length", o->length, "skin length L [mm]: solve for R_s (inextensible skin)");
  cmd->add_option("--ea", o->ea, "elastic skin: axial stiffness EA [N/mm per mm of depth]");
  cmd->add_option("--rest-length", o->rest_length, "elastic skin: rest length L0 [mm]");
  cmd->add_flag("--json", o->json, "print {R_s, perimeter, area, edges: [{i, alpha, fx, fy, torque}]}");
  cmd->add_flag("--numbers", o->numbers, "--svg: label every particle with its index");
  cmd->add_option("--svg", o->svg, "draw particles, skin, direct (red) and skin (blue) forces");
  cmd->callback([o, &exit_code] {
    run_skin(*o);
    exit_code = 0;
  });
}

}  // namespace vac::cli
