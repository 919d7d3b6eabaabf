#include "dem/pressure_model.hpp"

#include "analytic/skin.hpp"
#include "analytic/skin_length_solve.hpp"

namespace vac::dem {

void PressureModel::update(World& w) {
  const ParticleState& s = w.particles;
  Packing disks;
  if (p_.members.empty()) {
    disks.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) disks[i] = {s.position[i], s.radius[i]};
  } else {
    for (std::size_t i : p_.members) disks.push_back({s.position[i], s.radius[i]});
  }
  auto particle_of = [&](std::size_t k) { return p_.members.empty() ? k : p_.members[k]; };
  if (radius_ == 0) radius_ = p_.skin_radius_mm;
  if (p_.mode == SkinMode::constant_length) {
    if (target_length_ == 0) target_length_ = skin_length(disks, radius_);  // the initial length is kept
    radius_ = skin_radius_for_length_near(disks, target_length_, radius_).skin_radius;
  } else if (p_.mode == SkinMode::elastic) {
    radius_ = skin_radius_for_elastic_skin_near(disks, p_.axial_stiffness, p_.rest_length_mm, p_.pressure_MPa, radius_)
                  .skin_radius;
  }
  const Skin skin = compute_skin(disks, radius_, p_.pressure_MPa);
  w.prestress.assign(s.size(), {});
  w.prestress_torque.assign(s.size(), 0.0);
  for (const ParticlePrestress& e : skin.edge_particles) {
    w.prestress[particle_of(e.particle)] = e.total;
    w.prestress_torque[particle_of(e.particle)] = e.torque;
  }
  w.skin_radius = radius_;
  w.skin_length = skin.perimeter;
  lengths_.push_back(skin.perimeter);
  radii_.push_back(radius_);
}

void PressureModel::add_forces(World& w) {
  if (w.prestress.size() != w.particles.size() || w.step % static_cast<std::uint64_t>(p_.update_interval) == 0) update(w);
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    w.particles.force[i] += w.prestress[i];
    w.particles.torque[i] += w.prestress_torque[i];
  }
}

}  // namespace vac::dem
