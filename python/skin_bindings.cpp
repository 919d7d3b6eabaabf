// vacuumatics.skin: the skin of any disk packing at a given R_s, or at the R_s of a skin length or of an
// elastic skin, as `vacuumatics skin` computes it; the results as NumPy arrays.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "python/bindings.hpp"
#include "skin/compute.hpp"
#include "skin/length_solve.hpp"

namespace vac::python {
namespace {

py::dict skin(const DoubleArray& x, const DoubleArray& y, const DoubleArray& r, double P_v, std::optional<double> R_s,
              std::optional<double> length, std::optional<double> ea, std::optional<double> rest_length) {
  const int modes = R_s.has_value() + length.has_value() + (ea.has_value() || rest_length.has_value());
  if (modes != 1) throw InputError("skin: give exactly one of R_s, length, or ea with rest_length");
  require_positive_finite("P_v", P_v, "MPa");
  const Packing disks = disks_from_arrays(x, y, r);
  double radius = 0;
  int iterations = 0;
  if (length) {
    const SkinRadiusSolution s = skin_radius_for_length(disks, *length);
    radius = s.skin_radius;
    iterations = s.iterations;
  } else if (ea || rest_length) {
    if (!ea || !rest_length) throw InputError("skin: ea and rest_length go together");
    const SkinRadiusSolution s = skin_radius_for_elastic_skin(disks, *ea, *rest_length, P_v);
    radius = s.skin_radius;
    iterations = s.iterations;
  } else {
    require_positive_finite("R_s", *R_s, "mm");
    radius = *R_s;
  }
  const Skin s = compute_skin(disks, radius, P_v);

  py::dict out;
  out["R_s"] = radius;
  out["brent_iterations"] = iterations;
  out["length"] = s.perimeter;
  out["area"] = s.area;
  out["P_v"] = P_v;

  const std::size_t n = s.edge_particles.size();
  std::vector<std::size_t> index(n);
  std::vector<double> alpha(n), torque(n);
  std::vector<Vec2> direct(n), skin_force(n), total(n);
  for (std::size_t k = 0; k < n; ++k) {
    const ParticlePrestress& p = s.edge_particles[k];
    index[k] = p.particle;
    alpha[k] = p.alpha;
    direct[k] = p.direct;
    skin_force[k] = p.skin;
    total[k] = p.total;
    torque[k] = p.torque;
  }
  py::dict edges;
  edges["i"] = to_array(index);
  edges["alpha"] = to_array(alpha);
  edges["direct"] = to_array(direct);
  edges["skin"] = to_array(skin_force);
  edges["force"] = to_array(total);
  edges["torque"] = to_array(torque);
  out["edges"] = edges;

  const std::size_t a = s.arcs.size();
  std::vector<std::size_t> from(a), to(a);
  std::vector<Vec2> centre(a);
  std::vector<double> arc_radius(a), angle(a), tension(a);
  for (std::size_t k = 0; k < a; ++k) {
    from[k] = s.arcs[k].from;
    to[k] = s.arcs[k].to;
    centre[k] = s.arcs[k].centre;
    arc_radius[k] = s.arcs[k].radius;
    angle[k] = s.arcs[k].angle;
    tension[k] = s.arcs[k].tension;
  }
  py::dict arcs;
  arcs["from"] = to_array(from);
  arcs["to"] = to_array(to);
  arcs["centre"] = to_array(centre);
  arcs["radius"] = to_array(arc_radius);
  arcs["angle"] = to_array(angle);
  arcs["tension"] = to_array(tension);
  out["arcs"] = arcs;

  const std::size_t c = s.covered.size();
  std::vector<std::size_t> particle(c);
  std::vector<double> start(c), covered_alpha(c);
  std::vector<Vec2> start_point(c), end_point(c);
  for (std::size_t k = 0; k < c; ++k) {
    particle[k] = s.covered[k].particle;
    start[k] = s.covered[k].theta_start;
    covered_alpha[k] = s.covered[k].alpha;
    start_point[k] = s.covered[k].start_point;
    end_point[k] = s.covered[k].end_point;
  }
  py::dict covered;
  covered["particle"] = to_array(particle);
  covered["theta_start"] = to_array(start);
  covered["alpha"] = to_array(covered_alpha);
  covered["start_point"] = to_array(start_point);
  covered["end_point"] = to_array(end_point);
  out["covered"] = covered;
  return out;
}

}  // namespace

void bind_skin(py::module_& m) {
  m.def("skin", &skin, py::arg("x"), py::arg("y"), py::arg("r"), py::arg("P_v"), py::kw_only(),
        py::arg("R_s") = py::none(), py::arg("length") = py::none(), py::arg("ea") = py::none(),
        py::arg("rest_length") = py::none(),
        R"(The skin of a disk packing (the Atmospheric Pressure Model), as `vacuumatics skin` computes it.

x, y, r: 1-D arrays of the disks' centres and radii [mm]; P_v: vacuum pressure [MPa]. Give exactly one
of R_s [mm] (a uniform skin radius), length [mm] (an inextensible skin of that length: R_s solved by
Brent), or ea [N/mm per mm of depth] with rest_length [mm] (an elastic skin, T = EA (L - L0)/L0 = R_s P_v).

Returns a dict: R_s [mm], brent_iterations, length [mm], area [mm^2], P_v [MPa];
edges: i (particle index), alpha [rad], direct, skin, force ((n, 2) [N/mm]), torque [N mm/mm], one row
per edge particle in index order; arcs: from, to, centre ((n, 2) [mm]), radius [mm], angle [rad],
tension [N/mm], one per skin arc in counter-clockwise order; covered: particle, theta_start, alpha
[rad], start_point, end_point [mm], one per covered arc.)");
}

}  // namespace vac::python
