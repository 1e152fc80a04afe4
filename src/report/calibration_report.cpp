#include "report/calibration_report.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "report/atomic_file.hpp"
#include "report/provenance.hpp"
#include "report/report_format.hpp"
#include "report/svg_plot.hpp"
#include "traction/model/model.hpp"
#include "traction/model/units.hpp"

namespace traction::report {

namespace {

std::string num(double v, int prec = 4) {
  if (!std::isfinite(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}

std::string mm(double v_m, int prec = 3) { return fixed(v_m * kMmPerM, prec); }

/// "rotational_scale" -> group "rotational"; "scale:hip" -> "hip"; else "".
std::string group_of(const std::string& name) {
  if (name == "rotational_scale") return "rotational";
  if (name == "ligament_scale") return "ligament";
  if (name.rfind("scale:", 0) == 0) return name.substr(6);
  return "";
}

nlohmann::ordered_json rmse_json(const RmseTable& t) {
  nlohmann::ordered_json j;
  j["overall_mm"] = t.overall * kMmPerM;
  for (const auto& [g, v] : t.by_group) j[g + "_mm"] = v * kMmPerM;
  return j;
}

}  // namespace

nlohmann::ordered_json calibration_json(const CalibrationProblem& pb, const CalibrationResult& r,
                                        const CalibrationRunInfo& info) {
  nlohmann::ordered_json j;
  j["model"] = info.model;
  j["data"] = info.data;
  j["engine"] = info.engine;
  j["protocol"] = info.protocol;
  j["force_N"] = info.force;
  j["algorithm"] = r.algorithm;
  j["stop_reason"] = r.stop_reason;
  j["evaluations"] = r.evaluations;
  j["jacobian_evaluations"] = r.jacobian_evaluations;
  j["points"] = pb.points.size();
  auto& ps = j["parameters"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.names.size(); ++i)
    ps.push_back({{"name", r.names[i]},
                  {"initial", r.initial[i]},
                  {"value", r.values[i]},
                  {"std_error", std::isfinite(r.std_errors[i]) ? nlohmann::ordered_json(r.std_errors[i])
                                                               : nlohmann::ordered_json()},
                  {"lower", r.lower[i]},
                  {"upper", r.upper[i]},
                  {"at_bound", bool(r.at_bound[i])},
                  {"doc", pb.free[i].doc}});
  j["correlation"] = r.correlation;
  j["objective_before"] = r.objective_before;
  j["objective_after"] = r.objective_after;
  j["rmse_before"] = rmse_json(r.rmse_before);
  j["rmse_after"] = rmse_json(r.rmse_after);
  j["wall_time_s"] = info.wall_time_s;
  j["command"] = info.command_line;
  return j;
}

std::string calibrated_model_xml(const std::string& name, const CalibrationProblem& pb,
                                 const CalibrationResult& r, const CalibrationRunInfo& info) {
  std::ostringstream c, body;
  c << "Calibrated against " << info.data << " (" << pb.points.size()
    << " values: every device, side, segment and "
    << "angle; C2-C7 totals excluded as sums) on engine '" << info.engine << "', protocol " << info.protocol
    << ", " << info.force << " N, by `traction calibrate` (NLopt " << r.algorithm << ", " << r.evaluations
    << " evaluations, " << r.stop_reason << ").\n";
  for (std::size_t i = 0; i < r.names.size(); ++i)
    c << "     " << r.names[i] << " = " << num(r.values[i], 5) << " +- " << num(r.std_errors[i], 2)
      << " (standard error from the Jacobian at the optimum; start " << num(r.initial[i], 5) << ", bounds ["
      << num(r.lower[i]) << ", " << num(r.upper[i]) << "]" << (r.at_bound[i] ? ", AT A BOUND" : "") << ")\n";
  c << "     RMSE per value before -> after: overall " << mm(r.rmse_before.overall) << " -> "
    << mm(r.rmse_after.overall) << " mm";
  for (const char* g : {"inclined", "sitting"})
    if (r.rmse_before.by_group.count(g))
      c << "; " << g << " " << mm(r.rmse_before.by_group.at(g)) << " -> " << mm(r.rmse_after.by_group.at(g))
        << " mm";
  c << ".\n     Command: " << (info.command_line.empty() ? "(library call)" : info.command_line);
  std::string desc = "Model '" + info.model + "' with parameters fitted to the measured data:";
  for (std::size_t i = 0; i < r.names.size(); ++i) desc += " " + r.names[i] + " " + num(r.values[i], 4);
  desc += " (relative to the base model's file).";
  body << "<?xml version=\"1.0\"?>\n<!-- " << desc << "\n     " << c.str() << " -->\n"
       << "<traction version=\"1\" name=\"" << name << "\">\n  <description>" << desc << "</description>\n"
       << "  <extends model=\"" << info.model << "\"/>\n";
  for (std::size_t i = 0; i < r.names.size(); ++i) {
    const std::string g = group_of(r.names[i]);
    if (!g.empty())
      body << "  <scale group=\"" << g << "\" factor=\"" << num(r.values[i], 6) << "\"/>\n";
    else {  // in SI, with the unit the reader requires for the parameter's dimension
      const auto dim = parameter_dimension(pb.base, r.names[i]);
      const std::string unit = dim && *dim != Dimension::dimensionless ? si_unit(*dim) : "";
      body << "  <set name=\"" << r.names[i] << "\" value=\"" << num(r.values[i], 6)
           << (unit.empty() ? "" : " " + unit) << "\"/>\n";
    }
  }
  body << "</traction>\n";
  return body.str();
}

std::string write_calibration_report(const std::string& dir, const CalibrationProblem& pb,
                                     const CalibrationResult& r, const CalibrationRunInfo& info) {
  auto j = calibration_json(pb, r, info);
  j["provenance"] = provenance_json(Model::compile(r.fitted).get());  // the fingerprint of the fitted model
  write_file_atomic(dir + "/calibration.json", j.dump(2) + "\n");
  std::ostringstream csv;
  csv << "device,side,segment,angle_deg,measured_mm,before_mm,after_mm\n";
  for (std::size_t i = 0; i < pb.points.size(); ++i) {
    const auto& p = pb.points[i];
    csv << p.device << "," << p.side << "," << p.segment << "," << p.angle_deg << "," << p.measured * kMmPerM
        << "," << r.predicted_before[i] * kMmPerM << "," << r.predicted_after[i] * kMmPerM << "\n";
  }
  write_file_atomic(dir + "/fit.csv", csv.str());

  std::set<std::string> devices, sides, segments;
  for (const auto& p : pb.points) {
    devices.insert(p.device);
    sides.insert(p.side);
  }
  std::vector<std::string> figs;
  for (const auto& dev : devices)
    for (const auto& side : sides) {
      BarChart b;
      b.title = "Fit, " + dev + ", " + side + ": per segment and angle (black: measured)";
      b.ylabel = "change of disc space (mm)";
      std::vector<std::size_t> idx;
      for (std::size_t i = 0; i < pb.points.size(); ++i)
        if (pb.points[i].device == dev && pb.points[i].side == side) {
          idx.push_back(i);
          b.categories.push_back(pb.points[i].segment + " " + num(pb.points[i].angle_deg) + "°");
        }
      BarSeries before{"before", {}, palette(7), {}}, after{"after", {}, palette(0), {}};
      for (auto i : idx) {
        before.values.push_back(r.predicted_before[i] * kMmPerM);
        after.values.push_back(r.predicted_after[i] * kMmPerM);
        before.reference.push_back(pb.points[i].measured * kMmPerM);
        after.reference.push_back(pb.points[i].measured * kMmPerM);
      }
      b.series = {before, after};
      b.width = 900;
      const std::string f = "fit_" + dev + "_" + side + ".svg";
      write_file_atomic(dir + "/" + f, b.svg());
      figs.push_back(f);
    }

  std::ostringstream md;
  md << "# Calibration of `" << info.model << "`\n\n"
     << "Data `" << info.data << "`, " << pb.points.size()
     << " values (C2–C7 totals excluded: they are sums). Engine `" << info.engine << "`, protocol `"
     << info.protocol << "`, " << info.force << " N. Bounded least squares with NLopt `" << r.algorithm
     << "`: " << r.evaluations
     << " evaluations (each one trial per device × angle), stopped: " << r.stop_reason
     << "; standard errors from the Jacobian at the optimum (" << r.jacobian_evaluations
     << " more evaluations), s² = S/(n − p).\n\n"
     << "| parameter | start | fitted | standard error | bounds | at bound |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.names.size(); ++i)
    md << "| `" << r.names[i] << "` | " << num(r.initial[i], 5) << " | " << num(r.values[i], 5) << " | "
       << num(r.std_errors[i], 2) << " | [" << num(r.lower[i]) << ", " << num(r.upper[i]) << "] | "
       << (r.at_bound[i] ? "yes" : "no") << " |\n";
  if (r.names.size() > 1) {
    md << "\nCorrelation of the estimates:\n\n|  |";
    for (const auto& n : r.names) md << " " << n << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < r.names.size(); ++i) md << "---|";
    md << "\n";
    for (std::size_t a = 0; a < r.names.size(); ++a) {
      md << "| " << r.names[a] << " |";
      for (std::size_t b = 0; b < r.names.size(); ++b) md << " " << num(r.correlation[a][b], 3) << " |";
      md << "\n";
    }
  }
  md << "\n## RMSE per value (mm)\n\n| group | before | after |\n|---|---|---|\n| all | "
     << mm(r.rmse_before.overall) << " | " << mm(r.rmse_after.overall) << " |\n";
  for (const auto& [g, v] : r.rmse_before.by_group)
    md << "| " << g << " | " << mm(v) << " | " << mm(r.rmse_after.by_group.at(g)) << " |\n";
  md << "\n## Figures\n\n";
  for (const auto& f : figs) md << "![" << f << "](" << f << ")\n\n";
  md << "## How this was made\n\n```\n"
     << (info.command_line.empty() ? "(library call)" : info.command_line)
     << "\n```\n\nAll values per point: `fit.csv`; everything else: `calibration.json`. Wall time "
     << num(info.wall_time_s, 3) << " s.\n";
  write_file_atomic(dir + "/report.md", md.str());
  return dir + "/report.md";
}

}  // namespace traction::report
