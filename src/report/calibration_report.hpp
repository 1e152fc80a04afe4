// Outputs of `traction calibrate`: calibration.json, fit.csv, report.md, a
// figure of model vs data before and after, and the fitted model as a derived
// model file (<extends> + <scale>/<set>).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "traction/analysis/calibration.hpp"

namespace traction::report {

struct CalibrationRunInfo {
  std::string model;  ///< the base model's name or file, as given
  std::string data;   ///< the data file
  std::string engine, protocol;
  double force = 148;
  std::string command_line;  ///< recorded in the report and the model file
  double wall_time_s = 0;
};

nlohmann::ordered_json calibration_json(const CalibrationProblem& pb, const CalibrationResult& r,
                                        const CalibrationRunInfo& info);

/// The derived model file: extends `info.model`, applies the fitted values, and
/// says in a comment what was fitted, how well and how (values with their
/// standard errors, RMSE before/after, the command, the engine).
std::string calibrated_model_xml(const std::string& name, const CalibrationProblem& pb,
                                 const CalibrationResult& r, const CalibrationRunInfo& info);

/// Writes calibration.json, fit.csv, report.md and fit_<device>_<side>.svg under
/// `dir` (atomically). Returns the path of report.md.
std::string write_calibration_report(const std::string& dir, const CalibrationProblem& pb,
                                     const CalibrationResult& r, const CalibrationRunInfo& info);

}  // namespace traction::report
