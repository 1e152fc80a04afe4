// traction-mpi: the `traction` command under MPI (docs/cluster.md).
//   mpirun -n N traction-mpi sweep GRID.json --out DIR [--jobs K]
//   mpirun -n N traction-mpi calibrate ...
// Every rank runs the same command; the sweeps and the batches of trials it
// runs (calibration's evaluations, the discrepancy workflow) are spread over
// the ranks (traction/mpi/mpi.hpp). Rank 0 prints; the other ranks are quiet
// except for their errors. An error on any rank ends the whole job (exit 1):
// a restart of a sweep completes what is missing.
#include "cli/app.hpp"
#include "traction/mpi/mpi.hpp"

int main(int argc, char** argv) {
  traction::mpi::Session mpi(argc, argv);
  mpi.quiet_other_ranks();
  traction::cli::FrontEnd front_end;
  front_end.description = "traction-mpi: the traction command over the ranks of an MPI job (docs/cluster.md)";
  front_end.on_error = [&mpi](const std::string& message) {
    mpi.error("error: " + message);
    if (mpi.size() > 1) mpi.abort(1);
    return 1;
  };
  return traction::cli::run_command_line(argc, argv, front_end);
}
