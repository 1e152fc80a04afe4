#include "report/discovery_model.hpp"

#include <cstdio>

#include "traction/parse/model_writer.hpp"

namespace traction::report {
namespace {

std::string num(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.5g", v);
  return b;
}
std::string mm(double v_m) {
  char b[48];
  std::snprintf(b, sizeof b, "%.3f", v_m * 1e3);
  return b;
}
std::string short_name(const std::string& n) {
  const auto d = n.find('.');
  return d == std::string::npos ? n : n.substr(d + 1);
}

}  // namespace

std::vector<std::string> discovery_model_comment(const DiscoveryResult& r, const DiscoveryModelInfo& info) {
  std::vector<std::string> c;
  c.push_back("Model '" + info.name + "': '" + r.base +
              "' with the effects named by the discrepancy workflow (" +
              "traction discover, docs/discovery.md).");
  c.push_back("Data " + info.data + " (" + std::to_string(r.n) + " values), engine " + info.engine +
              ", protocol " + info.protocol + ", noise " +
              (r.sigma_rule.empty() ? num(r.noise_mm) + " mm per value" : r.sigma_rule) + ", seed " +
              std::to_string(r.seed) + ".");
  for (std::size_t i = 0; i < r.recalibrated.size(); ++i)
    c.push_back(
        "recalibrated base parameter " + r.recalibrated[i] + " = " + num(r.recalibrated_values[i]) +
        " in step 1" +
        (i < r.final_base_values.size() ? ", " + num(r.final_base_values[i]) + " in this model" : ""));
  int named = 0;
  for (const auto& e : r.named) {
    if (e.dropped) continue;
    ++named;
    std::string s = "named (round " + std::to_string(e.round) + "): " + e.effect + ":";
    for (std::size_t j = 0; j < e.values.size(); ++j) {
      s.append(" ").append(short_name(e.parameters[j])).append(" = ").append(num(e.values[j]));
      if (j < e.intervals.size()) {
        const Interval& iv = e.intervals[j];
        s.append(", 95% profile interval [")
            .append(num(iv.lower))
            .append(", ")
            .append(num(iv.upper))
            .append("]");
        if (iv.touches_lower || iv.touches_upper) s += " (touches a bound)";
        if (moved_since_naming(e) && j < e.values_at_naming.size())
          s.append(" about ").append(num(e.values_at_naming[j])).append(", its value at naming");
      }
      if (j < e.on_bound.size() && e.on_bound[j])
        s.append(", ON ITS ").append(e.bound_side[j] < 0 ? "LOWER" : "UPPER").append(" BOUND");
    }
    s.append("; bootstrap ").append(num(100 * e.bootstrap_frequency)).append("%");
    if (!e.holdout_note.empty()) s.append("; held-out check: ").append(e.holdout_note);
    c.push_back(s);
  }
  if (named == 0) c.push_back("nothing was named: this file reproduces the (recalibrated) base");
  for (const auto& e : r.named)
    if (e.dropped)
      c.push_back("named in round " + std::to_string(e.round) + " and later dropped: " + e.effect);
  std::string g = "RMSE per value before -> after: overall " + mm(r.rmse_before.overall) + " -> " +
                  mm(r.rmse_after.overall) + " mm";
  for (const auto& [k, v] : r.rmse_before.by_group)
    if (k.find('/') == std::string::npos && r.rmse_after.by_group.count(k))
      g += "; " + k + " " + mm(v) + " -> " + mm(r.rmse_after.by_group.at(k));
  c.push_back(g + "; chi2 " + num(r.chi2_before) + " -> " + num(r.chi2_after) + " on " + std::to_string(r.n) +
              " values.");
  if (!r.stop_reason.empty()) c.push_back("stopped: " + r.stop_reason);
  if (!info.command_line.empty()) c.push_back("Command: " + info.command_line);
  return c;
}

std::string discovery_model_xml(const DiscoveryResult& r, const ModelSpec& base,
                                const DiscoveryModelInfo& info) {
  DerivedModelFile f;
  f.extends = info.extends;
  f.name = info.name;
  std::string what;
  for (const auto& e : r.named)
    if (!e.dropped) what += (what.empty() ? "" : ", ") + e.effect;
  f.description = "Model '" + r.base + "' with the effects the discrepancy workflow named" +
                  (what.empty() ? std::string(" (none)") : ": " + what) + ".";
  f.comment_lines = discovery_model_comment(r, info);
  return derived_model_xml(base, r.final_spec, f);
}

}  // namespace traction::report
