#pragma once
// Global damping towards a static state: viscous (F -= c m v, c in 1/s) or Cundall's local non-viscous
// damping (each component F_k -= alpha |F_k| sign(v_k), 0 < alpha < 1), which leaves the static state
// untouched and does not depend on the mass scale.
//
// Scene entry: type = "damping", kind = "cundall" | "viscous", coefficient (alpha, default 0.7; or c in
// 1/s, default 1).
#include <cmath>

#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

enum class DampingKind { viscous, cundall };

struct DampingModelSpec final : ModelSpec {
  DampingKind kind = DampingKind::cundall;
  double coefficient = 0.7;
  const char* type() const override { return "damping"; }
  ModelTraits traits() const override { return {.damps = true, .state_only = true}; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override {
    out.value("kind", kind == DampingKind::cundall ? "cundall" : "viscous");
    out.value("coefficient", coefficient);
  }
};
std::shared_ptr<const ModelSpec> read_damping_model(const io::TomlTable& entry, const SceneSpec& scene);

template <class S>
class BasicDampingModel final : public BasicModel<S> {
public:
  using World = BasicWorld<S>;
  BasicDampingModel(DampingKind kind, double coefficient) : kind_(kind), c_(coefficient) {}
  const char* name() const override { return "damping"; }
  ModelStage stage() const override { return ModelStage::damping; }
  void add_forces(World& w) override;

private:
  DampingKind kind_;
  double c_;
};
using DampingModel = BasicDampingModel<Planar>;
extern template class BasicDampingModel<Planar>;
extern template class BasicDampingModel<Spatial>;

}  // namespace vac::dem
