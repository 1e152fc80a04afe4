#include "studies/experiment_targets.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/report_format.hpp"

namespace traction::report {

namespace {

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

/// The largest (post − ant) C2–C7 step between neighbouring angles, mm.
template <class Flexion>
FlexionJump largest_jump(const std::vector<double>& angles, const Flexion& flexion) {
  FlexionJump j;
  for (std::size_t k = 0; k + 1 < angles.size(); ++k) {
    const double d = flexion(angles[k + 1]) - flexion(angles[k]);
    if (std::isfinite(d) && !(d <= j.size)) j = {d, angles[k], angles[k + 1]};
  }
  return j;
}

std::string mm(double v, int prec = 2) { return fixed(v, prec); }

}  // namespace

ExperimentTargets experiment_targets(const ExperimentStudyOptions& o, const ExperimentResults& res,
                                     const MeasuredData& data, const std::optional<SpreadData>& spread) {
  ExperimentTargets t;
  std::vector<double> angles = o.angles_deg;
  std::sort(angles.begin(), angles.end());
  if (!has(o.devices, "inclined") || !has(o.devices, "sitting") || angles.size() < 2) return t;
  t.available = true;
  auto measured = [&](const std::string& dev, const char* side, double a) {
    const auto v = data.find(dev, side, "C27", a);
    return v ? *v * kMmPerM : NAN;
  };
  for (double a : angles)
    t.data_inclined_opens_more += measured("inclined", "posterior", a) > measured("sitting", "posterior", a);
  t.data_jump = largest_jump(angles, [&](double a) {
    return measured("inclined", "posterior", a) - measured("inclined", "anterior", a);
  });
  for (const auto& m : o.models) {
    ModelTargets mt;
    mt.model = m;
    const auto& g = res.rmse.at(m).by_group;
    if (auto it = g.find("inclined"); it != g.end()) mt.rmse_inclined = it->second * kMmPerM;
    if (auto it = g.find("sitting"); it != g.end()) mt.rmse_sitting = it->second * kMmPerM;
    auto sim = [&](const std::string& dev, double a) { return res.find(m, dev, a)->r.changes.c2c7; };
    for (double a : angles) {
      ++mt.angles;
      mt.inclined_opens_more += sim("inclined", a).posterior > sim("sitting", a).posterior;
      for (const char* dev : kDevices) {
        const double meas = measured(dev, "anterior", a);
        if (!std::isfinite(meas)) continue;
        ++mt.anterior_cells;
        mt.anterior_sign_right += (sim(dev, a).anterior > 0) == (meas > 0);
      }
    }
    mt.jump = largest_jump(angles, [&](double a) {
      const auto c = sim("inclined", a);
      return (c.posterior - c.anterior) * kMmPerM;
    });
    t.models.push_back(mt);
  }
  if (spread) {
    auto pts = res.points;
    apply_spread_sigmas(pts, *spread);
    for (const char* dev : kDevices)
      if (const double v = rms_sigma(pts, dev); v > 0) t.noise_rmse[dev] = v * kMmPerM;
    const auto n = spread->subjects_in_mean.find("inclined");
    if (n != spread->subjects_in_mean.end() && std::isfinite(t.data_jump.size)) {
      auto var = [&](double a) {
        const double sa = rule_sd(*spread, "inclined", "anterior", a, NoiseRule{}),
                     sp = rule_sd(*spread, "inclined", "posterior", a, NoiseRule{});
        return (sa * sa + sp * sp) / n->second;
      };
      t.data_jump_se = std::sqrt(var(t.data_jump.from_deg) + var(t.data_jump.to_deg)) * kMmPerM;
    }
  }
  return t;
}

std::string experiment_targets_md(const ExperimentTargets& t) {
  if (!t.available) return "";
  std::ostringstream md;
  md << "## Against the radiographs' targets (docs/validation.md §7)\n\n"
     << "| model | RMSE inclined (≤ 0.25) | RMSE sitting (≤ 0.20) | inclined > sitting posterior C2–C7 | "
        "anterior C2–C7 sign right (≥ 7 of 8) | largest inclined flexion jump, mm "
        "|\n|---|---|---|---|---|---|\n";
  for (const auto& m : t.models)
    md << "| `" << m.model << "` | " << mm(m.rmse_inclined, 4) << " | " << mm(m.rmse_sitting, 4) << " | "
       << m.inclined_opens_more << " of " << m.angles << " | " << m.anterior_sign_right << " of "
       << m.anterior_cells << " | " << mm(m.jump.size) << " (" << angle_label(m.jump.from_deg) << "→"
       << angle_label(m.jump.to_deg) << ") |\n";
  md << "| measured | "
     << (t.noise_rmse.count("inclined") ? "noise " + mm(t.noise_rmse.at("inclined"), 3) : "") << " | "
     << (t.noise_rmse.count("sitting") ? "noise " + mm(t.noise_rmse.at("sitting"), 3) : "") << " | "
     << t.data_inclined_opens_more << " of " << t.models.front().angles << " | | " << mm(t.data_jump.size)
     << (std::isfinite(t.data_jump_se) ? " ± " + mm(t.data_jump_se) : "") << " ("
     << angle_label(t.data_jump.from_deg) << "→" << angle_label(t.data_jump.to_deg) << ") |\n\n";
  md << "Flexion: (posterior − anterior) C2–C7, inclined; a jump is its change between neighbouring angles.";
  if (!t.noise_rmse.empty())
    md << " *noise*: the RMS of the per-value sigmas from the subjects' spread (docs/discovery.md, \"Noise "
          "from "
          "the data\"), the RMSE a model exact in expectation would still show against these means. The "
          "data's jump ± one standard error from the subjects' spread (Tables 6/14; anterior and posterior "
          "taken as independent).";
  md << "\n\n";
  for (const auto& m : t.models)
    if (std::isfinite(t.data_jump_se) && std::isfinite(m.jump.size) && m.jump.size > t.data_jump.size)
      md << "- `" << m.model << "`: its largest jump is " << mm(m.jump.size - t.data_jump.size)
         << " mm above the data's, " << mm((m.jump.size - t.data_jump.size) / t.data_jump_se)
         << " standard errors.\n";
  md << "\n";
  return md.str();
}

nlohmann::ordered_json experiment_targets_json(const ExperimentTargets& t) {
  nlohmann::ordered_json j;
  if (!t.available) return j;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  for (const auto& m : t.models)
    j["models"][m.model] = {{"rmse_inclined_mm", num(m.rmse_inclined)},
                            {"rmse_sitting_mm", num(m.rmse_sitting)},
                            {"inclined_opens_more_posterior", m.inclined_opens_more},
                            {"angles", m.angles},
                            {"anterior_sign_right", m.anterior_sign_right},
                            {"anterior_cells", m.anterior_cells},
                            {"largest_flexion_jump_mm", num(m.jump.size)},
                            {"largest_flexion_jump_from_deg", num(m.jump.from_deg)},
                            {"largest_flexion_jump_to_deg", num(m.jump.to_deg)}};
  j["measured"] = {{"inclined_opens_more_posterior", t.data_inclined_opens_more},
                   {"largest_flexion_jump_mm", num(t.data_jump.size)},
                   {"largest_flexion_jump_se_mm", num(t.data_jump_se)},
                   {"largest_flexion_jump_from_deg", num(t.data_jump.from_deg)},
                   {"largest_flexion_jump_to_deg", num(t.data_jump.to_deg)}};
  for (const auto& [dev, v] : t.noise_rmse) j["noise_rmse_mm"][dev] = v;
  return j;
}

}  // namespace traction::report
