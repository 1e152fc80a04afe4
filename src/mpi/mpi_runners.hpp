// The runners a Session installs (not installed).
#pragma once
#include <vector>

#include "traction/sim/batch.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::mpi_detail {

/// run_trials over the ranks (set_batch_runner).
std::vector<BatchItem> run_trials_mpi(const std::vector<TrialSpec>& trials, const BatchOptions& opt);
/// run_sweep over the ranks (set_sweep_runner).
SweepSummary run_sweep_mpi(const std::vector<SweepTrial>& trials, const SweepOptions& opt);

}  // namespace traction::mpi_detail
