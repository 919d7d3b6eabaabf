#pragma once
// The runs of one verification, kept so that several checks read one DEM run or one bending test
// instead of repeating it. Owned by the driver; keyed by the content of what is run (a scene's
// canonical description and its budget), so the same run asked for by two scenarios is one run.
//
// Scenarios run on several workers at once (verify/driver.cpp), so the cache is shared between
// threads: the first to ask for a run computes it while later askers wait for it, and every asker
// gets the same result whichever came first. A run is deterministic and independent of the thread
// count of its engine, so neither the schedule nor `one_engine_thread` changes any figure.
#include <algorithm>
#include <any>
#include <atomic>
#include <exception>
#include <filesystem>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <optional>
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

// What one run of the cache cost, and the check that made it (the report's timing table).
struct RunRecord {
  std::string what;             // "scene NAME", "bending 4 x 20 ...", a memo's key
  double seconds = 0;           // its wall time
  std::string scenario, check;  // who asked for it first, and so paid for it
  std::size_t reuses = 0;       // how many later asks it answered
};

// Who is asking, per thread: the driver sets it around each check, the cache adds to it.
struct CheckCosts {
  std::string scenario, check;
  std::size_t runs_made = 0, runs_reused = 0;
  double made_seconds = 0;    // the wall time of the runs it made
  double reused_seconds = 0;  // what the runs it reused cost whoever made them
};

class RunCache {
public:
  // Told what is about to run (a scene, a bending test) and for which scenario, for progress lines; may
  // be empty. Called from the thread that runs it.
  std::function<void(const std::string& scenario, const std::string& what)> on_run;
  // Run every engine on one thread: the verification's scenes are small (at most a few thousand bodies),
  // where a second OpenMP thread costs more than it gains, and the cores go to scenarios and runs side by
  // side instead. The results are the same (an engine's figures do not depend on its thread count).
  bool one_engine_thread = true;

  // The threads the verification may run at once, and how many of them scenario workers hold; the rest
  // are spare for in_parallel. A worker with no scenario left hands its thread back.
  void set_threads(std::size_t total, std::size_t workers) {
    spare_ = static_cast<long>(total) - static_cast<long>(workers);
  }
  void release_worker() { ++spare_; }
  // Runs `tasks` (each asking this cache for runs) side by side on the spare threads and the calling one,
  // returning when all are done; the first task's error, in task order, is rethrown. A check calls it with
  // the runs it is about to read, then reads them as before: it changes when they run, not what they give.
  void in_parallel(const std::vector<std::function<void()>>& tasks);

  // The scene file read, run on its engine to the end of its budget.
  const SceneRun& scene(const std::filesystem::path& file);
  const SceneRun& scene(const dem::SceneSpec& spec);
  const protocols::BeamBendingResult& bending(const protocols::BeamBendingSpec& spec);

  // Any other derived result, computed once per key.
  template <class T, class Compute>
  const T& memo(const std::string& key, Compute&& compute) {
    return std::any_cast<const T&>(once<std::any>(other_, key, label_of(key), [&] { return std::any(compute()); }));
  }

  // The costs of the check running on this thread go to `costs` until it is set again (nullptr: none).
  static void attribute_to(CheckCosts* costs);
  std::vector<RunRecord> records() const;  // every run made, in the order they were asked for

private:
  static std::string label_of(const std::string& key) {
    return key.substr(0, std::min(key.find('\n'), std::size_t{60}));
  }
  template <class T>
  struct Slot {
    std::shared_future<void> ready;
    std::optional<T> value;
    std::exception_ptr error;
    std::size_t record = 0;  // its index in records_
  };
  // Defined in run_cache.cpp for the three kinds of slot.
  template <class T>
  const T& once(std::map<std::string, Slot<T>>& slots, const std::string& key, const std::string& what,
                const std::function<T()>& compute);

  mutable std::mutex mutex_;
  std::map<std::string, Slot<SceneRun>> scenes_;
  std::map<std::string, Slot<protocols::BeamBendingResult>> bending_;
  std::map<std::string, Slot<std::any>> other_;
  std::vector<RunRecord> records_;
  std::mutex lammps_;  // LAMMPS' library keeps global state: one instance runs at a time
  std::atomic<long> spare_{0};
};

}  // namespace vac::verify
