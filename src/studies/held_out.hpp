// The `held-out` study (docs/studies.md; the guard against over-fitting): Model 1,
// Model 2 and Model 3 side by side against Tables 7/8, each as shipped and with
// its free parameters refitted, in sample and held out:
//   - leave one angle out: fit on three angles, predict the fourth;
//   - cross-device: fit on the inclined values, predict the sitting ones, and
//     the reverse;
// on the subjects' spread as per-value sigmas (noise.hpp). Each row is one
// traction::validate_holdout() (`traction validate-fit`); the study adds the
// table, the fitted values with their bounds, the figure and the sentences.
//
// A row is "MODEL" (nothing fitted: the model predicts the same held out as in
// sample) or "MODEL:NAME,NAME,..." with calibration names (free_parameter(),
// calibration.hpp) fitted inside their default bounds.
#pragma once
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "studies/study_batch.hpp"
#include "traction/analysis/calibration.hpp"
#include "traction/analysis/holdout.hpp"
#include "traction/sim/backend.hpp"

namespace traction::report {

struct HeldOutEntry {
  std::string model;              ///< name or file
  std::vector<std::string> free;  ///< calibration names; empty: as shipped
  std::string note;               ///< what the row is (the report's "what" column)
};

/// "MODEL" or "MODEL:NAME,NAME"; throws std::invalid_argument naming the text
/// for an empty model or an empty name.
HeldOutEntry parse_held_out_entry(const std::string& text);
/// "MODEL" or "MODEL:NAME,NAME" (the inverse of parse_held_out_entry).
std::string held_out_entry_text(const HeldOutEntry& e);

/// The default rows: each model of the seed's and this project's path as
/// shipped and with the parameters its own calibration frees (docs/validation.md
/// §7 "Model 1 → Model 2 → Model 3, held out").
std::vector<HeldOutEntry> default_held_out_entries();

struct HeldOutOptions {
  std::vector<HeldOutEntry> entries = default_held_out_entries();
  std::string engine = kDefaultEngine;
  std::string protocol = "ch45";             ///< ch45, ch3 or quick (discovery_protocol())
  std::string data = "segment_changes.csv";  ///< Tables 7/8; the spread tables next to it
  double noise_floor_mm = 0.05;              ///< floor of the per-value sigmas
  bool noise_pooled = false;                 ///< each device and side's SD pooled over the angles (noise.hpp)
  std::string out = "results/held-out";
  std::string command_line;
  int jobs = 2;
  /// Replaces the engine (tests); see DiscoveryOptions::predictor.
  std::function<std::vector<double>(const ModelSpec&, const std::vector<FitPoint>&)> predictor;
};

struct HeldOutRow {
  HeldOutEntry entry;
  HoldoutSummary summary;
  std::vector<FreeParameter> parameters;  ///< the free parameters with their bounds (summary.values fitted)
  std::vector<bool> on_bound;             ///< per parameter: within 0.1% of its range from a bound
  double chi2_per_dof = 0;                ///< in-sample χ² / (n − number of free parameters)
  double wall_time_s = 0;
};

struct HeldOutResult {
  std::string engine, protocol, data, sigma_rule;
  std::size_t n_values = 0;
  /// The RMS of the sigmas, all values and per device ("inclined", "sitting"),
  /// m: the RMSE a model exact in expectation would show against these means.
  double rms_sigma = 0;
  std::map<std::string, double> rms_sigma_by_device;
  std::vector<HeldOutRow> rows;
  double total_wall_time_s = 0;
};

/// Runs every row; throws what validate_holdout() throws, naming the row.
HeldOutResult compute_held_out(const HeldOutOptions& o, const StudyProgress& progress = {});
/// Writes report.md, results.csv, results.json and heldout_rmse.svg under o.out.
std::string write_held_out_report(const HeldOutOptions& o, const HeldOutResult& r);
/// Both; returns the path of report.md.
std::string run_held_out_study(const HeldOutOptions& o, const StudyProgress& progress = {});

}  // namespace traction::report
