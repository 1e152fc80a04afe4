// traction-mpi: the `traction` command under MPI (docs/cluster.md).
//   mpirun -n N traction-mpi sweep GRID.json --out DIR [--jobs K]
//   mpirun -n N traction-mpi calibrate ...
// Every rank runs the same command; the sweeps and the batches of trials it
// runs (calibration's evaluations, the discrepancy workflow) are spread over
// the ranks (traction/mpi/mpi.hpp). Rank 0 prints; the other ranks are quiet
// except for their errors. An error on any rank ends the whole job (exit 1):
// a restart of a sweep completes what is missing.
#include <algorithm>
#include <exception>

#include "cli/commands.hpp"
#include "cli/registry.hpp"
#include "traction/mpi/mpi.hpp"
#include "traction/sim/backend.hpp"

int main(int argc, char** argv) {
  traction::mpi::Session mpi(argc, argv);
  mpi.quiet_other_ranks();
  traction::register_builtin_backends();
  CLI::App app{"traction-mpi: the traction command over the ranks of an MPI job (docs/cluster.md)"};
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
    mpi.error(std::string("error: ") + e.what());
    if (mpi.size() > 1) mpi.abort(1);
    return 1;
  }
  return rc;
}
