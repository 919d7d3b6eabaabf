#include "verify/driver.hpp"

#include <algorithm>
#include <chrono>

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
  s.root.only_keys({"name", "title", "source", "case", "table", "settings", "checks", "known_discrepancy"});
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

VerificationRun run_verification(const VerifyOptions& options,
                                 const std::function<void(double, const std::string&)>& on_progress) {
  const auto start = std::chrono::steady_clock::now();
  VerificationRun run;
  std::error_code error;
  if (!std::filesystem::is_directory(options.data_dir, error))
    throw InputError("--data " + options.data_dir.string() + ": not a directory");
  const std::vector<std::filesystem::path> files = scenario_files(options.data_dir);
  if (files.empty()) throw InputError("--data " + options.data_dir.string() + ": no scenario files (*.toml) in it");
  RunCache cache;
  std::size_t index = 0;
  std::string current;
  if (on_progress)
    cache.on_run = [&](const std::string& what) {
      on_progress(static_cast<double>(index) / static_cast<double>(files.size()), current + ": " + what);
    };
  for (const auto& file : files) {
    try {
      const Scenario s(file);
      if (!options.only.empty() && s.name != options.only) {
        ++index;
        continue;
      }
      current = s.name;
      if (on_progress) on_progress(static_cast<double>(index) / static_cast<double>(files.size()), s.name);
      const auto scenario_start = std::chrono::steady_clock::now();
      validate_scenario(s);
      const std::vector<io::TomlTable> checks = s.root.tables("checks");
      std::vector<CheckResult> results;
      ReportExtras extras;
      for (const io::TomlTable& spec : checks) {
        const std::string name = spec.string("name");
        const CheckContext ctx{s, spec, name, extras, cache, options.fast};
        for (auto& r : check_registry().at(name).run(ctx)) results.push_back(std::move(r));
      }
      for (CheckResult& r : results) judge(r);
      run.results.insert(run.results.end(), results.begin(), results.end());
      ScenarioSummary summary{s.name, s.title, s.source, file,
                              std::chrono::duration<double>(std::chrono::steady_clock::now() - scenario_start).count(),
                              run.figures.size(), extras.figures.size(), run.markdown.size(), extras.markdown.size()};
      run.figures.insert(run.figures.end(), extras.figures.begin(), extras.figures.end());
      run.markdown.insert(run.markdown.end(), extras.markdown.begin(), extras.markdown.end());
      run.scenarios.push_back(summary);
      ++run.scenarios_run;
    } catch (const io::TomlError& e) {
      run.input_errors.push_back({file, e.what()});
    } catch (const InputError& e) {
      run.input_errors.push_back({file, file.string() + ": " + e.what()});
    }
    ++index;
  }
  if (!options.only.empty() && run.scenarios_run == 0 && run.input_errors.empty())
    throw InputError("--only " + options.only + ": no scenario of that name in " + options.data_dir.string());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace vac::verify
