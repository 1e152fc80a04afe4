#include "studies/held_out.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "report/atomic_file.hpp"
#include "report/holdout_json.hpp"
#include "report/provenance.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/noise.hpp"
#include "traction/parse/measured_data.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::report {

namespace {

std::vector<std::string> split_names(const std::string& text, const std::string& whole) {
  std::vector<std::string> names;
  std::string cur;
  for (char ch : text + ",") {
    if (ch != ',') {
      cur += ch;
      continue;
    }
    if (cur.empty())
      throw std::invalid_argument("held-out entry '" + whole +
                                  "': an empty parameter name (expected MODEL or MODEL:NAME,NAME,...)");
    names.push_back(cur);
    cur.clear();
  }
  return names;
}

/// Within 0.1% of the range from a bound (as the discovery's named values).
bool near_bound(double v, const FreeParameter& p) {
  const double tol = 1e-3 * (p.upper - p.lower);
  return v <= p.lower + tol || v >= p.upper - tol;
}

std::string mm3(double m) { return fixed(m * kMmPerM, 3); }

std::string fitted_text(const HeldOutRow& row) {
  if (row.parameters.empty()) return "(none)";
  std::string s;
  for (std::size_t i = 0; i < row.parameters.size(); ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%.4g", row.summary.values[i]);
    s += (i ? ", " : "") + row.parameters[i].name + " " + b + (row.on_bound[i] ? " (on its bound)" : "");
  }
  return s;
}

std::vector<std::string> fold_names(const HeldOutResult& r) {
  std::vector<std::string> names;
  for (const auto& row : r.rows)
    for (const auto& f : row.summary.folds)
      if (std::find(names.begin(), names.end(), f.name) == names.end()) names.push_back(f.name);
  return names;
}

std::string intro_md(const HeldOutResult& r) {
  std::ostringstream md;
  md << "# Held out: Model 1 → Model 2 → Model 3 against Tables 7/8\n\n"
     << "Each row is one model, as shipped or with the named parameters refitted (inside their default "
        "bounds, docs/discovery.md). Engine `"
     << r.engine << "`, protocol `" << r.protocol << "`, data `" << r.data << "` (" << r.n_values
     << " per-segment values); sigmas: " << r.sigma_rule
     << ". A scale is relative to the row's model file (1 = as shipped).\n\n"
     << "- **in sample**: the fit on every value;\n"
     << "- **leave one angle out**: for each angle, the parameters refitted on the other three predict it "
        "(pooled over the four angles, every value held out once);\n"
     << "- **cross-device**: the parameters fitted on one chair predict the other (pooled);\n"
     << "- a row with nothing fitted predicts the same held out as in sample.\n\n"
     << "The issue's guard against over-fitting: the leave-one-angle-out RMSE within 0.1 mm of the fit's. "
        "RMSEs are unweighted, per segment value, mm; χ² is against the sigmas.\n\n"
     << "**The noise's own RMSE**: a model exact in expectation would still miss these means by the RMS of "
        "their sigmas, "
     << mm3(r.rms_sigma) << " mm";
  for (const auto& [dev, v] : r.rms_sigma_by_device) md << " (" << dev << " " << mm3(v) << ")";
  md << ", with χ²/dof ≈ 1; an RMSE below that is fitting the subjects' noise.\n\n";
  return md.str();
}

std::string main_table_md(const HeldOutResult& r) {
  std::ostringstream md;
  md << "## The models side by side\n\n| # | model | fitted (all data) | χ² (χ²/dof) | in sample | leave one "
        "angle out | cross-device | within 0.1 mm |\n|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const auto& row = r.rows[i];
    const auto& h = row.summary;
    char chi[64];
    std::snprintf(chi, sizeof chi, "%.1f (%.2f)", h.chi2_in_sample, row.chi2_per_dof);
    const bool within = h.rmse_angle >= 0 && h.rmse_angle - h.rmse_in_sample <= 1e-4;
    md << "| " << i + 1 << " | `" << row.entry.model << "`"
       << (row.entry.note.empty() ? "" : ": " + row.entry.note) << " | " << fitted_text(row) << " | " << chi
       << " | " << mm3(h.rmse_in_sample) << " | " << (h.rmse_angle >= 0 ? mm3(h.rmse_angle) : "–") << " | "
       << (h.rmse_device >= 0 ? mm3(h.rmse_device) : "–") << " | "
       << (h.rmse_angle < 0 ? "–"
           : within         ? "yes"
                            : "**no**")
       << " |\n";
  }
  const auto names = fold_names(r);
  md << "\n## Held-out RMSE per fold (mm)\n\nEach fold: the values it holds out, predicted by the parameters "
        "fitted without them (the all-data fit on the same values in brackets).\n\n| # |";
  for (const auto& n : names) md << " " << n << " |";
  md << "\n|---|";
  for (std::size_t k = 0; k < names.size(); ++k) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    md << "| " << i + 1 << " |";
    for (const auto& n : names) {
      const HoldoutFoldResult* f = nullptr;
      for (const auto& g : r.rows[i].summary.folds)
        if (g.name == n) f = &g;
      md << " " << (f ? mm3(f->rmse_test) + " (" + mm3(f->rmse_test_in_sample) + ")" : "–") << " |";
    }
    md << "\n";
  }
  return md.str();
}

