// A trial's result as JSON: the one serialisation of a TrialResult. The
// sweep's result files hold it (sweep_record.cpp), and so do `traction run
// --json`, every summary.json and the studies' results.json
// (report/trial_output.cpp: summary_json adds the run's cycles, wall time,
// series description and provenance). Not installed: nlohmann-json stays a
// private dependency of the installed sweep layer; the command's report layer
// links it itself.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "traction/sim/trial.hpp"

namespace traction {

/// {"anterior_mm": .., "posterior_mm": ..} of a side pair (m in, mm out).
nlohmann::ordered_json sides_json(const SidePair& p);
/// Adds "c2c7", "upper_c2c4" and "lower_c4c7" (sides_json of each sum) to `j`.
void add_sums_json(nlohmann::ordered_json& j, const SeparationSummary& changes);

/// A trial's result in report units (mm, deg, N, s), in this order: engine,
/// model, device, angle_deg (rounded to 1e-9 deg: 30, not
/// 29.999999999999996), force_N, protocol, dt_s, substeps, segments
/// {SEG: sides}, c2c7, upper_c2c4, lower_c4c7, movement, end_state, settle,
/// warnings. Not in it: the baseline, the series, poses and wall time.
nlohmann::ordered_json trial_result_json(const TrialResult& r);

/// Reads what trial_result_json wrote back into `out` (lengths through mm, so
/// within an ulp; the angle as rounded). False, with the reason in `why`, for
/// a missing field or one of the wrong type; `out` is then unchanged.
bool trial_result_from_json(const nlohmann::ordered_json& j, TrialResult& out, std::string* why = nullptr);

namespace sweep_detail {

/// Typed reads of one JSON object's fields that remember the first field
/// missing or of the wrong type (then the read gives a default value).
class JsonFields {
 public:
  explicit JsonFields(const nlohmann::ordered_json& j);
  /// A number; null (how non-finite values are written) reads as NaN.
  double num(const std::string& key);
  std::string str(const std::string& key);
  bool boolean(const std::string& key);
  std::vector<std::string> strings(const std::string& key);
  /// An object field (an empty one if missing).
  const nlohmann::ordered_json& object(const std::string& key);
  /// The first problem, "" if none.
  const std::string& problem() const { return problem_; }

 private:
  const nlohmann::ordered_json* get(const std::string& key, bool (*ok)(const nlohmann::ordered_json&),
                                    const char* kind);
  const nlohmann::ordered_json& j_;
  std::string problem_;
};

}  // namespace sweep_detail
}  // namespace traction
