// Internal to the discrepancy workflow (src/core/discrepancy*.cpp): parameter
// blocks ("terms"), the memoised grid evaluator, the bounded linear least squares
// and the fits with real evaluations. Not installed.
#pragma once
#include <Eigen/Dense>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "traction/analysis/discrepancy.hpp"

namespace traction::discovery {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

/// A block of parameters that changes a spec: a base free parameter (1 value)
/// or an effect (its parameters).
struct Term {
  std::string label;
  EffectPtr effect;  // null for a base parameter
  FreeParameter free;
  std::vector<std::string> names;
  std::vector<double> lo, hi, neutral, step;
  bool on_bound_null = false;
  int size() const { return int(names.size()); }
  void apply(ModelSpec& s, const double* v) const {
    if (effect)
      apply_effect(s, *effect, std::vector<double>(v, v + size()));
    else
      free.apply(s, v[0]);
  }
};

Term effect_term(const EffectPtr& e);
Term free_term(const FreeParameter& f);

using Terms = std::vector<const Term*>;

class Evaluator {
 public:
  Evaluator(const ModelSpec& base, const std::vector<FitPoint>& pts, const DiscoveryOptions& o)
      : base_(base), pts_(pts), o_(o), y_(pts.size()), sigma_(pts.size()) {
    std::ostringstream k;
    k << base.name << "|" << o.predict.engine << "|" << o.predict.protocol.name << "|" << o.predict.force
      << "|" << bool(o.predictor) << "|";
    for (std::size_t i = 0; i < pts.size(); ++i) {
      y_[i] = pts[i].measured;
      sigma_[i] = pts[i].sigma;
      k << pts[i].device << pts[i].side << pts[i].segment << pts[i].angle_deg << ";";
    }
    prefix_ = k.str();
  }
  Vec mu(const Terms& ts, const Vec& x) {
    std::ostringstream key;
    key.precision(17);
    ModelSpec s = base_;
    int k = 0;
    for (auto* t : ts) {
      key << t->label << "=";
      for (int i = 0; i < t->size(); ++i) key << x[k + i] << ",";
      key << ";";
      t->apply(s, x.data() + k);
      k += t->size();
    }
    {
      std::lock_guard lock(mu_);
      if (auto it = cache_.find(key.str()); it != cache_.end()) return it->second;
    }
    if (o_.cache) {
      std::lock_guard lock(o_.cache->mu);
      if (auto it = o_.cache->values.find(prefix_ + key.str()); it != o_.cache->values.end()) {
        Vec v = Eigen::Map<const Vec>(it->second.data(), Eigen::Index(it->second.size()));
        std::lock_guard l2(mu_);
        cache_[key.str()] = v;
        return v;
      }
    }
    const std::vector<double> p = o_.predictor ? o_.predictor(s, pts_) : predict(s, pts_, o_.predict);
    Vec v = Eigen::Map<const Vec>(p.data(), Eigen::Index(p.size()));
    if (o_.cache) {
      std::lock_guard lock(o_.cache->mu);
      o_.cache->values[prefix_ + key.str()] = p;
    }
    std::lock_guard lock(mu_);
    ++count_;
    cache_[key.str()] = v;
    return v;
  }
  ModelSpec spec(const Terms& ts, const Vec& x) const {
    ModelSpec s = base_;
    int k = 0;
    for (auto* t : ts) {
      t->apply(s, x.data() + k);
      k += t->size();
    }
    return s;
  }
  Vec r(const Terms& ts, const Vec& x) { return ((y_ - mu(ts, x)).array() / sigma_.array()).matrix(); }
  Vec to_mu(const Vec& r) const { return y_ - (r.array() * sigma_.array()).matrix(); }
  const Vec& y() const { return y_; }
  const Vec& sigma() const { return sigma_; }
  int count() const { return count_; }

