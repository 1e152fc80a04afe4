#include "report/discovery_report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/discovery_sections.hpp"
#include "report/provenance.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"

namespace traction::report {

namespace {

std::string f(double v, int prec = 3) { return fixed(v, prec); }
std::string fs(double v, int prec = 2) { return fmt(v, prec); }

std::string values_text(const std::vector<std::string>& names, const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::string n = names[i];
    if (auto d = n.find('.'); d != std::string::npos) n = n.substr(d + 1);
    s += (i ? ", " : "") + n + " " + f(v[i], 4);
  }
  return s;
}

std::vector<std::pair<std::string, std::string>> device_sides(const std::vector<FitPoint>& pts) {
  std::vector<std::pair<std::string, std::string>> ds;
  for (const auto& p : pts)
    if (std::find(ds.begin(), ds.end(), std::make_pair(p.device, p.side)) == ds.end())
      ds.emplace_back(p.device, p.side);
  return ds;
}

}  // namespace

nlohmann::ordered_json discovery_json(const DiscoveryResult& r, const DiscoveryReportInfo& info) {
  nlohmann::ordered_json j;
  j["base"] = info.base;
  j["data"] = info.data;
  j["engine"] = info.engine;
  j["protocol"] = info.protocol;
  j["noise_mm"] = r.noise_mm;
  j["seed"] = r.seed;
  j["dispersion_estimated"] = r.estimated_dispersion;
  j["n"] = r.n;
  auto named = nlohmann::ordered_json::array();
  for (const auto& e : r.named) {
    if (e.dropped) continue;
    nlohmann::ordered_json x;
    x["effect"] = e.effect;
    nlohmann::ordered_json ps, iv, at;
    for (std::size_t i = 0; i < e.values.size(); ++i) {
      std::string n = e.parameters[i];
      if (auto d = n.find('.'); d != std::string::npos) n = n.substr(d + 1);
      ps[n] = e.values[i];
      iv[n] = {e.intervals[i].lower, e.intervals[i].upper};
      if (i < e.values_at_naming.size()) at[n] = e.values_at_naming[i];
    }
    x["parameters"] = ps;
    x["interval"] = iv;
    x["parameters_at_naming"] = at;  // the intervals lie about these
    x["interval_touches_bound"] = std::any_of(e.intervals.begin(), e.intervals.end(), [](const Interval& i) {
      return i.touches_lower || i.touches_upper;
    });
    x["on_bound"] = e.on_bound;
    x["bootstrap_frequency"] = e.bootstrap_frequency;
    x["round"] = e.round;
    if (!e.holdout_note.empty()) x["holdout"] = e.holdout_note;
    named.push_back(x);
  }
  j["named"] = named;
  j["dropped"] = nlohmann::ordered_json::array();
  for (const auto& e : r.named)
    if (e.dropped) j["dropped"].push_back(e.effect);
  j["ambiguous"] = r.ambiguous;
  j["rmse_before_mm"] = r.rmse_before.overall * kMmPerM;
  j["rmse_after_mm"] = r.rmse_after.overall * kMmPerM;
  nlohmann::ordered_json g;
  for (const auto& [k, v] : r.rmse_before.by_group)
    g[k] = {{"before_mm", v * kMmPerM},
            {"after_mm", r.rmse_after.by_group.count(k) ? r.rmse_after.by_group.at(k) * kMmPerM : NAN}};
  j["rmse_by_group"] = g;
  nlohmann::ordered_json ga;
  for (const auto& [a, v] : r.rmse_angle_before)
    ga[f(a, 0)] = {{"before_mm", v * kMmPerM}, {"after_mm", r.rmse_angle_after.at(a) * kMmPerM}};
  j["rmse_by_angle"] = ga;
  j["chi2_before"] = r.chi2_before;
  j["chi2_after"] = r.chi2_after;
  j["recalibrated"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.recalibrated.size(); ++i)
    j["recalibrated"][r.recalibrated[i]] = r.recalibrated_values[i];
  j["final_base"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.recalibrated.size() && i < r.final_base_values.size(); ++i)
    j["final_base"][r.recalibrated[i]] = r.final_base_values[i];
  j["disagreement"] = r.disagreement_words;
  j["stop_reason"] = r.stop_reason;
  j["moving_at_end"] = r.moving_at_end;
  auto rounds = nlohmann::ordered_json::array();
  for (const auto& rd : r.rounds) {
    nlohmann::ordered_json x;
    x["round"] = rd.index;
    x["included"] = rd.included;
    x["chi2"] = rd.chi2;
    x["dispersion"] = rd.dispersion;
    x["named"] = rd.named;
    x["ambiguous"] = rd.ambiguous;
    x["dropped"] = rd.dropped;
    x["decision"] = rd.decision;
    auto pairs = nlohmann::ordered_json::array();
    for (const auto& p : rd.indistinguishable)
      pairs.push_back({{"a", p.a}, {"b", p.b}, {"cosine", p.cosine}});
    x["indistinguishable"] = pairs;
    auto cs = nlohmann::ordered_json::array();
    for (const auto& c : rd.candidates) {
      nlohmann::ordered_json y;
      y["effect"] = c.effect;
      y["values"] = c.values;
      y["score"] = c.score;
      y["chi2"] = c.chi2;
      y["gain"] = c.gain;
      y["lrt"] = c.lrt;
      y["p"] = c.p;
      y["p_holm"] = c.p_holm;
      y["aicc"] = c.aicc;
      y["bic"] = c.bic;
      y["weight"] = c.weight;
      y["passes"] = c.passes;
      y["refined"] = c.refined;
      y["evaluations"] = c.evaluations;
      y["on_bound"] = c.on_bound;
      cs.push_back(y);
    }
    x["candidates"] = cs;
    add_pairs_json(x, rd);
    rounds.push_back(x);
  }
  j["rounds"] = rounds;
  add_sections_json(j, r);
  j["evaluations"] = r.evaluations;
  j["wall_time_s"] = r.wall_time_s;
  return j;
}

