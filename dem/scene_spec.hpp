#pragma once
// A scene as plain data: the particles, the material, one spec per Model, the run controls and the
// outputs. It holds no runtime object, so it can be validated, printed, fingerprinted for a restart and
// handed to any engine (dem/engine.hpp). Scene files load into it (dem/scene_reader.hpp); protocols
// build it in code (protocols/beam_bending.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/disk.hpp"
#include "core/vec3.hpp"
#include "dem/material.hpp"
#include "dem/model.hpp"
#include "dem/run_controls.hpp"

namespace vac::dem {

struct OutputOptions {
  std::uint64_t frame_interval = 0;  // steps between frames; 0: the final frame only
  bool csv = true, vtk = true, svg = true;
  // A 3D scene's network figure: the contact network projected on this plane ("xy", "xz" or "yz").
  std::string projection = "xz";
};

struct SceneSpec {
  std::filesystem::path file;  // where it was read from (empty: built in code)
  std::string name;
  // 2: disks per mm of depth (`particles`); 3: spheres (`spheres`), forces in N, torques in N mm.
  int dimension = 2;
  Packing particles;            // mm, 2D; the index is the particle's identity
  std::vector<Sphere> spheres;  // mm, 3D
  // 3D: each sphere's velocity (mm/s) and angular velocity (rad/s) at t = 0; empty: at rest.
  std::vector<Vec3> initial_velocity_mm_s, initial_angular_velocity_rad_s;
  std::size_t particle_count() const { return dimension == 3 ? spheres.size() : particles.size(); }
  double max_initial_overlap = 0.01;  // fraction of the smaller radius
  MaterialSpec material;
  std::vector<std::shared_ptr<const ModelSpec>> models;  // in scene order
  RunControls run;
  OutputOptions output;
  std::string engine = "native";

  // The canonical text of everything that changes the state a step computes: not the name, the file,
  // the outputs, the thread count (results are bit-identical for any) or the run's budget and stopping
  // rule (max_steps, tolerance, residual_interval), which a restart may change.
  std::string describe() const;
  std::string fingerprint() const { return fingerprint_of(describe()); }
};

// Throws InputError unless every particle has a finite centre and a mass (density x pi r^2 per mm of
// depth in 2D, density x 4/3 pi r^3 in 3D) and an inertia (m r^2 / 2; 2/5 m r^2) that are normal, finite
// doubles: a radius of 1e-308 mm has a mass of 0, one of 1e150 mm an infinite inertia, and the
// integrator divides by both.
void validate_particles(const SceneSpec& spec);

}  // namespace vac::dem
