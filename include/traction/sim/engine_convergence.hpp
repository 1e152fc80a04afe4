// Fixed-step engines against an error-controlled reference: the
// same trial on the reference engine at a tight accuracy and on each
// fixed-step engine at a sequence of trial steps, the error of each against
// the reference and the order of convergence it shows. Engine-free: engines
// are named, not known.
#pragma once
#include <string>
#include <vector>

#include "traction/sim/engine_comparison.hpp"
#include "traction/sim/trial.hpp"

namespace traction {

/// One fixed-step engine at one trial step.
struct ConvergencePoint {
  double dt = 0.0;          ///< s
  double max_err_m = 0.0;   ///< largest |x - x_ref| over segments, sides and C2–C7 (end of trial), m
  std::string worst;        ///< where
  double series_rel = 0.0;  ///< largest time-series difference over the reference series' peak
  bool at_rest = false;     ///< settled at rest and ended at rest
  double wall_s = 0.0;
};

struct EngineConvergence {
  std::string engine;
  std::vector<ConvergencePoint> points;  ///< one per dt, in the order asked
  /// log(e_i / e_{i+1}) / log(dt_i / dt_{i+1}) for consecutive points (NaN
  /// where an error is 0).
  std::vector<double> orders;
};

struct ConvergenceReport {
  std::string label;
  std::string reference;          ///< engine name
  double reference_accuracy = 0;  ///< as passed to the backend
  TrialResult reference_result;
  std::vector<EngineConvergence> engines;
  /// Largest difference between the fixed-step engines at the first dt (their
  /// mutual agreement), m, and where.
  double mutual_m = 0.0;
  std::string mutual_worst;
};

/// Runs `trial` on `reference` at `reference_accuracy` (its own dt, the
/// protocol's) and on each of `engines` at each dt of `dts` (the protocol's
/// other settings unchanged; the series is recorded at the same times).
ConvergenceReport convergence_against_reference(const TrialSpec& trial,
                                                const std::vector<std::string>& engines,
                                                const std::string& reference, double reference_accuracy,
                                                const std::vector<double>& dts,
                                                const AgreementTolerance& tol = {});

}  // namespace traction
