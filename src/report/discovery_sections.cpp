#include "report/discovery_sections.hpp"

#include "report/holdout_json.hpp"

#include <cmath>
#include <map>
#include <set>

#include "report/report_format.hpp"

namespace traction::report {
namespace {

std::string f(double v, int prec = 3) { return fixed(v, prec); }

struct ZStats {
  double chi2 = 0, within1 = 0, within2 = 0;
};
ZStats zstats(const DiscoveryResult& r, const std::vector<double>& pred) {
  ZStats z;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const double e = std::abs(r.points[i].measured - pred[i]) / r.points[i].sigma;
    z.chi2 += e * e;
    z.within1 += e <= 1.0;
    z.within2 += e <= 2.0;
  }
  const double n = std::max<std::size_t>(1, r.points.size());
  z.within1 /= n, z.within2 /= n;
  return z;
}

int dof(const DiscoveryResult& r, int params) { return std::max(1, r.n - params); }

std::string short_name(const std::string& n) {
  const auto d = n.find('.');
  return d == std::string::npos ? n : n.substr(d + 1);
}

}  // namespace

void pairs_section(std::ostream& md, const Round& rd) {
  if (rd.pair_candidates.empty() && rd.pair_decision.empty()) return;
  md << "\nPair step (effects that only help together; docs/discovery.md \"Pairs\"): " << rd.pair_decision
     << ".\n\n| rank | pair | fitted | Δχ² | LRT/φ | p (Holm) | AICc | passes | fit |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  int k = 1;
  for (const auto& c : rd.pair_candidates) {
    std::string v;
    for (std::size_t i = 0; i < c.values.size() && i < c.parameters.size(); ++i)
      v += (v.empty() ? "" : ", ") + c.parameters[i] + " " + f(c.values[i], 4);
    md << "| " << k++ << " | " << c.effect << " | " << v << (c.on_bound ? " (bound)" : "") << " | "
       << f(c.gain, 1) << " | " << f(c.lrt, 1) << " | " << pval(c.p_holm) << " | " << f(c.aicc, 1) << " | "
       << (c.passes ? "yes" : "no") << " | "
       << (c.refined ? std::to_string(c.evaluations) + " evals" : "linearised") << " |\n";
  }
}

void add_pairs_json(nlohmann::ordered_json& x, const Round& rd) {
  if (rd.pair_candidates.empty() && rd.pair_decision.empty()) return;
  x["pair_decision"] = rd.pair_decision;
  auto ps = nlohmann::ordered_json::array();
  for (const auto& c : rd.pair_candidates)
    ps.push_back({{"pair", c.effect},
                  {"parameters", c.parameters},
                  {"values", c.values},
                  {"chi2", c.chi2},
                  {"gain", c.gain},
                  {"lrt", c.lrt},
                  {"p_holm", c.p_holm},
                  {"aicc", c.aicc},
                  {"passes", c.passes},
                  {"refined", c.refined},
                  {"on_bound", c.on_bound}});
  x["pairs"] = ps;
}

void noise_section(std::ostream& md, const DiscoveryResult& r) {
  const ZStats b = zstats(r, r.predicted_before), a = zstats(r, r.predicted_after);
  const int q0 = int(r.recalibrated.size());
  double lo = 1e300, hi = 0, s2 = 0;
  for (const auto& p : r.points)
    lo = std::min(lo, p.sigma), hi = std::max(hi, p.sigma), s2 += p.sigma * p.sigma;
  md << "## Against the noise\n\n"
     << (r.sigma_rule.empty() ? "One noise level for every value: " + f(r.noise_mm, 2) + " mm."
                              : "Sigmas: " + r.sigma_rule + ".")
     << " Sigma per value " << f(lo * kMmPerM) << "–" << f(hi * kMmPerM) << " mm (RMS "
     << f(std::sqrt(s2 / std::max(1, r.n)) * kMmPerM) << " mm).\n\n"
     << "| | χ² | dof | χ²/dof | RMSE (mm) | values within 1σ | within 2σ |\n|---|---|---|---|---|---|---|\n"
     << "| before | " << f(b.chi2, 1) << " | " << dof(r, 0) << " | " << f(b.chi2 / dof(r, 0), 2) << " | "
     << f(r.rmse_before.overall * kMmPerM) << " | " << f(100 * b.within1, 0) << "% | "
     << f(100 * b.within2, 0) << "% |\n"
     << "| after | " << f(a.chi2, 1) << " | " << dof(r, r.parameters_after) << " | "
     << f(a.chi2 / dof(r, r.parameters_after), 2) << " | " << f(r.rmse_after.overall * kMmPerM) << " | "
     << f(100 * a.within1, 0) << "% | " << f(100 * a.within2, 0) << "% |\n\n"
     << "A model consistent with the noise has χ²/dof ≈ 1 and about 68% / 95% of the values within 1σ / 2σ"
     << (q0 ? " (dof before: the base's free parameters not counted)" : "") << ".\n\n";
}

