#pragma once
// Supports hold chosen degrees of freedom of chosen particles: the held components of the net force
// become the reaction (recorded, and reported as "reaction_N_per_mm"), and the integrator keeps those
// components of the velocity at zero. Several supports Models may hold the same particle; a component
// one of them has already cancelled carries no reaction in the next, so their reactions add up.
//
// Scene entry: type = "supports", particles = [indices], hold = "all" | "x" | "y" | "xy" | "rotation";
// in 3D also "z", "xz", "yz", "xyz" ("all": every translation and the rotation).
#include <vector>

#include "dem/figure_keys.hpp"
#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct SupportModelSpec final : ModelSpec {
  std::vector<std::size_t> particles;
  std::uint8_t hold = hold_all;
  const char* type() const override { return "supports"; }
  ModelTraits traits() const override { return {.holds = true, .state_only = true}; }
  bool once_per_scene() const override { return false; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override {
    out.indices("particles", particles);
    out.value("hold", static_cast<int>(hold));
  }
};
std::shared_ptr<const ModelSpec> read_support_model(const io::TomlTable& entry, const SceneSpec& scene);

template <class S>
class BasicSupportModel final : public BasicModel<S> {
public:
  using World = BasicWorld<S>;
  BasicSupportModel(std::vector<std::size_t> held, std::uint8_t hold) : particles_(std::move(held)), hold_(hold) {}
  const char* name() const override { return "supports"; }
  ModelStage stage() const override { return ModelStage::support; }
  void initialise(World& w) override {
    for (std::size_t i : particles_) w.particles.constraint[i] |= hold_;
  }
  void add_forces(World& w) override {
    auto& s = w.particles;
    reaction_.assign(s.size(), {});
    for (std::size_t i : particles_) {
      if (hold_ & hold_x) reaction_[i].x = -s.force[i].x, s.force[i].x = 0;
      if (hold_ & hold_y) reaction_[i].y = -s.force[i].y, s.force[i].y = 0;
      if constexpr (S::dimension == 3)
        if (hold_ & hold_z) reaction_[i].z = -s.force[i].z, s.force[i].z = 0;
      if (hold_ & hold_rotation) s.torque[i] = {};
    }
  }
  void report(ModelFigures& f, const World&) const override {
    if constexpr (S::dimension == 2)
      f.particle_vectors.push_back({figure::reaction_N_per_mm, reaction_});
    else
      f.particle_vectors_3d.push_back({figure::reaction_N, reaction_});
  }

private:
  std::vector<std::size_t> particles_;
  std::uint8_t hold_;
  std::vector<typename S::Vector> reaction_;  // N/mm (2D) or N (3D), on every particle (zero where none is held)
};
using SupportModel = BasicSupportModel<Planar>;

}  // namespace vac::dem
