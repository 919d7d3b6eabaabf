#include "dem/models/point_load_model.hpp"

#include <algorithm>

#include "dem/figure_keys.hpp"
#include "dem/model_parsing.hpp"
#include "dem/scene_spec.hpp"

namespace vac::dem {

std::unique_ptr<Model> PointLoadModelSpec::create(const SceneSpec&) const {
  return std::make_unique<PointLoadModel>(loads, ramp_steps, initial_factor);
}

std::unique_ptr<Model3D> PointLoadModelSpec::create_3d(const SceneSpec&) const {
  return std::make_unique<BasicPointLoadModel<Spatial>>(loads_3d, ramp_steps, initial_factor);
}

void PointLoadModelSpec::describe(SpecWriter& out) const {
  for (const PointLoad& l : loads) {
    out.value("particle", static_cast<std::uint64_t>(l.particle));
    out.value("fx", l.force.x);
    out.value("fy", l.force.y);
    out.value("torque", l.torque);
  }
  for (const PointLoad3D& l : loads_3d) {
    out.value("particle", static_cast<std::uint64_t>(l.particle));
    out.value("fx", l.force.x);
    out.value("fy", l.force.y);
    out.value("fz", l.force.z);
    out.value("tx", l.torque.x);
    out.value("ty", l.torque.y);
    out.value("tz", l.torque.z);
  }
  out.value("ramp_steps", ramp_steps);
  out.value("initial_factor", initial_factor);
}

std::shared_ptr<const ModelSpec> read_point_load_model(const io::TomlTable& t, const SceneSpec& scene) {
  t.only_keys({"type", "loads", "ramp_steps"});
  auto spec = std::make_shared<PointLoadModelSpec>();
  const bool three_d = scene.dimension == 3;
  if (!t.has("loads"))
    t.fail("loads", three_d ? "missing (an array of {particle, fx_N, fy_N, fz_N})"
                            : "missing (an array of {particle, fx_N_per_mm, fy_N_per_mm})");
  const std::size_t n = scene.particle_count();
  for (const io::TomlTable& l : t.tables("loads")) {
    if (three_d) {
      l.only_keys({"particle", "fx_N", "fy_N", "fz_N", "torque_N_mm"});
      const long long i = l.integer("particle");
      if (i < 0 || static_cast<unsigned long long>(i) >= n)
        l.fail("particle", "particle indices run from 0 to " + std::to_string(n - 1) + ", got " + std::to_string(i));
      const Vec3 f{l.number("fx_N", 0), l.number("fy_N", 0), l.number("fz_N", 0)};
      if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z)) l.fail_here("the load must be finite");
      spec->loads_3d.push_back({static_cast<std::size_t>(i), f, read_vec3(l, "torque_N_mm", {}, "N mm")});
      continue;
    }
    l.only_keys({"particle", "fx_N_per_mm", "fy_N_per_mm", "torque_N_mm_per_mm"});
    const long long i = l.integer("particle");
    if (i < 0 || static_cast<unsigned long long>(i) >= n)
      l.fail("particle", "particle indices run from 0 to " + std::to_string(n - 1) + ", got " + std::to_string(i));
    const Vec2 f{l.number("fx_N_per_mm", 0), l.number("fy_N_per_mm", 0)};
    const double torque = l.number("torque_N_mm_per_mm", 0);
    if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(torque)) l.fail_here("the load must be finite");
    spec->loads.push_back({static_cast<std::size_t>(i), f, torque});
  }
  spec->ramp_steps = static_cast<std::uint64_t>(t.integer_in("ramp_steps", 0, 0, 1000000000000LL));
  return spec;
}

template <class S>
double BasicPointLoadModel<S>::ramp_factor(std::uint64_t step) const {
  return ramp_ == 0 ? 1.0 : std::min(1.0, static_cast<double>(step) / static_cast<double>(ramp_));
}

template <class S>
void BasicPointLoadModel<S>::add_forces(World& w) {
  const double f = factor_ * ramp_factor(w.step);
  for (const PointLoad& l : loads_) {
    w.particles.force[l.particle] += f * l.force;
    w.particles.torque[l.particle] += f * l.torque;
  }
}

template <class S>
double BasicPointLoadModel<S>::force_scale(const World& w) const {
  double f = 0;
  for (const PointLoad& l : loads_)
    f = std::max(f, norm(l.force) + spin_norm(l.torque) / w.particles.radius[l.particle]);
  return f;
}

template <class S>
bool BasicPointLoadModel<S>::set_control(std::string_view name, double value) {
  if (name != "load_factor") return false;
  factor_ = value;
  ramp_ = 0;
  return true;
}

template <class S>
void BasicPointLoadModel<S>::report(ModelFigures& f, const World& w) const {
  std::vector<typename S::Vector> applied(w.particles.size());
  std::vector<typename S::Spin> torque(w.particles.size());
  const double k = factor_ * ramp_factor(w.step);
  for (const PointLoad& l : loads_) applied[l.particle] += k * l.force, torque[l.particle] += k * l.torque;
  f.scalars.push_back({figure::load_factor, k});
  if constexpr (S::dimension == 2) {
    f.particle_vectors.push_back({figure::point_load_N_per_mm, applied});
    f.particle_scalars.push_back({figure::point_torque_N_mm_per_mm, torque});
  } else {
    f.particle_vectors_3d.push_back({figure::point_load_N, applied});
    f.particle_vectors_3d.push_back({figure::point_torque_N_mm, torque});
  }
}

template class BasicPointLoadModel<Planar>;
template class BasicPointLoadModel<Spatial>;

}  // namespace vac::dem
