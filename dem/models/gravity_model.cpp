#include "dem/models/gravity_model.hpp"

#include "dem/model_parsing.hpp"

namespace vac::dem {

std::unique_ptr<Model> GravityModelSpec::create(const SceneSpec&) const {
  return std::make_unique<GravityModel>(acceleration_mm_s2);
}

std::shared_ptr<const ModelSpec> read_gravity_model(const io::TomlTable& t, const SceneSpec&) {
  t.only_keys({"type", "acceleration_mm_s2"});
  auto spec = std::make_shared<GravityModelSpec>();
  spec->acceleration_mm_s2 = read_vec2(t, "acceleration_mm_s2", spec->acceleration_mm_s2, "mm/s^2");
  return spec;
}

}  // namespace vac::dem
