// Per-value sigmas from the subjects' spread (include/traction/analysis/noise.hpp).
#include "traction/analysis/noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace traction {
namespace {

/// Rows of a CSV file as fields, with the header checked; each row keeps its line number.
std::vector<std::pair<int, std::vector<std::string>>> read_csv(const std::string& path,
                                                               const std::string& header) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open '" + path + "' (the subjects' spread)");
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  std::string line;
  int n = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++n;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (first) {
      first = false;
      if (line != header)
        throw std::runtime_error(path + ":" + std::to_string(n) + ": expected '" + header + "'");
      continue;
    }
    std::vector<std::string> f;
    std::stringstream s(line);
    std::string x;
    while (std::getline(s, x, ',')) f.push_back(x);
    rows.emplace_back(n, f);
  }
  return rows;
}

double number(const std::string& s, const std::string& path, int line) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(path + ":" + std::to_string(line) + ": '" + s + "' is not a number");
}

}  // namespace

SpreadData read_spread(const std::string& dir) {
  namespace fs = std::filesystem;
  SpreadData d;
  const std::string t6 = (fs::path(dir) / "c2c7_space_change_n3.csv").string();
  const std::string t14 = (fs::path(dir) / "posterior_consistency_n3.csv").string();
  const std::string t5 = (fs::path(dir) / "subjects.csv").string();
  d.files = {t6, t14, t5};
  for (const auto& [line, f] : read_csv(t6, "position,angle_deg,side,mean_mm,sd_mm,p_value")) {
    if (f.size() != 6) throw std::runtime_error(t6 + ":" + std::to_string(line) + ": expected 6 columns");
    SpreadRow r;
    r.device = f[0], r.side = f[2];
    r.angle_deg = number(f[1], t6, line);
    r.sd_table6 = number(f[4], t6, line) * 1e-3;
    d.rows.push_back(r);
  }
  for (const auto& [line, f] : read_csv(t14, "position,angle_deg,mean_mm,sd_percent")) {
    if (f.size() != 4) throw std::runtime_error(t14 + ":" + std::to_string(line) + ": expected 4 columns");
    const double a = number(f[1], t14, line);
    const double sd = number(f[2], t14, line) * number(f[3], t14, line) / 100.0 * 1e-3;
    for (auto& r : d.rows)
      if (r.device == f[0] && r.side == "posterior" && std::abs(r.angle_deg - a) < 1e-9) r.sd_table14 = sd;
  }
  for (const auto& [line, f] :
       read_csv(t5, "subject,age_group,inclined_tested,sitting_tested,traction_force_N")) {
    if (f.size() != 5) throw std::runtime_error(t5 + ":" + std::to_string(line) + ": expected 5 columns");
    d.subjects_in_mean["inclined"] += f[2] == "yes";
    d.subjects_in_mean["sitting"] += f[3] == "yes";
  }
  return d;
}

double spread_sigma(const SpreadRow& row, int n_subjects, const NoiseRule& rule) {
  if (n_subjects < 1) throw std::invalid_argument("spread_sigma: no subjects in the mean of " + row.device);
  const double sd = std::max(row.sd_table6, row.sd_table14);
  return std::max(rule.floor_mm * 1e-3,
                  sd / std::sqrt(double(rule.segments)) / std::sqrt(double(n_subjects)));
}

double rule_sd(const SpreadData& spread, const std::string& device, const std::string& side, double angle_deg,
               const NoiseRule& rule) {
  double sum = 0;
  int n = 0;
  for (const auto& r : spread.rows)
    if (r.device == device && r.side == side &&
        (rule.pool_angles || std::abs(r.angle_deg - angle_deg) < 1e-9)) {
      const double sd = std::max(r.sd_table6, r.sd_table14);
      sum += sd * sd;
      ++n;
    }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

std::string apply_spread_sigmas(std::vector<FitPoint>& points, const SpreadData& spread,
                                const NoiseRule& rule) {
  int floored = 0;
  double lo = 1e300, hi = 0;
  for (auto& p : points) {
    const SpreadRow* row = nullptr;
    for (const auto& r : spread.rows)
      if (r.device == p.device && r.side == p.side && std::abs(r.angle_deg - p.angle_deg) < 1e-9) row = &r;
    const auto n = spread.subjects_in_mean.find(p.device);
    if (!row || n == spread.subjects_in_mean.end())
      throw std::invalid_argument("no subjects' spread for " + p.device + " " + p.side + " at " +
                                  std::to_string(p.angle_deg) + " deg (Tables 6/14 give the seed's grid)");
    SpreadRow used = *row;
    if (rule.pool_angles)
      used.sd_table6 = rule_sd(spread, p.device, p.side, p.angle_deg, rule), used.sd_table14 = 0;
    p.sigma = spread_sigma(used, n->second, rule);
    floored += p.sigma <= rule.floor_mm * 1e-3;
    lo = std::min(lo, p.sigma), hi = std::max(hi, p.sigma);
  }
  char b[360];
  std::snprintf(b, sizeof b,
                "per-value sigma from the subjects' spread: max(%.3g mm, SD_C2-C7%s / sqrt(%d) / sqrt(n)), "
                "%.3f to %.3f mm, %d of %zu values at the floor",
                rule.floor_mm, rule.pool_angles ? " pooled over the angles" : "", rule.segments, lo * 1e3,
                hi * 1e3, floored, points.size());
  return b;
}

double rms_sigma(const std::vector<FitPoint>& points, const std::string& device) {
  double sum = 0;
  int n = 0;
  for (const auto& p : points)
    if (device.empty() || p.device == device) sum += p.sigma * p.sigma, ++n;
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

}  // namespace traction
