#include "studies/positions.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"
#include "report/trial_output.hpp"
#include "studies/study_batch.hpp"
#include "traction/parse/measured_data.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/batch.hpp"

namespace traction::report {

namespace {

struct Cell {
  std::string device;
  double angle;
  TrialResult r;
};

}  // namespace

std::string run_positions_study(const PositionsStudyOptions& o,
                                const std::function<void(double, const std::string&)>& progress) {
  const ModelPtr model = load_model(o.model);
  const MeasuredData data = read_measured_csv(resolve_data_path(o.data));
  std::vector<TrialSpec> trials;
  std::vector<std::pair<std::string, double>> where;
  for (const char* dev : kDevices) {
    const DeviceSpec device = load_device(dev);
    for (double a : o.angles_deg) {
      TrialSpec t;
      t.model = model;
      t.device = device;
      t.angle = deg2rad(a);
      t.force = o.force;
      t.protocol = protocol_by_name(o.protocol);
      t.engine = o.engine;
      trials.push_back(t);
      where.emplace_back(dev, a);
    }
  }
  auto results = run_study_trials(trials, o.jobs, progress);
  std::vector<Cell> cells;
  for (std::size_t i = 0; i < results.size(); ++i) {
    write_trial_outputs(o.out + "/trials/" + where[i].first + "_" + std::to_string(int(where[i].second)),
                        *model, results[i]);
    cells.push_back({where[i].first, where[i].second, std::move(results[i])});
  }
  const auto& names = cells.front().r.changes.names;
  auto measured = [&](const std::string& dev, int side, const std::string& seg, double a) {
    const auto v = data.find(dev, kSides[side], seg, a);
    return v ? *v * kMm : NAN;
  };

  // ---- numbers --------------------------------------------------------------
  std::ostringstream csv;
  csv << "device,angle_deg,side,segment,simulated_mm,measured_mm\n";
  nlohmann::ordered_json js = nlohmann::ordered_json::array();
  for (const auto& c : cells) {
    for (int side = 0; side < 2; ++side) {
      for (std::size_t i = 0; i < names.size(); ++i)
        csv << c.device << "," << c.angle << "," << kSides[side] << "," << names[i] << ","
            << side_of(c.r.changes.segments[i], side) * kMm << ","
            << measured(c.device, side, names[i], c.angle) << "\n";
      csv << c.device << "," << c.angle << "," << kSides[side] << ",C27,"
          << side_of(c.r.changes.c2c7, side) * kMm << "," << measured(c.device, side, "C27", c.angle) << "\n";
    }
    js.push_back(summary_json(c.r));
  }
  write_file_atomic(o.out + "/results.csv", csv.str());
  write_file_atomic(o.out + "/results.json", js.dump(2) + "\n");

  // ---- figures ----------------------------------------------------------------
  std::vector<std::string> figs;
  auto fig = [&](const std::string& file, const std::string& svg) {
    write_file_atomic(o.out + "/" + file, svg);
    figs.push_back(file);
  };
  for (const char* dev : kDevices) {  // time responses, seed Fig. 60
    LinePlot p;
    p.title = std::string("Time response, ") + dev + ", C2-C7, " + o.model + " (" + o.engine + ")";
    p.xlabel = "time since start of traction (s)";
    p.ylabel = "change of disc space, C2-C7 (mm)";
    int k = 0;
    for (const auto& c : cells) {
      if (c.device != dev) continue;
      for (int side = 0; side < 2; ++side) {
        Series s{angle_label(c.angle) + " " + kSides[side], {}, {}, palette(k), side == 0};
        for (const auto& row : c.r.series) {
          SidePair tot;
          for (const auto& x : row.change) tot += x;
          s.x.push_back(row.t);
          s.y.push_back(side_of(tot, side) * kMm);
        }
        p.series.push_back(s);
      }
      ++k;
    }
    fig(std::string("time_response_") + dev + ".svg", p.svg());
  }
  for (const char* dev : kDevices)  // per-segment bars, seed Figs. 25/26, 40
    for (int side = 0; side < 2; ++side) {
      BarChart b;
      b.title =
          std::string("Per segment, ") + dev + ", " + kSides[side] + " (bars: simulated, black: measured)";
      b.ylabel = "change of disc space (mm)";
      b.categories = names;
      int k = 0;
      for (const auto& c : cells) {
        if (c.device != dev) continue;
        BarSeries s{angle_label(c.angle), {}, palette(k++), {}};
        for (std::size_t i = 0; i < names.size(); ++i) {
          s.values.push_back(side_of(c.r.changes.segments[i], side) * kMm);
          s.reference.push_back(measured(dev, side, names[i], c.angle));
        }
        b.series.push_back(s);
      }
      fig(std::string("segments_") + dev + "_" + kSides[side] + ".svg", b.svg());
    }
  struct Measure {
    std::string key, title;
    std::vector<std::string> segs;
    SidePair SeparationSummary::*field;
  };
  const std::vector<Measure> measures = {
      {"c2c7", "C2-C7", {"C27"}, &SeparationSummary::c2c7},
      {"upper_c2c4", "upper spine C2-C4", {"C23", "C34"}, &SeparationSummary::upper},
      {"lower_c4c7", "lower spine C4-C7", {"C45", "C56", "C67"}, &SeparationSummary::lower}};
  for (const auto& ms : measures)  // vs angle with the measured data, seed Figs. 63–66
    for (int side = 0; side < 2; ++side) {
      LinePlot p;
      p.title = ms.title + " " + kSides[side] + " vs traction angle";
      p.xlabel = "traction angle (deg)";
      p.ylabel = "change of disc space (mm)";
      int k = 0;
      for (const char* dev : kDevices) {
        Series sim{std::string(dev) + " simulated", {}, {}, palette(k), false, true};
        Series mea{std::string(dev) + " measured", {}, {}, palette(k), true, true};
        for (const auto& c : cells) {
          if (c.device != dev) continue;
          sim.x.push_back(c.angle);
          sim.y.push_back(side_of(c.r.changes.*ms.field, side) * kMm);
          double m = 0;
          for (const auto& seg : ms.segs) m += measured(dev, side, seg, c.angle);
          if (std::isfinite(m)) {
            mea.x.push_back(c.angle);
            mea.y.push_back(m);
          }
        }
        p.series.push_back(sim);
        if (!mea.x.empty()) p.series.push_back(mea);
        ++k;
      }
      fig(ms.key + "_" + kSides[side] + "_vs_angle.svg", p.svg());
    }
  for (const auto& c : cells)  // spine pictures, seed Figs. 61/62
    if (std::abs(c.angle - 30) < 1e-9)
      fig("spine_" + c.device + "_30.svg",
          spine_picture_svg(*model, c.r,
                            "Spine, " + c.device + " 30°, " + std::to_string(int(o.force)) + " N"));

  // ---- report -------------------------------------------------------------------
  std::ostringstream md;
  md << "# Traction positions: inclined vs sitting\n\n"
     << "Model `" << o.model << "` on engine `" << o.engine << "`, protocol `" << o.protocol << "`, "
     << o.force << " N, traction angles";
  for (double a : o.angles_deg) md << " " << angle_label(a);
  md << ". Measured data: `" << data.file << "` (seed Tables 7/8, mean of 4 inclined and 5 sitting subjects "
     << "pulled at 100–160 N). Changes are during − before traction, mm; + opens the disc space.\n\n";
  // Plain-language summary.
  md << "## Summary\n\n";
  for (int side = 1; side >= 0; --side) {
    int inclined_more = 0, n = 0;
    for (double a : o.angles_deg) {
      double vi = 0, vs = 0;
      for (const auto& c : cells)
        if (std::abs(c.angle - a) < 1e-9)
          (c.device == "inclined" ? vi : vs) = side_of(c.r.changes.c2c7, side);
      inclined_more += vi > vs;
      ++n;
    }
    md << "- " << (side ? "Posterior" : "Anterior")
       << " C2–C7: the inclined position gives the larger change at " << inclined_more << " of " << n
       << " angles.\n";
  }
  for (const char* dev : kDevices) {
    const Cell* best = nullptr;
    for (const auto& c : cells)
      if (c.device == dev && (!best || c.r.changes.c2c7.posterior > best->r.changes.c2c7.posterior))
        best = &c;
    std::size_t top = 0;
    for (std::size_t i = 1; i < names.size(); ++i)
      if (best->r.changes.segments[i].posterior > best->r.changes.segments[top].posterior) top = i;
    md << "- " << dev << ": the posterior C2–C7 opening is largest at " << angle_label(best->angle) << " ("
       << fmt(best->r.changes.c2c7.posterior * kMm) << " mm), most of it at " << names[top] << " ("
       << fmt(best->r.changes.segments[top].posterior * kMm) << " mm); the lower spine C4–C7 opens "
       << fmt(best->r.changes.lower.posterior * kMm) << " mm and the upper C2–C4 "
       << fmt(best->r.changes.upper.posterior * kMm) << " mm posteriorly. Trunk lean "
       << fmt(rad2deg(best->r.movement.trunk_lean), 1) << "°, back "
       << (best->r.movement.left_backrest ? "left" : "stayed on") << " the backrest.\n";
  }
  // RMSE against the measured per-segment values.
  md << "\n## Against the measured data\n\n| device | side | RMSE per segment (mm) | n "
        "|\n|---|---|---|---|\n";
  for (const char* dev : kDevices)
    for (int side = 0; side < 2; ++side) {
      double ss = 0;
      int n = 0;
      for (const auto& c : cells)
        if (c.device == dev)
          for (std::size_t i = 0; i < names.size(); ++i) {
            const double m = measured(dev, side, names[i], c.angle);
            if (!std::isfinite(m)) continue;
            ss += std::pow(side_of(c.r.changes.segments[i], side) * kMm - m, 2);
            ++n;
          }
      md << "| " << dev << " | " << kSides[side] << " | " << (n ? fixed(std::sqrt(ss / n), 3) : "–") << " | "
         << n << " |\n";
    }
  md << "\n## C2–C7, upper and lower spine\n\n| device | angle | C2–C7 ant sim | meas | C2–C7 post sim | "
        "meas | "
        "C2–C4 post | C4–C7 post | trunk lean ° | left backrest | end speed mm/s "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : cells)
    md << "| " << c.device << " | " << angle_label(c.angle) << " | " << fmt(c.r.changes.c2c7.anterior * kMm)
       << " | " << fmt(measured(c.device, 0, "C27", c.angle)) << " | "
       << fmt(c.r.changes.c2c7.posterior * kMm) << " | " << fmt(measured(c.device, 1, "C27", c.angle))
       << " | " << fmt(c.r.changes.upper.posterior * kMm) << " | " << fmt(c.r.changes.lower.posterior * kMm)
       << " | " << fmt(rad2deg(c.r.movement.trunk_lean), 1) << " | "
       << (c.r.movement.left_backrest ? "yes" : "no") << " | " << fixed(c.r.max_body_speed_end * kMm, 3)
       << " |\n";
  md << "\n## Per segment (simulated / measured, mm)\n\n";
  for (const char* dev : kDevices)
    for (int side = 0; side < 2; ++side) {
      md << "**" << dev << ", " << kSides[side] << "**\n\n| angle |";
      for (const auto& n : names) md << " " << n << " |";
      md << "\n|---|";
      for (std::size_t i = 0; i < names.size(); ++i) md << "---|";
      md << "\n";
      for (const auto& c : cells) {
        if (c.device != dev) continue;
        md << "| " << angle_label(c.angle) << " |";
        for (std::size_t i = 0; i < names.size(); ++i)
          md << " " << fmt(side_of(c.r.changes.segments[i], side) * kMm) << " / "
             << fmt(measured(dev, side, names[i], c.angle)) << " |";
        md << "\n";
      }
      md << "\n";
    }
  md << "## Figures\n\n";
  for (const auto& f : figs) md << "![" << f << "](" << f << ")\n\n";
  md << "## How this was made\n\n```\n"
     << (o.command_line.empty() ? "(library call)" : o.command_line)
     << "\n```\n\nEach trial's summary, time series and pictures are under `trials/`; all numbers are in "
        "`results.csv` and `results.json`. Wall time per trial:";
  for (const auto& c : cells) md << " " << fixed(c.r.wall_time_s, 2) << " s";
  md << "; substeps per step: " << cells.front().r.substeps << ".\n";
  write_file_atomic(o.out + "/report.md", md.str());
  return o.out + "/report.md";
}

}  // namespace traction::report
