// Fuzz target: the command line's number parsing and validation, through `vacuumatics calc` (which
// computes and prints, writing no file): the input is split into arguments at newlines. Bad input must
// end in a CLI11 parse error or an InputError, as in main().
#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"vacuumatics", "calc"};
  std::string current;
  for (std::size_t k = 0; k < size && args.size() < 40; ++k) {
    const char c = static_cast<char>(data[k]);
    if (c == '\n')
      args.push_back(current), current.clear();
    else if (c != '\0')
      current += c;
  }
  if (!current.empty()) args.push_back(current);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream sink;
  std::streambuf* saved = std::cout.rdbuf(sink.rdbuf());
  CLI::App app{"fuzz"};
  int exit_code = 0;
  vac::cli::add_calc_command(app, exit_code);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error&) {
  } catch (const vac::InputError&) {}
  std::cout.rdbuf(saved);
  return 0;
}