std::string findings_md(const HeldOutResult& r) {
  std::ostringstream md;
  md << "\n## What the table says\n\n";
  const HeldOutRow* best = nullptr;
  for (const auto& row : r.rows)
    if (row.summary.rmse_device >= 0 && (!best || row.summary.rmse_device < best->summary.rmse_device))
      best = &row;
  if (best)
    md << "- The best transfer between the chairs: `" << held_out_entry_text(best->entry)
       << "`, cross-device " << mm3(best->summary.rmse_device) << " mm (in sample "
       << mm3(best->summary.rmse_in_sample) << ").\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const auto& h = r.rows[i].summary;
    if (h.rmse_angle >= 0 && h.rmse_angle - h.rmse_in_sample > 1e-4)
      md << "- Row " << i + 1 << ": leave one angle out " << mm3(h.rmse_angle) << " mm, "
         << mm3(h.rmse_angle - h.rmse_in_sample) << " mm above its fit (the guard allows 0.1).\n";
    for (std::size_t k = 0; k < r.rows[i].parameters.size(); ++k)
      if (r.rows[i].on_bound[k])
        md << "- Row " << i + 1 << ": " << r.rows[i].parameters[k].name << " is fitted to its bound ["
           << plain(r.rows[i].parameters[k].lower) << ", " << plain(r.rows[i].parameters[k].upper)
           << "]: the fit is cut there, so the value is a limit, not an estimate.\n";
  }
  return md.str();
}

std::string results_csv(const HeldOutResult& r) {
  std::ostringstream csv;
  csv << "row,model,free,scheme,held_out,rmse_test_mm,rmse_test_in_sample_mm,rmse_train_mm,chi2_test\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const auto& row = r.rows[i];
    std::string free;
    for (const auto& n : row.entry.free) free += (free.empty() ? "" : ";") + n;
    csv << i + 1 << "," << row.entry.model << "," << free << ",all,none,"
        << row.summary.rmse_in_sample * kMmPerM << "," << row.summary.rmse_in_sample * kMmPerM << ","
        << row.summary.rmse_in_sample * kMmPerM << "," << row.summary.chi2_in_sample << "\n";
    for (const auto& f : row.summary.folds)
      csv << i + 1 << "," << row.entry.model << "," << free << "," << f.scheme << "," << f.name << ","
          << f.rmse_test * kMmPerM << "," << f.rmse_test_in_sample * kMmPerM << "," << f.rmse_train * kMmPerM
          << "," << f.chi2_test << "\n";
  }
  return csv.str();
}

