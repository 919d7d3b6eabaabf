// vacuumatics.calc: eqs. 1-7 for one edge particle, over NumPy arrays that broadcast against each other
// as NumPy's own operators do. Every element is evaluated in C++ by the same functions as `calc`.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "analytic/edge_particle.hpp"
#include "core/input_error.hpp"
#include "python/bindings.hpp"

namespace vac::python {
namespace {

// The inputs broadcast to one shape and made contiguous; `scalar` when every input was a scalar, so the
// results are returned as floats.
struct Broadcast {
  std::vector<DoubleArray> inputs;
  std::vector<py::ssize_t> shape;
  std::size_t size = 1;
  bool scalar = true;
};

Broadcast broadcast(const std::vector<py::object>& values) {
  const py::module_ np = py::module_::import("numpy");
  Broadcast b;
  py::list arrays;
  for (const py::object& v : values) {
    DoubleArray a = DoubleArray::ensure(v);
    if (!a) throw InputError("calc: every argument must be a number or an array of numbers");
    if (a.ndim() > 0) b.scalar = false;
    arrays.append(a);
  }
  const py::list views = np.attr("broadcast_arrays")(*arrays);
  for (const py::handle v : views) b.inputs.push_back(DoubleArray::ensure(np.attr("ascontiguousarray")(v)));
  const DoubleArray& first = b.inputs.front();
  for (py::ssize_t d = 0; d < first.ndim(); ++d) b.shape.push_back(first.shape(d));
  b.size = static_cast<std::size_t>(first.size());
  return b;
}

// One output column per key, filled element by element.
class Columns {
public:
  Columns(const Broadcast& b, std::vector<const char*> keys) : b_(b), keys_(std::move(keys)) {
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      arrays_.emplace_back(b_.shape);
      data_.push_back(arrays_.back().mutable_data());
    }
  }
  double* operator[](std::size_t key) { return data_[key]; }
  py::dict result() const {
    py::dict d;
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      if (b_.scalar)
        d[keys_[k]] = arrays_[k].data()[0];
      else
        d[keys_[k]] = arrays_[k];
    }
    return d;
  }

private:
  const Broadcast& b_;
  std::vector<const char*> keys_;
  std::vector<py::array_t<double>> arrays_;
  std::vector<double*> data_;  // the arrays' storage, looked up once
};

// An error at one element of a sweep names it; a scalar call keeps the command line's message.
[[noreturn]] void rethrow_at(const InputError& e, const Broadcast& b, std::size_t element) {
  if (b.scalar) throw;
  throw InputError(std::string(e.what()) + " (at flat index " + std::to_string(element) + " of the broadcast inputs)");
}

enum Key {
  R_s_ij,
  R_s_ik,
  gamma,
  gamma_deg,
  beta_ij,
  beta_ik,
  alpha,
  F_dir,
  F_s_ij,
  F_s_ik,
  F_indir,
  F_v,
  F_bisector,
  F_across,
  M
};
const std::vector<const char*> general_keys = {"R_s_ij",  "R_s_ik", "gamma",      "gamma_deg", "beta_ij",
                                               "beta_ik", "alpha",  "F_dir",      "F_s_ij",    "F_s_ik",
                                               "F_indir", "F_v",    "F_bisector", "F_across",  "M"};

void store(Columns& c, std::size_t e, const EdgeParticleForces& f, double Rs_ij, double Rs_ik) {
  c[R_s_ij][e] = Rs_ij;
  c[R_s_ik][e] = Rs_ik;
  c[gamma][e] = f.angles.gamma;
  c[gamma_deg][e] = f.angles.gamma * 180 / std::numbers::pi;
  c[beta_ij][e] = f.angles.beta_ij;
  c[beta_ik][e] = f.angles.beta_ik;
  c[alpha][e] = f.angles.alpha;
  c[F_dir][e] = f.F_dir;
  c[F_s_ij][e] = f.F_s_ij;
  c[F_s_ik][e] = f.F_s_ik;
  c[F_indir][e] = f.F_indir;
  c[F_v][e] = f.F_v;
  c[F_bisector][e] = f.F_bisector;
  c[F_across][e] = f.F_across;
  c[M][e] = f.M;
}

