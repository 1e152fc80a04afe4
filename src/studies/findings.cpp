#include "studies/findings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/provenance.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"
#include "studies/ch3_sweep.hpp"
#include "studies/hip_stiffness.hpp"
#include "studies/stiffness_sensitivity.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::report {

namespace {

std::string f2(double v, int prec = 2) { return fmt(v, prec); }

std::string list(const std::vector<double>& v, int prec = 2) {
  std::string s;
  for (double x : v) {
    if (!s.empty()) s += ' ';
    s += f2(x, prec);
  }
  return s;
}

/// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0.0;
}

/// "Increases with angle": positive least-squares slope and last above first
/// (sign = -1 for "decreases").
bool trend(const std::vector<double>& x, const std::vector<double>& y, int sign) {
  return sign * slope(x, y) > 0 && sign * (y.back() - y.front()) > 0;
}

/// The settings a check's sub-study shares with the findings: model, engine,
/// the test protocol override, jobs; and no per-trial output.
template <class StudyOptions>
StudyOptions substudy_options(const FindingsOptions& o, const std::string& model) {
  StudyOptions so;
  so.model = model;
  so.engine = o.engine;
  if (o.use_override) so.protocol_override = o.protocol_override;
  so.jobs = o.jobs;
  so.write_trials = false;
  return so;
}

}  // namespace

bool FindingsResult::all_pass() const {
  return std::all_of(findings.begin(), findings.end(), [](const Finding& f) { return f.pass; });
}

nlohmann::ordered_json findings_json(const FindingsResult& r) {
  nlohmann::ordered_json j;
  j["all_pass"] = r.all_pass();
  auto& a = j["findings"] = nlohmann::ordered_json::array();
  for (const auto& f : r.findings)
    a.push_back({{"check", f.number},
                 {"title", f.title},
                 {"pass", f.pass},
                 {"numbers", f.numbers},
                 {"detail", f.detail}});
  return j;
}

namespace {

/// What every check sees: the options, the main grid (Model 1 and Model 2 in
/// both devices at the study's angles) and the progress of the study.
struct CheckContext {
  const FindingsOptions& o;
  const ExperimentResults& grid;
  std::function<std::function<void(int, int)>(const std::string&)> stage;