namespace {

/// residuals.csv: one row per data point, the model before, recalibrated and after.
void write_residuals_csv(const DiscoveryResult& r, const std::string& out) {
  const auto& pts = r.points;
  std::ostringstream c;
  c << "device,side,segment,angle_deg,measured_mm,before_mm,recalibrated_mm,after_mm,z_before,z_after\n";
  for (std::size_t i = 0; i < pts.size(); ++i)
    c << pts[i].device << "," << pts[i].side << "," << pts[i].segment << "," << pts[i].angle_deg << ","
      << pts[i].measured * kMmPerM << "," << r.predicted_before[i] * kMmPerM << ","
      << r.predicted_recalibrated[i] * kMmPerM << "," << r.predicted_after[i] * kMmPerM << ","
      << (pts[i].measured - r.predicted_before[i]) / pts[i].sigma << ","
      << (pts[i].measured - r.predicted_after[i]) / pts[i].sigma << "\n";
  write_file_atomic(out + "/residuals.csv", c.str());
}

/// candidates.csv: every candidate of every round.
void write_candidates_csv(const DiscoveryResult& r, const std::string& out) {
  std::ostringstream k;
  k << "round,effect,values,score,chi2,gain,lrt,p,p_holm,aicc,bic,weight,passes,refined,evaluations\n";
  for (const auto& rd : r.rounds)
    for (const auto& cd : rd.candidates) {
      k << rd.index << "," << cd.effect << ",";
      for (std::size_t i = 0; i < cd.values.size(); ++i) k << (i ? ";" : "") << cd.values[i];
      k << "," << cd.score << "," << cd.chi2 << "," << cd.gain << "," << cd.lrt << "," << cd.p << ","
        << cd.p_holm << "," << cd.aicc << "," << cd.bic << "," << cd.weight << "," << cd.passes << ","
        << cd.refined << "," << cd.evaluations << "\n";
    }
  write_file_atomic(out + "/candidates.csv", k.str());
}

/// C2–C7 of one device and side against angle: the data and the model before / after.
std::string write_c2c7_figure(const DiscoveryResult& r, const DiscoveryReportInfo& info,
                              const std::string& dev, const std::string& side, const std::string& out) {
  const auto& pts = r.points;
  LinePlot p;
  p.title = "C2-C7 " + side + ", " + dev + ": data vs model before / after";
  p.xlabel = "traction angle (deg)";
  p.ylabel = "change of disc space, sum C23..C67 (mm)";
  std::map<double, double> m, b, a;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].device == dev && pts[i].side == side) {
      m[pts[i].angle_deg] += pts[i].measured * kMmPerM;
      b[pts[i].angle_deg] += r.predicted_before[i] * kMmPerM;
      a[pts[i].angle_deg] += r.predicted_after[i] * kMmPerM;
    }
  auto series = [](const std::string& l, const std::map<double, double>& v, const std::string& col,
                   bool dash) {
    Series s{l, {}, {}, col, dash, true};
    for (auto& [x, y] : v) s.x.push_back(x), s.y.push_back(y);
    return s;
  };
  p.series.push_back(series("measured", m, "#000000", false));
  p.series.push_back(series("model before (" + info.base + ")", b, palette(3), true));
  p.series.push_back(series("model after", a, palette(0), false));
  const std::string file = "c2c7_" + dev + "_" + side + ".svg";
  write_file_atomic(out + "/" + file, p.svg());
  return file;
}

