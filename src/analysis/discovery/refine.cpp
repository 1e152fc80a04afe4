// Step 4 of the discrepancy workflow: fit the most promising candidates with
// real evaluations, until the refine_top best by the current estimate (real
// where refined, linearised otherwise) are all real fits: the decision then
// compares real fits only, whichever way a linearisation erred.
#include <algorithm>
#include <numeric>

#include "discovery_steps.hpp"

namespace traction::discovery {

void refine_candidate(Evaluator& ev, const State& s, const Screen& sc, Candidate& c,
                      const DiscoveryOptions& o) {
  const int n = int(s.r.size()), q = int(s.x.size());
  const double chi2_cur = s.r.squaredNorm();
  const double d_lin = c.fit.x[q] - c.term->neutral[0];  // the linearised fit's move of the first parameter
  Fit f;
  f.x = Vec(q + c.term->size());
  f.x << s.x, Eigen::Map<const Vec>(c.term->neutral.data(), c.term->size());
  f.r = s.r;
  f.chi2 = chi2_cur;
  f.J = Mat(n, q + c.term->size());
  f.J << sc.Jc, c.S;
  if (!(c.fit.chi2 < chi2_cur - 1e-9)) {  // no linearised gain: the neutral value is the fit (exact)
    c.fit = f;
    return;
  }
  if (o.log) o.log("  fitting " + c.term->label);
  c.fit = c.term->size() == 1 ? fit_one_parameter(ev, c.terms, f, c.lo, c.hi, c.scale, d_lin,
                                                  o.fit_evaluations, c.term->step[0])
                              : fit_terms(ev, c.terms, f, c.lo, c.hi, c.scale, o.fit_evaluations);
}

std::vector<int> refine(Evaluator& ev, const State& s, Screen& sc, const DiscoveryOptions& o) {
  auto& cands = sc.cands;
  std::vector<int> order(cands.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<bool> tried(cands.size(), false);
  auto by_chi2 = [&] {
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return cands[a].fit.chi2 < cands[b].fit.chi2; });
  };
  for (by_chi2();; by_chi2()) {
    int next = -1;
    for (int i = 0; i < int(order.size()) && i < o.refine_top; ++i)
      if (!tried[order[i]]) {
        next = order[i];
        break;
      }
    if (next < 0) break;
    tried[next] = true;
    refine_candidate(ev, s, sc, cands[next], o);
  }
  return order;
}

}  // namespace traction::discovery
