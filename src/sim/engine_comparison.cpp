#include "traction/sim/engine_comparison.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace traction {

std::vector<std::pair<std::string, double>> comparison_quantities(const TrialResult& r) {
  std::vector<std::pair<std::string, double>> q;
  for (std::size_t i = 0; i < r.changes.names.size(); ++i) {
    q.emplace_back(r.changes.names[i] + " anterior", r.changes.segments[i].anterior);
    q.emplace_back(r.changes.names[i] + " posterior", r.changes.segments[i].posterior);
  }
  q.emplace_back("C2-C7 anterior", r.changes.c2c7.anterior);
  q.emplace_back("C2-C7 posterior", r.changes.c2c7.posterior);
  return q;
}

namespace {

double series_difference(const TrialResult& a, const TrialResult& b) {
  const std::size_t n = std::min(a.series.size(), b.series.size());
  double peak = 0, diff = 0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < a.series[k].change.size(); ++i) {
      const SidePair& x = a.series[k].change[i];
      const SidePair& y = b.series[k].change[i];
      peak = std::max({peak, std::abs(x.anterior), std::abs(x.posterior)});
      diff = std::max({diff, std::abs(x.anterior - y.anterior), std::abs(x.posterior - y.posterior)});
    }
  return peak > 0 ? diff / peak : 0.0;
}

}  // namespace

ConfigurationAgreement compare_engines(const TrialSpec& trial, const std::vector<std::string>& engines,
                                       const AgreementTolerance& tol, const ProgressFn& progress) {
  if (engines.size() < 2) throw std::invalid_argument("compare_engines needs at least two engines");
  ConfigurationAgreement c;
  std::ostringstream label;
  label << trial.model->name() << " " << trial.device.name << " " << rad2deg(trial.angle) << " deg "
        << trial.force << " N";
  c.label = label.str();
  for (std::size_t e = 0; e < engines.size(); ++e) {
    TrialSpec t = trial;
    t.engine = engines[e];
    ProgressFn p;
    if (progress) p = [&, e](double f, double ts) { progress((e + f) / engines.size(), ts); };
    c.runs.push_back({engines[e], run_trial(t, p)});
  }
  c.within_tolerance = true;
  c.at_rest = true;
  const auto ref = comparison_quantities(c.runs[0].result);
  for (const auto& run : c.runs) {
    c.at_rest = c.at_rest && run.result.settled && run.result.max_body_speed_end <= tol.rest_speed;
    const auto q = comparison_quantities(run.result);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double d = std::abs(q[i].second - ref[i].second);
      const double mag = std::max(std::abs(q[i].second), std::abs(ref[i].second));
      if (d > std::max(tol.abs_m, tol.rel * mag)) c.within_tolerance = false;
      if (d > c.max_diff_m) {
        c.max_diff_m = d;
        c.max_rel = mag > 0 ? d / mag : 0.0;
        c.worst = q[i].first;
      }
    }
    c.series_max_rel = std::max(c.series_max_rel, series_difference(c.runs[0].result, run.result));
  }
  for (std::size_t i = 0; i < c.runs.size(); ++i)
    for (std::size_t k = i + 1; k < c.runs.size(); ++k) {
      ConfigurationAgreement::Pair p{c.runs[i].engine, c.runs[k].engine, 0.0, ""};
      const auto qa = comparison_quantities(c.runs[i].result), qb = comparison_quantities(c.runs[k].result);
      for (std::size_t q = 0; q < qa.size() && q < qb.size(); ++q)
        if (std::abs(qa[q].second - qb[q].second) > p.max_diff_m) {
          p.max_diff_m = std::abs(qa[q].second - qb[q].second);
          p.worst = qa[q].first;
        }
      c.pairs.push_back(p);
    }
  return c;
}

}  // namespace traction
