// The data's own noise for the discrepancy workflow (docs/discovery.md, "Noise
// from the data"): per-value sigmas from the subjects' spread that the seed
// reports (Table 6: SD of the C2–C7 change of the 3 subjects tested in both
// devices, per device, side and angle; Table 14: the posterior C2–C7 SD as a
// percentage of the mean, same subjects) and the number of subjects in each
// device's mean (Table 5).
//
// Rule [chosen]: a segment value is the mean over n_device subjects (4
// inclined, 5 sitting) of one of the 5 segments whose sum is the C2–C7 change.
// With the segments independent and equally variable, the between-subject SD
// of a segment is SD_C27 / sqrt(5), and the standard error of the device's mean
//   sigma = max(floor, SD_C27 / sqrt(5) / sqrt(n_device)),
// with SD_C27 the larger of Table 6's and (posterior) Table 14's spread for that
// device, side and angle, and floor 0.05 mm: a 3-subject SD is itself uncertain
// (for 2 degrees of freedom its 95% range is x0.52 to x6.3 of the true SD),
// so a near-zero one must not give a value an overwhelming weight.
//
// Pooled over the angles (NoiseRule::pool_angles, `--noise-pooled`) [chosen,
// an alternative]: SD_C27 is then, per device and side, the root mean square of
// that SD over the angles (the pooled variance, 8 degrees of freedom instead
// of 2). The seed's per-angle SDs do not reject equal variances: Hartley's
// F_max = largest / smallest variance over the 4 angles is at most 36.8
// (inclined posterior; 29 anterior), under its 5% critical value 142 for 4
// groups of 2 degrees of freedom (Hartley 1950, Biometrika 37:308).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "traction/analysis/calibration.hpp"

namespace traction {

/// The spread of the C2–C7 change for one device, side and angle.
struct SpreadRow {
  std::string device, side;
  double angle_deg = 0.0;
  double sd_table6 = 0.0;   ///< m (Table 6)
  double sd_table14 = 0.0;  ///< m (Table 14: percentage x mean), 0 when not given (anterior)
  int subjects = 3;         ///< subjects behind the SD
};

struct SpreadData {
  std::vector<SpreadRow> rows;
  std::map<std::string, int> subjects_in_mean;  ///< device -> subjects in the data's means
  std::vector<std::string> files;
};

/// Reads c2c7_space_change_n3.csv (Table 6), posterior_consistency_n3.csv
/// (Table 14) and subjects.csv (Table 5) from `dir`. Throws std::runtime_error
/// naming a missing file or a bad line.
SpreadData read_spread(const std::string& dir);

struct NoiseRule {
  double floor_mm = 0.05;    ///< [chosen], see above
  int segments = 5;          ///< segments in the C2–C7 sum
  bool pool_angles = false;  ///< SD_C27 pooled over the angles per device and side (see above)
};

/// Sets each point's sigma by the rule above; returns the rule in words.
/// Throws std::invalid_argument naming a point whose device, side or angle the
/// spread does not give.
std::string apply_spread_sigmas(std::vector<FitPoint>& points, const SpreadData& spread,
                                const NoiseRule& rule = {});

/// The sigma the rule gives for one row of the spread and a device mean of n
/// subjects, m (per angle: pool_angles is applied by apply_spread_sigmas).
double spread_sigma(const SpreadRow& row, int n_subjects, const NoiseRule& rule = {});

/// The C2–C7 SD the rule uses for a device, side and angle, m: the larger of
/// Table 6's and Table 14's, or with pool_angles the root mean square of that
/// over every angle of the device and side in the spread; 0 when it has none.
double rule_sd(const SpreadData& spread, const std::string& device, const std::string& side, double angle_deg,
               const NoiseRule& rule);

/// The RMS of the points' sigmas (those of `device`, or all when empty), m:
/// the RMSE a model exact in expectation would show against their means. 0 for none.
double rms_sigma(const std::vector<FitPoint>& points, const std::string& device = "");

}  // namespace traction