  /// Posterior C2-C7 change (mm) of `model` in `device` at every angle.
  std::vector<double> posterior(const std::string& model, const std::string& device) const {
    std::vector<double> v;
    for (double a : o.angles_deg)
      v.push_back(grid.find(model, device, a)->r.changes.c2c7.posterior * kMmPerM);
    return v;
  }
  /// A sub-study's progress callback reporting as the stage `what`.
  std::function<void(double, const std::string&)> sub_progress(const std::string& what, int total) const {
    auto st = stage(what);
    return [st, total](double fr, const std::string&) { st(int(std::lround(fr * total)), total); };
  }
};

const char* const kDevices[] = {"inclined", "sitting"};

// ---- 1. Model 1, Chapter 3: inclined > sitting posterior at every angle and force
// (the ch3-sweep study's computation, at this study's grid size)
Finding check_ch3_inclined_above_sitting(const CheckContext& c) {
  const FindingsOptions& o = c.o;
  Finding f{1,
            "Model 1 (" + o.model1 +
                ", Chapter 3 protocol): inclined gives larger posterior C2-C7 separation "
                "than sitting at every angle 10-40 deg and force 60-200 N [seed §3.3.3]",
            false,
            "",
            {}};
  auto so = substudy_options<Ch3SweepOptions>(o, o.model1);
  so.angles_deg = o.ch3_angles_deg;
  so.forces = o.ch3_forces;
  const int total = int(2 * so.angles_deg.size() * so.forces.size());
  const Ch3SweepResult r = compute_ch3_sweep(so, c.sub_progress("chapter 3 grid", total));
  double worst = 1e9;
  auto& det = f.detail["cells"] = nlohmann::ordered_json::array();
  for (const auto& cell : r.check1) {
    worst = std::min(worst, cell.difference() * kMmPerM);
    det.push_back({{"force_N", cell.force},
                   {"angle_deg", cell.angle_deg},
                   {"inclined_mm", cell.inclined_posterior * kMmPerM},
                   {"sitting_mm", cell.sitting_posterior * kMmPerM}});
  }
  f.pass = r.check1_pass();
  std::ostringstream s;
  s << "inclined > sitting in " << r.check1_passed << " of " << r.check1.size()
    << " (angle x force) cells; smallest margin inclined - sitting " << f2(worst) << " mm";
  f.numbers = s.str();
  return f;
}

/// Checks 2 and 3: the posterior C2-C7 of `model` against angle has the trend
/// `sign` (+1 increases, -1 decreases) in both devices.
Finding posterior_trend_check(const CheckContext& c, int number, const std::string& model, int sign,
                              const std::string& title) {
  Finding f{number, title, true, "", {}};
  const auto& A = c.o.angles_deg;
  const std::string word = sign > 0 ? "increase" : "decrease";
  std::ostringstream s;
  for (const char* d : kDevices) {
    const auto v = c.posterior(model, d);
    const bool ok = trend(A, v, sign);
    f.pass = f.pass && ok;
    s << d << ": " << list(v) << " mm (slope " << f2(slope(A, v), 4) << " mm/deg) "
      << (ok ? word + "s" : "does not " + word) << "; ";
    f.detail[d] = v;
  }
  f.numbers = s.str();
  return f;
}

// ---- 2. Model 1, Chapter 4–5: posterior decreases with angle in both devices
Finding check_model1_posterior_falls(const CheckContext& c) {
  const FindingsOptions& o = c.o;
  return posterior_trend_check(c, 2, o.model1_ch45, -1,
                               "Model 1 (" + o.model1_ch45 + ", Chapter 4-5 protocol, " +
                                   f2(o.force, 0).substr(1) +
                                   " N): posterior C2-C7 separation decreases with traction angle in "
                                   "both devices [seed §4.4.4, §5.3.5.1]");
}

// ---- 3. Model 2: posterior increases with angle in both devices
Finding check_model2_posterior_rises(const CheckContext& c) {
  return posterior_trend_check(c, 3, c.o.model2, +1,
                               "Model 2 (" + c.o.model2 +
                                   "): posterior C2-C7 separation increases with angle in both devices "
                                   "[seed §5.3.1, §5.3.3]");
}

// ---- 4. Model 2: inclined > sitting at all angles
Finding check_model2_inclined_above_sitting(const CheckContext& c) {
  Finding f{4, "Model 2: inclined > sitting posterior C2-C7 at all four angles [seed §5.3.3]", true, "", {}};
  const auto& A = c.o.angles_deg;
  const auto vi = c.posterior(c.o.model2, "inclined"), vs = c.posterior(c.o.model2, "sitting");
  int ok = 0;
  for (std::size_t i = 0; i < A.size(); ++i) ok += vi[i] > vs[i];
  f.pass = ok == int(A.size());
  f.numbers = "inclined " + list(vi) + " mm, sitting " + list(vs) + " mm: inclined larger at " +
              std::to_string(ok) + " of " + std::to_string(A.size()) + " angles";
  f.detail = {{"inclined", vi}, {"sitting", vs}};
  return f;
}

// ---- 5. Model 2 inclined: lower spine rises 20->40, upper stays within 0.3 mm of 10°
Finding check_model2_lower_rises_upper_flat(const CheckContext& c) {
  Finding f{
      5,
      "Model 2, inclined: lower spine (C4-C7) posterior separation increases with angle from 20 to 40 deg "
      "while the upper spine (C2-C4) stays within +-0.3 mm of its 10 deg value [seed §5.3.4, Table 7]",
      true,
      "",
      {}};
  const auto& A = c.o.angles_deg;
  std::vector<double> lo, up;
  for (double a : A) {
    const auto& r = c.grid.find(c.o.model2, "inclined", a)->r;
    lo.push_back(r.changes.lower.posterior * kMmPerM);
    up.push_back(r.changes.upper.posterior * kMmPerM);
  }
  bool rising = true;
  double prev = NAN;
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (A[i] < 20 - 1e-9) continue;
    if (std::isfinite(prev)) rising = rising && lo[i] > prev;
    prev = lo[i];
  }
  double dev_up = 0;
  for (double u : up) dev_up = std::max(dev_up, std::abs(u - up.front()));
  f.pass = rising && dev_up <= 0.3;
  f.numbers = "lower C4-C7 " + list(lo) + " mm (" + (rising ? "rises" : "does not rise") +
              " from 20 deg); upper C2-C4 " + list(up) + " mm, largest departure from its 10 deg value " +
              f2(dev_up) + " mm";
  f.detail = {{"lower", lo}, {"upper", up}};
  return f;
}

