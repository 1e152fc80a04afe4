#include "studies/experiment.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/provenance.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"
#include "report/trial_output.hpp"
#include "studies/experiment_targets.hpp"
#include "studies/study_batch.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/batch.hpp"

namespace traction::report {

namespace {

/// Unsigned (RMSE and other magnitudes).
std::string fmt_u(double v, int prec = 3) {
  if (!std::isfinite(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}

}  // namespace

const GridCell* ExperimentResults::find(const std::string& model, const std::string& device,
                                        double angle) const {
  for (const auto& c : cells)
    if (c.model == model && c.device == device && std::abs(c.angle_deg - angle) < 1e-9) return &c;
  return nullptr;
}

ExperimentResults run_experiment_trials(const ExperimentStudyOptions& o,
                                        const std::function<void(double, const std::string&)>& progress) {
  ExperimentResults res;
  const MeasuredData data = read_measured_csv(resolve_data_path(o.data));
  for (const auto& p : fit_points(data))
    for (const auto& d : o.devices)
      for (double a : o.angles_deg)
        if (p.device == d && std::abs(p.angle_deg - a) < 1e-9) res.points.push_back(p);
  if (res.points.empty()) {
    std::string devs, angles;
    for (const auto& d : o.devices) devs += (devs.empty() ? "" : ", ") + d;
    for (double a : o.angles_deg) angles += (angles.empty() ? "" : ", ") + std::to_string(a).substr(0, 5);
    throw std::invalid_argument("nothing to compare: '" + data.file +
                                "' has no per-segment row for the devices (" + devs + ") at the angles (" +
                                angles + ") deg");
  }
  const Protocol protocol = o.use_override ? o.protocol_override : protocol_by_name(o.protocol);
  const SweepGrid g = study_grid(o.models, o.devices, o.angles_deg, {o.force}, protocol, o.engine);
  const StudyTrials trials(g);
  for (const GridPoint& p : trials.points)
    res.cells.push_back({g.models[p.model], g.devices[p.device], g.angles_deg[p.angle], {}});
  auto results = run_study_trials(trials.specs, o.jobs, progress);
  for (std::size_t i = 0; i < results.size(); ++i) res.cells[i].r = std::move(results[i]);
  for (const auto& name : o.models) {
    auto& y = res.predicted[name];
    for (const auto& p : res.points) y.push_back(point_value(res.find(name, p.device, p.angle_deg)->r, p));
    res.rmse[name] = rmse(res.points, y);
  }
  return res;
}

namespace {

/// A measured change (mm) from the data file: device, side, segment, angle; NaN if none.
struct Measured {
  const MeasuredData& data;
  double operator()(const std::string& dev, int side, const std::string& seg, double a) const {
    const auto v = data.find(dev, kSides[side], seg, a);
    return v ? *v * kMmPerM : NAN;
  }
};

// ---- numbers ------------------------------------------------------------------

std::string experiment_results_csv(const ExperimentResults& res, const Measured& measured) {
  const auto& names = res.cells.front().r.changes.names;
  std::ostringstream csv;
  csv << "model,device,angle_deg,side,segment,simulated_mm,measured_mm\n";
  for (const auto& c : res.cells)
    for (int side = 0; side < 2; ++side) {
      for (std::size_t i = 0; i < names.size(); ++i)
        csv << c.model << "," << c.device << "," << c.angle_deg << "," << kSides[side] << "," << names[i]
            << "," << side_of(c.r.changes.segments[i], side) * kMmPerM << ","
            << measured(c.device, side, names[i], c.angle_deg) << "\n";
      csv << c.model << "," << c.device << "," << c.angle_deg << "," << kSides[side] << ",C27,"
          << side_of(c.r.changes.c2c7, side) * kMmPerM << "," << measured(c.device, side, "C27", c.angle_deg)
          << "\n";
    }
  return csv.str();
}

/// Points of the data in RMSE group `g` (a device, a side or "device/side").
int points_in_group(const ExperimentResults& res, const std::string& g) {
  int n = 0;
  for (const auto& p : res.points) n += p.device == g || p.side == g || p.device + "/" + p.side == g;
  return n;
}

std::string experiment_rmse_csv(const ExperimentStudyOptions& o, const ExperimentResults& res) {
  std::ostringstream rcsv;
  rcsv << "model,group,rmse_mm,n\n";
  for (const auto& m : o.models) {
    const RmseTable& t = res.rmse.at(m);
    rcsv << m << ",all," << t.overall * kMmPerM << "," << res.points.size() << "\n";
    for (const auto& [g, v] : t.by_group)
      rcsv << m << "," << g << "," << v * kMmPerM << "," << points_in_group(res, g) << "\n";
  }
  return rcsv.str();
}

nlohmann::ordered_json experiment_results_json(const ExperimentStudyOptions& o,
                                               const ExperimentResults& res) {
  nlohmann::ordered_json js;
  js["engine"] = o.engine;
  js["force_N"] = o.force;
  auto& jt = js["trials"] = nlohmann::ordered_json::array();
  for (const auto& c : res.cells) jt.push_back(summary_json(c.r));
  auto& jr = js["rmse_mm"];
  for (const auto& m : o.models) {
    const RmseTable& t = res.rmse.at(m);
    jr[m]["all"] = t.overall * kMmPerM;
    for (const auto& [g, v] : t.by_group) jr[m][g] = v * kMmPerM;
  }
  return js;
}

// ---- figures (seed Figs. 67–69) -----------------------------------------------------

void experiment_line_figures(const ExperimentStudyOptions& o, const ExperimentResults& res,
                             const Measured& measured, FigureSet& figs) {
  struct Measure {
    std::string key, title;
    std::vector<std::string> segs;
    SidePair SeparationSummary::*field;
  };
  const std::vector<Measure> measures = {
      {"c2c7", "C2-C7", {"C27"}, &SeparationSummary::c2c7},
      {"upper_c2c4", "upper spine C2-C4", {"C23", "C34"}, &SeparationSummary::upper},
      {"lower_c4c7", "lower spine C4-C7", {"C45", "C56", "C67"}, &SeparationSummary::lower}};
  for (const auto& dev : o.devices)
    for (const auto& ms : measures)
      for (int side = 0; side < 2; ++side) {
        if (ms.key != "c2c7" && side == 0) continue;  // upper/lower: posterior (seed Fig. 69)
        LinePlot p;
        p.title = ms.title + " " + kSides[side] + ", " + dev + " (" + o.engine + ")";
        p.xlabel = "traction angle (deg)";
        p.ylabel = "change of disc space (mm)";
        int k = 0;
        for (const auto& m : o.models) {
          Series s{m, {}, {}, palette(k++), false, true};
          for (double a : o.angles_deg) {
            const GridCell* c = res.find(m, dev, a);
            s.x.push_back(a);
            s.y.push_back(side_of(c->r.changes.*ms.field, side) * kMmPerM);
          }
          p.series.push_back(s);
        }
        Series mea{"measured (Tables 7/8)", {}, {}, "#000000", true, true};
        for (double a : o.angles_deg) {
          double v = 0;
          for (const auto& seg : ms.segs) v += measured(dev, side, seg, a);
          if (std::isfinite(v)) {
            mea.x.push_back(a);
            mea.y.push_back(v);
          }
        }
        if (!mea.x.empty()) p.series.push_back(mea);
        figs.add(ms.key + "_" + kSides[side] + "_" + dev + ".svg", p.svg());
      }
}

void experiment_rmse_figure(const ExperimentStudyOptions& o, const ExperimentResults& res, FigureSet& figs) {
  BarChart b;
  b.title = "RMSE per segment value against Tables 7/8";
  b.ylabel = "RMSE (mm)";
  for (const auto& dev : o.devices)
    for (const char* side : kSides) b.categories.push_back(dev + " " + side);
  int k = 0;
  for (const auto& m : o.models) {
    BarSeries s{m, {}, palette(k++), {}};
    for (const auto& dev : o.devices)
      for (const char* side : kSides) {
        const auto& g = res.rmse.at(m).by_group;
        const auto it = g.find(dev + "/" + side);
        s.values.push_back(it == g.end() ? NAN : it->second * kMmPerM);
      }
    b.series.push_back(s);
  }
  figs.add("rmse.svg", b.svg());
}

// ---- report text ------------------------------------------------------------------

/// The trials still moving at their end (not ended_at_rest: a body faster
/// than kEndRestSpeed over the last second): their changes are read in
/// motion, not at a rest pose. Empty when every trial ends at rest.
std::string not_at_rest_md(const ExperimentResults& res) {
  std::ostringstream md;
  int n = 0;
  for (const auto& c : res.cells) {
    if (ended_at_rest(c.r)) continue;
    if (n++ == 0)
      md << "\n**Not at rest at the end** (a body moves faster than " << fmt_u(kEndRestSpeed * kMmPerM, 0)
         << " mm/s over the last second; these values are read in motion, docs/validation.md §7):\n\n"
            "| model | device | angle | fastest body | speed mm/s | hip angle change ° |\n"
            "|---|---|---|---|---|---|\n";
    md << "| `" << c.model << "` | " << c.device << " | " << angle_label(c.angle_deg) << " | "
       << c.r.fastest_body_end << " | " << fmt_u(c.r.max_body_speed_end * kMmPerM, 1) << " | "
       << fmt(rad2deg(c.r.movement.trunk_lean), 1) << " |\n";
  }
  return md.str();
}

std::string experiment_rmse_md(const ExperimentStudyOptions& o, const ExperimentResults& res,
                               const MeasuredData& data) {
  std::ostringstream md;
  md << "# Experiment vs Model 1, Model 1 modified and Model 2 (seed Figs. 67–69)\n\n"
     << "Engine `" << o.engine << "`, protocol `"
     << (o.use_override ? o.protocol_override.name + " (shortened)" : o.protocol) << "`, " << o.force
     << " N. Measured: `" << data.file << "` (seed Tables 7/8: means of 4 inclined and 5 sitting "
     << "subjects pulled at 100–160 N). Changes are during − before traction, mm; + opens the disc space. "
        "RMSE is "
     << "over the per-segment values (C23…C67, both sides, every angle; the C2–C7 totals are sums and left "
        "out).\n\n"
     << "## RMSE per segment value (mm)\n\n| model | all |";
  std::vector<std::string> groups;
  for (const auto& dev : o.devices) groups.push_back(dev);
  for (const char* s : kSides) groups.push_back(s);
  for (const auto& dev : o.devices)
    for (const char* s : kSides) groups.push_back(dev + "/" + s);
  for (const auto& g : groups) md << " " << g << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < groups.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& m : o.models) {
    const RmseTable& t = res.rmse.at(m);
    md << "| `" << m << "` | " << fmt_u(t.overall * kMmPerM) << " |";
    for (const auto& g : groups)
      md << " " << (t.by_group.count(g) ? fmt_u(t.by_group.at(g) * kMmPerM) : "–") << " |";
    md << "\n";
  }
  md << not_at_rest_md(res);
  return md.str();
}

std::string experiment_sums_md(const ExperimentStudyOptions& o, const ExperimentResults& res,
                               const Measured& measured) {
  std::ostringstream md;
  md << "\n## C2–C7 and upper/lower spine (simulated; measured in the last rows)\n\n";
  for (const auto& dev : o.devices) {
    md << "**" << dev
       << "**\n\n| model | angle | C2–C7 ant | C2–C7 post | C2–C4 post | C4–C7 post | trunk lean ° | "
       << "left backrest | head moved mm | C2 rot ° |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& m : o.models)
      for (double a : o.angles_deg) {
        const auto& r = res.find(m, dev, a)->r;
        md << "| `" << m << "` | " << angle_label(a) << " | " << fmt(r.changes.c2c7.anterior * kMmPerM)
           << " | " << fmt(r.changes.c2c7.posterior * kMmPerM) << " | "
           << fmt(r.changes.upper.posterior * kMmPerM) << " | " << fmt(r.changes.lower.posterior * kMmPerM)
           << " | " << fmt(rad2deg(r.movement.trunk_lean), 1) << " | "
           << (r.movement.left_backrest ? "yes" : "no") << " | "
           << fmt_u(r.movement.head_displacement * kMmPerM, 1) << " | "
           << fmt(rad2deg(r.movement.c2_rotation), 1) << " |\n";
      }
    for (double a : o.angles_deg)
      md << "| measured | " << angle_label(a) << " | " << fmt(measured(dev, 0, "C27", a)) << " | "
         << fmt(measured(dev, 1, "C27", a)) << " | "
         << fmt(measured(dev, 1, "C23", a) + measured(dev, 1, "C34", a)) << " | "
         << fmt(measured(dev, 1, "C45", a) + measured(dev, 1, "C56", a) + measured(dev, 1, "C67", a))
         << " | | | | |\n";
    md << "\n";
  }
  return md.str();
}

std::string experiment_segments_md(const ExperimentStudyOptions& o, const ExperimentResults& res,
                                   const Measured& measured) {
  const auto& names = res.cells.front().r.changes.names;
  std::ostringstream md;
  md << "## Per segment (simulated / measured, mm)\n\n";
  for (const auto& m : o.models)
    for (const auto& dev : o.devices)
      for (int side = 0; side < 2; ++side) {
        md << "**`" << m << "`, " << dev << ", " << kSides[side] << "**\n\n| angle |";
        for (const auto& n : names) md << " " << n << " |";
        md << "\n|---|";
        for (std::size_t i = 0; i < names.size(); ++i) md << "---|";
        md << "\n";
        for (double a : o.angles_deg) {
          const auto& r = res.find(m, dev, a)->r;
          md << "| " << angle_label(a) << " |";
          for (std::size_t i = 0; i < names.size(); ++i)
            md << " " << fmt(side_of(r.changes.segments[i], side) * kMmPerM) << " / "
               << fmt(measured(dev, side, names[i], a)) << " |";
          md << "\n";
        }
        md << "\n";
      }
  return md.str();
}

}  // namespace

std::string write_experiment_report(const ExperimentStudyOptions& o, const ExperimentResults& res) {
  const MeasuredData data = read_measured_csv(resolve_data_path(o.data));
  const Measured measured{data};
  std::optional<SpreadData> spread;  // the subjects' spread next to the data, if there
  try {
    const auto dir = std::filesystem::path(data.file).parent_path().string();
    spread = read_spread(dir.empty() ? "." : dir);
  } catch (const std::exception&) {
  }
  const ExperimentTargets targets = experiment_targets(o, res, data, spread);
  write_file_atomic(o.out + "/results.csv", experiment_results_csv(res, measured));
  write_file_atomic(o.out + "/rmse.csv", experiment_rmse_csv(o, res));
  auto js = experiment_results_json(o, res);
  if (targets.available) js["targets"] = experiment_targets_json(targets);
  write_file_atomic(o.out + "/results.json", js.dump(2) + "\n");
  FigureSet figs{o.out, {}};
  experiment_line_figures(o, res, measured, figs);
  experiment_rmse_figure(o, res, figs);
  std::ostringstream md;
  md << experiment_rmse_md(o, res, data) << experiment_targets_md(targets)
     << experiment_sums_md(o, res, measured) << experiment_segments_md(o, res, measured) << "## Figures\n\n";
  for (const auto& [f, caption] : figs.files_and_captions) md << "![" << f << "](" << f << ")\n\n";
  md << "## How this was made\n\n```\n"
     << (o.command_line.empty() ? "(library call)" : o.command_line) << "\n```\n\n"
     << provenance_markdown() << "\n\nAll numbers: `results.csv`, `rmse.csv`, `results.json`.\n";
  write_file_atomic(o.out + "/report.md", md.str());
  return o.out + "/report.md";
}

std::string run_experiment_study(const ExperimentStudyOptions& o,
                                 const std::function<void(double, const std::string&)>& progress) {
  return write_experiment_report(o, run_experiment_trials(o, progress));
}

}  // namespace traction::report
