// traction: the command-line front end. Thin: parses arguments, calls the library.
// Exit codes (docs/user-guide.md, "Exit codes"): 0 done, 1 failed, 2 usage
// error, 3 a sweep finished with failed trials, 130 interrupted.
#include <algorithm>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/registry.hpp"
#include "cli/usage_errors.hpp"
#include "report/provenance.hpp"
#include "traction/sim/backend.hpp"

int main(int argc, char** argv) {
  traction::register_builtin_backends();
  CLI::App app{"traction: multibody simulation of cervical traction therapy"};
  app.require_subcommand(1);
  app.set_version_flag("--version", traction::report::version_text());
  int rc = 0;
  traction::cli::add_validate_command(app, rc);
  traction::cli::add_describe_command(app, rc);
  traction::cli::add_run_command(app, rc);
  traction::cli::add_compare_engines_command(app, rc);
  traction::cli::CommandContext ctx{&rc, {}};
  for (int i = 0; i < argc; ++i) ctx.command_line += (i ? " " : "") + std::string(argv[i]);
  traction::report::set_command_line(ctx.command_line);
  auto adders = traction::cli::command_adders();
  std::sort(adders.begin(), adders.end());
  for (const auto& [name, add] : adders) add(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version: printed, exit 0
  } catch (const CLI::ParseError& e) {
    std::cerr << "traction: error: " << traction::cli::usage_error_message(app, e, argc, argv) << "\n";
    return traction::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "traction: error: " << e.what() << "\n";
    return traction::cli::kExitFailed;
  }
  return rc;
}
