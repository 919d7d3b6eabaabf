#pragma once
// The NLopt fits of the verification driver. Each states its algorithm and stopping rule, which the
// report prints with the result.
#include <map>
#include <string>
#include <vector>

#include "analytic/truss_solve.hpp"
#include "core/disk.hpp"
#include "verify/printed_value.hpp"

namespace vac::verify {

struct FitReport {
  std::string algorithm;      // e.g. "NLopt LN_BOBYQA (derivative-free)"
  std::string stopping_rule;  // e.g. "xtol_rel 1e-12 or 5000 evaluations"
  int evaluations = 0;
  double objective = 0;
};

// (a) R_s and gamma from one printed row of a regular edge particle (R_p, P_v known), by weighted least
// squares: residual_k = (model_k - printed_k) / sigma_k, sigma_k = half_unit_k / sqrt(3) (the standard
// deviation of a value rounded to its printed digit), 1e-12 for an exact symbol. BOBYQA on
// (ln R_s, gamma): derivative-free, because the model has kinks nowhere but its gradient would only be
// a finite difference anyway, and BOBYQA's quadratic models suit a smooth least-squares surface.
// Uncertainty: the linearised covariance (J^T J)^-1 of the normalised residuals gives sigma; the
// rounding bound is the worst case of the linearised fit over every printed value moving anywhere in
// its half-unit band.
struct TableRowFit {
  FitReport report;
  double skin_radius = 0, gamma = 0;              // mm, rad
  double sigma_skin_radius = 0, sigma_gamma = 0;  // 1 standard deviation
  double bound_skin_radius = 0, bound_gamma = 0;  // worst case from the rounding
  std::map<std::string, double> residual;         // quantity -> model - printed (in its unit)
};
TableRowFit fit_table_row(double particle_radius, double pressure, const std::map<std::string, PrintedValue>& row);

// (b) The uniform R_s whose rigid truss forces on `disks` best match `forces` (least squares over the
// contacts). BOBYQA on ln R_s in [ln(R_p/100), ln(100 R_p)], xtol_rel 1e-12.
struct SkinRadiusFit {
  FitReport report;
  double skin_radius = 0;   // mm
  double rms_residual = 0;  // N/mm
};
SkinRadiusFit fit_skin_radius_to_contact_forces(const Packing& disks, const std::vector<ContactForce>& forces,
                                                double pressure, double start_radius);

// (c) Per-gap skin radii that enclose the least area at a given skin length, as a frictionless
// membrane does. SLSQP (gradient-based, with the equality constraint L(R) = L0), gradients by five-point
// differences, variables scaled by each gap's dL/dR; stopping at xtol_abs 1e-13 R_s or 3000 evaluations.
struct MembraneFit {
  FitReport report;
  std::vector<double> radii;  // mm, one per gap
  double length = 0;          // mm, at the optimum
  double area = 0;            // mm^2
};
MembraneFit fit_membrane_radii(const Packing& disks, double base_radius, double target_length,
                               const std::vector<double>& start);

}  // namespace vac::verify
