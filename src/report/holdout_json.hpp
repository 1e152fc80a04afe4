// A held-out check (traction::HoldoutSummary, holdout.hpp) as JSON, in report
// units (mm): shared by `traction validate-fit`, the discovery's summary.json
// and the held-out study's results.json.
#pragma once
#include <nlohmann/json.hpp>

#include "traction/analysis/holdout.hpp"

namespace traction::report {

/// "model", "fitted" (name -> all-data value), the in-sample RMSE and χ², per
/// scheme the pooled held-out RMSE, the all-data fit's on the same values and
/// the held-out χ² (null when the scheme was not run), "folds" (every field of
/// each fold) and "evaluations".
nlohmann::ordered_json holdout_summary_json(const HoldoutSummary& h);

}  // namespace traction::report
