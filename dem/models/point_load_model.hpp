#pragma once
// Point loads on chosen particles, ramped linearly from zero over `ramp_steps` steps (0: at once). A
// protocol scales them with the control "load_factor" (load control of a bending test).
//
// Scene entry: type = "point_loads", loads = [{particle, fx_N_per_mm, fy_N_per_mm, torque_N_mm_per_mm}],
// ramp_steps. In 3D: loads = [{particle, fx_N, fy_N, fz_N, torque_N_mm = [tx, ty, tz]}].
#include <vector>

#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

template <class S>
struct BasicPointLoad {
  std::size_t particle = 0;
  typename S::Vector force;   // N/mm (2D) or N (3D) at full load
  typename S::Spin torque{};  // N mm/mm (2D) or N mm (3D) at full load
};
using PointLoad = BasicPointLoad<Planar>;
using PointLoad3D = BasicPointLoad<Spatial>;

struct PointLoadModelSpec final : ModelSpec {
  std::vector<PointLoad> loads;       // 2D
  std::vector<PointLoad3D> loads_3d;  // 3D
  std::uint64_t ramp_steps = 0;
  double initial_factor = 1.0;  // of the given forces, until a protocol sets another
  const char* type() const override { return "point_loads"; }
  ModelTraits traits() const override { return {.state_only = true}; }
  bool once_per_scene() const override { return false; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override;
};
std::shared_ptr<const ModelSpec> read_point_load_model(const io::TomlTable& entry, const SceneSpec& scene);

template <class S>
class BasicPointLoadModel final : public BasicModel<S> {
public:
  using World = BasicWorld<S>;
  using PointLoad = BasicPointLoad<S>;
  BasicPointLoadModel(std::vector<PointLoad> loads, std::uint64_t ramp_steps, double factor)
      : loads_(std::move(loads)), ramp_(ramp_steps), factor_(factor) {}
  const char* name() const override { return "point_loads"; }
  void add_forces(World& w) override;
  double force_scale(const World&) const override;
  // "load_factor": every load becomes `value` times its given force from now on (the ramp is over).
  bool set_control(std::string_view name, double value) override;
  void report(ModelFigures& figures, const World& world) const override;
  void save(StateWriter& out) const override { out.record("point_loads").real(factor_).count(ramp_); }
  void restore(StateReader& in, const World&) override {
    in.record("point_loads");
    factor_ = in.finite();
    ramp_ = in.count();
  }

private:
  double ramp_factor(std::uint64_t step) const;
  std::vector<PointLoad> loads_;
  std::uint64_t ramp_;
  double factor_;
};
using PointLoadModel = BasicPointLoadModel<Planar>;
extern template class BasicPointLoadModel<Planar>;
extern template class BasicPointLoadModel<Spatial>;

}  // namespace vac::dem
