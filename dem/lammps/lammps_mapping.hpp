#pragma once
// A scene in LAMMPS' terms: which of its parts LAMMPS computes, with which commands, and why a scene it
// cannot model exactly is refused. Pure: no LAMMPS is needed to map or to test the mapping, and the
// engine (dem/lammps/lammps_engine.hpp) runs exactly these commands. docs/lammps.md derives every line.
//
// Split of the work. LAMMPS computes the contacts (pair_style granular) and integrates (fix
// nve/sphere disc, fix enforce2d). Every other Model of the scene (the atmospheric pressure, gravity,
// point loads, supports, damping) runs as this toolkit's own Model, the same code as in the native
// engine, inside `fix external` (pf/callback): the forces come back through fix external's array, the
// torques straight into LAMMPS' torque array.
//
// Units: LAMMPS' `lj` units read as mm, s, N per mm of depth; the mass unit is then N s^2/mm = t per mm
// of depth, so `set density/disc` takes the density in t/mm^3 (rho [kg/m^3] x 1e-12), which LAMMPS
// multiplies by pi r^2 in 2D, as ParticleState does.
//
// A 3D scene: `dimension 3`, boundaries m m m, `set density` (4/3 pi r^3 rho), fix nve/sphere without
// enforce2d; forces in N. Hertz's k_n is 4/3 E* for every pair (no depth), Mindlin's k_t = 1.5 ratio
// k_n as in 2D; compute pair/local's p1 p2 p3 give the tangential force's three components.
#include <string>
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/scene_spec.hpp"

namespace vac::dem {

// LAMMPS' `damping tsuji` coefficient alpha(e) of a restitution e (LAMMPS' own polynomial fit, applied
// by pair_coeff), and its inverse on [0, 1]: the e to give LAMMPS so that its dashpot equals ours.
double lammps_tsuji_alpha(double restitution);
double lammps_tsuji_restitution_for_alpha(double alpha);

struct LammpsContactMapping {
  ContactLawParameters law;         // ours, which it maps (the engine reports the contact figures by it)
  std::string pair_coeff;           // the whole `pair_coeff * * ...` command
  double normal_stiffness = 0;      // k_n as LAMMPS reads it: hertz N/mm^2 per mm of depth, hooke N/mm per mm
  double tangential_stiffness = 0;  // k_t as LAMMPS reads it; 0 without friction
  double dashpot_alpha = 0;         // LAMMPS' eta_n / sqrt(m* k_secant); 0: no dashpot
  double tsuji_restitution = 0;     // what pair_coeff gives `damping tsuji` (when dashpot_alpha > 0)
};

// The pair_coeff of the scene's contact Model and material. InputError, naming the reason, for a law
// LAMMPS' kn cannot hold exactly (the default Hertz depth of a polydisperse packing: it varies per pair).
LammpsContactMapping map_contact_law(const SceneSpec& scene);

// Every command that sets the scene up in LAMMPS: before the atoms are created (through the library, with
// their radii) and after.
struct LammpsSetup {
  std::vector<std::string> before_atoms, after_atoms;
  LammpsContactMapping contact;
};
LammpsSetup lammps_setup(const SceneSpec& scene, double time_step_s);

// Throws InputError, naming the first part of the scene the LAMMPS engine cannot run and why; returns
// when it can run the whole scene.
void check_lammps_can_run(const SceneSpec& scene);

}  // namespace vac::dem
