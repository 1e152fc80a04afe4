#include "report/trial_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/provenance.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"
#include "report/trial_view.hpp"

namespace traction::report {

nlohmann::ordered_json study_json(const std::string& study, const std::string& model,
                                  const std::string& engine, const std::string& protocol, double ramp_s,
                                  double hold_s, const Model* m) {
  nlohmann::ordered_json js;
  js["study"] = study;
  js["model"] = model;
  js["engine"] = engine;
  js["protocol"] = {{"name", protocol}, {"ramp_s", ramp_s}, {"hold_s", hold_s}};
  js["provenance"] = provenance_json(m);
  return js;
}

nlohmann::ordered_json cycles_json(const TrialResult& r) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  if (r.protocol != "intermittent") return out;
  const LoadProfile pr = protocol_by_name(r.protocol).profile;
  for (int c = 0; c < pr.cycles; ++c) {
    const double t0 = c * pr.period_s, t1 = t0 + pr.on_s;
    SidePair peak{-1e300, -1e300}, hold_sum;
    int n_on = 0, n_hold = 0;
    for (const auto& row : r.series) {
      if (row.t <= t0 || row.t > t1 + 1e-9) continue;
      SidePair tot;
      for (const auto& x : row.change) tot += x;
      peak.anterior = std::max(peak.anterior, tot.anterior);
      peak.posterior = std::max(peak.posterior, tot.posterior);
      ++n_on;
      if (pr.fraction(row.t) >= 1.0 - 1e-12) {  // the hold: the force at its target
        hold_sum += tot;
        ++n_hold;
      }
    }
    if (!n_on) continue;
    nlohmann::ordered_json j;
    j["cycle"] = c + 1;
    j["on_s"] = {t0, t1};
    j["peak_c2c7"] = sides_json(peak);
    j["hold_mean_c2c7"] = n_hold ? sides_json({hold_sum.anterior / n_hold, hold_sum.posterior / n_hold})
                                 : nlohmann::ordered_json();
    j["rows"] = n_on;
    out.push_back(j);
  }
  return out;
}

nlohmann::ordered_json summary_json(const TrialResult& r, const Model* m) {
  nlohmann::ordered_json j = trial_result_json(r);
  if (r.protocol == "intermittent") {  // the cycles stand before the warnings
    nlohmann::ordered_json warnings = std::move(j["warnings"]);
    j.erase("warnings");
    j["cycles"] = cycles_json(r);
    j["cycles_note"] =
        "segments/c2c7 above are the last measurement window, in the off phase; per cycle: the peak and the "
        "mean over the hold (force at its target) of the C2-C7 change, from the time series";
    j["warnings"] = std::move(warnings);
  }
  j["wall_time_s"] = r.wall_time_s;
  j["series_csv"] = {
      {"t_s", "time since the start of traction, s"},
      {"changes", "change of each disc space from the baseline (before traction), mm; + opens"},
      {"rows", r.series.size()}};
  j["provenance"] = provenance_json(m);
  return j;
}

std::string series_csv(const TrialResult& r) {
  std::ostringstream o;
  o << "t_s,force_N,hip_deg";
  for (const auto& n : r.changes.names) o << "," << n << "_anterior_mm," << n << "_posterior_mm";
  o << ",c2c7_anterior_mm,c2c7_posterior_mm\n";
  char b[64];
  for (const auto& row : r.series) {
    std::snprintf(b, sizeof b, "%.6f,%.6f,%.6f", row.t, row.force, rad2deg(row.hip_angle));
    o << b;
    SidePair tot;
    for (const auto& c : row.change) {
      std::snprintf(b, sizeof b, ",%.9g,%.9g", c.anterior * kMmPerM, c.posterior * kMmPerM);
      o << b;
      tot += c;
    }
    std::snprintf(b, sizeof b, ",%.9g,%.9g\n", tot.anterior * kMmPerM, tot.posterior * kMmPerM);
    o << b;
  }
  return o.str();
}

void write_trial_outputs(const std::string& dir, const Model& m, const TrialResult& r) {
  write_file_atomic(dir + "/summary.json", summary_json(r, &m).dump(2) + "\n");
  write_file_atomic(dir + "/series.csv", series_csv(r));
  write_file_atomic(dir + "/poses.csv", poses_csv(m, r));
  write_file_atomic(dir + "/scene.json", scene_json(m, r).dump(1) + "\n");
  LinePlot p;
  std::ostringstream t;
  t << r.model << ", " << r.device << " " << rad2deg(r.angle) << " deg, " << r.force << " N (" << r.engine
    << ")";
  p.title = "C2-C7 separation change: " + t.str();
  p.xlabel = "time since start of traction (s)";
  p.ylabel = "change of disc space, C2-C7 sum (mm)";
  Series ant{"anterior", {}, {}, "#d62728"}, post{"posterior", {}, {}, "#1f77b4"};
  for (const auto& row : r.series) {
    SidePair tot;
    for (const auto& c : row.change) tot += c;
    ant.x.push_back(row.t);
    ant.y.push_back(tot.anterior * kMmPerM);
    post.x.push_back(row.t);
    post.y.push_back(tot.posterior * kMmPerM);
  }
  p.series = {ant, post};
  write_file_atomic(dir + "/time_response.svg", p.svg());
  write_file_atomic(dir + "/spine.svg", spine_picture_svg(m, r, "Spine, sagittal plane: " + t.str()));
}

}  // namespace traction::report
