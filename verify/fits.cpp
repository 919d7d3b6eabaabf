#include "verify/fits.hpp"

#include "verify/table_quantities.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <nlopt.hpp>
#include <numbers>
#include <stdexcept>

#include "analytic/edge_particle.hpp"
#include "core/input_error.hpp"
#include "skin/compute.hpp"
#include "skin/hertz_network.hpp"
#include "skin/prestress_loads.hpp"

namespace vac::verify {
namespace {

template <class F>
double objective_adapter(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms pass no gradient
  return (*static_cast<F*>(data))(std::vector<double>(x, x + n));
}

}  // namespace

TableRowFit fit_table_row(double R_p, double P_v, const std::map<std::string, PrintedValue>& row) {
  // Printed numbers enter the least squares; printed symbols (alpha = pi) are exact, so they are
  // equality constraints, not data with a tiny sigma (which would make the problem stiff).
  std::vector<std::string> data_names, exact_names;
  std::vector<double> data_value, data_sigma, exact_value;
  for (const auto& [q, v] : row) {
    // Checked here: inside NLopt's callbacks an InputError would only read as a failed evaluation.
    if (!is_table_quantity(q))
      throw InputError("fit: unknown quantity '" + q + "' (known: " + table_quantity_names + ")");
    if (v.symbolic) {
      exact_names.push_back(q);
      exact_value.push_back(v.value);
    } else {
      data_names.push_back(q);
      data_value.push_back(v.value);
      data_sigma.push_back(v.half_unit / std::sqrt(3.0));
    }
  }
  auto model = [&](double rs, double gamma) { return evaluate_regular_edge_particle(R_p, gamma, rs, P_v); };
  auto residuals = [&](double rs, double gamma) {
    const RegularEdgeForces r = model(rs, gamma);
    Eigen::VectorXd out(static_cast<Eigen::Index>(data_names.size()));
    for (std::size_t k = 0; k < data_names.size(); ++k)
      out[static_cast<Eigen::Index>(k)] = (table_quantity(r, data_names[k]) - data_value[k]) / data_sigma[k];
    return out;
  };
  auto constraints = [&](double rs, double gamma) {
    const RegularEdgeForces r = model(rs, gamma);
    Eigen::VectorXd out(static_cast<Eigen::Index>(exact_names.size()));
    for (std::size_t k = 0; k < exact_names.size(); ++k)
      out[static_cast<Eigen::Index>(k)] = table_quantity(r, exact_names[k]) - exact_value[k];
    return out;
  };
  struct Context {
    std::function<double(double, double)> objective;
    std::function<double(double, double, std::size_t)> constraint;
    int evaluations = 0;
  } context;
  // NLopt's C++ wrapper turns a std::invalid_argument (our InputError) thrown in a callback into an
  // "invalid argument" failure, so points outside the geometry's domain return a large value instead.
  context.objective = [&](double rs, double gamma) {
    try {
      return residuals(rs, gamma).squaredNorm();
    } catch (const InputError&) {
      return 1e300;
    }
  };
  context.constraint = [&](double rs, double gamma, std::size_t k) {
    try {
      return constraints(rs, gamma)[static_cast<Eigen::Index>(k)];
    } catch (const InputError&) {
      return 1e300;
    }
  };
  const bool constrained = !exact_names.empty();
  // BOBYQA (derivative-free, bound-constrained quadratic models) when every cell is a number; COBYLA
  // (derivative-free, with the exact cells as equality constraints) otherwise.
  nlopt::opt opt(constrained ? nlopt::LN_COBYLA : nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({std::log(1e-3 * R_p), 1.0 * std::numbers::pi / 180});
  opt.set_upper_bounds({std::log(1e3 * R_p), 179.0 * std::numbers::pi / 180});
  opt.set_xtol_rel(1e-12);
  opt.set_maxeval(20000);
  opt.set_min_objective(
      [](unsigned, const double* x, double*, void* data) {
        auto* c = static_cast<Context*>(data);
        ++c->evaluations;
        return c->objective(std::exp(x[0]), x[1]);
      },
      &context);
  std::vector<std::pair<Context*, std::size_t>> constraint_data;
  for (std::size_t k = 0; k < exact_names.size(); ++k) constraint_data.emplace_back(&context, k);
  for (auto& cd : constraint_data)
    opt.add_equality_constraint(
        [](unsigned, const double* x, double*, void* data) {
          auto* p = static_cast<std::pair<Context*, std::size_t>*>(data);
          return p->first->constraint(std::exp(x[0]), x[1], p->second);
        },
        &cd, 1e-13);
  std::vector<double> x{std::log(R_p), std::numbers::pi / 2};  // start: R_s = R_p, gamma = 90 deg
  double best = 0;
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {
    // The limit of double precision on a (near-)exact fit: x is the best point found.
  }
  TableRowFit fit;
  fit.report = {constrained
                    ? "NLopt LN_COBYLA (derivative-free; exact printed symbols as equality constraints to 1e-13; "
                      "bounds R_s in [1e-3, 1e3] R_p, gamma in [1, 179] deg)"
                    : "NLopt LN_BOBYQA (derivative-free; bounds R_s in [1e-3, 1e3] R_p, gamma in [1, 179] deg)",
                "xtol_rel 1e-12 or 20000 evaluations", context.evaluations, best};
  fit.skin_radius = std::exp(x[0]);
  fit.gamma = x[1];
  // Jacobians in (R_s, gamma) by central differences.
  const double h_rs = 1e-6 * fit.skin_radius, h_g = 1e-6;
  Eigen::MatrixXd J(static_cast<Eigen::Index>(data_names.size()), 2);
  J.col(0) = (residuals(fit.skin_radius + h_rs, fit.gamma) - residuals(fit.skin_radius - h_rs, fit.gamma)) / (2 * h_rs);
  J.col(1) = (residuals(fit.skin_radius, fit.gamma + h_g) - residuals(fit.skin_radius, fit.gamma - h_g)) / (2 * h_g);
  // Parameter directions left free by the exact cells: the null space N of their Jacobian C.
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(2, 2);
  if (constrained) {
    Eigen::MatrixXd C(static_cast<Eigen::Index>(exact_names.size()), 2);
    C.col(0) =
        (constraints(fit.skin_radius + h_rs, fit.gamma) - constraints(fit.skin_radius - h_rs, fit.gamma)) / (2 * h_rs);
    C.col(1) =
        (constraints(fit.skin_radius, fit.gamma + h_g) - constraints(fit.skin_radius, fit.gamma - h_g)) / (2 * h_g);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(C);
    N = lu.kernel();
  }
  const Eigen::MatrixXd Jt = J * N;
  const Eigen::MatrixXd cov_t = (Jt.transpose() * Jt).inverse();
  const Eigen::MatrixXd covariance = N * cov_t * N.transpose();
  fit.sigma_skin_radius = std::sqrt(covariance(0, 0));
  fit.sigma_gamma = std::sqrt(covariance(1, 1));
  // Linearised response of the fit to the data, dx = -N cov_t Jt^T dr, with |dr_k| <= half_unit_k / sigma_k.
  const Eigen::MatrixXd G = N * cov_t * Jt.transpose();
  for (std::size_t k = 0; k < data_names.size(); ++k) {
    const double band = row.at(data_names[k]).half_unit / data_sigma[k];
    fit.bound_skin_radius += std::fabs(G(0, static_cast<Eigen::Index>(k))) * band;
    fit.bound_gamma += std::fabs(G(1, static_cast<Eigen::Index>(k))) * band;
  }
  const RegularEdgeForces at = model(fit.skin_radius, fit.gamma);
  for (const auto& [q, v] : row) fit.residual[q] = table_quantity(at, q) - v.value;
  return fit;
}

SkinRadiusFit fit_skin_radius_to_contact_forces(const Packing& disks, const std::vector<ContactForce>& forces,
                                                double pressure, double start_radius) {
  std::vector<Contact> contacts;
  for (const ContactForce& f : forces) contacts.push_back({f.i, f.j});
  double R_p = 0;
  for (const Disk& d : disks) R_p = std::max(R_p, d.radius);
  int evaluations = 0;
  auto objective = [&](const std::vector<double>& x) {
    ++evaluations;
    try {
      const NetworkSolution s =
          solve_linear_network(disks, contacts, skin_prestress_loads(disks, std::exp(x[0]), pressure));
      double sum = 0;
      for (std::size_t c = 0; c < forces.size(); ++c)
        sum += std::pow(s.contacts[c].normal_force - forces[c].normal_force, 2);
      return sum;
    } catch (const InputError&) {
      return HUGE_VAL;
    }
  };
  nlopt::opt opt(nlopt::LN_BOBYQA, 1);
  opt.set_lower_bounds(std::vector<double>{std::log(R_p / 100)});
  opt.set_upper_bounds(std::vector<double>{std::log(100 * R_p)});
  opt.set_xtol_rel(1e-12);
  opt.set_maxeval(2000);
  opt.set_min_objective(objective_adapter<decltype(objective)>, &objective);
  std::vector<double> x{std::log(start_radius)};
  double best = 0;
  try {
    opt.optimize(x, best);
  } catch (const nlopt::roundoff_limited&) {}
  SkinRadiusFit fit;
  fit.report = {"NLopt LN_BOBYQA (derivative-free, on ln R_s in [ln(R_p/100), ln(100 R_p)])",
                "xtol_rel 1e-12 or 2000 evaluations", evaluations, best};
  fit.skin_radius = std::exp(x[0]);
  fit.rms_residual = std::sqrt(best / static_cast<double>(forces.size()));
  return fit;
}

MembraneFit fit_membrane_radii(const Packing& disks, double base_radius, double target_length,
                               const std::vector<double>& start) {
  const SkinTopology topology = trace_skin(disks, base_radius);
  const unsigned n = static_cast<unsigned>(topology.gap_count());
  if (start.size() != n) throw InputError("membrane fit: " + std::to_string(n) + " gaps need as many start radii");
  // Radii beyond the bounds below could open a gap wider than 2 R_g; NLopt's wrapper would turn our
  // InputError into "invalid argument", so it is rethrown as a runtime error naming the fit.
  auto measure = [&](const std::vector<double>& r) {
    try {
      const Skin s = evaluate_skin(disks, topology, base_radius, 1.0, r);
      return std::pair{s.perimeter, s.area};
    } catch (const InputError& e) {
      throw std::runtime_error(std::string("membrane fit left the skin's domain: ") + e.what());
    }
  };
  // The gaps' sensitivities dL/dR_g differ by two orders of magnitude (a gap between nearly touching
  // particles barely changes L), which stalls SLSQP. So it works on y_g = w_g (R_g - base), with
  // w_g = |dL/dR_g| at the base radius: in y every gap moves L alike.
  std::vector<double> w(n);
  {
    std::vector<double> r(n, base_radius);
    for (unsigned k = 0; k < n; ++k) {
      const double h = 1e-6 * base_radius;
      r[k] = base_radius + h;
      const double up = measure(r).first;
      r[k] = base_radius - h;
      const double down = measure(r).first;
      r[k] = base_radius;
      w[k] = std::max(std::fabs(up - down) / (2 * h), 1e-6);
    }
  }
  auto radii_of = [&](const double* y) {
    std::vector<double> r(n);
    for (unsigned k = 0; k < n; ++k) r[k] = base_radius + y[k] / w[k];
    return r;
  };
  // Gradient in y of the perimeter (which = 0) or the area (which = 1), by the five-point stencil
  // (-f(+2h) + 8 f(+h) - 8 f(-h) + f(-2h)) / 12h with h = 1e-3 R_g: truncation ~h^4 f^(5) ~ 1e-12,
  // rounding ~ulp(A)/h ~ 1e-10, where a two-point difference at the best h would leave ~1e-7.
  auto gradient = [&](const double* y, double* g, int which) {
    std::vector<double> r = radii_of(y);
    for (unsigned k = 0; k < n; ++k) {
      const double h = 1e-3 * r[k], keep = r[k];
      auto at = [&](double offset) {
        r[k] = keep + offset;
        const auto v = measure(r);
        return which ? v.second : v.first;
      };
      g[k] = (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12 * h) / w[k];
      r[k] = keep;
    }
  };
  struct Context {
    decltype(measure)* m;
    decltype(gradient)* g;
    decltype(radii_of)* radii;
    double target;
    int evaluations;
  } context{&measure, &gradient, &radii_of, target_length, 0};
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  std::vector<double> lower(n), upper(n), y(n);
  for (unsigned k = 0; k < n; ++k) {
    lower[k] = -0.1 * base_radius * w[k];
    upper[k] = 0.2 * base_radius * w[k];
    y[k] = (start[k] - base_radius) * w[k];
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(
      [](unsigned, const double* x, double* grad, void* data) {
        auto* c = static_cast<Context*>(data);
        ++c->evaluations;
        if (grad) (*c->g)(x, grad, 1);
        return (*c->m)((*c->radii)(x)).second;
      },
      &context);
  opt.add_equality_constraint(
      [](unsigned, const double* x, double* grad, void* data) {
        auto* c = static_cast<Context*>(data);
        if (grad) (*c->g)(x, grad, 0);
        return (*c->m)((*c->radii)(x)).first - c->target;
      },
      &context, 1e-12 * target_length);
  opt.set_xtol_abs(std::vector<double>(n, 1e-13 * base_radius));
  opt.set_ftol_abs(1e-15 * target_length * target_length);
  opt.set_maxeval(3000);
  // SLSQP's quasi-Newton Hessian degrades on this flat objective; a few restarts from the last point,
  // each with a fresh Hessian, take the radii the rest of the way.
  double best = 0;
  for (int restart = 0; restart < 8; ++restart) {
    const std::vector<double> before = y;
    try {
      opt.optimize(y, best);
    } catch (const nlopt::roundoff_limited&) {
      // SLSQP at the limit of the finite-difference gradients: y is the best point found.
    }
    double moved = 0;
    for (unsigned k = 0; k < n; ++k) moved = std::max(moved, std::fabs(y[k] - before[k]) / w[k]);
    if (moved < 1e-12 * base_radius) break;
  }
  // Second stage. Near the optimum the area changes by (1/2) sum |dL/dR_g| dR_g^2, ~1e-13 mm^2 for
  // dR = 3e-7 mm, which is the rounding of A itself: no method that compares areas can go further.
  // The first-order conditions can: grad A = mu grad L and L = L0, with gradients good to ~1e-10.
  // BOBYQA (derivative-free) minimises their squared residual over (R, mu), from SLSQP's point.
  std::vector<double> z(n + 1);
  for (unsigned k = 0; k < n; ++k) z[k] = y[k];
  {
    std::vector<double> ga(n), gl(n);
    gradient(y.data(), ga.data(), 1);
    gradient(y.data(), gl.data(), 0);
    double num = 0, den = 0;
    for (unsigned k = 0; k < n; ++k) num += ga[k] * gl[k], den += gl[k] * gl[k];
    z[n] = num / den;  // the least-squares multiplier at the SLSQP point
  }
  struct KktContext {
    decltype(measure)* m;
    decltype(gradient)* g;
    decltype(radii_of)* radii;
    unsigned n;
    double target;
    int evaluations;
  } kkt{&measure, &gradient, &radii_of, n, target_length, 0};
  nlopt::opt polish(nlopt::LN_BOBYQA, n + 1);
  // A box around SLSQP's point: BOBYQA scales its trust region by the bounds, and the answer lies
  // within ~1e-6 R_s of that point.
  std::vector<double> lo2(n + 1), hi2(n + 1);
  for (unsigned k = 0; k < n; ++k) {
    lo2[k] = std::max(lower[k], z[k] - 1e-4 * base_radius * w[k]);
    hi2[k] = std::min(upper[k], z[k] + 1e-4 * base_radius * w[k]);
  }
  lo2[n] = z[n] - 1e-3 * base_radius;
  hi2[n] = z[n] + 1e-3 * base_radius;
  polish.set_lower_bounds(lo2);
  polish.set_upper_bounds(hi2);
  polish.set_min_objective(
      [](unsigned, const double* x, double*, void* data) {
        auto* c = static_cast<KktContext*>(data);
        ++c->evaluations;
        std::vector<double> ga(c->n), gl(c->n);
        (*c->g)(x, ga.data(), 1);
        (*c->g)(x, gl.data(), 0);
        double sum = 0;
        for (unsigned k = 0; k < c->n; ++k) sum += std::pow(ga[k] - x[c->n] * gl[k], 2);
        // The constraint in mm: a radius error dR moves L by |dL/dR| dR, the scaled gradient residual by dR,
        // so both terms weigh alike.
        const double gap = (*c->m)((*c->radii)(x)).first - c->target;
        // Scaled by 1e12: the residuals are ~1e-7 at the start and ~1e-10 at the end, and BOBYQA's models
        // lose their digits on objective values of 1e-20.
        return 1e12 * (sum + gap * gap);
      },
      &kkt);
  polish.set_xtol_abs(std::vector<double>(n + 1, 1e-14 * base_radius));
  std::vector<double> step(n + 1, 1e-5 * base_radius);
  for (unsigned k = 0; k < n; ++k) step[k] = 1e-5 * base_radius * w[k];  // SLSQP left it within ~1e-6 R_s
  polish.set_initial_step(step);
  polish.set_maxeval(8000);
  double kkt_residual = 0;
  try {
    polish.optimize(z, kkt_residual);
  } catch (const nlopt::roundoff_limited&) {}
  for (unsigned k = 0; k < n; ++k) y[k] = z[k];

  MembraneFit fit;
  fit.report = {
      "NLopt LD_SLSQP (gradient-based, equality constraint L(R) = L0 to 1e-12 L0; five-point "
      "difference gradients; variables scaled by |dL/dR_g|)",
      "xtol_abs 1e-13 R_s in the scaled variables or 3000 evaluations, restarted (fresh Hessian) until a "
      "restart moves no radius by 1e-12 R_s, at most 8 times; then NLopt LN_BOBYQA on the squared residual of "
      "the first-order conditions grad A = mu grad L, L = L0 (xtol_abs 1e-14 R_s or 8000 evaluations)",
      context.evaluations + kkt.evaluations, best};
  fit.radii = radii_of(y.data());
  const auto [L, A] = measure(fit.radii);
  fit.length = L;
  fit.area = A;
  return fit;
}

}  // namespace vac::verify
