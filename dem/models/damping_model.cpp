#include "dem/models/damping_model.hpp"

#include <cmath>

namespace vac::dem {

std::unique_ptr<Model> DampingModelSpec::create(const SceneSpec&) const {
  return std::make_unique<DampingModel>(kind, coefficient);
}

std::unique_ptr<Model3D> DampingModelSpec::create_3d(const SceneSpec&) const {
  return std::make_unique<BasicDampingModel<Spatial>>(kind, coefficient);
}

namespace {

// +1, -1 or 0 (and 0 for NaN) without a branch: a relaxing packing's velocities change sign at random, and
// the branches were mispredicted about once a particle.
double sign(double v) { return static_cast<double>(v > 0) - static_cast<double>(v < 0); }

// Cundall's rule on each component of a force (or torque) against its velocity.
inline void cundall(double c, double& f, double v) { f -= c * std::fabs(f) * sign(v); }
inline void cundall(double c, Vec2& f, Vec2 v) { cundall(c, f.x, v.x), cundall(c, f.y, v.y); }
inline void cundall(double c, Vec3& f, Vec3 v) { cundall(c, f.x, v.x), cundall(c, f.y, v.y), cundall(c, f.z, v.z); }

}  // namespace

template <class S>
void BasicDampingModel<S>::add_forces(World& w) {
  auto& s = w.particles;
  auto* const force = s.force.data();
  auto* const torque = s.torque.data();
  const auto* const velocity = s.velocity.data();
  const auto* const spin = s.angular_velocity.data();
  const double* const mass = s.mass.data();
  const double* const inertia = s.inertia.data();
  const double c = c_;  // a local: through `this` it was reloaded after every store to a force
  const long n = static_cast<long>(s.size());
  // Each particle on its own, so the thread count changes nothing.
  if (kind_ == DampingKind::viscous) {
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
    for (long i = 0; i < n; ++i) {
      force[i] -= c * mass[i] * velocity[i];
      torque[i] -= c * inertia[i] * spin[i];
    }
    return;
  }
#pragma omp parallel for schedule(static) num_threads(w.threads) if (w.threads > 1)
  for (long i = 0; i < n; ++i) {
    cundall(c, force[i], velocity[i]);
    cundall(c, torque[i], spin[i]);
  }
}

template class BasicDampingModel<Planar>;
template class BasicDampingModel<Spatial>;

std::shared_ptr<const ModelSpec> read_damping_model(const io::TomlTable& t, const SceneSpec&) {
  t.only_keys({"type", "kind", "coefficient"});
  auto spec = std::make_shared<DampingModelSpec>();
  spec->kind =
      t.choice("kind", "cundall", {"cundall", "viscous"}) == "cundall" ? DampingKind::cundall : DampingKind::viscous;
  spec->coefficient = t.positive("coefficient", spec->kind == DampingKind::cundall ? 0.7 : 1.0);
  if (spec->kind == DampingKind::cundall && spec->coefficient >= 1)
    t.fail("coefficient", "Cundall's alpha = " + format_number(spec->coefficient) + " must lie in (0, 1)");
  return spec;
}

}  // namespace vac::dem
