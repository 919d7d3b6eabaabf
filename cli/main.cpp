// vacuumatics: the command-line front end. Exit codes: 0 done; 1 a check failed, or the run was not
// relaxed; 2 bad input (one line on stderr naming the input, its value and the rule); 3 a bug (reported
// with a request to report it); 130 and 143 interrupted by SIGINT and SIGTERM (what was done is kept).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <cstdio>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "commit.hpp"  // generated: VACUUMATICS_COMMIT
#include "core/input_error.hpp"
#include "dem/lammps/mpi_context.hpp"

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A first argument that is no subcommand: name the nearest one.
void refuse_unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  const std::string given = argv[1];
  std::string nearest;
  std::size_t best = SIZE_MAX;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == given) return;
    const std::size_t d = edit_distance(given, sub->get_name());
    if (d < best) best = d, nearest = sub->get_name();
  }
  throw vac::InputError("'" + given + "' is not a subcommand" + (best <= 3 ? ": did you mean '" + nearest + "'?" : "") +
                        " (see vacuumatics --help)");
}

// An option the subcommand does not have: name the nearest one it has (CLI11 says only that the argument
// was not expected, and lists its value with it).
std::string unexpected_option_hint(const CLI::App& app) {
  const std::vector<const CLI::App*> given = app.get_subcommands([](const CLI::App* s) { return s->parsed(); });
  const CLI::App& scope = given.empty() ? app : *given.front();
  const std::string where = given.empty() ? "vacuumatics" : "vacuumatics " + scope.get_name();
  for (const std::string& arg : app.remaining(true)) {
    if (arg.size() < 2 || arg[0] != '-') continue;
    const std::string name = arg.substr(0, arg.find('='));
    std::string nearest;
    std::size_t best = SIZE_MAX;
    for (const CLI::Option* o : scope.get_options()) {
      std::vector<std::string> names;
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
      for (const std::string& n : o->get_snames()) names.push_back("-" + n);
      for (const std::string& n : names)
        if (const std::size_t d = edit_distance(name, n); d < best) best = d, nearest = n;
    }
    if (best <= std::max<std::size_t>(2, name.size() / 3))
      return "'" + name + "' is not an option of " + where + ": did you mean '" + nearest + "'? (see " + where +
             " --help)";
    return "'" + name + "' is not an option of " + where + " (see " + where + " --help)";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun every rank runs this program. Each learns its rank before anything else; only rank 0
  // speaks (the others' output would repeat it) and writes files; only `simulate` with the LAMMPS
  // engine divides its work between them.
  if (vac::dem::started_by_mpirun()) {
    vac::dem::start_mpi();
    if (vac::dem::mpi_rank() != 0) {
      if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) return 3;
    }
    if (vac::dem::mpi_size() > 1 && (argc < 2 || std::string(argv[1]) != "simulate")) {
      std::cerr << "vacuumatics: error: under mpirun only `simulate SCENE --engine lammps` runs (on "
                << vac::dem::mpi_size() << " ranks); run other commands without mpirun\n";
      return 2;
    }
  }
  vac::cli::install_signal_handlers();
  CLI::App app{"vacuumatics: mechanics of vacuumatic structures (closed forms, skin, packings, DEM, verification)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "vacuumatics " VACUUMATICS_VERSION " (commit " VACUUMATICS_COMMIT ")");
  app.footer(
      "Exit codes: 0 done; 1 a check failed, or the run was not relaxed; 2 bad input (one line on stderr naming "
      "the input, its value and the rule); 3 a bug in vacuumatics (please report it); 130, 143 interrupted by "
      "SIGINT, SIGTERM (the run's summary and restart state are kept).");
  int exit_code = 0;
  vac::cli::add_calc_command(app, exit_code);
  vac::cli::add_skin_command(app, exit_code);
  vac::cli::add_packing_command(app, exit_code);
  vac::cli::add_simulate_command(app, exit_code);
  vac::cli::add_verify_command(app, exit_code);
  try {
    refuse_unknown_subcommand(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    const std::string hint = unexpected_option_hint(app);
    std::cerr << "vacuumatics: error: " << (hint.empty() ? std::string(e.what()) : hint) << '\n';
    return 2;
  } catch (const CLI::RequiredError& e) {
    if (argc < 2) {  // no arguments at all: the usage, and where to read more
      std::cerr << "vacuumatics: error: a subcommand is required; usage: vacuumatics calc|skin|packing|simulate|verify "
                   "[options] (see vacuumatics --help, or vacuumatics SUBCOMMAND --help)\n";
      return 2;
    }
    std::cerr << "vacuumatics: error: " << e.what() << '\n';
    return 2;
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
    std::cerr
        << "vacuumatics: internal error (a bug in vacuumatics; please report it with the command line and its input "
           "files): "
        << e.what() << '\n';
    return 3;
  }
  return exit_code;
}
