#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "mpi_runners.hpp"
#include "traction/mpi/mpi.hpp"

namespace traction::mpi {

bool launched_by_mpi() {
  // OpenMPI's mpirun, PMIx (srun --mpi=pmix, OpenMPI 5), PMI/PMI-2 (MPICH, srun --mpi=pmi2).
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_SERIALIZED) {
    error(
        "this MPI library does not support MPI_THREAD_SERIALIZED (threads taking turns), which the runner "
        "needs");
    abort(1);
  }
  set_batch_runner(mpi_detail::run_trials_mpi);
  set_sweep_runner(mpi_detail::run_sweep_mpi);
}

Session::~Session() {
  if (!active_) return;
  if (std::getenv("TRACTION_MPI_STATS")) {  // the scheduling costs (scripts/bench_mpi.sh)
    const SchedulerStats st = scheduler_stats();
    char line[256];
    if (rank_ == 0)
      std::snprintf(line, sizeof line, "scheduler: rank 0: %ld hand-outs, %.1f us each", st.handouts,
                    st.handouts ? 1e6 * st.handout_s / st.handouts : 0.0);
    else
      std::snprintf(
          line, sizeof line,
          "scheduler: %ld requests, waited %.1f us each for the answer (the %ld first of a batch: "
          "%.1f us each)",
          st.requests - st.first_requests,
          st.requests > st.first_requests ? 1e6 * st.wait_s / (st.requests - st.first_requests) : 0.0,
          st.first_requests, st.first_requests ? 1e6 * st.first_wait_s / st.first_requests : 0.0);
    error(line);
  }
  set_batch_runner({});
  set_sweep_runner({});
  MPI_Finalize();
}

void Session::quiet_other_ranks() {
  if (rank_ == 0) return;
  std::fflush(stdout);
  std::fflush(stderr);
  if (saved_stderr_ < 0) saved_stderr_ = ::dup(2);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  ::dup2(null, 1);
  ::dup2(null, 2);
  ::close(null);
}

void Session::error(const std::string& message) const {
  const std::string line =
      "traction: " + (rank_ > 0 ? "rank " + std::to_string(rank_) + ": " : std::string()) + message + "\n";
  const ssize_t n = ::write(saved_stderr_ >= 0 ? saved_stderr_ : 2, line.data(), line.size());
  (void)n;
}

void Session::abort(int code) const {
  std::fflush(stdout);
  std::fflush(stderr);
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace traction::mpi
