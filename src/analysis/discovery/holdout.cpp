// Held-out checks (include/traction/analysis/holdout.hpp): the folds, and each
// fold's refit of the model's parameters on its training points.
#include "traction/analysis/holdout.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "discovery_steps.hpp"

namespace traction {

std::vector<HoldoutFold> holdout_folds(const std::vector<FitPoint>& pts,
                                       const std::vector<std::string>& schemes) {
  std::vector<HoldoutFold> folds;
  for (const auto& scheme : schemes) {
    if (scheme != "angle" && scheme != "device")
      throw std::invalid_argument("unknown held-out scheme '" + scheme + "' (schemes: angle, device)");
    std::map<std::string, std::vector<int>> groups;  // ordered: deterministic folds
    std::map<std::string, double> angle_of;
    for (int i = 0; i < int(pts.size()); ++i) {
      char key[32];
      std::snprintf(key, sizeof key, "%012.4f", pts[i].angle_deg);  // sorts numerically
      const std::string g = scheme == "angle" ? std::string(key) : pts[i].device;
      groups[g].push_back(i);
      angle_of[g] = pts[i].angle_deg;
    }
    if (groups.size() < 2)
      throw std::invalid_argument("held-out scheme '" + scheme + "' needs at least two " +
                                  (scheme == "angle" ? "angles" : "devices") + " in the data");
    for (const auto& [g, test] : groups) {
      HoldoutFold f;
      f.scheme = scheme;
      char name[64];
      std::snprintf(name, sizeof name, "%g deg", angle_of[g]);
      std::string others;
      for (const auto& [h, _] : groups)
        if (h != g) others += (others.empty() ? "" : "+") + h;
      f.name = scheme == "angle" ? std::string(name) : g + " from " + others;
      f.test = test;
      for (const auto& [h, idx] : groups)
        if (h != g) f.train.insert(f.train.end(), idx.begin(), idx.end());
      folds.push_back(f);
    }
  }
  return folds;
}

namespace discovery {
namespace {

double rmse_of(const std::vector<FitPoint>& pts, const Vec& mu, const std::vector<int>& idx) {
  double s = 0;
  for (int i : idx) s += std::pow(mu[i] - pts[i].measured, 2);
  return idx.empty() ? 0.0 : std::sqrt(s / idx.size());
}

}  // namespace

HoldoutSummary holdout(const ModelSpec& base, const std::vector<FitPoint>& pts, const Terms& ts, const Vec& x,
                       const std::vector<HoldoutFold>& folds, const DiscoveryOptions& o,
                       const std::string& label) {
  HoldoutSummary h;
  h.model = label;
  for (auto* t : ts) h.parameters.insert(h.parameters.end(), t->names.begin(), t->names.end());
  h.values.assign(x.data(), x.data() + x.size());
  Evaluator all(base, pts, o);
  const Vec mu_all = all.mu(ts, x);
  std::vector<int> every(pts.size());
  for (int i = 0; i < int(pts.size()); ++i) every[i] = i;
  h.rmse_in_sample = rmse_of(pts, mu_all, every);
  h.chi2_in_sample = all.r(ts, x).squaredNorm();
  const Vec lo = concat_vec(ts, &Term::lo), hi = concat_vec(ts, &Term::hi),
            step = concat_vec(ts, &Term::step);
  std::map<std::string, std::pair<double, int>> pooled, pooled_in;
  std::map<std::string, double> chi2;
  for (const auto& fold : folds) {
    std::vector<FitPoint> pf = pts;  // the test points do not count: r = 0 there
    for (int i : fold.test) pf[i].sigma = std::numeric_limits<double>::infinity();
    Evaluator ev(base, pf, o);
    Vec xf = x;
    HoldoutFoldResult fr;
    if (!ts.empty()) {
      Fit f;
      f.x = x;
      f.r = ev.r(ts, x);
      f.J = jacobian(ev, ts, x, f.r, step, lo, hi);
      f = fit_terms(ev, ts, f, lo, hi, step.cwiseAbs(), o.holdout_evaluations);
      xf = f.x;
    }
    const Vec mu = ev.mu(ts, xf);
    fr.scheme = fold.scheme, fr.name = fold.name;
    fr.n_train = int(fold.train.size()), fr.n_test = int(fold.test.size());
    fr.values.assign(xf.data(), xf.data() + xf.size());
    fr.rmse_train = rmse_of(pts, mu, fold.train);
    fr.rmse_test = rmse_of(pts, mu, fold.test);
    fr.rmse_test_in_sample = rmse_of(pts, mu_all, fold.test);
    for (int i : fold.test) fr.chi2_test += std::pow((pts[i].measured - mu[i]) / pts[i].sigma, 2);
    fr.evaluations = ev.count();
    h.evaluations += ev.count();
    h.chi2_heldout += fr.chi2_test;
    chi2[fold.scheme] += fr.chi2_test;
    pooled[fold.scheme].first += fr.rmse_test * fr.rmse_test * fr.n_test;
    pooled[fold.scheme].second += fr.n_test;
    pooled_in[fold.scheme].first += fr.rmse_test_in_sample * fr.rmse_test_in_sample * fr.n_test;
    pooled_in[fold.scheme].second += fr.n_test;
    h.folds.push_back(fr);
  }
  auto root = [](const std::pair<double, int>& p) { return p.second ? std::sqrt(p.first / p.second) : -1.0; };
  if (pooled.count("angle"))
    h.rmse_angle = root(pooled["angle"]), h.rmse_angle_in_sample = root(pooled_in["angle"]);
  if (pooled.count("device"))
    h.rmse_device = root(pooled["device"]), h.rmse_device_in_sample = root(pooled_in["device"]);
  if (chi2.count("angle")) h.chi2_angle = chi2["angle"];
  if (chi2.count("device")) h.chi2_device = chi2["device"];
  h.evaluations += all.count();
  return h;
}

}  // namespace discovery

HoldoutSummary validate_holdout(const ModelSpec& base, const std::vector<FitPoint>& points,
                                const DiscoveryOptions& options) {
  using namespace discovery;
  DiscoveryOptions o = options;
  if (!o.cache) o.cache = std::make_shared<EvaluationCache>();
  if (o.holdout.empty()) o.holdout = {"angle", "device"};
  DiscoveryResult R = start_result(base, points, o);
  std::vector<Term> terms;
  for (const auto& f : o.free) terms.push_back(free_term(free_parameter(base, f)));
  Evaluator ev(base, R.points, o);
  State s;
  for (auto& t : terms) s.cur.push_back(&t);
  s.x = concat_vec(s.cur, &Term::neutral);
  s.r = ev.r(s.cur, s.x);
  recalibrate(ev, s, o, R);
  std::string label = base.name;
  for (std::size_t i = 0; i < o.free.size(); ++i) label += (i ? ", " : " (fitted: ") + o.free[i];
  if (!o.free.empty()) label += ")";
  HoldoutSummary h = holdout(base, R.points, s.cur, s.x, holdout_folds(R.points, o.holdout), o, label);
  h.evaluations += ev.count();
  return h;
}

}  // namespace traction
