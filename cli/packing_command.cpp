// `vacuumatics packing triangle|hexagon|beam|square`: a regular packing, its skin prestress and its
// contact forces by truss equilibrium (linear network, rigid geometry or a linear contact stiffness).
#include <cmath>
#include <iostream>

#include "analytic/disk_csv.hpp"
#include "analytic/input_error.hpp"
#include "analytic/packing_generators.hpp"
#include "analytic/truss_solve.hpp"
#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/json_writer.hpp"
#include "io/svg_writer.hpp"
#include "io/text_table.hpp"

namespace vac::cli {
namespace {

struct PackingOptions {
  std::string kind;
  std::size_t rings = 1, rows = 0, cols = 0;
  bool shift_even_rows = false, json = false;
  double rp = 50, pv = 0.1, rs = 50;
  std::string law = "rigid", svg, csv;
};

Packing make_packing(const PackingOptions& o) {
  if (o.kind == "triangle") return triangle_packing(o.rp);
  if (o.kind == "hexagon") return hexagon_packing(o.rings, o.rp);
  if (o.kind == "beam" || o.kind == "square") {
    if (o.rows < 1) throw InputError("--rows = " + std::to_string(o.rows) + ": must be at least 1");
    if (o.cols < 1) throw InputError("--cols = " + std::to_string(o.cols) + ": must be at least 1");
    if (o.kind == "square") return square_packing(o.rows, o.cols, o.rp);
    return beam_packing(o.rows, o.cols, o.rp, o.shift_even_rows ? RowOffset::shift_even_rows : RowOffset::shift_odd_rows);
  }
  throw InputError("packing kind '" + o.kind + "': use triangle, hexagon, beam or square");
}

void write_svg(const std::string& file, const Packing& p, const NetworkSolution& s) {
  io::BoundingBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Disk& d : p)
    box = {std::min(box.x_min, d.centre.x - d.radius), std::min(box.y_min, d.centre.y - d.radius),
           std::max(box.x_max, d.centre.x + d.radius), std::max(box.y_max, d.centre.y + d.radius)};
  io::SvgWriter svg(box, 900);
  for (const Disk& d : p) svg.circle(d.centre.x, d.centre.y, d.radius, "#bbb", "none", 0.7);
  for (const ContactForce& c : s.contacts) {
    const double width = 0.5 + 8.0 * std::fabs(c.normal_force) / s.max_contact_force;  // width ~ force
    svg.line(p[c.i].centre.x, p[c.i].centre.y, p[c.j].centre.x, p[c.j].centre.y, c.tension ? "red" : "black", width);
  }
  svg.text_px(10, 18, "contact forces: line width proportional to F_n (max " + io::fixed(s.max_contact_force) +
                          " N/mm); red: tension");
  io::write_file_atomically(file, [&](std::ostream& out) { svg.write(out); });
}

void run_packing(const PackingOptions& o) {
  require_positive_finite("--pv", o.pv, "MPa");
  require_positive_finite("--rs", o.rs, "mm");
  const Packing p = make_packing(o);
  const std::vector<Contact> contacts = find_contacts(p);
  const NetworkSolution s = solve_linear_network(p, contacts, skin_prestress_loads(p, o.rs, o.pv));
  if (!o.csv.empty()) io::write_file_atomically(o.csv, [&](std::ostream& out) { write_disks_csv(out, p); });
  if (!o.svg.empty()) write_svg(o.svg, p, s);
  if (o.json) {
    io::JsonWriter w(std::cout);
    w.begin_object().key("particles").begin_array();
    for (std::size_t i = 0; i < p.size(); ++i)
      w.begin_object().field("i", i).field("x", p[i].centre.x).field("y", p[i].centre.y).field("r", p[i].radius)
          .field("fx", s.prestress[i].x).field("fy", s.prestress[i].y).end_object();
    w.end_array().key("contacts").begin_array();
    for (const ContactForce& c : s.contacts)
      w.begin_object().field("i", c.i).field("j", c.j).field("F_n", c.normal_force).end_object();
    w.end_array().end_object();
    std::cout << '\n';
    return;
  }
  std::cout << o.kind << ": " << p.size() << " particles, " << s.contacts.size() << " contacts; R_p = "
            << io::fixed(o.rp) << " mm, R_s = " << io::fixed(o.rs) << " mm, P_v = " << io::fixed(o.pv)
            << " MPa; law " << o.law << " (linear network)\n";
  io::TextTable t;
  for (auto [h, u] : {std::pair{"i", ""}, {"j", ""}, {"F_n", "[N/mm]"}, {"", ""}}) t.add_column(h, u);
  for (const ContactForce& c : s.contacts)
    t.add_row({std::to_string(c.i), std::to_string(c.j), io::fixed(c.normal_force), c.tension ? "TENSION" : ""});
  t.print(std::cout);
  io::TextTable q;
  for (auto [h, u] : {std::pair{"i", ""}, {"fx", "[N/mm]"}, {"fy", "[N/mm]"}}) q.add_column(h, u);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (norm(s.prestress[i]) > 0) q.add_row({std::to_string(i), io::fixed(s.prestress[i].x), io::fixed(s.prestress[i].y)});
  std::cout << "prestress on the edge particles:\n";
  q.print(std::cout);
  std::cout << "largest force residual " << io::fixed(s.max_residual, 3) << " N/mm ("
            << io::fixed(s.max_residual / s.max_contact_force, 3) << " of the largest contact force)"
            << (s.has_tension ? "; WARNING: some contacts would have to carry tension" : "") << '\n';
}

}  // namespace

void add_packing_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PackingOptions>();
  CLI::App* cmd = app.add_subcommand("packing", "A regular packing and its contact forces by truss equilibrium");
  cmd->add_option("kind", o->kind, "triangle, hexagon, beam, or square (a mechanism: reported, not solved)")->required();
  cmd->add_option("--rings", o->rings, "hexagon: rings around the centre disk (1: 7 disks)");
  cmd->add_option("--rows", o->rows, "beam: rows");
  cmd->add_option("--cols", o->cols, "beam: columns");
  cmd->add_flag("--shift-even-rows", o->shift_even_rows, "beam: shift rows 0, 2, ... instead of 1, 3, ...");
  cmd->add_option("--rp", o->rp, "particle radius R_p [mm]")->capture_default_str();
  cmd->add_option("--pv", o->pv, "vacuum pressure P_v [MPa]")->capture_default_str();
  cmd->add_option("--rs", o->rs, "skin radius R_s [mm]")->capture_default_str();
  cmd->add_option("--law", o->law, "rigid (equal axial stiffness) or linear (a linear contact law's stiffness)")
      ->check(CLI::IsMember({"rigid", "linear"}))->capture_default_str();
  cmd->add_flag("--json", o->json, "print {particles: [...], contacts: [{i, j, F_n}]}, compression positive");
  cmd->add_option("--svg", o->svg, "draw the centre-line grid, line width proportional to force");
  cmd->add_option("--csv", o->csv, "write the disks as x,y,r (the input of `vacuumatics skin`)");
  cmd->callback([o, &exit_code] {
    run_packing(*o);
    exit_code = 0;
  });
}

}  // namespace vac::cli
