#pragma once
// Gravity: m g on every particle. Scene entry: type = "gravity", acceleration_mm_s2 = [gx, gy] in 2D
// (default [0, -9810]: y is up), [gx, gy, gz] in 3D (default [0, 0, -9810]: z is up).
#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct GravityModelSpec final : ModelSpec {
  Vec3 acceleration_mm_s2{0, -9810, 0};  // z: 3D scenes only
  bool three_d = false;
  const char* type() const override { return "gravity"; }
  ModelTraits traits() const override { return {.body_force = true, .state_only = true}; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override {
    out.value("gx", acceleration_mm_s2.x);
    out.value("gy", acceleration_mm_s2.y);
    if (three_d) out.value("gz", acceleration_mm_s2.z);
  }
};
std::shared_ptr<const ModelSpec> read_gravity_model(const io::TomlTable& entry, const SceneSpec& scene);

template <class S>
class BasicGravityModel final : public BasicModel<S> {
public:
  using World = BasicWorld<S>;
  explicit BasicGravityModel(typename S::Vector acceleration_mm_s2) : g_(acceleration_mm_s2) {}
  const char* name() const override { return "gravity"; }
  void add_forces(World& w) override {
    for (std::size_t i = 0; i < w.particles.size(); ++i) w.particles.force[i] += w.particles.mass[i] * g_;
  }
  double force_scale(const World& w) const override {
    double m = 0;
    for (double x : w.particles.mass) m = m > x ? m : x;
    return m * norm(g_);
  }

private:
  typename S::Vector g_;
};
using GravityModel = BasicGravityModel<Planar>;

}  // namespace vac::dem
