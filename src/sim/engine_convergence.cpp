#include "traction/sim/engine_convergence.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace traction {

namespace {

/// Largest end difference between two results, and where.
std::pair<double, std::string> end_difference(const TrialResult& a, const TrialResult& b) {
  const auto qa = comparison_quantities(a), qb = comparison_quantities(b);
  double d = 0.0;
  std::string where;
  for (std::size_t i = 0; i < qa.size() && i < qb.size(); ++i) {
    const double e = std::abs(qa[i].second - qb[i].second);
    if (e > d) {
      d = e;
      where = qa[i].first;
    }
  }
  return {d, where};
}

/// Largest difference of the series rows that fall at the same time (to
/// 1e-9 s), over the peak of the reference's series.
double series_rel(const TrialResult& x, const TrialResult& ref) {
  double peak = 0.0, diff = 0.0;
  std::size_t j = 0;
  for (const SeriesRow& r : ref.series) {
    for (const SidePair& p : r.change) peak = std::max({peak, std::abs(p.anterior), std::abs(p.posterior)});
    while (j < x.series.size() && x.series[j].t < r.t - 1e-9) ++j;
    if (j >= x.series.size() || std::abs(x.series[j].t - r.t) > 1e-9) continue;
    for (std::size_t i = 0; i < r.change.size() && i < x.series[j].change.size(); ++i)
      diff = std::max({diff, std::abs(x.series[j].change[i].anterior - r.change[i].anterior),
                       std::abs(x.series[j].change[i].posterior - r.change[i].posterior)});
  }
  return peak > 0 ? diff / peak : 0.0;
}

bool at_rest(const TrialResult& r, const AgreementTolerance& tol) {
  return r.settled && r.max_body_speed_end <= tol.rest_speed;
}

}  // namespace

ConvergenceReport convergence_against_reference(const TrialSpec& trial,
                                                const std::vector<std::string>& engines,
                                                const std::string& reference, double reference_accuracy,
                                                const std::vector<double>& dts,
                                                const AgreementTolerance& tol) {
  if (engines.empty()) throw std::invalid_argument("convergence_against_reference: no fixed-step engine");
  if (dts.empty()) throw std::invalid_argument("convergence_against_reference: no dt");
  ConvergenceReport rep;
  std::ostringstream label;
  label << trial.model->name() << " " << trial.device.name << " " << rad2deg(trial.angle) << " deg "
        << trial.force << " N";
  rep.label = label.str();
  rep.reference = reference;
  rep.reference_accuracy = reference_accuracy;
  TrialSpec rt = trial;
  rt.engine = reference;
  rt.accuracy = reference_accuracy;
  rep.reference_result = run_trial(rt);

  std::vector<TrialResult> at_first;  // each engine at dts[0], for the mutual agreement
  for (const std::string& e : engines) {
    EngineConvergence ec;
    ec.engine = e;
    for (double dt : dts) {
      if (!(dt > 0)) throw std::invalid_argument("convergence_against_reference: dt must be > 0");
      TrialSpec t = trial;
      t.engine = e;
      t.protocol.dt = dt;
      // The series at the reference's times: every stride * (dt0 / dt) steps.
      const double ratio = trial.protocol.dt / dt;
      t.series_stride = static_cast<int>(std::lround(trial.series_stride * ratio));
      const TrialResult r = run_trial(t);
      ConvergencePoint p;
      p.dt = dt;
      std::tie(p.max_err_m, p.worst) = end_difference(r, rep.reference_result);
      p.series_rel = series_rel(r, rep.reference_result);
      p.at_rest = at_rest(r, tol);
      p.wall_s = r.wall_time_s;
      ec.points.push_back(p);
      if (dt == dts[0]) at_first.push_back(r);
    }
    for (std::size_t i = 0; i + 1 < ec.points.size(); ++i) {
      const ConvergencePoint &a = ec.points[i], &b = ec.points[i + 1];
      ec.orders.push_back(a.max_err_m > 0 && b.max_err_m > 0
                              ? std::log(a.max_err_m / b.max_err_m) / std::log(a.dt / b.dt)
                              : std::numeric_limits<double>::quiet_NaN());
    }
    rep.engines.push_back(std::move(ec));
  }
  for (std::size_t i = 0; i < at_first.size(); ++i)
    for (std::size_t k = i + 1; k < at_first.size(); ++k) {
      const auto [d, where] = end_difference(at_first[i], at_first[k]);
      if (d > rep.mutual_m) {
        rep.mutual_m = d;
        rep.mutual_worst = where;
      }
    }
  return rep;
}

}  // namespace traction
