// Step 5 of the discrepancy workflow: the naming rule on a round's fits
// (naming_decision(): boundary-corrected, Holm-corrected LRT and ΔAICc >= 2
// on the quasi-likelihood scale), the candidate table, and the check of a
// name by a parametric (linearised) bootstrap.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "discovery_steps.hpp"

namespace traction::discovery {

NamingDecision decide(const Evaluator& ev, const State& s, Screen& sc, const DiscoveryOptions& o) {
  const int n = int(s.r.size()), q = int(s.x.size());
  const double chi2_cur = s.r.squaredNorm();
  std::vector<double> chi2s;
  std::vector<int> ks;
  std::vector<bool> ob;
  for (auto& c : sc.cands) {
    chi2s.push_back(c.fit.chi2);
    ks.push_back(c.term->size());
    ob.push_back(c.term->on_bound_null);
  }
  const NamingDecision dec = naming_decision(chi2_cur, q, chi2s, ks, ob, n, naming_rule(o));
  const double best = *std::min_element(dec.aicc.begin(), dec.aicc.end());
  double wsum = std::exp(-0.5 * (aicc(chi2_cur / dec.phi, q, n) - best));
  for (std::size_t i = 0; i < sc.cands.size(); ++i) {
    auto& f = sc.table[i];
    auto& c = sc.cands[i];
    f.refined = c.fit.refined;
    f.evaluations = c.fit.evals;
    f.values.assign(c.fit.x.data() + q, c.fit.x.data() + c.fit.x.size());
    f.chi2 = c.fit.chi2;
    f.gain = chi2_cur - c.fit.chi2;
    f.lrt = dec.lrt[i];
    f.p = dec.p[i];
    f.p_holm = dec.p_holm[i];
    f.aicc = dec.aicc[i];
    f.bic = c.fit.chi2 / dec.phi + (q + c.term->size()) * std::log(double(n));
    f.passes = dec.p_holm[i] <= o.alpha;
    for (int j = 0; j < c.term->size(); ++j) {
      const double span = c.term->hi[j] - c.term->lo[j];
      f.on_bound = f.on_bound || f.values[j] <= c.term->lo[j] + 1e-3 * span ||
                   f.values[j] >= c.term->hi[j] - 1e-3 * span;
    }
    const Vec mu = ev.to_mu(c.fit.r);
    f.predicted.assign(mu.data(), mu.data() + n);
    wsum += std::exp(-0.5 * (f.aicc - best));
  }
  for (auto& f : sc.table) f.weight = std::exp(-0.5 * (f.aicc - best)) / wsum;
  return dec;
}

double bootstrap_frequency(const Evaluator& ev, const State& s, const Screen& sc, const NamingDecision& dec,
                           int round, const DiscoveryOptions& o) {
  if (o.bootstrap <= 0) return 1.0;
  const int n = int(s.r.size()), q = int(s.x.size());
  std::vector<int> ks;
  std::vector<bool> ob;
  for (auto& c : sc.cands) ks.push_back(c.term->size()), ob.push_back(c.term->on_bound_null);
  NormalStream ns(o.seed * 1000003ull + round);
  const Vec mu_w = ev.to_mu(sc.cands[dec.named].fit.r);
  const Vec mu_0 = ev.to_mu(s.r);
  int hits = 0;
  for (int b = 0; b < o.bootstrap; ++b) {
    Vec eps(n);
    for (int i = 0; i < n; ++i) eps[i] = ns.next();
    auto refit = [&](const Vec& mu_m, const Mat& J, const Vec& xm, const Vec& lo, const Vec& hi) {
      const Vec rs = ((mu_w - mu_m).array() / ev.sigma().array()).matrix() + eps;
      if (J.cols() == 0) return rs.squaredNorm();
      const Vec d = bounded_ls(J, rs, xm, lo, hi);
      return (rs - J * d).squaredNorm();
    };
    const double c0 = refit(mu_0, sc.Jc, s.x, sc.lo, sc.hi);
    std::vector<double> cs;
    for (auto& c : sc.cands) cs.push_back(refit(ev.to_mu(c.fit.r), c.fit.J, c.fit.x, c.lo, c.hi));
    hits += naming_decision(c0, q, cs, ks, ob, n, naming_rule(o)).named == dec.named;
  }
  return double(hits) / o.bootstrap;
}

std::vector<CandidateFit> by_aicc(const std::vector<CandidateFit>& table) {
  std::vector<int> idx(table.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return table[a].aicc < table[b].aicc; });
  std::vector<CandidateFit> out;
  for (int i : idx) out.push_back(table[i]);
  return out;
}

}  // namespace traction::discovery
