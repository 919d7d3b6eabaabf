// vacuumatics: the command-line front end. Exit codes: 0 done; 1 a check failed, or the run was not
// relaxed; 2 bad input (one line on stderr naming the input, its value and the rule); 3 a bug (reported
// with a request to report it); 130 and 143 interrupted by SIGINT and SIGTERM (what was done is kept).
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>

#include "core/input_error.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vacuumatics: mechanics of vacuumatic structures (closed forms, skin, packings, DEM, verification)"};
  app.require_subcommand(1);
  app.footer("Exit codes: 0 done; 1 a check failed, or the run was not relaxed; 2 bad input (one line on stderr naming "
             "the input, its value and the rule); 3 a bug in vacuumatics (please report it); 130, 143 interrupted by "
             "SIGINT, SIGTERM (the run's summary and restart state are kept).");
  int exit_code = 0;
  vac::cli::add_calc_command(app, exit_code);
  vac::cli::add_skin_command(app, exit_code);
  vac::cli::add_packing_command(app, exit_code);
  vac::cli::add_simulate_command(app, exit_code);
  vac::cli::add_verify_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "vacuumatics: error: " << e.what() << '\n';
    return 2;
  } catch (const vac::InputError& e) {  // every reader's and writer's error derives from it
    std::cerr << "vacuumatics: error: " << e.what() << '\n';
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "vacuumatics: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vacuumatics: internal error (a bug in vacuumatics; please report it with the command line and its input "
                 "files): " << e.what() << '\n';
    return 3;
  }
  return exit_code;
}
