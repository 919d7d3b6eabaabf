#pragma once
// What a user reads at the end of a run: the result in a few lines of 100 columns, and, for a run that
// did not relax, where it is stuck and a likely cause.
#include <string>
#include <vector>

#include "dem/scene_spec.hpp"
#include "dem/snapshot.hpp"

namespace vac::output {

// "name: relaxed in N steps, ...", the residuals, each Model's scalar figures, and where the outputs are.
std::string run_summary(const std::string& scene_name, const dem::SceneSpec& spec, const dem::Snapshot& s,
                        const dem::RunReport& report, const std::string& out_dir);

// For a run that did not reach its tolerance: the particle with the largest unbalanced force (its index,
// position and force over the mean contact force), whether the residual was still falling over the
// second half of the run (`residual_history`, the residual at every check), and a hint.
std::string diagnose_unrelaxed(const dem::SceneSpec& spec, const dem::Snapshot& s,
                               const std::vector<double>& residual_history);

// Warnings before a run: a scene the user most likely did not mean (no contact Model: nothing keeps the
// particles apart; gravity with no supports: nothing holds the packing up).
std::vector<std::string> scene_warnings(const dem::SceneSpec& spec);

}  // namespace vac::output
