#include "verify/driver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>

#include "core/input_error.hpp"
#include "verify/check_helpers.hpp"
#include "verify/checks.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {
namespace {

void add_keys(std::vector<std::string_view>& to, const std::vector<std::string_view>& keys) {
  for (std::string_view k : keys)
    if (std::find(to.begin(), to.end(), k) == to.end()) to.push_back(k);
}

// Every key of the scenario must be one its checks read: an unknown key (a typo, a unit in the wrong
// name) is an error before anything runs.
}  // namespace

void validate_scenario(const Scenario& s) {
  const std::vector<io::TomlTable> checks = s.root.tables("checks");
  if (checks.empty()) s.root.fail("checks", "missing: a scenario names at least one check");
  s.root.only_keys({"name", "title", "source", "case", "table", "settings", "checks", "known_discrepancy", "long"});
  std::vector<std::string_view> case_keys, table_keys, settings_keys;
  for (const io::TomlTable& spec : checks) {
    const std::string name = spec.string("name");
    const auto found = check_registry().find(name);
    if (found == check_registry().end()) spec.fail("name", "unknown check '" + name + "'");
    std::vector<std::string_view> keys = {"name"};
    add_keys(keys, found->second.check_keys);
    spec.only_keys(keys);
    add_keys(case_keys, found->second.case_keys);
    add_keys(table_keys, found->second.table_keys);
    add_keys(settings_keys, found->second.settings_keys);
  }
  auto check_table = [&](const char* key, const std::vector<std::string_view>& keys) {
    if (const auto t = s.root.table(key)) {
      if (keys.empty()) s.root.fail(key, "no check of this scenario reads it");
      t->only_keys(keys);
    }
  };
  check_table("case", case_keys);
  check_table("table", table_keys);
  check_table("settings", settings_keys);
  // The long tier's settings ([long.case], ...; laid over these by `verify --long`): the same keys.
  if (const auto l = s.root.table("long")) {
    l->only_keys({"case", "table", "settings"});
    for (const auto& [key, keys] :
         {std::pair{"case", &case_keys}, {"table", &table_keys}, {"settings", &settings_keys}})
      if (const auto t = l->table(key)) {
        if (!s.root.table(key)) l->fail(key, std::string("there is no [") + key + "] for it to replace keys of");
        t->only_keys(*keys);
      }
  }
  known_discrepancies(s);  // validates its entries
}

bool VerificationRun::all_must_hold_pass() const {
  for (const auto& r : results)
    if (r.outcome == Outcome::fail) return false;
  return true;
}

int VerificationRun::exit_code() const {
  if (!input_errors.empty()) return 2;
  return all_must_hold_pass() ? 0 : 1;
}

double VerificationRun::scenario_seconds() const {
  double sum = 0;
  for (const ScenarioSummary& s : scenarios) sum += s.seconds;
  return sum;
}

namespace {

// What one scenario file gave: run by any worker, merged in file order.
struct ScenarioOutcome {
  bool ran = false;
  std::vector<CheckResult> results;
  ReportExtras extras;
  ScenarioSummary summary;
  std::vector<CheckTiming> timings;
  std::optional<ScenarioInputError> error;
  std::exception_ptr bug;  // anything but bad input: rethrown after every worker has stopped
};

ScenarioOutcome run_scenario(const std::filesystem::path& file, const VerifyOptions& options, RunCache& cache,
                             const std::function<void(const std::string&)>& starting) {
  ScenarioOutcome o;
  try {
    const Scenario s(file, options.long_tier ? Tier::long_tier : Tier::standard);
    if (!options.only.empty() && s.name != options.only) return o;
    starting(s.name);
    const auto scenario_start = std::chrono::steady_clock::now();
    validate_scenario(s);
    for (const io::TomlTable& spec : s.root.tables("checks")) {
      const std::string name = spec.string("name");
      const CheckContext ctx{s, spec, name, o.extras, cache, options.fast};
      CheckCosts costs{s.name, name};
      RunCache::attribute_to(&costs);
      const auto check_start = std::chrono::steady_clock::now();
      std::vector<CheckResult> results;
      try {
        results = check_registry().at(name).run(ctx);
      } catch (...) {
        RunCache::attribute_to(nullptr);
        throw;
      }
      RunCache::attribute_to(nullptr);
      o.timings.push_back({s.name, name,
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - check_start).count(),
                           costs.runs_made, costs.runs_reused, costs.made_seconds, costs.reused_seconds});
      for (auto& r : results) o.results.push_back(std::move(r));
    }
    for (CheckResult& r : o.results) judge(r);
    o.summary = {s.name,
                 s.title,
                 s.source,
                 file,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - scenario_start).count(),
                 0,
                 o.extras.figures.size(),
                 0,
                 o.extras.markdown.size()};
    o.ran = true;
  } catch (const io::TomlError& e) {
    o.error = ScenarioInputError{file, e.what()};
  } catch (const InputError& e) {
    o.error = ScenarioInputError{file, file.string() + ": " + e.what()};
  } catch (...) {
    o.bug = std::current_exception();
  }
  return o;
}

}  // namespace