 private:
  const ModelSpec& base_;
  const std::vector<FitPoint>& pts_;
  const DiscoveryOptions& o_;
  Vec y_, sigma_;
  std::mutex mu_;
  std::map<std::string, Vec> cache_;
  std::string prefix_;
  int count_ = 0;
};

Vec concat_vec(const Terms& ts, auto field) {
  std::vector<double> v;
  for (auto* t : ts)
    for (double a : (t->*field)) v.push_back(a);
  return Eigen::Map<Vec>(v.data(), Eigen::Index(v.size()));
}

/// min |r - J d|^2 subject to lo <= x + d <= hi (small active-set solver).
Vec bounded_ls(const Mat& J, const Vec& r, const Vec& x, const Vec& lo, const Vec& hi);

struct Fit {
  Vec x, r;
  Mat J;
  double chi2 = 0;
  int evals = 0;
  bool refined = false;
};

/// Gauss–Newton from the signature Jacobian, refined by real evaluations with
/// Broyden updates and a trust factor (no derivative evaluations).
Fit fit_terms(Evaluator& ev, const Terms& ts, Fit f, const Vec& lo, const Vec& hi, const Vec& scale,
              int max_evals);

/// Finite-difference columns of J (d r / d x is minus these: J = d(mu/sigma)/dx).
Mat jacobian(Evaluator& ev, const Terms& ts, const Vec& x, const Vec& r0, const Vec& step, const Vec& lo,
             const Vec& hi);

/// A signature column (r0 - r(x + h e_col)) / h with the step h adapted to the
/// noise: starting from the declared step (its sign gives the direction), h is
/// rescaled (secant on log |change|^2 against log h, at most `max_extra` more
/// evaluations) until the standardised change |r0 - r(x + h e_col)|^2 is within
/// a factor 2 of `lambda`, keeping h between |declared| / 20 and the bound. A
/// finite difference is only informative about the change the data can detect:
/// a declared step far larger than that (small noise) averages a nonlinear
/// response over a range the fit never visits, one far smaller (large noise)
/// extrapolates it. lambda <= 0: the declared step as it is.
struct SignatureColumn {
  double step = 0.0;
  Vec column;
  int evaluations = 0;
};
SignatureColumn adapted_signature(Evaluator& ev, const Terms& ts, const Vec& x, const Vec& r0, int col,
                                  double declared, double lo, double hi, double lambda, int max_extra = 3);

/// Fits a one-parameter candidate (the last entry of `start.x`; the others are
/// the current parameters, moved linearly by their columns of `start.J`) with
/// real evaluations, from the linearised optimum `d_lin` (offset from the
/// neutral value). Strongly nonlinear responses (e.g. shear unlocking: the
/// change grows like |d|^2 to |d|^5) defeat a Gauss–Newton/secant step from the
/// neutral value, so this is a root-find of the amplitude
///   w(theta) = <P r0, P D(theta)> / |P D(theta)|^2 = 1,
/// D(theta) = r0 - r(theta) the change the effect makes, P the projection off
/// the current parameters' columns: w is the multiple of that change the data
/// ask for; secant steps on log w against log |theta - neutral| (exact for a
/// power-law response), kept inside the bracket and the bounds. The best real
/// χ² seen is kept. w = 1 is the optimum only for a response linear in theta,
/// so the evaluations left then take secant Gauss–Newton steps on the profile
/// χ² through the best probe and its nearest neighbour while they predict a
/// fall of at least one unit (a saturating response, such as a follower
/// preload's, otherwise stops far short). With current parameters, the last
/// evaluations polish the joint fit by fit_terms. The returned J's last column is the chord through
/// the two evaluations nearest the optimum. `sig_step` != 0: the last column of
/// start.J is the signature (r0 - r(neutral + sig_step)) / sig_step, whose
/// evaluation then serves as a first probe.
Fit fit_one_parameter(Evaluator& ev, const Terms& ts, const Fit& start, const Vec& lo, const Vec& hi,
                      const Vec& scale, double d_lin, int max_evals, double sig_step = 0.0);

}  // namespace traction::discovery
