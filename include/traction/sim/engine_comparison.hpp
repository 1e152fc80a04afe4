// Running the same trials on several engines and measuring how far apart they
// end. Engine-free: engines are named, not known.
#pragma once
#include <string>
#include <vector>

#include "traction/sim/trial.hpp"

namespace traction {

struct AgreementTolerance {
  double abs_m = 5e-6;  ///< 5 µm ...
  double rel = 0.01;    ///< ... or 1% of the magnitude, whichever is larger
  double rest_speed =
      kEndRestSpeed;  ///< a trial is at rest if no body moved faster than this over its last second, m/s
};

struct EngineRun {
  std::string engine;
  TrialResult result;
};

struct ConfigurationAgreement {
  std::string label;              ///< "model2 inclined 30 deg 148 N"
  std::vector<EngineRun> runs;    ///< one per engine, in the order asked
  double max_diff_m = 0.0;        ///< largest |a - b| over segments and sides (end of trial)
  double max_rel = 0.0;           ///< that difference over its magnitude
  std::string worst;              ///< where: "C45 posterior"
  double series_max_rel = 0.0;    ///< largest time-series difference over the peak of the series
  bool within_tolerance = false;  ///< every segment and side within tolerance
  bool at_rest = false;           ///< every engine's trial settled at rest (the protocol's rest_speed over
                                  ///< the baseline window) and ended at rest (tol.rest_speed)
  /// Every pair of engines (i < k in the order asked): largest end difference, m, and where.
  struct Pair {
    std::string a, b;
    double max_diff_m = 0.0;
    std::string worst;
  };
  std::vector<Pair> pairs;
  bool ok() const { return within_tolerance && at_rest; }
};

/// Every compared quantity of a result, with its name: per segment and side
/// ("C45 anterior"), then the C2–C7 sums.
std::vector<std::pair<std::string, double>> comparison_quantities(const TrialResult& r);

/// Runs `trial` on each engine (at least two) and compares the ends and the
/// time series. Every segment and side is compared, plus the C2–C7 sums.
ConfigurationAgreement compare_engines(const TrialSpec& trial, const std::vector<std::string>& engines,
                                       const AgreementTolerance& tol = {}, const ProgressFn& progress = {});

}  // namespace traction
