// A trial's outputs: the summary (JSON), the time series (CSV) and its figures.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "traction/sim/trial.hpp"

namespace traction::report {

/// {"anterior_mm": .., "posterior_mm": ..} of a side pair (m in, mm out).
nlohmann::ordered_json sides_json(const SidePair& p);
/// Adds "c2c7", "upper_c2c4" and "lower_c4c7" (sides_json of each sum) to `j`.
void add_sums_json(nlohmann::ordered_json& j, const SeparationSummary& changes);
/// The head of a study's results.json: study, model, engine and
/// protocol {name, ramp_s, hold_s}, and the provenance.
nlohmann::ordered_json study_json(const std::string& study, const std::string& model,
                                  const std::string& engine, const std::string& protocol, double ramp_s,
                                  double hold_s, const Model* m = nullptr);
/// Intermittent protocol: per cycle, the peak and the mean over the hold of
/// the C2–C7 change (from the time series); empty for other protocols.
nlohmann::ordered_json cycles_json(const TrialResult& r);
/// A trial's summary in report units (mm, deg, N, s), with its provenance
/// (the model's fingerprint when `m` is given).
nlohmann::ordered_json summary_json(const TrialResult& r, const Model* m = nullptr);
/// Time series: t_s, force_N, hip_deg, then <seg>_anterior_mm, <seg>_posterior_mm
/// per segment, c2c7_anterior_mm, c2c7_posterior_mm.
std::string series_csv(const TrialResult& r);
/// Writes summary.json, series.csv, poses.csv, scene.json, time_response.svg
/// and spine.svg into `dir`, each atomically.
void write_trial_outputs(const std::string& dir, const Model& m, const TrialResult& r);

}  // namespace traction::report
