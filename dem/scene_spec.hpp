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
#include "dem/material.hpp"
#include "dem/model.hpp"
#include "dem/run_controls.hpp"

namespace vac::dem {

struct OutputOptions {
  std::uint64_t frame_interval = 0;  // steps between frames; 0: the final frame only
  bool csv = true, vtk = true, svg = true;
};

struct SceneSpec {
  std::filesystem::path file;  // where it was read from (empty: built in code)
  std::string name;
  Packing particles;                  // mm; the index is the particle's identity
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

// Throws InputError unless every particle has a finite centre and a mass (density x pi r^2) and an
// inertia (m r^2 / 2) that are normal, finite doubles: a radius of 1e-308 mm has a mass of 0, one of
// 1e150 mm an infinite inertia, and the integrator divides by both.
void validate_particles(const SceneSpec& spec);

}  // namespace vac::dem
