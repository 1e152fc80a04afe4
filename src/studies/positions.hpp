// The `positions` study (issue 5, the main job): a model in the inclined and
// the sitting device at 10/20/30/40° and 148 N, against the radiographs.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "traction/sim/trial.hpp"

namespace traction::report {

struct PositionsStudyOptions {
  std::string model =
      "model3";  ///< Model 3 (models/model3.xml): better than model2-calibrated, docs/validation.md
  std::string engine = "bullet";
  std::string protocol = "ch45";
  std::vector<double> angles_deg{10, 20, 30, 40};
  double force = 148;
  std::string data = "segment_changes.csv";  ///< measured data (Tables 7/8)
  std::string out = "results/positions";
  std::string command_line;  ///< recorded in the report
  int jobs = 0;              ///< worker threads (0: one per core); results do not depend on it
};

/// Runs the study, writes report.md, figures (SVG), results.csv/json and every
/// trial's own outputs under `out`. Progress goes to `progress` (fraction, label).
/// Returns the path of report.md.
std::string run_positions_study(const PositionsStudyOptions& o,
                                const std::function<void(double, const std::string&)>& progress = {});

}  // namespace traction::report
