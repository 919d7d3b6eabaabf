#include "dem/models/gravity_model.hpp"

#include "dem/model_parsing.hpp"
#include "dem/scene_spec.hpp"

namespace vac::dem {

std::unique_ptr<Model> GravityModelSpec::create(const SceneSpec&) const {
  return std::make_unique<GravityModel>(Vec2{acceleration_mm_s2.x, acceleration_mm_s2.y});
}

std::unique_ptr<Model3D> GravityModelSpec::create_3d(const SceneSpec&) const {
  return std::make_unique<BasicGravityModel<Spatial>>(acceleration_mm_s2);
}

std::shared_ptr<const ModelSpec> read_gravity_model(const io::TomlTable& t, const SceneSpec& scene) {
  t.only_keys({"type", "acceleration_mm_s2"});
  auto spec = std::make_shared<GravityModelSpec>();
  if (scene.dimension == 3) {
    spec->three_d = true;
    spec->acceleration_mm_s2 = read_vec3(t, "acceleration_mm_s2", {0, 0, -9810}, "mm/s^2");
  } else {
    const Vec2 g = read_vec2(t, "acceleration_mm_s2", {0, -9810}, "mm/s^2");
    spec->acceleration_mm_s2 = {g.x, g.y, 0};
  }
  return spec;
}

}  // namespace vac::dem