// ---- 6. spine movement smaller inclined than sitting, both models
Finding check_movement_smaller_inclined(const CheckContext& c) {
  Finding f{6,
            "Spine movement (head displacement relative to the chair) is smaller in the inclined device than "
            "in sitting at every angle, for both models [seed §3.3.1, §5.3.2]",
            true,
            "",
            {}};
  const auto& A = c.o.angles_deg;
  std::ostringstream s;
  for (const auto& m : {c.o.model1_ch45, c.o.model2}) {
    std::vector<double> hi, hs;
    int ok = 0;
    for (double a : A) {
      hi.push_back(c.grid.find(m, "inclined", a)->r.movement.head_displacement * kMmPerM);
      hs.push_back(c.grid.find(m, "sitting", a)->r.movement.head_displacement * kMmPerM);
      ok += hi.back() < hs.back();
    }
    f.pass = f.pass && ok == int(A.size());
    s << m << ": head moved inclined " << list(hi, 1) << " mm, sitting " << list(hs, 1)
      << " mm (smaller inclined at " << ok << " of " << A.size() << "); ";
    f.detail[m] = {{"inclined_mm", hi}, {"sitting_mm", hs}};
  }
  f.numbers = s.str();
  return f;
}

// ---- 7. hip stiffness sensitivity (30/50/100 %): the hip-stiffness study's computation
Finding check_sitting_more_hip_sensitive(const CheckContext& c) {
  Finding f{7,
            "Model 2: sitting is more sensitive to hip stiffness (30/50/100% of the model's) than inclined "
            "[seed §5.4.1]",
            false,
            "",
            {}};
  auto ho = substudy_options<HipStiffnessOptions>(c.o, c.o.model2);
  ho.angles_deg = c.o.hip_angles_deg;
  ho.force = c.o.force;
  const int total = int(2 * ho.angles_deg.size() * ho.hip_percent.size());
  const HipStiffnessResult r = compute_hip_stiffness(ho, c.sub_progress("hip stiffness", total));
  std::ostringstream s;
  for (const auto& hs : r.sensitivity) {
    s << hs.device << ": max |post C2-C7(30%) - (100%)| " << f2(hs.sensitivity * kMmPerM, 3) << " mm at "
      << int(hs.at_angle_deg) << " deg (mean over angles " << f2(hs.mean_abs_change * kMmPerM, 3)
      << " mm, trunk lean change up to " << f2(rad2deg(hs.max_trunk_lean_change), 1) << " deg); ";
    f.detail[hs.device] = {{"sensitivity_mm", hs.sensitivity * kMmPerM},
                           {"mean_abs_change_mm", hs.mean_abs_change * kMmPerM},
                           {"at_angle_deg", hs.at_angle_deg}};
  }
  f.pass = r.check7_pass;
  f.numbers = s.str();
  return f;
}

// ---- 8. +-30 % stiffness groups: the stiffness-sensitivity study's computation
Finding check_axial_group_most_influential(const CheckContext& c) {
  Finding f{8,
            "Model 2: of the +-30% stiffness groups (rotational, tension/compression, shear, all), "
            "tension/compression changes posterior C2-C7 the most, in both devices [seed §5.4.2]",
            false,
            "",
            {}};
  auto so = substudy_options<StiffnessSensitivityOptions>(c.o, c.o.model2);
  so.angles_deg = c.o.sensitivity_angles_deg;
  so.force = c.o.force;
  const int total = int(2 * so.angles_deg.size() * (1 + so.groups.size() * so.factors.size()));
  const StiffnessSensitivityResult r =
      compute_stiffness_sensitivity(so, c.sub_progress("stiffness groups", total));
  std::ostringstream s;
  for (const char* d : kDevices) {
    s << d << ": largest |change| of posterior C2-C7";
    for (const auto& e : r.effects)
      if (e.device == d) {
        s << " " << e.group << " " << f2(e.effect * kMmPerM, 3);
        f.detail[d][e.group] = e.effect * kMmPerM;
      }
    s << " mm; ";
  }
  f.pass = r.check8_pass;
  s << "(without the combined group: "
    << (r.check8_single_pass ? "axial largest in both" : "axial not largest in both") << ")";
  f.numbers = s.str();
  return f;
}

// ---- 9. RMSE against Tables 7/8
Finding check_model2_rmse(const CheckContext& c) {
  const FindingsOptions& o = c.o;
  Finding f{
      9,
      "Model 2 against Tables 7/8: per-segment RMSE of the 40 inclined and 40 sitting values; the inclined "
      "RMSE should be below 0.3 mm",
      false,
      "",
      {}};
  const RmseTable& t = c.grid.rmse.at(o.model2);
  const double inc = t.by_group.count("inclined") ? t.by_group.at("inclined") * kMmPerM : NAN;
  const double sit = t.by_group.count("sitting") ? t.by_group.at("sitting") * kMmPerM : NAN;
  int n_inc = 0;
  for (const auto& p : c.grid.points) n_inc += p.device == "inclined";
  f.pass = inc < 0.3;
  f.numbers = "inclined RMSE " + f2(inc, 3).substr(1) + " mm (" + std::to_string(n_inc) +
              " values), sitting " + f2(sit, 3).substr(1) + " mm; " + o.model1_ch45 + ": inclined " +
              f2(c.grid.rmse.at(o.model1_ch45).by_group.at("inclined") * kMmPerM, 3).substr(1) +
              ", sitting " + f2(c.grid.rmse.at(o.model1_ch45).by_group.at("sitting") * kMmPerM, 3).substr(1) +
              " mm";
  f.detail = {{"inclined_mm", inc}, {"sitting_mm", sit}};
  return f;
}

