// The `tamp` command line: one subcommand per job. CLI11 lives only in this file (it costs
// ~10 s of compile time per translation unit); each subcommand's work is a function in its own
// file taking a plain options struct. Exit codes: exit_codes.h.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "exit_codes.h"

int main(int argc, char** argv) {
  using namespace tamp::apps;
  CLI::App app{"tamp: TMP-IDAN vs a grounded PDDL A* baseline on one geometric backend"};
  app.require_subcommand(1);
  int exit_code = kExitOk;

  // --- subcommands are registered below, one block each ---

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  return exit_code;
}