/// Per segment, all angles pooled: bars before/after with the data as markers.
std::string write_segments_figure(const DiscoveryResult& r, const std::string& dev, const std::string& side,
                                  const std::string& out) {
  const auto& pts = r.points;
  BarChart bc;
  bc.title = side + ", " + dev + ": per segment and angle (bars: model, black: measured)";
  bc.ylabel = "change of disc space (mm)";
  BarSeries sb{"before", {}, palette(3), {}}, sa{"after", {}, palette(0), {}};
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].device == dev && pts[i].side == side) {
      bc.categories.push_back(pts[i].segment + "@" + f(pts[i].angle_deg, 0));
      sb.values.push_back(r.predicted_before[i] * kMmPerM);
      sa.values.push_back(r.predicted_after[i] * kMmPerM);
      sb.reference.push_back(pts[i].measured * kMmPerM);
      sa.reference.push_back(pts[i].measured * kMmPerM);
    }
  bc.series = {sb, sa};
  bc.width = 900;
  const std::string file = "segments_" + dev + "_" + side + ".svg";
  write_file_atomic(out + "/" + file, bc.svg());
  return file;
}

/// The title and what was run: base, data, engine, protocol, noise, seed, cost.
void header_section(std::ostream& md, const DiscoveryResult& r, const DiscoveryReportInfo& info) {
  md << "# Discrepancy discovery: what is `" << info.base << "` missing?\n\n"
     << "Base model `" << info.base << "`, data `" << info.data << "` (" << r.n
     << " per-segment values; C2–C7 totals "
     << "not used, they are sums), engine `" << info.engine << "`, protocol `" << info.protocol << "`. "
     << (!r.sigma_rule.empty() ? "Noise: " + r.sigma_rule
                               : "Noise " + f(r.noise_mm, 2) + " mm per value" +
                                     (info.noise_given ? " (given)"
                                                       : " (default: the seed's Tables 6/14 spread suggests "
                                                         "0.2–1.0 mm per C2–C7 value, less per segment)"))
     << ". Random seed " << r.seed << ". " << r.evaluations << " simulations of the data grid, "
     << f(r.wall_time_s, 0) << " s.\n\n";
  if (!info.command_line.empty()) md << "Command: `" << info.command_line << "`\n\n";
}

