#include "dem/models/support_model.hpp"

#include "dem/model_parsing.hpp"
#include "dem/scene_spec.hpp"

namespace vac::dem {

std::unique_ptr<Model> SupportModelSpec::create(const SceneSpec&) const {
  return std::make_unique<SupportModel>(particles, hold);
}

std::unique_ptr<Model3D> SupportModelSpec::create_3d(const SceneSpec&) const {
  return std::make_unique<BasicSupportModel<Spatial>>(particles, hold);
}

std::shared_ptr<const ModelSpec> read_support_model(const io::TomlTable& t, const SceneSpec& scene) {
  t.only_keys({"type", "particles", "hold"});
  auto spec = std::make_shared<SupportModelSpec>();
  spec->particles = read_particle_indices(t, "particles", scene.particle_count());
  if (scene.dimension == 3) {
    const std::string hold = t.choice("hold", "all", {"all", "x", "y", "z", "xy", "xz", "yz", "xyz", "rotation"});
    if (hold == "all")
      spec->hold = hold_all_3d;
    else if (hold == "rotation")
      spec->hold = hold_rotation;
    else {
      spec->hold = 0;
      for (char c : hold) spec->hold |= c == 'x' ? hold_x : c == 'y' ? hold_y : hold_z;
    }
    return spec;
  }
  const std::string hold = t.choice("hold", "all", {"all", "x", "y", "xy", "rotation"});
  spec->hold = hold == "all"  ? hold_all
               : hold == "x"  ? hold_x
               : hold == "y"  ? hold_y
               : hold == "xy" ? hold_x | hold_y
                              : hold_rotation;
  return spec;
}

}  // namespace vac::dem
