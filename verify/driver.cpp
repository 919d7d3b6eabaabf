#include "verify/driver.hpp"

#include <chrono>

#include "analytic/input_error.hpp"
#include "io/toml_reader.hpp"
#include "verify/checks.hpp"
#include "verify/scenario.hpp"

namespace vac::verify {

bool VerificationRun::all_must_hold_pass() const {
  for (const auto& r : results)
    if (r.outcome == Outcome::fail) return false;
  return true;
}

int VerificationRun::exit_code() const {
  if (!input_errors.empty()) return 2;
  return all_must_hold_pass() ? 0 : 1;
}

VerificationRun run_verification(const VerifyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  VerificationRun run;
  if (!std::filesystem::is_directory(options.data_dir))
    throw InputError("--data " + options.data_dir.string() + ": not a directory");
  for (const auto& file : scenario_files(options.data_dir)) {
    try {
      const Scenario s(file);
      if (!options.only.empty() && s.name != options.only) continue;
      const toml::array* checks = s.document["checks"].as_array();
      if (!checks || checks->empty()) s.fail(s.document, "checks", "missing: a scenario names at least one check");
      std::vector<CheckResult> scenario_results;
      ReportExtras extras;
      extras.fast = options.fast;
      for (const toml::node& node : *checks) {
        const toml::table* spec = node.as_table();
        if (!spec) s.fail(node, "checks", "must be an array of tables");
        const std::string name = s.string(*spec, "name", "checks.name");
        const auto found = check_registry().find(name);
        if (found == check_registry().end()) s.fail(*spec, "checks.name", "unknown check '" + name + "'");
        for (auto& r : found->second(s, *spec, extras)) scenario_results.push_back(std::move(r));
      }
      run.results.insert(run.results.end(), scenario_results.begin(), scenario_results.end());
      run.figures.insert(run.figures.end(), extras.figures.begin(), extras.figures.end());
      run.markdown.insert(run.markdown.end(), extras.markdown.begin(), extras.markdown.end());
      ++run.scenarios_run;
    } catch (const ScenarioError& e) {
      run.input_errors.push_back({file, e.what()});
    } catch (const InputError& e) {
      run.input_errors.push_back({file, file.string() + ": " + e.what()});
    } catch (const io::TomlError& e) {
      run.input_errors.push_back({file, e.what()});
    }
  }
  if (!options.only.empty() && run.scenarios_run == 0 && run.input_errors.empty())
    throw InputError("--only " + options.only + ": no scenario of that name in " + options.data_dir.string());
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace vac::verify
