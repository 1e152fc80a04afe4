#include "cli/app.hpp"

#include <algorithm>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/registry.hpp"
#include "cli/usage_errors.hpp"
#include "report/provenance.hpp"
#include "traction/sim/backend.hpp"

namespace traction::cli {

int run_command_line(int argc, char** argv, const FrontEnd& front_end) {
  register_builtin_backends();
  CLI::App app{front_end.description};
  app.require_subcommand(1);
  app.set_version_flag("--version", report::version_text());
  int rc = 0;
  add_validate_command(app, rc);
  add_describe_command(app, rc);
  add_run_command(app, rc);
  add_compare_engines_command(app, rc);
  CommandContext ctx{&rc, {}};
  for (int i = 0; i < argc; ++i) ctx.command_line += (i ? " " : "") + std::string(argv[i]);
  report::set_command_line(ctx.command_line);
  auto adders = command_adders();
  std::sort(adders.begin(), adders.end());
  for (const auto& [name, add] : adders) add(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version: printed, exit 0
  } catch (const CLI::ParseError& e) {
    std::cerr << "traction: error: " << usage_error_message(app, e, argc, argv) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    if (front_end.on_error) return front_end.on_error(e.what());
    std::cerr << "traction: error: " << e.what() << "\n";
    return kExitFailed;
  }
  return rc;
}

}  // namespace traction::cli
