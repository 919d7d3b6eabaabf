#pragma once
// The runs of one verification, kept so that several checks read one DEM run or one bending test
// instead of repeating it. Owned by the driver; keyed by the content of what is run (a scene's
// canonical description and its budget), so the same run asked for by two scenarios is one run.
#include <any>
#include <functional>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "protocols/beam_bending.hpp"

namespace vac::verify {

struct SceneRun {
  dem::SceneSpec spec;
  dem::Snapshot initial, final;
  dem::RunReport report;
  std::vector<double> history_step, history_residual;  // the residual at every check
};

class RunCache {
public:
  // Told what is about to run (a scene, a bending test), for progress lines; may be empty.
  std::function<void(const std::string&)> on_run;

  // The scene file read, run on its engine to the end of its budget.
  const SceneRun& scene(const std::filesystem::path& file);
  const SceneRun& scene(const dem::SceneSpec& spec);
  const protocols::BeamBendingResult& bending(const protocols::BeamBendingSpec& spec);

  // Any other derived result, computed once per key.
  template <class T, class Compute>
  const T& memo(const std::string& key, Compute&& compute) {
    auto it = other_.find(key);
    if (it == other_.end()) it = other_.emplace(key, std::any(compute())).first;
    return *std::any_cast<T>(&it->second);
  }

private:
  std::map<std::string, SceneRun> scenes_;
  std::map<std::string, protocols::BeamBendingResult> bending_;
  std::map<std::string, std::any> other_;
};

}  // namespace vac::verify
