// The MPI runner: sweeps, and the batches of trials of calibration and the
// discrepancy workflow, spread over the ranks of an MPI job (docs/cluster.md).
//
// Every rank runs the same program on the same inputs (SPMD): each one builds
// the same list of trials, so only trial numbers and results travel. Rank 0
// hands the trials out one at a time (dynamic scheduling: a rank's thread asks
// for the next one when it is free) and computes with its own threads too; the
// other ranks ask, compute on their threads and send the outcome back.
//   - run_sweep: the other ranks write their result files themselves into the
//     shared output directory; rank 0 holds the lock, scans, keeps timing.csv
//     and writes results.csv. The files and bytes are those of a one-machine
//     sweep, and a killed job restarted recomputes only what has no file.
//   - run_trials (calibration's objective evaluations, the discrepancy
//     workflow, synthetic data): the results are collected on rank 0 and sent
//     to every rank, bit for bit, so every rank takes the same decisions.
// MPI itself stays out of this header (the library is linked privately).
#pragma once
#include <string>

namespace traction::mpi {

/// True if this process was started by an MPI launcher (mpirun, mpiexec,
/// srun): its environment names a rank.
bool launched_by_mpi();

/// MPI for the life of a program. When launched by MPI: initialises it (at
/// the thread level MPI_THREAD_SERIALIZED) and installs the runners into
/// run_sweep and run_trials (set_sweep_runner, set_batch_runner), so that every
/// sweep and batch the program runs is spread over the ranks. Otherwise: one
/// process, nothing installed. The destructor removes the runners and
/// finalises MPI; with TRACTION_MPI_STATS set in the environment it first
/// prints each rank's scheduler_stats() on stderr.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// On ranks other than 0, sends stdout and stderr to /dev/null (rank 0
  /// speaks for the job); error() still reaches the original stderr.
  void quiet_other_ranks();
  /// A line on the original stderr, "traction: rank R: MESSAGE" on ranks > 0.
  void error(const std::string& message) const;
  /// Ends the whole job (MPI_Abort) with `code`; std::exit without MPI.
  [[noreturn]] void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
  int saved_stderr_ = -1;
};

/// This rank's scheduling costs since the start, for the benchmark
/// (docs/cluster.md). Rank 0: hand-outs made and the wall time its main
/// thread spent on them (receiving a request, recording the outcome, choosing
/// and sending the next trial). Other ranks: requests made and the wall time
/// their threads waited for the answers, the first request of each thread of
/// each batch or sweep apart (it waits for rank 0 to start: the directory scan).
struct SchedulerStats {
  long handouts = 0;
  double handout_s = 0.0;
  long requests = 0;    ///< all, the first ones included
  double wait_s = 0.0;  ///< waiting for the answers to all requests but the first ones
  long first_requests = 0;
  double first_wait_s = 0.0;
};
SchedulerStats scheduler_stats();

}  // namespace traction::mpi
