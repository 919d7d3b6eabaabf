#pragma once
// Reports of a verification run: a summary for the terminal, and Markdown, JSON and JUnit XML files.
#include <filesystem>
#include <ostream>

#include "output/output_directory.hpp"
#include "verify/driver.hpp"

namespace vac::verify {

// "pass", "FAIL" or "discrepancy", as report.json and the Python module write it.
const char* outcome_name(Outcome outcome);

// One line per scenario and a line or two per failure or discrepancy, in 100 columns.
void print_summary(const VerificationRun& run, std::ostream& out);
// Every result in one wide table (verify --verbose).
void print_table(const VerificationRun& run, std::ostream& out);

// Writes report.md, report.json and junit.xml into `directory` (created if missing), each atomically.
void write_reports(const VerificationRun& run, output::OutputDirectory& directory);

}  // namespace vac::verify
