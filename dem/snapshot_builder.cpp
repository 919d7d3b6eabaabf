#include "dem/snapshot_builder.hpp"

#include <utility>

namespace vac::dem {

SnapshotMotion motion_of(const World& world) {
  const ParticleState& p = world.particles;
  SnapshotMotion m{p.position, p.velocity, p.force, p.angle, p.angular_velocity, p.torque, {}, {}};
  for (const ContactPair& c : world.contact_pairs())
    m.contacts.push_back({c.i, c.j, c.normal_force, c.force_on_j, c.overlap, {}});
  return m;
}

SnapshotMotion motion_of(const World3D& world) {
  const ParticleState3D& p = world.particles;
  SnapshotMotion m;
  m.spatial = {p.position, p.velocity, p.angular_velocity, p.force, p.torque};
  for (const ContactPair3D& c : world.contact_pairs())
    m.contacts.push_back({c.i, c.j, c.normal_force, {}, c.overlap, c.force_on_j});
  return m;
}

template <class S>
Snapshot build_snapshot(const char* engine, SnapshotMotion motion, const BasicWorld<S>& world,
                        const std::vector<std::unique_ptr<BasicModel<S>>>& models, const Residual& residual,
                        const BasicFigureOverride<S>& own_figures) {
  Snapshot s;
  s.engine = engine;
  s.dimension = S::dimension;
  s.position = std::move(motion.position);
  s.velocity = std::move(motion.velocity);
  s.force = std::move(motion.force);
  s.angle = std::move(motion.angle);
  s.angular_velocity = std::move(motion.angular_velocity);
  s.torque = std::move(motion.torque);
  s.spatial = std::move(motion.spatial);
  s.contacts = std::move(motion.contacts);
  s.radius = world.particles.radius;
  s.held = world.particles.constraint;
  for (const auto& m : models) {
    ModelFigures f;
    f.model = m->name();
    if (!own_figures || !own_figures(*m, f)) m->report(f, world);
    s.models.push_back(std::move(f));
  }
  s.step = world.step;
  s.time_s = world.time;
  s.time_step_s = world.time_step;
  s.residual = residual;
  return s;
}

template Snapshot build_snapshot(const char*, SnapshotMotion, const World&, const std::vector<std::unique_ptr<Model>>&,
                                 const Residual&, const FigureOverride&);
template Snapshot build_snapshot(const char*, SnapshotMotion, const World3D&,
                                 const std::vector<std::unique_ptr<Model3D>>&, const Residual&,
                                 const BasicFigureOverride<Spatial>&);

}  // namespace vac::dem
