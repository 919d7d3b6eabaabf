#include "dem/lammps/lammps_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "dem/models/contact_model.hpp"

namespace vac::dem {
namespace {

// Every command carries doubles at full precision: LAMMPS parses them with strtod, so 17 significant
// digits give back the same double.
std::string exact(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The law of the scene's contact Model, if it has one.
std::optional<ContactLawParameters> contact_law_of_scene(const SceneSpec& scene) {
  std::optional<ContactLawParameters> found;
  for (const auto& m : scene.models)
    if (auto law = m->contact_law(scene)) found = law;
  return found;
}

}  // namespace

double lammps_tsuji_alpha(double e) {
  // LAMMPS (pair granular, damping tsuji) replaces the coefficient e by this fit of Tsuji et al. (1992).
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * std::pow(e, 4) - 18.022 * std::pow(e, 5) +
         4.8218 * std::pow(e, 6);
}

double lammps_tsuji_restitution_for_alpha(double alpha) {
  // alpha(e) falls monotonically on [0, 1] from 1.2728 to 3e-4 (tested): bisection to the last bit.
  const double top = lammps_tsuji_alpha(0.0), bottom = lammps_tsuji_alpha(1.0);
  if (!(alpha <= top && alpha >= bottom))
    throw InputError("the contact dashpot needs LAMMPS' damping tsuji coefficient alpha = " + format_number(alpha) +
                     ", outside what its restitution fit reaches (" + format_number(bottom) + " to " +
                     format_number(top) + ")");
  double lo = 0, hi = 1;  // alpha(lo) >= alpha >= alpha(hi)
  for (int k = 0; k < 200 && hi - lo > 0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (lammps_tsuji_alpha(mid) >= alpha ? lo : hi) = mid;
  }
  return std::fabs(lammps_tsuji_alpha(lo) - alpha) <= std::fabs(lammps_tsuji_alpha(hi) - alpha) ? lo : hi;
}

LammpsContactMapping map_contact_law(const SceneSpec& scene) {
  const std::optional<ContactLawParameters> contact = contact_law_of_scene(scene);
  if (!contact)
    throw InputError(
        "engine \"lammps\": the scene has no contact Model; LAMMPS computes the contacts, so the scene needs one "
        "([[models]] type = \"contact\")");
  LammpsContactMapping m;
  m.law = *contact;
  const ContactLawParameters& law = m.law;
  std::string normal;
  // Our dashpot is c = 2 zeta sqrt(m* k_tangent); LAMMPS' tsuji dashpot is alpha sqrt(m* k_secant). The
  // linear law has k_tangent = k_secant; Hertz has k_tangent = 1.5 K sqrt(delta) = 1.5 k_secant.
  const double tangent_over_secant = law.law == NormalLaw::hertz ? 1.5 : 1.0;
  if (law.law == NormalLaw::hertz && scene.dimension == 3) {
    // Ours: F = K delta^(3/2), K = (4/3) E* sqrt(R*); LAMMPS' hertz: F = k_n sqrt(R* delta) delta, so
    // k_n = (4/3) E* for every pair, polydisperse or not.
    m.normal_stiffness =
        4.0 / 3.0 * law.hertz.young_modulus_MPa / (2.0 * (1.0 - law.hertz.poisson_ratio * law.hertz.poisson_ratio));
    normal = "hertz";
  } else if (law.law == NormalLaw::hertz) {
    // Ours: F = K delta^(3/2), K = (4/3) E* sqrt(R*) / depth. LAMMPS' hertz: F = k_n sqrt(R* delta) delta.
    // So k_n = (4/3) E* / depth: one constant only when every pair has the same depth.
    double depth = scene.material.depth_mm;
    if (!(depth > 0)) {
      const auto [lo, hi] = std::minmax_element(scene.particles.begin(), scene.particles.end(),
                                                [](const Disk& a, const Disk& b) { return a.radius < b.radius; });
      if (scene.particles.empty() || lo->radius != hi->radius)
        throw InputError(
            "engine \"lammps\": material.depth_mm is not set, so each Hertz pair's depth is its mean diameter "
            "r_i + r_j, which differs between pairs of this polydisperse packing (radii " +
            format_number(lo->radius) + " to " + format_number(hi->radius) +
            " mm); LAMMPS' hertz k_n is one constant per type pair. Set material.depth_mm to run it in LAMMPS");
      depth = 2 * lo->radius;  // equal radii: every pair has this depth, exactly as the native engine computes it
    }
    const double e_star =
        law.hertz.young_modulus_MPa / (2.0 * (1.0 - law.hertz.poisson_ratio * law.hertz.poisson_ratio));
    m.normal_stiffness = 4.0 / 3.0 * e_star / depth;
    normal = "hertz";
  } else {
    m.normal_stiffness = law.linear_stiffness_MPa;  // F = k_n delta in both
    normal = "hooke";
  }
  m.dashpot_alpha = 2.0 * law.damping_ratio * std::sqrt(tangent_over_secant);
  std::string damping;
  if (m.dashpot_alpha > 0) {
    try {
      m.tsuji_restitution = lammps_tsuji_restitution_for_alpha(m.dashpot_alpha);
    } catch (const InputError& e) {
      throw InputError("engine \"lammps\": material.restitution = " + format_number(scene.material.restitution) + ": " +
                       e.what() + "; its most viscous dashpot matches our restitution of about " +
                       (law.law == NormalLaw::hertz ? "0.148 (Hertz)" : "0.075 (linear)"));
    }
    damping = "damping tsuji";
  } else {
    damping = "damping viscoelastic";  // with a normal damping coefficient of 0: no dashpot
  }
  const double dashpot_coefficient = m.dashpot_alpha > 0 ? m.tsuji_restitution : 0.0;
  std::string tangential;
  if (law.friction > 0) {
    // Ours: k_t = ratio x k_tangent on the spring. LAMMPS' mindlin: k_t a with a = sqrt(R* delta), so
    // k_t = 1.5 ratio k_n; linear_history: k_t itself = ratio k_n. No tangential dashpot (x_gamma_t = 0).
    m.tangential_stiffness = law.tangential_stiffness_ratio * m.normal_stiffness * tangent_over_secant;
    tangential = std::string(law.law == NormalLaw::hertz ? "tangential mindlin " : "tangential linear_history ") +
                 exact(m.tangential_stiffness) + " 0.0 " + exact(law.friction);
  } else {
    tangential = "tangential linear_nohistory 0.0 0.0";
  }
  // limit_damping: the total normal force is never tensile, as our kernel clamps it.
  m.pair_coeff = "pair_coeff * * " + normal + " " + exact(m.normal_stiffness) + " " + exact(dashpot_coefficient) + " " +
                 tangential + " " + damping + " limit_damping";
  return m;
}

void check_lammps_can_run(const SceneSpec& scene) {
  if (scene.run.relaxation == Relaxation::fire)
    throw InputError(
        "engine \"lammps\": run.relaxation = \"fire\" is not mapped: our FIRE adapts the time step and mixes the "
        "velocities after every step, which LAMMPS' integrator does not expose to a callback, and its own "
        "min_style fire stops on its own criterion, not on ours. Use relaxation = \"damped\" with a damping "
        "Model (as data/scenes/beam_4x20.toml does), or \"none\"");
  std::size_t contacts = 0;
  // LAMMPS computes the contacts (pair granular); the other Models run in fix external's callback on
  // the gathered state, which only a Model that reads nothing else can (ModelTraits::state_only).
  for (const auto& m : scene.models) {
    if (m->contact_law(scene))
      ++contacts;
    else if (!m->traits().state_only)
      throw InputError("engine \"lammps\": the " + std::string(m->type()) +
                       " Model has no LAMMPS mapping (it reads more than the particles' state)");
  }
  if (contacts != 1)
    throw InputError(
        "engine \"lammps\": the scene has no contact Model; LAMMPS computes the contacts, so the scene needs one "
        "([[models]] type = \"contact\")");
  map_contact_law(scene);
}

namespace {

// A 3D scene: boundaries shrink-wrapped with a minimum in x, y and z; mass 4/3 pi r^3 rho (set density);
// fix nve/sphere on 3D spheres (I = 2/5 m r^2, as ParticleState3D), no enforce2d. Units as in 2D but
// without the depth: forces N, masses t (lj units read as mm, s, N).
LammpsSetup lammps_setup_3d(const SceneSpec& scene, double time_step_s) {
  LammpsSetup s;
  s.contact = map_contact_law(scene);
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  double r_min = INFINITY, r_max = 0;
  for (const Sphere& b : scene.spheres) {
    lo = {std::min(lo.x, b.centre.x - b.radius), std::min(lo.y, b.centre.y - b.radius),
          std::min(lo.z, b.centre.z - b.radius)};
    hi = {std::max(hi.x, b.centre.x + b.radius), std::max(hi.y, b.centre.y + b.radius),
          std::max(hi.z, b.centre.z + b.radius)};
    r_min = std::min(r_min, b.radius), r_max = std::max(r_max, b.radius);
  }
  const double margin = std::max({4 * r_max, 0.25 * (hi.x - lo.x), 0.25 * (hi.y - lo.y), 0.25 * (hi.z - lo.z)});
  s.before_atoms = {
      "units lj",
      "dimension 3",
      "atom_style sphere",
      "atom_modify map array",
      "boundary m m m",
      "comm_modify vel yes",
      "newton on",
      "region vacuumatics_box block " + exact(lo.x - margin) + " " + exact(hi.x + margin) + " " + exact(lo.y - margin) +
          " " + exact(hi.y + margin) + " " + exact(lo.z - margin) + " " + exact(hi.z + margin),
      "create_box 1 vacuumatics_box",
  };
  s.after_atoms = {
      "set type 1 density " + exact(scene.material.density_t_per_mm3()),
      "pair_style granular",
      s.contact.pair_coeff,
      "neighbor " + exact(0.2 * r_min) + " bin",
      "neigh_modify delay 0 every 1 check yes one 10000 page 200000",
      "fix vacuumatics_integrate all nve/sphere",
      "fix vacuumatics_models all external pf/callback 1 1",
      "timestep " + exact(time_step_s),
      "compute vacuumatics_pairs all pair/local dist force p1 p2 p3",
      "compute vacuumatics_pair_ids all property/local patom1 patom2",
      "thermo 0",
  };
  return s;
}

}  // namespace

LammpsSetup lammps_setup(const SceneSpec& scene, double time_step_s) {
  check_lammps_can_run(scene);
  if (scene.dimension == 3) return lammps_setup_3d(scene, time_step_s);
  LammpsSetup s;
  s.contact = map_contact_law(scene);
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY, r_min = INFINITY, r_max = 0;
  for (const Disk& d : scene.particles) {
    x_lo = std::min(x_lo, d.centre.x - d.radius), x_hi = std::max(x_hi, d.centre.x + d.radius);
    y_lo = std::min(y_lo, d.centre.y - d.radius), y_hi = std::max(y_hi, d.centre.y + d.radius);
    r_min = std::min(r_min, d.radius), r_max = std::max(r_max, d.radius);
  }
  // The x and y boundaries are shrink-wrapped with a minimum (m): the box grows with the packing but never
  // shrinks below the initial region, which is at least a few neighbour cutoffs wide (LAMMPS refuses to
  // bin a box smaller than its cutoff, 2 r_max + skin). z is periodic, as 2D requires.
  const double margin = std::max({4 * r_max, 0.25 * (x_hi - x_lo), 0.25 * (y_hi - y_lo)});
  s.before_atoms = {
      "units lj",
      "dimension 2",
      "atom_style sphere",
      "atom_modify map array",
      "boundary m m p",
      "comm_modify vel yes",
      "newton on",
      "region vacuumatics_box block " + exact(x_lo - margin) + " " + exact(x_hi + margin) + " " + exact(y_lo - margin) +
          " " + exact(y_hi + margin) + " -0.5 0.5",
      "create_box 1 vacuumatics_box",
  };
  // After create_atoms and the radii (scattered through the library): density/disc gives every disk
  // the mass rho pi r^2 of the native engine. The neighbour skin is a fifth of the smallest radius: the
  // quasi-static runs move a particle far less than that between rebuilds.
  s.after_atoms = {
      "set type 1 density/disc " + exact(scene.material.density_t_per_mm3()),
      "pair_style granular",
      s.contact.pair_coeff,
      "neighbor " + exact(0.2 * r_min) + " bin",
      // Room for a small disk among large ones: its list holds every disk within 2 r_max + skin.
      "neigh_modify delay 0 every 1 check yes one 10000 page 200000",
      "fix vacuumatics_integrate all nve/sphere disc",
      "fix vacuumatics_models all external pf/callback 1 1",
      "fix vacuumatics_2d all enforce2d",
      "timestep " + exact(time_step_s),
      "compute vacuumatics_pairs all pair/local dist force p1 p2",
      "compute vacuumatics_pair_ids all property/local patom1 patom2",
      "thermo 0",
  };
  return s;
}

}  // namespace vac::dem
