// Running a study's trials: the shared engine room (batch.hpp) with the
// study's progress callback and the total wall time.
#pragma once
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "traction/batch.hpp"

namespace traction::report {

/// Progress of a study: fraction done and a label ("3/8 trials").
using StudyProgress = std::function<void(double fraction, const std::string& label)>;

/// Runs `trials` on `jobs` threads (results in input order, independent of
/// `jobs`), reporting "done/total trials"; throws naming the first failed
/// trial. The total wall time goes to `*wall_s` if given.
inline std::vector<TrialResult> run_study_trials(const std::vector<TrialSpec>& trials, int jobs,
                                                 const StudyProgress& progress, double* wall_s = nullptr) {
  BatchOptions batch;
  batch.jobs = jobs;
  batch.progress = [&](int done, int total) {
    if (progress) progress(double(done) / total, std::to_string(done) + "/" + std::to_string(total) + " trials");
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto results = run_trials_or_throw(trials, batch);
  if (wall_s) *wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return results;
}

}  // namespace traction::report