nlohmann::ordered_json results_json(const HeldOutResult& r) {
  nlohmann::ordered_json js;
  js["study"] = "held-out";
  js["provenance"] = provenance_json();
  js["engine"] = r.engine;
  js["protocol"] = r.protocol;
  js["data"] = r.data;
  js["sigma_rule"] = r.sigma_rule;
  js["n_values"] = r.n_values;
  js["rms_sigma_mm"] = r.rms_sigma * kMmPerM;
  for (const auto& [dev, v] : r.rms_sigma_by_device) js["rms_sigma_mm_by_device"][dev] = v * kMmPerM;
  auto rows = nlohmann::ordered_json::array();
  for (const auto& row : r.rows) {
    nlohmann::ordered_json j = holdout_summary_json(row.summary);
    j["model"] = row.entry.model;
    j["note"] = row.entry.note;
    auto ps = nlohmann::ordered_json::array();  // with the bounds, in place of the shared name -> value
    for (std::size_t k = 0; k < row.parameters.size(); ++k)
      ps.push_back({{"name", row.parameters[k].name},
                    {"value", row.summary.values[k]},
                    {"lower", row.parameters[k].lower},
                    {"upper", row.parameters[k].upper},
                    {"on_bound", bool(row.on_bound[k])}});
    j["fitted"] = ps;
    j["chi2_per_dof"] = row.chi2_per_dof;
    j["wall_time_s"] = row.wall_time_s;
    rows.push_back(j);
  }
  js["rows"] = rows;
  js["total_wall_time_s"] = r.total_wall_time_s;
  return js;
}

std::string rmse_figure(const HeldOutResult& r) {
  BarChart b;
  b.title = "In sample and held out, per model (row numbers of the table)";
  b.ylabel = "RMSE per segment value (mm)";
  b.xlabel = "row";
  BarSeries in{"in sample", {}, palette(0), {}}, angle{"leave one angle out", {}, palette(1), {}},
      device{"cross-device", {}, palette(2), {}};
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const auto& h = r.rows[i].summary;
    b.categories.push_back(std::to_string(i + 1));
    in.values.push_back(h.rmse_in_sample * kMmPerM);
    angle.values.push_back(h.rmse_angle >= 0 ? h.rmse_angle * kMmPerM : NAN);
    device.values.push_back(h.rmse_device >= 0 ? h.rmse_device * kMmPerM : NAN);
  }
  b.series = {in, angle, device};
  return b.svg();
}

}  // namespace

HeldOutEntry parse_held_out_entry(const std::string& text) {
  HeldOutEntry e;
  const auto colon = text.find(':');
  e.model = text.substr(0, colon);
  if (e.model.empty())
    throw std::invalid_argument("held-out entry '" + text +
                                "': no model (expected MODEL or MODEL:NAME,NAME,...)");
  if (colon != std::string::npos) e.free = split_names(text.substr(colon + 1), text);
  return e;
}

std::string held_out_entry_text(const HeldOutEntry& e) {
  std::string s = e.model;
  for (std::size_t i = 0; i < e.free.size(); ++i) s += (i ? "," : ":") + e.free[i];
  return s;
}

std::vector<HeldOutEntry> default_held_out_entries() {
  return {
      {"model1-ch5", {}, "Model 1, the seed's Chapter 5 values"},
      {"model1-ch5", {"rotational_scale", "scale:axial"}, "Model 1, rotation and axial stiffness refitted"},
      {"model2", {}, "Model 2, the seed's in-vivo values"},
      {"model2", {"rotational_scale", "ligament_scale"}, "Model 2, the calibration of `model2-calibrated`"},
      {"model2", {"rotational_scale", "scale:axial"}, "Model 2, rotation and axial stiffness refitted"},
      {"model3-elements",
       {"rotational_scale", "ligament_scale", "tone.head_tone.k", "muscle.follower.gain",
        "halter.chin_fraction"},
       "Model 3, the calibration of `model3`"},
      {"model3-discovered", {}, "Model 3 as `discover` wrote it"},
      {"model3-discovered",
       {"rotational_scale", "muscle.follower.gain"},
       "Model 3 discovered, its rotation and co-contraction refitted (occiput on its bound and lordosis "
       "held)"},
  };
}

