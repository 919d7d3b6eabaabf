#pragma once
// Each subcommand registers itself on the app and runs through the callback it installs.
// A command reports bad input by throwing vac::InputError; main() maps that to exit code 2.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>

namespace vac::cli {

// A plausibility warning (core/plausibility.hpp), if any, on stderr; the exit code is not changed.
inline void warn(const std::optional<std::string>& warning) {
  if (warning) std::cerr << "vacuumatics: warning: " << *warning << '\n';
}

void add_calc_command(CLI::App& app, int& exit_code);
void add_verify_command(CLI::App& app, int& exit_code);
void add_skin_command(CLI::App& app, int& exit_code);
void add_packing_command(CLI::App& app, int& exit_code);
void add_simulate_command(CLI::App& app, int& exit_code);

}  // namespace vac::cli
