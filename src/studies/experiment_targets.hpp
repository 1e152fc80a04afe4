// The radiographs' targets, measured on the experiment study's trials, per
// model (docs/validation.md §7):
//   - per-segment RMSE, inclined and sitting, beside the noise's own RMSE (the
//     RMS of the per-value sigmas from the subjects' spread, noise.hpp: what a
//     model exact in expectation would still show against these means);
//   - the angles where inclined opens posterior C2–C7 more than sitting;
//   - the device × angle cells where the anterior C2–C7 change has the data's sign;
//   - the largest jump of the inclined flexion, (posterior − anterior) C2–C7,
//     between neighbouring angles, beside the data's largest jump and its
//     standard error: per angle sqrt(SD_ant² + SD_post²) / sqrt(n), each SD the
//     noise rule's per angle (rule_sd(), noise.hpp: the larger of Tables 6 and
//     14; on the seed's inclined rows Table 6's), the anterior and posterior
//     changes taken as independent, n the subjects in the inclined mean; for a
//     jump the two angles' in quadrature.
#pragma once
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "studies/experiment.hpp"
#include "traction/analysis/noise.hpp"
#include "traction/parse/measured_data.hpp"

namespace traction::report {

struct FlexionJump {
  double size = NAN;  ///< mm
  double from_deg = NAN, to_deg = NAN;
};

struct ModelTargets {
  std::string model;
  double rmse_inclined = NAN, rmse_sitting = NAN;  ///< mm
  int inclined_opens_more = 0, angles = 0;         ///< posterior C2–C7, inclined > sitting
  int anterior_sign_right = 0, anterior_cells = 0;
  FlexionJump jump;
};

struct ExperimentTargets {
  bool available = false;  ///< both devices and at least two angles in the study
  std::vector<ModelTargets> models;
  int data_inclined_opens_more = 0;
  FlexionJump data_jump;
  double data_jump_se = NAN;  ///< mm, NaN without the spread tables
  /// RMS of the per-value sigmas per device (mm); empty without the spread tables.
  std::map<std::string, double> noise_rmse;
};

/// The targets of `res` against `data`; `spread` (Tables 5/6/14) gives the
/// noise columns, or none.
ExperimentTargets experiment_targets(const ExperimentStudyOptions& o, const ExperimentResults& res,
                                     const MeasuredData& data, const std::optional<SpreadData>& spread);

/// The report's section ("" when not available).
std::string experiment_targets_md(const ExperimentTargets& t);
/// The same for results.json.
nlohmann::ordered_json experiment_targets_json(const ExperimentTargets& t);

}  // namespace traction::report
