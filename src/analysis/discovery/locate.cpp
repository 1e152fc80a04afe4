// Step 2 of the discrepancy workflow: locate the disagreement (residuals per
// device and side, the C2–C7 slope against angle, the worst segments) and say
// it in words.
#include "traction/analysis/discrepancy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

namespace traction {

namespace {

std::string fmt(double v, int prec = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}
std::string fmts(double v, int prec = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%+.*f", prec, v);
  return b;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  if (n < 2) return 0;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n,
               my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

}  // namespace

std::vector<DisagreementRow> locate_disagreement(const std::vector<FitPoint>& pts,
                                                 const std::vector<double>& pred) {
  std::vector<DisagreementRow> rows;
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& p : pts)
    if (std::find(keys.begin(), keys.end(), std::make_pair(p.device, p.side)) == keys.end())
      keys.emplace_back(p.device, p.side);
  for (const auto& [dev, side] : keys) {
    DisagreementRow r;
    r.device = dev, r.side = side;
    std::map<double, std::pair<double, double>> by_angle;  // model sum, data sum
    std::map<std::string, std::pair<double, int>> by_seg;
    double sum = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (pts[i].device != dev || pts[i].side != side) continue;
      const double res = (pts[i].measured - pred[i]) * 1e3;
      sum += res;
      r.chi2 += std::pow((pts[i].measured - pred[i]) / pts[i].sigma, 2);
      ++r.n;
      by_angle[pts[i].angle_deg].first += pred[i] * 1e3;
      by_angle[pts[i].angle_deg].second += pts[i].measured * 1e3;
      by_seg[pts[i].segment].first += std::abs(res);
      by_seg[pts[i].segment].second++;
    }
    r.mean_residual_mm = r.n ? sum / r.n : 0;
    std::vector<double> a, m, d;
    for (const auto& [ang, v] : by_angle) a.push_back(ang), m.push_back(v.first), d.push_back(v.second);
    r.slope_model = slope(a, m);
    r.slope_data = slope(a, d);
    std::vector<std::pair<double, std::string>> segs;
    for (const auto& [s, v] : by_seg) segs.emplace_back(v.first / v.second, s);
    std::sort(segs.rbegin(), segs.rend());
    for (std::size_t i = 0; i < segs.size() && i < 2; ++i) r.worst_segments.push_back(segs[i].second);
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::string> describe_disagreement(const std::vector<DisagreementRow>& rows) {
  std::vector<std::string> out;
  for (const auto& r : rows) {
    std::string s = r.side + ", " + r.device + ": the model's C2–C7 slope against angle is " +
                    fmts(r.slope_model, 3) + " mm/deg, the data's " + fmts(r.slope_data, 3) +
                    " mm/deg; the data are on average " + fmts(r.mean_residual_mm, 2) +
                    " mm per segment from the model";
    if (!r.worst_segments.empty()) {
      s += "; the gap is largest at ";
      for (std::size_t i = 0; i < r.worst_segments.size(); ++i) s += (i ? " and " : "") + r.worst_segments[i];
    }
    s += " (χ² " + fmt(r.chi2, 1) + " on " + std::to_string(r.n) + " values).";
    out.push_back(s);
  }
  return out;
}

}  // namespace traction
