#pragma once
// The named checks, one function each; checks.cpp puts them in the registry.
#include "verify/checks.hpp"

namespace vac::verify {

std::vector<CheckResult> printed_cells_match_closed_form(const CheckContext&);
std::vector<CheckResult> table_row_fits(const CheckContext&);
std::vector<CheckResult> membrane_fit_uniform(const CheckContext&);
std::vector<CheckResult> dem_matches_newton_solve(const CheckContext&);
std::vector<CheckResult> dem_matches_closed_form(const CheckContext&);
std::vector<CheckResult> dem_fit_skin_radius(const CheckContext&);
std::vector<CheckResult> dem_matches_printed_cells(const CheckContext&);
std::vector<CheckResult> dem_speed_accuracy_trade(const CheckContext&);
std::vector<CheckResult> dem_free_cluster_balances(const CheckContext&);
std::vector<CheckResult> engines_agree(const CheckContext&);
std::vector<CheckResult> beam_linear_small_loads(const CheckContext&);
std::vector<CheckResult> beam_opening_tensile_midspan(const CheckContext&);
std::vector<CheckResult> beam_skin_modes(const CheckContext&);
std::vector<CheckResult> beam_sweep(const CheckContext&);
std::vector<CheckResult> bead_chain_young_laplace(const CheckContext&);
std::vector<CheckResult> bead_chain_wrapped_disk(const CheckContext&);
std::vector<CheckResult> bead_chain_converges_to_apm(const CheckContext&);
std::vector<CheckResult> bead_chain_beam_bending(const CheckContext&);
std::vector<CheckResult> hertz_sphere_pair(const CheckContext&);
std::vector<CheckResult> statics_closed_form(const CheckContext&);
std::vector<CheckResult> momentum_conserved(const CheckContext&);
std::vector<CheckResult> stays_in_plane(const CheckContext&);
std::vector<CheckResult> lammps_script_agrees(const CheckContext&);

}  // namespace vac::verify
