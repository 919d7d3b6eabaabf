#include "dem/snapshot_builder.hpp"

#include <utility>

namespace vac::dem {

SnapshotMotion motion_of(const World& world) {
  const ParticleState& p = world.particles;
  SnapshotMotion m{p.position, p.velocity, p.force, p.angle, p.angular_velocity, p.torque, {}};
  for (const ContactPair& c : world.contact_pairs())
    m.contacts.push_back({c.i, c.j, c.normal_force, c.force_on_j, c.overlap});
  return m;
}

Snapshot build_snapshot(const char* engine, SnapshotMotion motion, const World& world,
                        const std::vector<std::unique_ptr<Model>>& models, const Residual& residual,
                        const FigureOverride& own_figures) {
  Snapshot s;
  s.engine = engine;
  s.position = std::move(motion.position);
  s.velocity = std::move(motion.velocity);
  s.force = std::move(motion.force);
  s.angle = std::move(motion.angle);
  s.angular_velocity = std::move(motion.angular_velocity);
  s.torque = std::move(motion.torque);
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

}  // namespace vac::dem
