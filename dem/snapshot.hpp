#pragma once
// What a run hands to everyone outside the engine: the state of the particles, the contacts with their
// forces, every Model's own figures, and the run's counts. Engine-neutral: the native engine and LAMMPS
// both produce it, and verify/, the outputs, the protocols and the CLI read nothing else.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec2.hpp"
#include "core/vec3.hpp"
#include "dem/figure_keys.hpp"
#include "dem/model_figures.hpp"
#include "dem/run_controls.hpp"

namespace vac::dem {

struct SnapshotContact {
  std::uint32_t i = 0, j = 0;  // i < j
  double normal_force = 0;     // N/mm (3D: N), compression positive
  Vec2 force_on_j;             // N/mm, normal + tangential; i gets the opposite (2D)
  double overlap = 0;          // mm
  Vec3 force_on_j_3d;          // N, the same in a 3D scene
};

// A 3D scene's motion, as 3-vectors (a 2D scene leaves these empty, and a 3D one the 2D fields).
struct SpatialMotion {
  std::vector<Vec3> position;          // mm
  std::vector<Vec3> velocity;          // mm/s
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<Vec3> force;             // N, net of the last evaluation (after supports, damping)
  std::vector<Vec3> torque;            // N mm
};

struct Snapshot {
  std::string engine;
  int dimension = 2;                      // 3: the motion is in `spatial`, forces in N and torques in N mm
  SpatialMotion spatial;                  // 3D only
  std::vector<Vec2> position;             // mm
  std::vector<Vec2> velocity;             // mm/s
  std::vector<double> radius;             // mm
  std::vector<double> angle;              // rad
  std::vector<double> angular_velocity;   // rad/s
  std::vector<std::uint8_t> held;         // Constraint flags (supports)
  std::vector<Vec2> force;                // N/mm, the net force of the last evaluation (after supports, damping)
  std::vector<double> torque;             // N mm/mm, likewise
  std::vector<SnapshotContact> contacts;  // in contact (overlap > 0), in (i, j) order
  std::vector<ModelFigures> models;       // in scene order
  std::uint64_t step = 0;
  double time_s = 0, time_step_s = 0;
  Residual residual;  // of the last residual check

  std::size_t size() const { return dimension == 3 ? spatial.position.size() : position.size(); }
  // The first Model of that type, or nullptr.
  const ModelFigures* model(std::string_view type) const {
    for (const ModelFigures& m : models)
      if (m.model == type) return &m;
    return nullptr;
  }
  std::optional<double> scalar(std::string_view type, std::string_view name) const {
    const ModelFigures* m = model(type);
    return m ? m->scalar(name) : std::nullopt;
  }
  // A per-particle vector summed over every Model that reports it (zero where none does): several
  // supports Models each report the reactions of their own holds.
  std::vector<Vec2> particle_vector_sum(std::string_view name) const {
    std::vector<Vec2> sum(size());
    for (const ModelFigures& m : models)
      if (const auto* v = m.particle_vector(name))
        for (std::size_t i = 0; i < sum.size() && i < v->size(); ++i) sum[i] += (*v)[i];
    return sum;
  }
  std::vector<Vec3> particle_vector_sum_3d(std::string_view name) const {
    std::vector<Vec3> sum(size());
    for (const ModelFigures& m : models)
      if (const auto* v = m.particle_vector_3d(name))
        for (std::size_t i = 0; i < sum.size() && i < v->size(); ++i) sum[i] += (*v)[i];
    return sum;
  }
  std::vector<Vec2> prestress() const { return particle_vector_sum(figure::prestress_N_per_mm); }
  std::vector<Vec2> reactions() const { return particle_vector_sum(figure::reaction_N_per_mm); }
};

}  // namespace vac::dem
