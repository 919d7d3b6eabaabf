#pragma once
// Rigid planar walls for 3D scenes: a container's floor and sides. A sphere touches a wall where its
// centre is closer than its radius to the plane, on the wall's side (the side its normal points to).
// The contact is the sphere-sphere law (dem/contact_force_3d.hpp) with the wall as a sphere of infinite
// radius and mass: R* = r, m* = m, K = (4/3) E* sqrt(r) on the scene's material (Hertz; or the contact
// Model's linear k_n), Mindlin's spring with history per sphere and wall, the friction `friction`
// (default the material's). The wall does not move and takes no torque; its contact point is the
// sphere's point nearest the plane, r - delta/2 from the centre as between spheres.
//
// LAMMPS' fix wall/gran with pair granular's hertz and mindlin computes the same law (docs/lammps.md);
// in the LAMMPS engine this Model runs in fix external's callback as the others (it reads only the
// particles' state and its own springs).
//
// Scene entry (3D): type = "walls", planes = [{point_mm = [x, y, z], normal = [nx, ny, nz]}, ...],
// friction (optional). The normal need not be unit; it is normalised.
#include <vector>

#include "dem/contact_force.hpp"
#include "dem/contact_force_3d.hpp"
#include "dem/model.hpp"
#include "io/toml_reader.hpp"

namespace vac::dem {

struct WallPlane {
  Vec3 point;   // mm, on the plane
  Vec3 normal;  // unit, toward the side the spheres are on
};

struct WallModelSpec final : ModelSpec {
  std::vector<WallPlane> planes;
  double friction = -1;  // mu; negative: the material's
  const char* type() const override { return "walls"; }
  ModelTraits traits() const override { return {.holds = true, .state_only = true}; }
  std::unique_ptr<Model> create(const SceneSpec& scene) const override;
  std::unique_ptr<Model3D> create_3d(const SceneSpec& scene) const override;
  void describe(SpecWriter& out) const override;
};
std::shared_ptr<const ModelSpec> read_wall_model(const io::TomlTable& entry, const SceneSpec& scene);

class WallModel final : public Model3D {
public:
  WallModel(std::vector<WallPlane> planes, ContactLawParameters law, double friction);
  const char* name() const override { return "walls"; }
  void initialise(World& world) override;
  void add_forces(World& world) override;
  double critical_time_step(const World& world, double load_scale) const override;
  double current_critical_time_step(const World& world) const override;
  void report(ModelFigures& figures, const World& world) const override;
  void save(StateWriter& out) const override;
  void restore(StateReader& in, const World& world) override;

private:
  double coefficient(double radius) const;  // K of a sphere against a wall
  std::vector<WallPlane> planes_;
  ContactLawParameters law_;
  SphereLawParameters sphere_law_;
  double friction_;
  std::vector<Vec3> spring_;    // mm, per plane and sphere: spring_[p * n + i]
  std::vector<Vec3> reaction_;  // N, the walls' force on each sphere at the last evaluation
  double stiffest_ = 0, min_mass_ = INFINITY, mode_factor_ = 1, damping_factor_ = 1;
};

}  // namespace vac::dem
