// A trial's outputs: the summary (JSON), the time series (CSV) and its figures.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sweep/trial_json.hpp"  // sides_json, add_sums_json, trial_result_json
#include "traction/sim/trial.hpp"

namespace traction::report {

/// The head of a study's results.json: study, model, engine and
/// protocol {name, ramp_s, hold_s}, and the provenance.
nlohmann::ordered_json study_json(const std::string& study, const std::string& model,
                                  const std::string& engine, const std::string& protocol, double ramp_s,
                                  double hold_s, const Model* m = nullptr);
/// Intermittent protocol: per cycle, the peak and the mean over the hold of
/// the C2–C7 change (from the time series); empty for other protocols.
nlohmann::ordered_json cycles_json(const TrialResult& r);
/// A trial's summary in report units (mm, deg, N, s): trial_result_json (the
/// serialisation the sweep's result files share), the intermittent protocol's
/// cycles, the wall time, what series.csv holds and the provenance (the
/// model's fingerprint when `m` is given). What `traction run --json` prints.
nlohmann::ordered_json summary_json(const TrialResult& r, const Model* m = nullptr);
/// Time series: t_s, force_N, hip_deg, then <seg>_anterior_mm, <seg>_posterior_mm
/// per segment, c2c7_anterior_mm, c2c7_posterior_mm.
std::string series_csv(const TrialResult& r);
/// Writes summary.json, series.csv, poses.csv, scene.json, time_response.svg
/// and spine.svg into `dir`, each atomically.
void write_trial_outputs(const std::string& dir, const Model& m, const TrialResult& r);

}  // namespace traction::report
