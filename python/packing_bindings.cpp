// vacuumatics.packing and vacuumatics.truss: the generators of `vacuumatics packing` and the contact
// forces of a packing under its skin's prestress by truss equilibrium.
#include <string>
#include <vector>

#include "analytic/contact_network.hpp"
#include "analytic/packing_generators.hpp"
#include "core/input_error.hpp"
#include "python/bindings.hpp"
#include "skin/packing_forces.hpp"

namespace vac::python {
namespace {

py::dict contacts_dict(const std::vector<Contact>& contacts) {
  std::vector<std::size_t> i(contacts.size()), j(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c) i[c] = contacts[c].i, j[c] = contacts[c].j;
  py::dict d;
  d["i"] = to_array(i);
  d["j"] = to_array(j);
  return d;
}

py::dict packing(const std::string& kind, double R_p, long long rings, long long rows, long long cols, long long count,
                 double r_min, double r_max, long long seed, bool shift_even_rows, bool allow_square) {
  PackingRequest q;
  q.kind = kind;
  q.radius_mm = R_p;
  q.rings = rings;
  q.rows = rows;
  q.columns = cols;
  q.count = count;
  q.r_min_mm = r_min;
  q.r_max_mm = r_max;
  q.seed = seed;
  q.shift_even_rows = shift_even_rows;
  q.allow_square = allow_square;
  Packing disks;
  std::vector<Contact> contacts;
  {
    py::gil_scoped_release release;
    disks = generate_packing(q, "");
    contacts = find_contacts(disks);
  }
  py::dict out;
  add_disks(out, disks);
  out["contacts"] = contacts_dict(contacts);
  return out;
}

py::dict truss(const DoubleArray& x, const DoubleArray& y, const DoubleArray& r, double P_v, double R_s,
               const std::string& law, double kn, double young, double poisson, double depth) {
  require_positive_finite("P_v", P_v, "MPa");
  require_positive_finite("R_s", R_s, "mm");
  const Packing disks = disks_from_arrays(x, y, r);
  NetworkLawSpec spec;
  spec.law = parse_network_law(law, "law");
  spec.kn_MPa = kn;
  spec.hertz = {young, poisson, depth};
  std::vector<Contact> contacts;
  PackingForces solved;
  {
    py::gil_scoped_release release;
    contacts = find_contacts(disks);
    solved = solve_packing_forces(disks, contacts, R_s, P_v, spec);
  }
  const NetworkSolution& s = solved.network;
  std::vector<std::size_t> i(s.contacts.size()), j(s.contacts.size());
  std::vector<double> F_n(s.contacts.size());
  std::vector<bool> tension(s.contacts.size());
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    i[c] = s.contacts[c].i;
    j[c] = s.contacts[c].j;
    F_n[c] = s.contacts[c].normal_force;
    tension[c] = s.contacts[c].tension;
  }
  py::dict out;
  out["law"] = network_law_name(spec.law);
  out["i"] = to_array(i);
  out["j"] = to_array(j);
  out["F_n"] = to_array(F_n);
  py::array_t<bool> t(static_cast<py::ssize_t>(tension.size()));
  for (std::size_t c = 0; c < tension.size(); ++c) t.mutable_data()[c] = tension[c];
  out["tension"] = t;
  if (!solved.linearized.empty()) out["F_n_linearized"] = to_array(solved.linearized);
  out["prestress"] = to_array(s.prestress);
  py::dict geometry;
  add_disks(geometry, solved.geometry);
  out["geometry"] = geometry;
  out["max_residual"] = s.max_residual;
  out["max_contact_force"] = s.max_contact_force;
  out["statically_determinate"] = s.statically_determinate;
  out["has_tension"] = s.has_tension;
  out["newton_iterations"] = solved.iterations;
  return out;
}

}  // namespace

void bind_packing(py::module_& m) {
  m.def("packing", &packing, py::arg("kind"), py::kw_only(), py::arg("R_p") = 50.0, py::arg("rings") = 1,
        py::arg("rows") = 0, py::arg("cols") = 0, py::arg("count") = 50, py::arg("r_min") = 20.0,
        py::arg("r_max") = 60.0, py::arg("seed") = 1, py::arg("shift_even_rows") = false,
        py::arg("allow_square") = false,
        R"(A packing by name, as `vacuumatics packing` builds it (numbering in docs/generators.md).

kind: "triangle", "hexagon" (rings around the centre disk), "beam" (rows x cols, odd rows shifted, or
even ones with shift_even_rows), "cluster" (count disks of radii uniform in [r_min, r_max] mm, grown
from seed) or "square" (a mechanism, only with allow_square). R_p: radius [mm] of the regular packings.

Returns a dict: x, y, r [mm], and contacts: i, j (touching pairs, i < j).)");
  m.def("truss", &truss, py::arg("x"), py::arg("y"), py::arg("r"), py::arg("P_v"), py::arg("R_s"), py::kw_only(),
        py::arg("law") = "rigid", py::arg("kn") = 1e4, py::arg("young") = 3000.0, py::arg("poisson") = 0.35,
        py::arg("depth") = 0.0,
        R"(The contact forces of a packing under the prestress of its skin at a uniform R_s [mm] and P_v [MPa],
by truss equilibrium, as `vacuumatics packing --law` computes them.

law: "rigid" (equal axial stiffness, the undeformed geometry), "linear" (springs of kn [MPa = N/mm per
mm of overlap]) or "hertz" (the static state on the deformed geometry: young [MPa], poisson, depth
[mm], 0 for the pair's mean diameter).

Returns a dict: law; i, j, F_n [N/mm, compression positive], tension (bool: the contact would have to
pull); F_n_linearized [N/mm] (hertz only: the network linearised at the static state); prestress
((n, 2) [N/mm] on every particle); geometry (x, y, r of the solved state [mm]); max_residual,
max_contact_force [N/mm]; statically_determinate; has_tension; newton_iterations.)");
}

}  // namespace vac::python
