// Sections of the `traction discover` report about the data's noise, the
// held-out checks, named values on a bound and the gap per device, side,
// segment and angle (report.md and summary.json; docs/discovery.md).
#pragma once
#include <nlohmann/json.hpp>
#include <ostream>

#include "traction/analysis/discrepancy.hpp"

namespace traction::report {

/// χ²/dof before and after, the sigmas used, and the residuals against them.
void noise_section(std::ostream& md, const DiscoveryResult& r);
/// One row per model checked: in-sample, leave-one-angle-out and cross-device RMSE, per fold.
void holdout_section(std::ostream& md, const DiscoveryResult& r);
/// Each named value that sits on a bound, in words (nothing when none does).
void bounds_section(std::ostream& md, const DiscoveryResult& r);
/// Data − model per device, side and segment (rows) and angle (columns), before → after.
void gap_section(std::ostream& md, const DiscoveryResult& r);

/// A round's pair step (step 5b, `--pairs`): its verdict and the best pairs
/// (nothing when the step did not run).
void pairs_section(std::ostream& md, const Round& rd);
/// The same for a round of summary.json: "pair_decision", "pairs".
void add_pairs_json(nlohmann::ordered_json& x, const Round& rd);

/// The same for summary.json: "noise", "holdout", "gap".
void add_sections_json(nlohmann::ordered_json& j, const DiscoveryResult& r);

}  // namespace traction::report
