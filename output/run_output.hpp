#pragma once
// What a run writes into its output directory, every file atomically (temporary file, then rename),
// all from Snapshots:
//   particles_<step>.csv, contacts_<step>.csv  HADES-style frames: coordinates, every Model's
//                                              per-particle figures (prestress, reactions), contact forces
//   frame_<step>.vtp and run.pvd               the same for ParaView (VTK XML PolyData, no VTK library)
//   summary.json                               steps, residual, wall time, Model figures, particles, contacts
//   network.svg                                final contact network and prestress vectors
// The restart state is the engine's own (Engine::write_restart).
#include <filesystem>
#include <string>
#include <vector>

#include "dem/scene_spec.hpp"
#include "dem/snapshot.hpp"
#include "output/figure_columns.hpp"
#include "output/output_directory.hpp"

namespace vac::output {

class RunOutput {
public:
  RunOutput(OutputDirectory& directory, dem::OutputOptions options);
  const dem::OutputOptions& options() const { return options_; }
  void write_frame(const dem::Snapshot& s);
  // The final frame (unless it was just written), summary and SVG.
  void finish(const dem::Snapshot& s, const dem::RunReport& report, const std::string& scene_name);

private:
  OutputDirectory& dir_;
  dem::OutputOptions options_;
  void add_to_collection(double time_s, const std::string& vtk_name);  // run.pvd, rewritten
  std::uint64_t last_frame_step_ = ~std::uint64_t{0};
  std::vector<std::pair<double, std::string>> vtk_frames_;  // (time, file) for run.pvd
};

void write_summary_json(const std::filesystem::path& file, const dem::Snapshot& s, const dem::RunReport& report,
                        const std::string& scene_name);

// A 3D scene's (output/run_output_3d.cpp): the frame's CSVs and VTK file, the summary, the per-particle
// vector figures (reactions in N) summed over the Models that report them.
struct VectorColumn3D {
  std::string name;
  std::vector<Vec3> values;
};
std::vector<VectorColumn3D> vector_columns_3d(const dem::Snapshot& s);
void write_frame_files_3d(OutputDirectory& dir, const dem::Snapshot& s, const dem::OutputOptions& options,
                          const std::string& tag, const std::string& vtk_name);
void write_summary_json_3d(const std::filesystem::path& file, const dem::Snapshot& s, const dem::RunReport& report,
                           const std::string& scene_name);

}  // namespace vac::output