HeldOutResult compute_held_out(const HeldOutOptions& o, const StudyProgress& progress) {
  if (o.entries.empty()) throw std::invalid_argument("held-out: give at least one model");
  const auto t0 = std::chrono::steady_clock::now();
  HeldOutResult res;
  res.engine = o.engine;
  res.protocol = o.protocol;
  res.data = resolve_data_path(o.data);
  auto points = fit_points(read_measured_csv(res.data));
  NoiseRule rule;
  rule.floor_mm = o.noise_floor_mm;
  rule.pool_angles = o.noise_pooled;
  const auto dir = std::filesystem::path(res.data).parent_path().string();
  res.sigma_rule = apply_spread_sigmas(points, read_spread(dir.empty() ? "." : dir), rule);
  res.n_values = points.size();
  res.rms_sigma = rms_sigma(points);
  for (const char* dev : kDevices)
    if (const double v = rms_sigma(points, dev); v > 0) res.rms_sigma_by_device[dev] = v;
  DiscoveryOptions d;
  d.point_sigmas = true;
  d.sigma_rule = res.sigma_rule;
  d.holdout = {"angle", "device"};
  d.predict.engine = o.engine;
  d.predict.protocol = discovery_protocol(o.protocol);
  d.predict.jobs = o.jobs;
  d.predictor = o.predictor;
  for (std::size_t i = 0; i < o.entries.size(); ++i) {
    const auto& e = o.entries[i];
    const std::string label = held_out_entry_text(e);
    if (progress) progress(double(i) / o.entries.size(), label);
    const auto r0 = std::chrono::steady_clock::now();
    HeldOutRow row;
    row.entry = e;
    try {
      const ModelSpec base = load_model_spec(e.model);
      for (const auto& n : e.free) row.parameters.push_back(free_parameter(base, n));
      d.free = e.free;
      row.summary = validate_holdout(base, points, d);
    } catch (const std::exception& ex) {
      throw std::runtime_error("held-out row " + std::to_string(i + 1) + " (" + label + "): " + ex.what());
    }
    for (std::size_t k = 0; k < row.parameters.size(); ++k)
      row.on_bound.push_back(near_bound(row.summary.values[k], row.parameters[k]));
    const double dof = double(points.size()) - double(e.free.size());
    row.chi2_per_dof = dof > 0 ? row.summary.chi2_in_sample / dof : NAN;
    row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    res.rows.push_back(std::move(row));
  }
  if (progress) progress(1.0, "done");
  res.total_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::string write_held_out_report(const HeldOutOptions& o, const HeldOutResult& r) {
  write_file_atomic(o.out + "/results.csv", results_csv(r));
  write_file_atomic(o.out + "/results.json", results_json(r).dump(2) + "\n");
  FigureSet figs{o.out, {}};
  figs.add(
      "heldout_rmse.svg", rmse_figure(r),
      "Figure 1. Per-segment RMSE against Tables 7/8 of each row of the table: in sample, leave one angle "
      "out and cross-device. A model that only fits its own data has held-out bars well above its "
      "in-sample one.");
  std::string md = intro_md(r) + main_table_md(r) + findings_md(r) + "\n## Figure\n\n" + figs.markdown();
  int simulations = 0;
  for (const auto& row : r.rows) simulations += row.summary.evaluations;
  char b[200];
  std::snprintf(b, sizeof b, "; %zu rows, %d simulations. Wall time: %.1f s in all.\n", r.rows.size(),
                simulations, r.total_wall_time_s);
  md += "\n## How this was made\n\n```\n" +
        (o.command_line.empty() ? std::string("(library call)") : o.command_line) + "\n```\n\n" +
        provenance_markdown() + "\n\nAll numbers are in `results.csv` and `results.json`" + b;
  write_file_atomic(o.out + "/report.md", md);
  return o.out + "/report.md";
}

std::string run_held_out_study(const HeldOutOptions& o, const StudyProgress& progress) {
  return write_held_out_report(o, compute_held_out(o, progress));
}

}  // namespace traction::report
