// The trial's motion: body poses over time (poses.csv), the scene it was run
// in (scene.json), and a self-contained HTML page that plays one or several
// trials (docs/user-guide.md, "Watching a trial").
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "traction/sim/trial.hpp"

namespace traction::report {

/// Poses of every body at baseline (t = 0) and at each series row: t_s,
/// force_N, then <body>_y_m, <body>_z_m, <body>_theta_deg per body (world,
/// the base included), then apex_y_m, apex_z_m (the halter's apex, where the
/// pull line starts) and pull_y, pull_z (unit direction of the pull).
std::string poses_csv(const Model& m, const TrialResult& r);

/// What a viewer needs to draw the trial: bodies (name, mass, parent joint),
/// joints (parent, child, anchors, group) in topological order, disc sensors
/// (body-frame endplate points), the chair's planes, the pull's direction and
/// pulley distance, and the halter body, all in SI units, world coordinates.
nlohmann::ordered_json scene_json(const Model& m, const TrialResult& r);

/// Reads a trial directory written by `run --out` (summary.json, scene.json,
/// poses.csv, series.csv) into the viewer's data. Throws std::runtime_error
/// naming the file that is missing or malformed.
nlohmann::ordered_json read_trial_view_data(const std::string& dir, const std::string& label);

/// One self-contained HTML page (inline script and styles, nothing loaded
/// from outside) that plays the given trials side by side on one time slider.
std::string trial_view_html(const std::string& title, const std::vector<nlohmann::ordered_json>& trials);

/// Reads each directory and writes the page to `out_file` atomically.
void write_trial_view(const std::vector<std::string>& dirs, const std::vector<std::string>& labels,
                      const std::string& title, const std::string& out_file);

}  // namespace traction::report
