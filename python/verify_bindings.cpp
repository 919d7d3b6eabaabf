// vacuumatics.verify: the verification suite on a data directory, as `vacuumatics verify` runs it; each
// result as a record with the keys of report.json. The GIL is released while the checks run.
#include <filesystem>
#include <optional>
#include <string>

#include "core/input_error.hpp"
#include "output/output_directory.hpp"
#include "python/bindings.hpp"
#include "verify/driver.hpp"
#include "verify/reports.hpp"

namespace vac::python {
namespace {

py::list verify(const std::filesystem::path& data_dir, const std::string& only, bool fast, bool long_tier, int jobs,
                std::optional<std::filesystem::path> out, bool raise_on_input_error) {
  if (fast && long_tier) throw InputError("fast and long_tier: choose one (the cheapest settings, or the long tier)");
  if (!std::filesystem::is_directory(data_dir))
    throw MissingFileError("data_dir " + data_dir.string() + ": no such directory");
  verify::VerifyOptions options;
  options.data_dir = data_dir;
  options.only = only;
  options.fast = fast;
  options.long_tier = long_tier;
  options.jobs = jobs;
  verify::VerificationRun run;
  {
    py::gil_scoped_release release;
    std::unique_ptr<output::OutputDirectory> reports;
    if (out)
      reports = std::make_unique<output::OutputDirectory>(*out, "out");  // before any check: a bad out fails at once
    run = verify::run_verification(options);
    if (reports) verify::write_reports(run, *reports);
  }
  if (raise_on_input_error && !run.input_errors.empty()) throw InputError(run.input_errors.front().message);
  py::list records;
  for (const verify::CheckResult& r : run.results) {
    py::dict d;
    d["scenario"] = r.scenario;
    d["check"] = r.check;
    d["item"] = r.item;
    d["outcome"] = verify::outcome_name(r.outcome);
    d["computed"] = r.got;
    d["reference"] = r.expected;
    d["reference_as_printed"] = r.expected_text;
    d["deviation"] = r.deviation();
    d["tolerance"] = r.tolerance;
    d["unit"] = r.unit;
    d["note"] = r.note;
    d["seconds"] = r.seconds;
    d["timing"] = r.timing;
    records.append(d);
  }
  return records;
}

}  // namespace

void bind_verify(py::module_& m) {
  m.def("verify", &verify, py::arg("data_dir") = "data", py::kw_only(), py::arg("only") = "", py::arg("fast") = false,
        py::arg("long_tier") = false, py::arg("jobs") = 0, py::arg("out") = py::none(),
        py::arg("raise_on_input_error") = true,
        R"(Runs the verification scenarios in data_dir, as `vacuumatics verify` does.

only: the name of one scenario (default: all); fast: skip the expensive settings of DEM studies; long_tier:
every scenario's [long] settings (verify --long); jobs: scenarios run at once (0: one per core; the
results are the same for any number); out: a
directory to write report.html, report.md, report.json and junit.xml into. A broken scenario raises
ValueError with its file, line and key (raise_on_input_error=False: the others' results are returned).

Returns a list of dicts with the keys of report.json's results: scenario, check, item, outcome ("pass",
"FAIL" or "discrepancy"), computed, reference, reference_as_printed, deviation, tolerance, unit, note,
seconds, timing.)");
}

}  // namespace vac::python