/// What was named (values, intervals, bootstrap), dropped and ambiguous; the RMSE and χ².
void result_section(std::ostream& md, const DiscoveryResult& r) {
  md << "## Result\n\n";
  bool any = false;
  for (const auto& e : r.named) {
    if (e.dropped) continue;
    any = true;
    md << "- **" << e.effect << "** (round " << e.round << "): " << values_text(e.parameters, e.values)
       << "; 95% profile-likelihood interval";
    for (const auto& iv : e.intervals)
      md << " [" << f(iv.lower, 4) << ", " << f(iv.upper, 4) << "]"
         << (iv.touches_lower || iv.touches_upper ? " (touches a bound)" : "");
    if (moved_since_naming(e))
      md << " about the value at naming, " << values_text(e.parameters, e.values_at_naming)
         << " (later fits moved it)";
    md << "; chosen in " << f(100 * e.bootstrap_frequency, 0) << "% of bootstrap resamples"
       << (e.bootstrap_frequency < 0.6 ? " (below 60%: tentative)" : "")
       << (e.holdout_note.empty() ? "" : "; held out: " + e.holdout_note) << ".\n";
  }
  for (const auto& e : r.named)
    if (e.dropped)
      md << "- " << e.effect << " was named in round " << e.round
         << " and later dropped by the backward check.\n";
  if (!any) md << "- Nothing named.\n";
  if (!r.ambiguous.empty()) {
    md << "- Ambiguity set (cannot be told apart by these data):";
    for (const auto& a : r.ambiguous) md << " " << a;
    md << ".\n";
  }
  md << "- Stopped: " << r.stop_reason << ".\n";
  if (!r.moving_at_end.empty()) {
    md << "- **The final model does not come to rest** in";
    for (std::size_t i = 0; i < r.moving_at_end.size(); ++i) md << (i ? ", " : " ") << r.moving_at_end[i];
    md << ": those values are read in motion (the fit used them as they are).\n";
  }
  md << "- RMSE per segment value: **" << f(r.rmse_before.overall * kMmPerM) << " mm before, "
     << f(r.rmse_after.overall * kMmPerM) << " mm after**; χ² " << f(r.chi2_before, 1) << " → "
     << f(r.chi2_after, 1) << ".\n\n";
  if (!r.recalibrated.empty()) {
    md << "Step 1 recalibrated the base's free parameters:";
    for (std::size_t i = 0; i < r.recalibrated.size(); ++i)
      md << " " << r.recalibrated[i] << " = " << f(r.recalibrated_values[i], 4)
         << (i < r.final_base_values.size() ? " (final model: " + f(r.final_base_values[i], 4) + ")" : "");
    md << ".\n\n";
  }
}

/// One table row per device and side: mean residual, slopes, worst segments, χ².
void disagreement_rows(std::ostream& md, const std::vector<DisagreementRow>& rs) {
  for (const auto& x : rs) {
    md << "| " << x.device << " | " << x.side << " | " << fs(x.mean_residual_mm) << " | "
       << fs(x.slope_model, 4) << " | " << fs(x.slope_data, 4) << " | ";
    for (std::size_t i = 0; i < x.worst_segments.size(); ++i) md << (i ? ", " : "") << x.worst_segments[i];
    md << " | " << f(x.chi2, 1) << " | " << x.n << " |\n";
  }
}

/// Where the model disagrees with the data, in words and per device and side, before and after.
void disagreement_section(std::ostream& md, const DiscoveryResult& r) {
  md << "## Where the model disagrees (before)\n\n";
  for (const auto& w : r.disagreement_words) md << "- " << w << "\n";
  md << "\n| device | side | mean data − model (mm) | model slope (mm/deg) | data slope (mm/deg) | worst | "
        "χ² | n |\n"
        "|---|---|---|---|---|---|---|---|\n";
  disagreement_rows(md, r.disagreement_before);
  md << "\nAfter:\n\n| device | side | mean data − model (mm) | model slope (mm/deg) | data slope (mm/deg) | "
        "worst | χ² | n |\n"
        "|---|---|---|---|---|---|---|---|\n";
  disagreement_rows(md, r.disagreement_after);
}

/// RMSE before / after: overall, per group and per angle.
void rmse_section(std::ostream& md, const DiscoveryResult& r) {
  md << "\n## RMSE before / after (mm)\n\n| group | before | after |\n|---|---|---|\n| all | "
     << f(r.rmse_before.overall * kMmPerM) << " | " << f(r.rmse_after.overall * kMmPerM) << " |\n";
  for (const auto& [k, v] : r.rmse_before.by_group)
    md << "| " << k << " | " << f(v * kMmPerM) << " | "
       << f(r.rmse_after.by_group.count(k) ? r.rmse_after.by_group.at(k) * kMmPerM : NAN) << " |\n";
  for (const auto& [a, v] : r.rmse_angle_before)
    md << "| " << f(a, 0) << "° | " << f(v * kMmPerM) << " | " << f(r.rmse_angle_after.at(a) * kMmPerM)
       << " |\n";
  md << "\n";
}