/// The checks of docs/model-spec.md §9, in order.
using CheckFn = Finding (*)(const CheckContext&);
const CheckFn kChecks[] = {
    check_ch3_inclined_above_sitting,    check_model1_posterior_falls,        check_model2_posterior_rises,
    check_model2_inclined_above_sitting, check_model2_lower_rises_upper_flat, check_movement_smaller_inclined,
    check_sitting_more_hip_sensitive,    check_axial_group_most_influential,  check_model2_rmse};

/// The main grid of checks 2–6 and 9: both models, both devices, every angle.
ExperimentResults run_main_grid(const FindingsOptions& o,
                                const std::function<void(double, const std::string&)>& progress) {
  ExperimentStudyOptions eo;
  eo.models = {o.model1_ch45, o.model2};
  eo.engine = o.engine;
  eo.angles_deg = o.angles_deg;
  eo.force = o.force;
  eo.data = o.data;
  eo.jobs = o.jobs;
  eo.use_override = o.use_override;
  eo.protocol_override = o.protocol_override;
  return run_experiment_trials(eo, progress);
}

void write_findings_report(const FindingsOptions& o, const FindingsResult& out) {
  std::ostringstream md;
  md << "# Findings: the checks the models must show (docs/model-spec.md §9)\n\n"
     << "Engine `" << o.engine << "`; Model 1 `" << o.model1 << "` (check 1) and `" << o.model1_ch45
     << "` (checks 2, 6); Model 2 `" << o.model2 << "`; " << o.force << " N; protocols "
     << (o.use_override ? "shortened (" + o.protocol_override.name + ", test size)"
                        : std::string("ch3 (check 1), ch45 (the rest)"))
     << ". Result: **" << (out.all_pass() ? "all checks pass" : "some checks fail") << "**.\n\n"
     << "| # | check | result | numbers |\n|---|---|---|---|\n";
  for (const auto& f : out.findings)
    md << "| " << f.number << " | " << f.title << " | " << (f.pass ? "**pass**" : "**FAIL**") << " | "
       << f.numbers << " |\n";
  md << "\nCheck 1 grid: angles";
  for (double a : o.ch3_angles_deg) md << " " << a;
  md << " deg, forces";
  for (double F : o.ch3_forces) md << " " << F;
  md << " N. Check 7 angles:";
  for (double a : o.hip_angles_deg) md << " " << a;
  md << " deg. Check 8 angles:";
  for (double a : o.sensitivity_angles_deg) md << " " << a;
  md << " deg. \"Increases with angle\" = positive least-squares slope and the last angle above the "
        "first.\n\n"
     << "## How this was made\n\n```\n"
     << (o.command_line.empty() ? "(library call)" : o.command_line) << "\n```\n\n"
     << provenance_markdown() << "\n\nAll numbers: `findings.json`.\n";
  auto j = findings_json(out);
  j["provenance"] = provenance_json();
  write_file_atomic(o.out + "/findings.json", j.dump(2) + "\n");
  write_file_atomic(o.out + "/report.md", md.str());
}

}  // namespace

FindingsResult run_findings_study(const FindingsOptions& o,
                                  const std::function<void(double, const std::string&)>& progress) {
  const auto& A = o.angles_deg;
  // Progress over the four batches, weighted by their number of trials.
  const double n_all =
      double(2 * A.size() * 2 + o.ch3_angles_deg.size() * o.ch3_forces.size() * 2 +
             2 * 3 * o.hip_angles_deg.size() + 2 * (1 + 8) * o.sensitivity_angles_deg.size());
  double done_before = 0;
  auto stage = [&](const std::string& what) -> std::function<void(int, int)> {
    return [&, what](int done, int total) {
      if (progress)
        progress((done_before + done) / n_all,
                 what + " " + std::to_string(done) + "/" + std::to_string(total));
      if (done == total) done_before += total;
    };
  };
  auto st = stage("grid");
  const int grid_total = int(2 * 2 * A.size());
  const ExperimentResults grid = run_main_grid(
      o, [&](double f, const std::string&) { st(int(std::lround(f * grid_total)), grid_total); });
  const CheckContext ctx{o, grid, stage};
  FindingsResult out;
  for (CheckFn check : kChecks) out.findings.push_back(check(ctx));
  write_findings_report(o, out);
  out.report_path = o.out + "/report.md";
  return out;
}

}  // namespace traction::report
