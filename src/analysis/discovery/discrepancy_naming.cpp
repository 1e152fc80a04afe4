// Step 5 of the discrepancy workflow: the naming rule (include/traction/naming.hpp).
#include <algorithm>
#include <numeric>

#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/naming.hpp"

namespace traction {

NamingDecision naming_decision(double chi2_0, int q, const std::vector<double>& chi2,
                               const std::vector<int>& k, const std::vector<bool>& on_bound, int n,
                               const NamingRule& rule) {
  NamingDecision d;
  const int m = int(chi2.size());
  if (m == 0) return d;
  int best = 0;
  for (int c = 1; c < m; ++c)
    if (chi2[c] < chi2[best]) best = c;
  if (rule.estimate_dispersion) d.phi = std::max(1.0, chi2[best] / std::max(1, n - q - k[best]));
  d.p.resize(m), d.aicc.resize(m), d.lrt.resize(m);
  for (int c = 0; c < m; ++c) {
    d.lrt[c] = std::max(0.0, chi2_0 - chi2[c]) / d.phi;
    d.p[c] = lrt_p_value(d.lrt[c], k[c], on_bound[c]);
    d.aicc[c] = aicc(chi2[c] / d.phi, q + k[c], n);
  }
  d.p_holm = holm_adjust(d.p);
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d.aicc[a] < d.aicc[b]; });
  for (int c : order)
    if (d.p_holm[c] <= rule.alpha) d.passing.push_back(c);
  if (d.passing.empty()) return d;
  const int c1 = d.passing.front();
  const double runner = m > 1 ? (order[0] == c1 ? d.aicc[order[1]] : d.aicc[order[0]]) : 1e300;
  if (order[0] == c1 && runner - d.aicc[c1] >= rule.min_delta_aicc) {
    d.named = c1;
    return d;
  }
  for (int c : order)
    if (d.aicc[c] - d.aicc[order[0]] < rule.min_delta_aicc && (d.p_holm[c] <= rule.alpha || c == order[0]))
      d.ambiguous.push_back(c);
  return d;
}

}  // namespace traction
