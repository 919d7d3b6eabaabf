#pragma once
// The native engine: this toolkit's own DEM (dem/simulation.hpp) behind the engine seam, instantiated for
// the scene's dimension (make_engine picks NativeEngine or NativeEngine3D; dem/space.hpp).
//
// Restart file: text records (dem/state_io.hpp), hexadecimal doubles, in this order: a version line,
// the scene's fingerprint and particle count, the clock, FIRE, the residual, every particle, the contact
// pairs with their tangential springs, each Model's own records, and a checksum (FNV-1a over every byte
// before it). A 3D particle's record holds its position, velocity, angular velocity, force and torque as
// 3-vectors, a contact's its spring and tangential force. A file from another scene, a damaged file and a truncated one are refused, naming the
// reason, before anything of the run is changed.
#include "dem/engine.hpp"
#include "dem/simulation.hpp"

namespace vac::dem {

template <class S>
class BasicNativeEngine final : public Engine {
public:
  using Simulation = BasicSimulation<S>;
  explicit BasicNativeEngine(const SceneSpec& spec);
  const char* name() const override { return "native"; }
  RunReport run(const RunObserver& observer) override;
  Snapshot snapshot() const override;
  bool set_control(std::string_view name, double value) override;
  void add_supports(const std::vector<std::size_t>& particles, std::uint8_t hold) override;
  void place(const std::vector<std::size_t>& particles, const std::vector<Vec2>& positions) override;
  void write_restart(const std::filesystem::path& file) const override;
  std::string checkpoint() const override;
  void restore(const std::string& checkpoint) override { read_restart_content(checkpoint, "checkpoint"); }
  void read_restart(const std::filesystem::path& file) override;
  // The same from a restart file's content, as if read from `file` (tests, fuzzing).
  void read_restart_content(const std::string& content, const std::filesystem::path& file);

  const Simulation& simulation() const { return sim_; }  // the engine's tests

private:
  std::string fingerprint_;
  Simulation sim_;
};

using NativeEngine = BasicNativeEngine<Planar>;
using NativeEngine3D = BasicNativeEngine<Spatial>;
extern template class BasicNativeEngine<Planar>;
extern template class BasicNativeEngine<Spatial>;

// The World of a scene: its particles with the material's density.
World build_world(const SceneSpec& spec);
World3D build_world_3d(const SceneSpec& spec);
template <class S>
BasicWorld<S> build_world_of(const SceneSpec& spec) {
  if constexpr (S::dimension == 2)
    return build_world(spec);
  else
    return build_world_3d(spec);
}

// Every Model of a scene, created for its space (both engines build theirs so).
template <class S>
std::vector<std::unique_ptr<BasicModel<S>>> create_models(const SceneSpec& spec) {
  std::vector<std::unique_ptr<BasicModel<S>>> models;
  for (const auto& m : spec.models) {
    if constexpr (S::dimension == 2)
      models.push_back(m->create(spec));
    else
      models.push_back(m->create_3d(spec));
  }
  return models;
}

}  // namespace vac::dem
