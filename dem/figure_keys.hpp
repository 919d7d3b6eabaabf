#pragma once
// The names of the figures Models report (dem/model_figures.hpp), shared by the Models that write them and
// every reader (outputs, protocols, verify, Python), so that a renamed figure is one change and a typo a
// compile error. Each name carries its unit; the outputs write them as they are (summary.json keys,
// CSV and VTK columns).

namespace vac::dem::figure {

// The contact Model (and the LAMMPS engine's stand-in for it).
inline constexpr char stiffest_contact_N_per_mm_per_mm[] = "stiffest_contact_N_per_mm_per_mm";
inline constexpr char largest_overlap_fraction[] = "largest_overlap_fraction";
inline constexpr char stiffest_contact_N_per_mm[] = "stiffest_contact_N_per_mm";  // 3D: N per mm of overlap

// The supports (one vector per supports Model; the Snapshot sums them).
inline constexpr char reaction_N_per_mm[] = "reaction_N_per_mm";
inline constexpr char reaction_N[] = "reaction_N";  // 3D

// The point loads.
inline constexpr char load_factor[] = "load_factor";
inline constexpr char point_load_N_per_mm[] = "point_load_N_per_mm";
inline constexpr char point_torque_N_mm_per_mm[] = "point_torque_N_mm_per_mm";
inline constexpr char point_load_N[] = "point_load_N";            // 3D
inline constexpr char point_torque_N_mm[] = "point_torque_N_mm";  // 3D

// The walls (3D): each sphere's force from the walls, and their sum on the packing.
inline constexpr char wall_force_N[] = "wall_force_N";
inline constexpr char wall_force_x_N[] = "wall_force_x_N";
inline constexpr char wall_force_y_N[] = "wall_force_y_N";
inline constexpr char wall_force_z_N[] = "wall_force_z_N";

// The atmospheric pressure Model (and the bead chain's pressure_MPa, bead_radius_mm).
inline constexpr char pressure_MPa[] = "pressure_MPa";
inline constexpr char skin_radius_mm[] = "skin_radius_mm";
inline constexpr char skin_length_mm[] = "skin_length_mm";
inline constexpr char target_length_mm[] = "target_length_mm";
inline constexpr char rest_length_mm[] = "rest_length_mm";
inline constexpr char prestress_N_per_mm[] = "prestress_N_per_mm";
inline constexpr char prestress_torque_N_mm_per_mm[] = "prestress_torque_N_mm_per_mm";
inline constexpr char skin_outline_mm[] = "skin_outline_mm";
inline constexpr char direct_force_N_per_mm[] = "direct_force_N_per_mm";
inline constexpr char skin_force_N_per_mm[] = "skin_force_N_per_mm";

// The bead chain.
inline constexpr char bead_radius_mm[] = "bead_radius_mm";
inline constexpr char bead_count[] = "bead_count";
inline constexpr char first_bead[] = "first_bead";
inline constexpr char membrane_length_mm[] = "membrane_length_mm";
inline constexpr char membrane_rest_length_mm[] = "membrane_rest_length_mm";
inline constexpr char largest_tension_N_per_mm[] = "largest_tension_N_per_mm";
inline constexpr char mean_tension_N_per_mm[] = "mean_tension_N_per_mm";
inline constexpr char bead_mass_t_per_mm[] = "bead_mass_t_per_mm";
inline constexpr char bead_mass_scale[] = "bead_mass_scale";
inline constexpr char segment_tension_N_per_mm[] = "segment_tension_N_per_mm";
inline constexpr char segment_length_mm[] = "segment_length_mm";
inline constexpr char segment_rest_length_mm[] = "segment_rest_length_mm";
inline constexpr char bead_chain_mm[] = "bead_chain_mm";
inline constexpr char membrane_force_N_per_mm[] = "membrane_force_N_per_mm";

}  // namespace vac::dem::figure