void holdout_section(std::ostream& md, const DiscoveryResult& r) {
  if (r.holdout.empty()) return;
  md << "## Held-out checks\n\n"
        "Each model's free parameters (the named effects' and the recalibrated base's) refitted on the "
        "training points of each fold, starting from the all-data fit; RMSE on the held-out points (mm). "
        "Leave-one-angle-out: fit on three angles, predict the fourth; cross-device: fit on one device, "
        "predict the other. The held-out rule keeps a named effect only when it also lowers the held-out "
        "χ² of each scheme.\n\n"
        "| model | in-sample | leave-one-angle-out (in-sample on the same) | cross-device (in-sample) | "
        "held-out χ² (angle / device) | folds: held-out RMSE |\n|---|---|---|---|---|---|\n";
  for (const auto& h : r.holdout) {
    md << "| " << h.model << " | " << f(h.rmse_in_sample * kMmPerM) << " | "
       << (h.rmse_angle >= 0 ? f(h.rmse_angle * kMmPerM) + " (" + f(h.rmse_angle_in_sample * kMmPerM) + ")"
                             : "–")
       << " | "
       << (h.rmse_device >= 0 ? f(h.rmse_device * kMmPerM) + " (" + f(h.rmse_device_in_sample * kMmPerM) + ")"
                              : "–")
       << " | " << (h.chi2_angle >= 0 ? f(h.chi2_angle, 1) : "–") << " / "
       << (h.chi2_device >= 0 ? f(h.chi2_device, 1) : "–") << " | ";
    for (std::size_t i = 0; i < h.folds.size(); ++i)
      md << (i ? "; " : "") << h.folds[i].name << " " << f(h.folds[i].rmse_test * kMmPerM);
    md << " |\n";
  }
  md << "\n";
  for (const auto& rd : r.rounds)
    if (!rd.holdout.empty())
      md << "- Round " << rd.index << " (" << (rd.heldout_rejected.empty() ? rd.named : rd.heldout_rejected)
         << "): " << rd.holdout << ".\n";
  md << "\n";
}

void bounds_section(std::ostream& md, const DiscoveryResult& r) {
  bool any = false;
  for (const auto& e : r.named) {
    if (e.dropped) continue;
    for (std::size_t j = 0; j < e.on_bound.size(); ++j) {
      if (!e.on_bound[j]) continue;
      if (!any) md << "## Named values on a bound\n\n";
      any = true;
      md << "- **" << e.effect << "." << short_name(e.parameters[j]) << " = " << f(e.values[j], 4)
         << " sits on its " << (e.bound_side[j] < 0 ? "lower" : "upper")
         << " bound.** The data ask for at least this much; the fit and the interval are cut by the bound "
            "(the interval is one-sided), so the value is a limit, not an estimate. The bounds come from the "
            "literature (traction effects); widen them only where the literature allows, otherwise read a "
            "bound as a sign that the effect stands in for something the library lacks.\n";
    }
  }
  if (any) md << "\n";
}

void gap_section(std::ostream& md, const DiscoveryResult& r) {
  std::set<double> angles;
  std::map<std::string, std::map<double, std::pair<double, double>>> rows;  // "dev/side/seg" -> angle -> gaps
  std::vector<std::string> order;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const auto& p = r.points[i];
    const std::string k = p.device + " | " + p.side + " | " + p.segment;
    if (!rows.count(k)) order.push_back(k);
    rows[k][p.angle_deg] = {(p.measured - r.predicted_before[i]) * kMmPerM,
                            (p.measured - r.predicted_after[i]) * kMmPerM};
    angles.insert(p.angle_deg);
  }
  md << "## The gap per device, side, segment and angle\n\nData − model (mm), before → after.\n\n"
        "| device | side | segment |";
  for (double a : angles) md << " " << f(a, 0) << "° |";
  md << "\n|---|---|---|";
  for (std::size_t i = 0; i < angles.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& k : order) {
    md << "| " << k << " |";
    for (double a : angles) {
      const auto it = rows[k].find(a);
      md << " "
         << (it == rows[k].end() ? "–" : fixed(it->second.first, 2) + " → " + fixed(it->second.second, 2))
         << " |";
    }
    md << "\n";
  }
  md << "\n";
}

void add_sections_json(nlohmann::ordered_json& j, const DiscoveryResult& r) {
  const ZStats b = zstats(r, r.predicted_before), a = zstats(r, r.predicted_after);
  nlohmann::ordered_json n;
  n["rule"] = r.sigma_rule.empty() ? "one noise level for every value" : r.sigma_rule;
  n["rms_sigma_mm"] = r.noise_mm;
  n["chi2_dof_before"] = b.chi2 / dof(r, 0);
  n["chi2_dof_after"] = a.chi2 / dof(r, r.parameters_after);
  n["dof_before"] = dof(r, 0);
  n["dof_after"] = dof(r, r.parameters_after);
  n["within_1sigma_before"] = b.within1;
  n["within_1sigma_after"] = a.within1;
  n["within_2sigma_before"] = b.within2;
  n["within_2sigma_after"] = a.within2;
  j["noise"] = n;
  auto hs = nlohmann::ordered_json::array();
  for (const auto& h : r.holdout) hs.push_back(holdout_summary_json(h));
  j["holdout"] = hs;
  auto rounds = nlohmann::ordered_json::array();
  for (const auto& rd : r.rounds)
    rounds.push_back({{"round", rd.index}, {"verdict", rd.holdout}, {"rejected", rd.heldout_rejected}});
  j["holdout_rule"] = rounds;
  auto gap = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const auto& p = r.points[i];
    gap.push_back({{"device", p.device},
                   {"side", p.side},
                   {"segment", p.segment},
                   {"angle_deg", p.angle_deg},
                   {"sigma_mm", p.sigma * kMmPerM},
                   {"gap_before_mm", (p.measured - r.predicted_before[i]) * kMmPerM},
                   {"gap_after_mm", (p.measured - r.predicted_after[i]) * kMmPerM}});
  }
  j["gap"] = gap;
}

}  // namespace traction::report
