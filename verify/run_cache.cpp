#include "verify/run_cache.hpp"

#include <chrono>
#include <thread>

#include "dem/scene_reader.hpp"

namespace vac::verify {
namespace {

thread_local CheckCosts* asking = nullptr;

std::string budget_of(const dem::RunControls& c) {
  dem::SpecWriter w;
  w.value("max_steps", c.max_steps);
  w.value("tolerance", c.tolerance);
  w.value("residual_interval", c.residual_interval);
  return w.text();
}

}  // namespace

void RunCache::attribute_to(CheckCosts* costs) { asking = costs; }

std::vector<RunRecord> RunCache::records() const {
  const std::lock_guard lock(mutex_);
  return records_;
}

template <class T>
const T& RunCache::once(std::map<std::string, Slot<T>>& slots, const std::string& key, const std::string& what,
                        const std::function<T()>& compute) {
  std::unique_lock lock(mutex_);
  auto [it, first] = slots.try_emplace(key);
  Slot<T>& slot = it->second;  // map nodes stay put: the reference outlives later insertions
  if (!first) {
    const std::shared_future<void> ready = slot.ready;
    lock.unlock();
    ready.wait();  // (made by another worker, or already there)
    lock.lock();
    RunRecord& r = records_[slot.record];
    // A check reading a run it made itself (after in_parallel) reuses nothing.
    const bool own = asking && asking->scenario == r.scenario && asking->check == r.check;
    if (!own) {
      ++r.reuses;
      if (asking) ++asking->runs_reused, asking->reused_seconds += r.seconds;
    }
    lock.unlock();
    if (slot.error) std::rethrow_exception(slot.error);
    return *slot.value;
  }
  std::promise<void> done;
  slot.ready = done.get_future().share();
  slot.record = records_.size();
  records_.push_back({what, 0, asking ? asking->scenario : "", asking ? asking->check : "", 0});
  const std::string scenario = asking ? asking->scenario : "";
  lock.unlock();
  if (on_run) on_run(scenario, what);
  const auto start = std::chrono::steady_clock::now();
  try {
    slot.value.emplace(compute());
  } catch (...) {
    slot.error = std::current_exception();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  lock.lock();
  records_[slot.record].seconds = seconds;
  if (asking) ++asking->runs_made, asking->made_seconds += seconds;
  lock.unlock();
  done.set_value();
  if (slot.error) std::rethrow_exception(slot.error);
  return *slot.value;
}

void RunCache::in_parallel(const std::vector<std::function<void()>>& tasks) {
  // Borrow up to one spare thread per task beyond the first (the caller takes tasks too).
  long borrowed = 0;
  for (long s = spare_.load(); borrowed + 1 < static_cast<long>(tasks.size()) && s > 0;)
    if (spare_.compare_exchange_weak(s, s - 1)) ++borrowed, s = spare_.load();
  CheckCosts* costs = asking;  // the helpers' runs are the calling check's
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(tasks.size());
  auto take_tasks = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < tasks.size();) try {
        tasks[k]();
      } catch (...) {
        errors[k] = std::current_exception();
      }
  };
  std::vector<std::thread> helpers;
  for (long h = 0; h < borrowed; ++h)
    helpers.emplace_back([&] {
      attribute_to(costs);
      take_tasks();
      attribute_to(nullptr);
    });
  take_tasks();
  for (std::thread& t : helpers) t.join();
  spare_ += borrowed;
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

const SceneRun& RunCache::scene(const std::filesystem::path& file) { return scene(dem::read_scene(file)); }

const SceneRun& RunCache::scene(const dem::SceneSpec& given) {
  dem::SceneSpec spec = given;
  if (one_engine_thread) spec.run.threads = 1;
  const std::string key = given.describe() + budget_of(spec.run) + "engine " + spec.engine + "\n";
  return once<SceneRun>(scenes_, key, "scene " + spec.name, [&] {
    std::unique_lock<std::mutex> one_lammps(lammps_, std::defer_lock);
    if (spec.engine == "lammps") one_lammps.lock();
    SceneRun run;
    run.spec = given;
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
    return run;
  });
}

const protocols::BeamBendingResult& RunCache::bending(const protocols::BeamBendingSpec& given) {
  protocols::BeamBendingSpec spec = given;
  if (one_engine_thread) spec.relax.threads = 1;
  dem::SpecWriter w;
  w.value("loading", static_cast<int>(spec.loading));
  w.value("control", static_cast<int>(spec.control));
  for (double v : spec.levels) w.value("level", v);
  for (double v : spec.snapshot_levels) w.value("snapshot_level", v);
  const std::string key = protocols::bending_scene_spec(given).describe() + budget_of(spec.relax) + w.text();
  return once<protocols::BeamBendingResult>(
      bending_, key, "bending " + std::to_string(spec.rows) + " x " + std::to_string(spec.columns), [&] {
        std::unique_lock<std::mutex> one_lammps(lammps_, std::defer_lock);
        if (spec.engine == "lammps") one_lammps.lock();
        return protocols::run_beam_bending(spec);
      });
}

template const std::any& RunCache::once<std::any>(std::map<std::string, Slot<std::any>>&, const std::string&,
                                                  const std::string&, const std::function<std::any()>&);

}  // namespace vac::verify
