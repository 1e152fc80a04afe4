// Held-out checks of a fitted model (docs/discovery.md, "Held-out checks"):
// leave-one-angle-out (fit the free parameters on three angles, predict the
// fourth) and cross-device transfer (fit on one device, predict the other).
// The discrepancy workflow's held-out rule keeps a named effect only when it
// also lowers the held-out χ² of every scheme run; traction::validate_holdout()
// (discrepancy.hpp, `traction validate-fit`) reports the checks for any model
// and set of free parameters.
#pragma once
#include <string>
#include <vector>

#include "traction/analysis/calibration.hpp"

namespace traction {

/// One split: fit on `train`, predict `test` (indices into the points).
struct HoldoutFold {
  std::string scheme;  ///< "angle" or "device"
  std::string name;    ///< "20 deg" (held out), "sitting from inclined"
  std::vector<int> train, test;
};

/// The folds of the schemes, in order: "angle" gives one fold per angle (the
/// angle held out, ascending), "device" one per device (predicted from the
/// other devices, by name). Throws std::invalid_argument for an unknown scheme
/// or when a scheme has fewer than two groups.
std::vector<HoldoutFold> holdout_folds(const std::vector<FitPoint>& points,
                                       const std::vector<std::string>& schemes);

struct HoldoutFoldResult {
  std::string scheme, name;
  int n_train = 0, n_test = 0;
  std::vector<double> values;                ///< the parameters fitted on the training points
  double rmse_train = 0.0, rmse_test = 0.0;  ///< m
  double rmse_test_in_sample = 0.0;          ///< the all-data fit on the same test points, m
  double chi2_test = 0.0;                    ///< Σ ((y - mu) / sigma)² over the test points
  int evaluations = 0;
};

struct HoldoutSummary {
  std::string model;  ///< "base", "base + posterior_ligaments", ...
  std::vector<std::string> parameters;
  std::vector<double> values;  ///< the all-data fit
  double rmse_in_sample = 0.0, chi2_in_sample = 0.0;
  std::vector<HoldoutFoldResult> folds;
  /// Pooled over each scheme's folds (every point is held out once per
  /// scheme), m; negative when the scheme was not run.
  double rmse_angle = -1.0, rmse_device = -1.0;
  double rmse_angle_in_sample = -1.0, rmse_device_in_sample = -1.0;  ///< all-data fit, same points
  /// Σ χ² of the held-out points per scheme (the held-out rule's statistics:
  /// a named effect must lower each scheme's); negative when not run.
  double chi2_angle = -1.0, chi2_device = -1.0;
  double chi2_heldout = 0.0;  ///< pooled over every fold of every scheme
  int evaluations = 0;        ///< simulations of the grid (memoised ones not counted)
};

}  // namespace traction
