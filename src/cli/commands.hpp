// Subcommands of the `traction` command (new ones register themselves instead:
// see registry.hpp). Each add_* registers one subcommand
// on the app; the callback runs it and sets the exit code through `rc`.
#pragma once
#include <CLI/CLI.hpp>

namespace traction::cli {

void add_validate_command(CLI::App& app, int& rc);
void add_describe_command(CLI::App& app, int& rc);
void add_run_command(CLI::App& app, int& rc);
void add_compare_engines_command(CLI::App& app, int& rc);

}  // namespace traction::cli
