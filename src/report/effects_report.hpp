// The candidate-effect library as JSON (what `traction effects --json` prints
// and traction.effects() returns).
#pragma once
#include <nlohmann/json.hpp>

namespace traction::report {

/// [{name, summary, source, smooth, parameters: [{name, unit, doc, lower,
/// upper, neutral, step}]}] of every registered effect, sorted by name.
nlohmann::ordered_json effects_json();

}  // namespace traction::report
