#include "dem/models/point_load_model.hpp"

#include <algorithm>

#include "dem/figure_keys.hpp"
#include "dem/scene_spec.hpp"

namespace vac::dem {

std::unique_ptr<Model> PointLoadModelSpec::create(const SceneSpec&) const {
  return std::make_unique<PointLoadModel>(loads, ramp_steps, initial_factor);
}

void PointLoadModelSpec::describe(SpecWriter& out) const {
  for (const PointLoad& l : loads) {
    out.value("particle", static_cast<std::uint64_t>(l.particle));
    out.value("fx", l.force.x);
    out.value("fy", l.force.y);
    out.value("torque", l.torque);
  }
  out.value("ramp_steps", ramp_steps);
  out.value("initial_factor", initial_factor);
}

std::shared_ptr<const ModelSpec> read_point_load_model(const io::TomlTable& t, const SceneSpec& scene) {
  t.only_keys({"type", "loads", "ramp_steps"});
  auto spec = std::make_shared<PointLoadModelSpec>();
  if (!t.has("loads")) t.fail("loads", "missing (an array of {particle, fx_N_per_mm, fy_N_per_mm})");
  const std::size_t n = scene.particles.size();
  for (const io::TomlTable& l : t.tables("loads")) {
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

double PointLoadModel::ramp_factor(std::uint64_t step) const {
  return ramp_ == 0 ? 1.0 : std::min(1.0, static_cast<double>(step) / static_cast<double>(ramp_));
}

void PointLoadModel::add_forces(World& w) {
  const double f = factor_ * ramp_factor(w.step);
  for (const PointLoad& l : loads_) {
    w.particles.force[l.particle] += f * l.force;
    w.particles.torque[l.particle] += f * l.torque;
  }
}

double PointLoadModel::force_scale(const World& w) const {
  double f = 0;
  for (const PointLoad& l : loads_)
    f = std::max(f, norm(l.force) + std::fabs(l.torque) / w.particles.radius[l.particle]);
  return f;
}

bool PointLoadModel::set_control(std::string_view name, double value) {
  if (name != "load_factor") return false;
  factor_ = value;
  ramp_ = 0;
  return true;
}

void PointLoadModel::report(ModelFigures& f, const World& w) const {
  std::vector<Vec2> applied(w.particles.size());
  std::vector<double> torque(w.particles.size());
  const double k = factor_ * ramp_factor(w.step);
  for (const PointLoad& l : loads_) applied[l.particle] += k * l.force, torque[l.particle] += k * l.torque;
  f.scalars.push_back({figure::load_factor, k});
  f.particle_vectors.push_back({figure::point_load_N_per_mm, applied});
  f.particle_scalars.push_back({figure::point_torque_N_mm_per_mm, torque});
}

}  // namespace vac::dem
