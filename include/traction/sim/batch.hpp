// Running many independent trials on several threads. Every trial is
// deterministic and independent, so the results are the same whatever the
// number of threads; they come back in the order of the input.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "traction/sim/trial.hpp"

namespace traction {

struct BatchOptions {
  int jobs = 1;  ///< worker threads (<= 0: one per hardware thread)
  /// Called (from one thread at a time) after each finished trial.
  std::function<void(int done, int total)> progress;
};

struct BatchItem {
  TrialResult result;
  std::string error;  ///< non-empty if the trial threw; the message
  bool ok() const { return error.empty(); }
};

/// Runs every trial; a trial that throws is reported in its item, the others go on.
std::vector<BatchItem> run_trials(const std::vector<TrialSpec>& trials, const BatchOptions& opt = {});

/// What run_trials runs on instead of its local threads when set: the MPI
/// runner (traction/mpi/mpi.hpp, docs/cluster.md) installs one that spreads the
/// trials over the ranks of an MPI job. It must return the same items as the
/// local threads would. Process-wide; an empty function restores the default.
using BatchRunner =
    std::function<std::vector<BatchItem>(const std::vector<TrialSpec>& trials, const BatchOptions& opt)>;
void set_batch_runner(BatchRunner runner);

/// run_trials on this process's threads, whatever runner is set.
std::vector<BatchItem> run_trials_local(const std::vector<TrialSpec>& trials, const BatchOptions& opt = {});

/// As run_trials, but throws std::runtime_error naming the first failed trial.
std::vector<TrialResult> run_trials_or_throw(const std::vector<TrialSpec>& trials,
                                             const BatchOptions& opt = {});

}  // namespace traction
