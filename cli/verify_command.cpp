// `vacuumatics verify`: every scenario in data/, a summary on the terminal, reports in --out.
// Exit 0 when every check that must hold holds, 1 otherwise, 2 on a broken scenario or bad options.
#include <iostream>

#include "cli/commands.hpp"
#include "core/input_error.hpp"
#include "io/progress.hpp"
#include "output/output_directory.hpp"
#include "verify/baseline.hpp"
#include "verify/driver.hpp"
#include "verify/reports.hpp"

namespace vac::cli {

void add_verify_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<verify::VerifyOptions>();
  auto out_dir = std::make_shared<std::string>("verify-report");
  auto verbose = std::make_shared<bool>(false), quiet = std::make_shared<bool>(false);
  auto baseline = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("verify", "Run the verification scenarios in a data directory");
  cmd->add_option("--data", options->data_dir, "directory of scenario files (*.toml)")->capture_default_str();
  cmd->add_option("--out", *out_dir, "directory for report.md, report.json and junit.xml")->capture_default_str();
  cmd->add_option("--only", options->only, "run only the scenario of this name");
  cmd->add_flag("--fast", options->fast, "skip the expensive settings of DEM studies");
  cmd->add_flag("--long", options->long_tier,
                "the long tier: each scenario's [long] settings (the finest bead sizes, the stiffest membranes) over "
                "its defaults");
  cmd->add_option("--jobs", options->jobs,
                  "scenarios run at once (0: one per core); the report is the same for any number")
      ->capture_default_str();
  cmd->add_flag("--verbose", *verbose, "also print every result in one wide table");
  cmd->add_flag("--quiet", *quiet, "no progress lines on stderr");
  cmd->add_option("--baseline", *baseline,
                  "an earlier report.json: list every result and figure that drifted from it (exit 1 on drift)");
  cmd->callback([options, out_dir, verbose, quiet, baseline, &exit_code] {
    if (options->fast && options->long_tier)
      throw InputError("--fast and --long: choose one (the cheapest settings, or the long tier)");
    output::OutputDirectory reports(*out_dir);  // before any check runs: a bad --out fails at once
    if (!baseline->empty() && !std::filesystem::is_regular_file(*baseline))
      throw InputError("--baseline " + *baseline + ": no such file (give the report.json of an earlier run)");
    verify::VerificationRun run;
    {
      io::Progress progress("verify", *quiet);
      run = verify::run_verification(*options,
                                     [&](double done, const std::string& what) { progress.update(done, what); });
    }
    if (*verbose) verify::print_table(run, std::cout);
    verify::print_summary(run, std::cout);
    verify::write_reports(run, reports);
    std::cout << "reports: " << *out_dir << "/report.html, report.md, report.json, junit.xml\n";
    for (const auto& e : run.input_errors) std::cerr << "vacuumatics: error: " << e.message << '\n';
    exit_code = run.exit_code();
    if (!baseline->empty()) {
      const verify::BaselineComparison c = verify::compare_with_baseline(run, *baseline);
      verify::print_comparison(c, std::cout);
      if (c.drifted() && exit_code == 0) exit_code = 1;
    }
  });
}

}  // namespace vac::cli