// The regular form is symmetric: beta_ij = beta_ik, F_s_ij = F_s_ik, and F_across and M vanish, so only
// the distinct values are returned (fewer arrays to fill: a sweep's cost is mostly fresh memory).
py::dict regular(const py::object& R_p, const py::object& P_v, const py::object& R_s, const py::object& gamma_rad) {
  const Broadcast b = broadcast({R_p, P_v, R_s, gamma_rad});
  enum RegularKey { r_beta, r_alpha, r_F_dir, r_F_s, r_F_indir, r_F_v, r_F_n };
  Columns c(b, {"beta", "alpha", "F_dir", "F_s", "F_indir", "F_v", "F_n"});
  const double *rp = b.inputs[0].data(), *pv = b.inputs[1].data(), *rs = b.inputs[2].data(), *g = b.inputs[3].data();
  for (std::size_t e = 0; e < b.size; ++e) {
    try {
      const RegularEdgeForces r = evaluate_regular_edge_particle(rp[e], g[e], rs[e], pv[e]);
      c[r_beta][e] = r.forces.angles.beta_ij;
      c[r_alpha][e] = r.forces.angles.alpha;
      c[r_F_dir][e] = r.forces.F_dir;
      c[r_F_s][e] = r.forces.F_s_ij;
      c[r_F_indir][e] = r.forces.F_indir;
      c[r_F_v][e] = r.forces.F_v;
      c[r_F_n][e] = g[e] < std::numbers::pi ? r.F_n : NAN;
    } catch (const InputError& error) {
      rethrow_at(error, b, e);
    }
  }
  return c.result();
}

py::dict general(const py::object& R_i, const py::object& R_j, const py::object& R_k, const py::object& d_ij,
                 const py::object& d_ik, const py::object& d_jk, const py::object& Rs_ij, const py::object& Rs_ik,
                 const py::object& P_v) {
  const Broadcast b = broadcast({R_i, R_j, R_k, d_ij, d_ik, d_jk, Rs_ij, Rs_ik, P_v});
  Columns c(b, general_keys);
  std::vector<const double*> in;
  for (const DoubleArray& a : b.inputs) in.push_back(a.data());
  for (std::size_t e = 0; e < b.size; ++e) {
    try {
      const EdgeParticleGeometry g{in[0][e], in[1][e], in[2][e], in[3][e], in[4][e], in[5][e], in[6][e], in[7][e]};
      require_packing_overlap(g.R_i, g.R_j, g.d_ij, "d_ij");
      require_packing_overlap(g.R_i, g.R_k, g.d_ik, "d_ik");
      store(c, e, evaluate_edge_particle(g, in[8][e]), g.Rs_ij, g.Rs_ik);
    } catch (const InputError& error) {
      rethrow_at(error, b, e);
    }
  }
  return c.result();
}

}  // namespace

void bind_calc(py::module_& m) {
  py::module_ calc = m.def_submodule("calc", "The closed forms of one edge particle (the paper's eqs. 1-7).");
  calc.def("regular", &regular, py::arg("R_p"), py::arg("P_v"), py::arg("R_s"), py::arg("gamma") = std::numbers::pi / 3,
           R"(Regular edge particle: equal disks of radius R_p [mm] touching both skin neighbours at the
configuration angle gamma [rad, default pi/3], one skin radius R_s [mm], vacuum pressure P_v [MPa].

Arguments are numbers or NumPy arrays; they broadcast against each other. Returns a dict of floats
(all arguments scalar) or of arrays of the broadcast shape: beta (= beta_ij = beta_ik), alpha (eq. 6)
[rad]; F_dir (eq. 2), F_s (eq. 1, both skin forces), F_indir (eq. 5), F_v (eq. 4) [N/mm]; and
F_n = F_v / (2 cos(gamma/2)) [N/mm], the contact force of the paper's triangle (NaN for gamma >= pi,
where two contacts cannot balance F_v). By symmetry the force across the bisector and the torque M
vanish. The values are those `vacuumatics calc --json` prints under beta_ij, alpha, F_dir, F_s_ij,
F_indir, F_v and F_n. ValueError names the argument and, in a sweep, the element.)");
  calc.def("general", &general, py::arg("R_i"), py::arg("R_j"), py::arg("R_k"), py::arg("d_ij"), py::arg("d_ik"),
           py::arg("d_jk"), py::arg("Rs_ij"), py::arg("Rs_ik"), py::arg("P_v"),
           R"(General edge particle i between its skin neighbours j and k: radii R_i, R_j, R_k [mm], centre
distances d_ij, d_ik, d_jk [mm], skin radii Rs_ij, Rs_ik [mm] of the arcs i-j and i-k, P_v [MPa].

Broadcasts like calc.regular and returns the keys of `vacuumatics calc --json`: R_s_ij, R_s_ik
[mm]; gamma, beta_ij, beta_ik, alpha [rad]; gamma_deg [deg]; F_dir, F_s_ij, F_s_ik, F_indir, F_v,
F_bisector, F_across [N/mm]; M [N mm/mm]. F_bisector is the component along
the outward bisector of the covered arc (-F_v), F_across the one across it towards the i-k end, M
counter-clockwise positive. Overlaps beyond 10 % of the smaller radius are refused.)");
}

}  // namespace vac::python
