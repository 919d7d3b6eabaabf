// `vacuumatics packing triangle|hexagon|beam|square`: a regular packing, its skin prestress and its
// contact forces by truss equilibrium (linear network, rigid geometry or a linear contact stiffness).
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "analytic/packing_generators.hpp"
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
#include "skin/packing_forces.hpp"

namespace vac::cli {
namespace {

struct PackingOptions {
  std::string kind;
  long long rings = 1, rows = 0, cols = 0;
  bool shift_even_rows = false, json = false, allow_square = false, numbers = false;
  long long count = 50, seed = 1;
  double rmin = 20, rmax = 60;
  double kn = 1e4, young = 3000, poisson = 0.35, depth = 0;
  double rp = 50, pv = 0.1, rs = 50;
  std::string law = "rigid", svg, csv;
};

PackingRequest packing_request(const PackingOptions& o) {
  PackingRequest q;
  q.kind = o.kind;
  q.radius_mm = o.rp;
  q.rings = o.rings;
  q.rows = o.rows;
  q.columns = o.cols;
  q.shift_even_rows = o.shift_even_rows;
  q.count = o.count;
  q.r_min_mm = o.rmin;
  q.r_max_mm = o.rmax;
  q.seed = o.seed;
  q.allow_square = o.allow_square;
  return q;
}

void write_svg(const std::string& file, const Packing& p, const NetworkSolution& s, double skin_radius, double pressure,
               const std::string& what, bool numbers) {
  output::NetworkFigure f;
  f.numbers = numbers;
  f.title = what + ": " + count_of(s.contacts.size(), "contact", "contacts") + ", the largest F_n " +
            significant(s.max_contact_force, 4) + " N/mm";
  f.particles = p;
  for (const ContactForce& c : s.contacts) f.contacts.push_back({c.i, c.j, c.normal_force, c.tension});
  output::add_skin(f, compute_skin(p, skin_radius, pressure), p);
  output::write_network_svg(file, f);
}

NetworkLawSpec network_law(const PackingOptions& o) {
  NetworkLawSpec law;
  law.law = parse_network_law(o.law, "--law");
  if (law.law == NetworkLaw::linear) require_positive_finite("--kn", o.kn, "MPa");
  law.kn_MPa = o.kn;
  law.hertz = {o.young, o.poisson, o.depth};
  return law;
}

void run_packing(const PackingOptions& o) {
  require_positive_finite("--pv", o.pv, "MPa");
  require_positive_finite("--rs", o.rs, "mm");
  warn(vacuum_pressure_warning(o.pv, "--pv"));
  const Packing p = generate_packing(packing_request(o), "--");
  if (!o.csv.empty()) io::write_file_atomically(o.csv, [&](std::ostream& out) { write_disks_csv(out, p); });
  const std::vector<Contact> contacts = find_contacts(p);
  const PackingForces solved = solve_packing_forces(p, contacts, o.rs, o.pv, network_law(o));
  const NetworkSolution& s = solved.network;
  if (!o.svg.empty()) write_svg(o.svg, solved.geometry, s, o.rs, o.pv, o.kind + " (law " + o.law + ")", o.numbers);
  if (o.json) {
    io::JsonWriter w(std::cout);
    w.begin_object().field("law", o.law).key("particles").begin_array();
    for (std::size_t i = 0; i < p.size(); ++i)
      w.begin_object()
          .field("i", i)
          .field("x", solved.geometry[i].centre.x)
          .field("y", solved.geometry[i].centre.y)
          .field("r", p[i].radius)
          .field("fx", s.prestress[i].x)
          .field("fy", s.prestress[i].y)
          .end_object();
    w.end_array().key("contacts").begin_array();
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      w.begin_object().field("i", s.contacts[c].i).field("j", s.contacts[c].j).field("F_n", s.contacts[c].normal_force);
      if (!solved.linearized.empty()) w.field("F_n_linearized", solved.linearized[c]);
      w.field("tension", s.contacts[c].tension).end_object();
    }
    w.end_array()
        .field("max_residual", s.max_residual)
        .field("statically_determinate", s.statically_determinate)
        .end_object();
    std::cout << '\n';
    return;
  }
  std::cout << o.kind << ": " << count_of(p.size(), "particle", "particles") << ", "
            << count_of(s.contacts.size(), "contact", "contacts") << "; R_p = " << significant(o.rp)
            << " mm, R_s = " << significant(o.rs) << " mm, P_v = " << significant(o.pv) << " MPa\n"
            << io::wrapped("law " + o.law +
                           (o.law == "hertz" ? ": the static state on the deformed geometry (" +
                                                   count_of(static_cast<std::size_t>(solved.iterations), "Newton step",
                                                            "Newton steps") +
                                                   "), and the linearised network on the undeformed geometry"
                                             : ": a linear network on the undeformed geometry"))
            << (s.statically_determinate
                    ? "statically determinate (2N - 3 contacts): equilibrium alone fixes the forces\n"
                    : "hyperstatic: the forces depend on the contact stiffnesses\n");
  io::TextTable t;
  t.add_column("i", "");
  t.add_column("j", "");
  t.add_column("F_n", "[N/mm]");
  if (!solved.linearized.empty()) t.add_column("F_n linearised", "[N/mm]");
  t.add_column("", "");
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    std::vector<std::string> row{std::to_string(s.contacts[c].i), std::to_string(s.contacts[c].j),
                                 significant(s.contacts[c].normal_force)};
    if (!solved.linearized.empty()) row.push_back(significant(solved.linearized[c]));
    row.push_back(s.contacts[c].tension ? "TENSION" : "");
    t.add_row(row);
  }
  t.print(std::cout);
  io::TextTable q;
  for (auto [h, u] : {std::pair{"i", ""}, {"fx", "[N/mm]"}, {"fy", "[N/mm]"}}) q.add_column(h, u);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (norm(s.prestress[i]) > 0)
      q.add_row({std::to_string(i), significant(s.prestress[i].x), significant(s.prestress[i].y)});
  std::cout << "prestress on the edge particles:\n";
  q.print(std::cout);
  std::cout << "largest force residual " << significant(s.max_residual, 3) << " N/mm ("
            << significant(s.max_residual / s.max_contact_force, 3) << " of the largest contact force)"
            << (s.has_tension ? "; WARNING: some contacts would have to carry tension: the skin cannot hold the "
                                "packing together there"
                              : "")
            << '\n';
}

}  // namespace