/// One round: the model under test, its decision, the ranked candidates and the indistinguishable pairs.
void round_section(std::ostream& md, const Round& rd) {
  md << "\n## Round " << rd.index << "\n\nModel under test: base";
  for (const auto& e : rd.included) md << " + " << e;
  md << " (χ² " << f(rd.chi2, 1) << ", " << rd.parameters
     << " free parameters, dispersion φ = " << f(rd.dispersion, 2) << "). Decision: " << rd.decision
     << ".\n\n";
  if (!rd.dropped.empty()) {
    md << "Backward check dropped:";
    for (const auto& d : rd.dropped) md << " " << d;
    md << ".\n\n";
  }
  md << "| rank | effect | fitted | score | Δχ² | LRT/φ | p | p (Holm) | AICc | BIC | weight | passes | "
        "fit |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int k = 1;
  for (const auto& c : rd.candidates)
    md << "| " << k++ << " | " << c.effect << " | " << values_text(c.parameters, c.values)
       << (c.on_bound ? " (bound)" : "") << " | " << f(c.score, 1) << " | " << f(c.gain, 1) << " | "
       << f(c.lrt, 1) << " | " << pval(c.p) << " | " << pval(c.p_holm) << " | " << f(c.aicc, 1) << " | "
       << f(c.bic, 1) << " | " << f(c.weight, 3) << " | " << (c.passes ? "yes" : "no") << " | "
       << (c.refined ? std::to_string(c.evaluations) + " evals" : "linearised") << " |\n";
  if (!rd.indistinguishable.empty()) {
    md << "\nSignature pairs these data cannot tell apart (|cosine| > 0.95 after projecting off the free "
          "parameters):";
    for (const auto& p : rd.indistinguishable)
      md << " " << p.a << "/" << p.b << " (" << f(p.cosine, 3) << ")";
    md << ".\n";
  }
  pairs_section(md, rd);
}

/// The figures, the other files and the method in one paragraph.
void figures_and_method_section(std::ostream& md, const DiscoveryResult& r,
                                const std::vector<std::string>& figs) {
  md << "\n## Figures\n\n";
  for (const auto& fg : figs) md << "![" << fg << "](" << fg << ")\n\n";
  md << "Files: `summary.json`, `candidates.csv`, `residuals.csv`.\n\n"
     << "Method (docs/discovery.md): score statistics from one-sided finite-difference signatures (steps "
        "adapted "
        "to the noise) projected off the free parameters; linearised fits, the top candidates refitted with "
        "real "
        "simulations (one parameter: a root-find of the effect's amplitude; several: Gauss–Newton with "
        "Broyden "
        "secant steps), the others linearised; naming by the boundary-corrected LRT "
        "(½χ²₀+½χ²₁) with Holm's correction and ΔAICc ≥ 2, "
     << (r.estimated_dispersion ? "on a quasi-likelihood scale φ = max(1, χ²/df) of the best fit"
                                : "with the sigmas taken as known (φ = 1, `--known-noise`; the held-out rule "
                                  "guards against over-fitting)")
     << "; linearised parametric bootstrap; profile-likelihood intervals from real simulations.\n";
}

}  // namespace

std::string write_discovery_report(const DiscoveryResult& r, const DiscoveryReportInfo& info,
                                   const std::string& out) {
  write_residuals_csv(r, out);
  write_candidates_csv(r, out);
  auto js = discovery_json(r, info);
  js["provenance"] =
      provenance_json(Model::compile(r.final_spec).get());  // the fingerprint of the final model
  write_file_atomic(out + "/summary.json", js.dump(2) + "\n");

  std::vector<std::string> figs;
  for (const auto& [dev, side] : device_sides(r.points)) {
    figs.push_back(write_c2c7_figure(r, info, dev, side, out));
    figs.push_back(write_segments_figure(r, dev, side, out));
  }

  std::ostringstream md;
  header_section(md, r, info);
  result_section(md, r);
  bounds_section(md, r);
  disagreement_section(md, r);
  rmse_section(md, r);
  noise_section(md, r);
  holdout_section(md, r);
  gap_section(md, r);
  for (const auto& rd : r.rounds) round_section(md, rd);
  figures_and_method_section(md, r, figs);
  const std::string path = out + "/report.md";
  write_file_atomic(path, md.str());
  return path;
}

}  // namespace traction::report
