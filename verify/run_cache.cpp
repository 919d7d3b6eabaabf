#include "verify/run_cache.hpp"

#include "dem/scene_reader.hpp"

namespace vac::verify {
namespace {

std::string budget_of(const dem::RunControls& c) {
  dem::SpecWriter w;
  w.value("max_steps", c.max_steps);
  w.value("tolerance", c.tolerance);
  w.value("residual_interval", c.residual_interval);
  return w.text();
}

}  // namespace

const SceneRun& RunCache::scene(const std::filesystem::path& file) { return scene(dem::read_scene(file)); }

const SceneRun& RunCache::scene(const dem::SceneSpec& spec) {
  const std::string key = spec.describe() + budget_of(spec.run) + "engine " + spec.engine + "\n";
  auto it = scenes_.find(key);
  if (it != scenes_.end()) return it->second;
  if (on_run) on_run("scene " + spec.name);
  SceneRun run;
  run.spec = spec;
  const auto engine = dem::make_engine(spec);
  run.initial = engine->snapshot();
  dem::RunObserver observer;
  observer.on_progress = [&](const dem::RunProgress& p) {
    if (p.step % spec.run.residual_interval == 0) {
      run.history_step.push_back(static_cast<double>(p.step));
      run.history_residual.push_back(p.residual.max_relative);
    }
  };
  run.report = engine->run(observer);
  run.final = engine->snapshot();
  return scenes_.emplace(key, std::move(run)).first->second;
}

const protocols::BeamBendingResult& RunCache::bending(const protocols::BeamBendingSpec& spec) {
  dem::SpecWriter w;
  w.value("loading", static_cast<int>(spec.loading));
  w.value("control", static_cast<int>(spec.control));
  for (double v : spec.levels) w.value("level", v);
  for (double v : spec.snapshot_levels) w.value("snapshot_level", v);
  const std::string key = protocols::bending_scene_spec(spec).describe() + budget_of(spec.relax) + w.text();
  auto it = bending_.find(key);
  if (it == bending_.end()) {
    if (on_run) on_run("bending " + std::to_string(spec.rows) + " x " + std::to_string(spec.columns));
    it = bending_.emplace(key, protocols::run_beam_bending(spec)).first;
  }
  return it->second;
}

}  // namespace vac::verify