void add_packing_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PackingOptions>();
  CLI::App* cmd = app.add_subcommand("packing", "A regular packing and its contact forces by truss equilibrium");
  cmd->add_option("kind", o->kind, "triangle, hexagon, beam, cluster, or square (a mechanism: reported, not solved)")
      ->required();
  cmd->add_option("--count", o->count, "cluster: disks")
      ->check(CLI::Range(1LL, static_cast<long long>(max_packing_particles)));
  cmd->add_option("--rmin", o->rmin, "cluster: smallest radius [mm]")->capture_default_str();
  cmd->add_option("--rmax", o->rmax, "cluster: largest radius [mm]")->capture_default_str();
  cmd->add_option("--seed", o->seed, "cluster: random seed")->check(CLI::Range(0LL, 1LL << 62));
  const auto most = static_cast<long long>(max_packing_particles);
  cmd->add_option("--rings", o->rings, "hexagon: rings around the centre disk (1: 7 disks)")
      ->check(CLI::Range(1LL, static_cast<long long>(max_hexagon_rings)));
  cmd->add_option("--rows", o->rows, "beam: rows")->check(CLI::Range(1LL, most));
  cmd->add_option("--cols", o->cols, "beam: columns")->check(CLI::Range(1LL, most));
  cmd->add_flag("--shift-even-rows", o->shift_even_rows, "beam: shift rows 0, 2, ... instead of 1, 3, ...");
  cmd->add_option("--rp", o->rp, "particle radius R_p [mm]")->capture_default_str();
  cmd->add_option("--pv", o->pv, "vacuum pressure P_v [MPa]")->capture_default_str();
  cmd->add_option("--rs", o->rs, "skin radius R_s [mm]")->capture_default_str();
  cmd->add_option(
         "--law", o->law,
         "rigid (equal axial stiffness), linear (spring k_n), or hertz (static state on the deformed geometry)")
      ->check(CLI::IsMember({"rigid", "linear", "hertz"}))
      ->capture_default_str();
  cmd->add_option("--kn", o->kn, "linear law: normal stiffness k_n [N/mm per mm of overlap = MPa]")
      ->capture_default_str();
  cmd->add_option("--young", o->young, "hertz: Young's modulus E [MPa]")->capture_default_str();
  cmd->add_option("--poisson", o->poisson, "hertz: Poisson's ratio")->capture_default_str();
  cmd->add_option("--depth", o->depth, "hertz: layer depth [mm] (0: the pair's mean diameter)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            return end == v.c_str() || *end != 0 ? "'" + v + "' is not a number"
                   : x >= 0                      ? std::string()
                                                 : "must not be negative";
          },
          "NONNEGATIVE"));
  cmd->add_flag("--allow-square", o->allow_square, "build the square packing (a mechanism: the solver says so)");
  cmd->add_flag("--json", o->json, "print {particles: [...], contacts: [{i, j, F_n}]}, compression positive");
  cmd->add_option("--svg", o->svg, "draw the contact network, the skin and its forces");
  cmd->add_flag("--numbers", o->numbers, "--svg: label every particle with its index");
  cmd->add_option("--csv", o->csv, "write the disks as x,y,r (the input of `vacuumatics skin`)");
  cmd->callback([o, &exit_code] {
    run_packing(*o);
    exit_code = 0;
  });
}

}  // namespace vac::cli
