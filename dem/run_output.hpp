#pragma once
// What a run writes into its output directory, every file atomically (temporary file, then rename):
//   particles_<step>.csv, contacts_<step>.csv  HADES-style frames: coordinates, prestress, contact forces
//   frame_<step>.vtp and run.pvd               the same for ParaView (VTK XML PolyData, no VTK library)
//   summary.json                               steps, residual, wall time, particles, contacts
//   network.svg                                final contact network and prestress vectors
//   state.restart                              everything needed to continue bit-identically
#include <filesystem>
#include <string>
#include <vector>

#include "dem/scene.hpp"
#include "dem/simulation.hpp"

namespace vac::dem {

class RunOutput {
public:
  RunOutput(std::filesystem::path directory, OutputOptions options);
  // Writes a frame when the step is on the frame interval.
  void on_step(const Simulation& sim);
  void write_frame(const Simulation& sim);
  // The final frame, summary, SVG and restart state.
  void finish(const Simulation& sim, const RunReport& report, const std::string& scene_name);

private:
  std::filesystem::path dir_;
  OutputOptions options_;
  std::vector<std::pair<double, std::string>> vtk_frames_;  // (time, file) for run.pvd
};

void write_summary_json(const std::filesystem::path& file, const Simulation& sim, const RunReport& report,
                        const std::string& scene_name);
void write_network_svg(const std::filesystem::path& file, const World& world);

}  // namespace vac::dem
