// The pile of LAMMPS' examples/pour/in.pour.2d after its 25000 steps (pile.txt, its write_dump), released
// (no walls) under its gravity for N steps in our engine; prints the pair_coeff of the same law for LAMMPS
// on stderr (make_phase2.py writes it into LAMMPS' input), and the state: id x y vx vy omega fx fy torque.
// Run by run.sh beside it.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "dem/lammps/lammps_mapping.hpp"
#include "dem/models/contact_model.hpp"
#include "dem/models/gravity_model.hpp"
#include "dem/simulation.hpp"
using namespace vac;
using namespace vac::dem;
struct Atom {
  long id;
  double x, y, vx, vy, w, r, m;
};
int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: pour_release_native STEPS (reads pile.txt in the working directory)\n");
    return 2;
  }
  const unsigned long steps = std::strtoul(argv[1], nullptr, 10);
  std::ifstream in("pile.txt");
  std::string line;
  for (int k = 0; k < 9; ++k) std::getline(in, line);
  std::vector<Atom> atoms;
  Atom a;
  while (in >> a.id >> a.x >> a.y >> a.vx >> a.vy >> a.w >> a.r >> a.m) atoms.push_back(a);
  std::sort(atoms.begin(), atoms.end(), [](const Atom& p, const Atom& q) { return p.id < q.id; });
  // The example's law where ours can say it: Hertz k_n = 4000 (pair granular's F = k_n sqrt(R* d) d, as
  // gran/hertz/history's Kn), k_t = 2/7 k_n (its default), mu = 0.5; no dashpot (its gamma_n is not ours).
  SceneSpec scene;
  scene.material.young_modulus_MPa = 6000;  // k_n = (4/3) E* / depth, E* = E / 2 for nu = 0, depth 1
  scene.material.poisson_ratio = 0;
  scene.material.depth_mm = 1;
  scene.material.friction = 0.5;
  scene.material.restitution = 1;
  scene.material.tangential_stiffness_ratio = (2.0 / 7.0) / 1.5;  // mindlin k_t = 1.5 ratio k_n
  for (const Atom& p : atoms) scene.particles.push_back({{p.x, p.y}, p.r});
  scene.models.push_back(std::make_shared<ContactModelSpec>());
  const LammpsContactMapping mapping = map_contact_law(scene);
  std::fprintf(stderr, "%s\nk_n %.17g k_t %.17g\n", mapping.pair_coeff.c_str(), mapping.normal_stiffness,
               mapping.tangential_stiffness);
  World w;
  for (const Atom& p : atoms) {
    w.particles.add({p.x, p.y}, p.r, 1);
    w.particles.mass.back() = p.m;
    w.particles.inertia.back() = 0.5 * p.m * p.r * p.r;
    w.particles.velocity.back() = {p.vx, p.vy};
    w.particles.angular_velocity.back() = p.w;
  }
  std::vector<std::unique_ptr<Model>> models;
  models.push_back(std::make_unique<ContactModel>(mapping.law));
  models.push_back(std::make_unique<GravityModel>(Vec2{0, -1}));
  RunControls rc;
  rc.relaxation = Relaxation::none;
  rc.time_step_s = 1e-3;
  rc.max_steps = steps;
  rc.threads = 1;
  rc.force_time_step = true;  // the example's step; the check below reports the bound
  Simulation sim(std::move(w), std::move(models), rc);
  sim.run();
  const ParticleState& s = sim.world().particles;
  for (std::size_t i = 0; i < s.size(); ++i)
    std::printf("%ld %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", atoms[i].id, s.position[i].x, s.position[i].y,
                s.velocity[i].x, s.velocity[i].y, s.angular_velocity[i], s.force[i].x, s.force[i].y, s.torque[i]);
  std::fprintf(stderr, "contacts %zu\n", sim.world().contact_pairs().size());
}
