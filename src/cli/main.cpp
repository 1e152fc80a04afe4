// traction: the command-line front end. Thin: parses arguments, calls the library.
#include <algorithm>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/registry.hpp"
#include "traction/sim/backend.hpp"

int main(int argc, char** argv) {
  traction::register_builtin_backends();
  CLI::App app{"traction: multibody simulation of cervical traction therapy"};
  app.require_subcommand(1);
  int rc = 0;
  traction::cli::add_validate_command(app, rc);
  traction::cli::add_describe_command(app, rc);
  traction::cli::add_run_command(app, rc);
  traction::cli::add_compare_engines_command(app, rc);
  traction::cli::CommandContext ctx{&rc, {}};
  for (int i = 0; i < argc; ++i) ctx.command_line += (i ? " " : "") + std::string(argv[i]);
  auto adders = traction::cli::command_adders();
  std::sort(adders.begin(), adders.end());
  for (const auto& [name, add] : adders) add(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "traction: error: " << e.what() << "\n";
    return 1;
  }
  return rc;
}