VerificationRun run_verification(const VerifyOptions& options,
                                 const std::function<void(double, const std::string&)>& on_progress) {
  const auto start = std::chrono::steady_clock::now();
  VerificationRun run;
  std::error_code error;
  if (!std::filesystem::is_directory(options.data_dir, error))
    throw InputError("--data " + options.data_dir.string() + ": not a directory");
  const std::vector<std::filesystem::path> files = scenario_files(options.data_dir);
  if (files.empty()) throw InputError("--data " + options.data_dir.string() + ": no scenario files (*.toml) in it");
  if (options.jobs < 0) throw InputError("--jobs " + std::to_string(options.jobs) + ": give 0 (one per core) or more");
  // Workers: one per core unless told, never more than there are scenarios to run; cores no worker holds
  // (with --only, or once the scenarios are all started) run a check's runs side by side (in_parallel).
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t to_run = options.only.empty() ? files.size() : 1;
  const std::size_t jobs =
      std::min<std::size_t>(options.jobs > 0 ? static_cast<std::size_t>(options.jobs) : cores, to_run);
  run.jobs = static_cast<int>(jobs);
  RunCache cache;
  cache.set_threads(cores, jobs);
  // Progress from every worker, one line at a time: the files done, and what runs where.
  std::mutex progress_mutex;
  std::size_t done = 0;
  auto report = [&](const std::string& what) {
    if (!on_progress) return;
    const std::lock_guard lock(progress_mutex);
    on_progress(static_cast<double>(done) / static_cast<double>(files.size()), what);
  };
  if (on_progress)
    cache.on_run = [&](const std::string& scenario, const std::string& what) { report(scenario + ": " + what); };
  std::vector<ScenarioOutcome> outcomes(files.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < files.size();) {
      outcomes[k] = run_scenario(files[k], options, cache, report);
      const std::lock_guard lock(progress_mutex);
      ++done;
    }
    cache.release_worker();  // nothing left to start: this core is spare for the runs of the others
  };
  std::vector<std::thread> workers;
  for (std::size_t w = 1; w < jobs; ++w) workers.emplace_back(work);
  work();
  for (std::thread& w : workers) w.join();
  // Merged in file order, so that nothing in the report depends on the schedule.
  for (ScenarioOutcome& o : outcomes) {
    if (o.bug) std::rethrow_exception(o.bug);
    if (o.error) run.input_errors.push_back(*o.error);
    if (!o.ran) continue;
    o.summary.first_figure = run.figures.size();
    o.summary.first_markdown = run.markdown.size();
    run.results.insert(run.results.end(), o.results.begin(), o.results.end());
    run.figures.insert(run.figures.end(), o.extras.figures.begin(), o.extras.figures.end());
    run.markdown.insert(run.markdown.end(), o.extras.markdown.begin(), o.extras.markdown.end());
    run.check_timings.insert(run.check_timings.end(), o.timings.begin(), o.timings.end());
    run.scenarios.push_back(o.summary);
    ++run.scenarios_run;
  }
  if (!options.only.empty() && run.scenarios_run == 0 && run.input_errors.empty())
    throw InputError("--only " + options.only + ": no scenario of that name in " + options.data_dir.string());
  run.runs = cache.records();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace vac::verify
