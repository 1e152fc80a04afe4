// The naming rule's recovery ceiling on a data grid (include/traction/naming.hpp):
// exact linear fits of every candidate to y = Δy_truth + N(0, I), then the rule.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/naming.hpp"

namespace traction {

double RecoveryCeiling::rate(int truth) const {
  if (draws <= 0) return 0.0;
  if (truth >= 0) return double(named.at(std::size_t(truth))) / draws;
  int any = 0;
  for (int x : named) any += x;
  return double(any) / draws;
}

RecoveryCeiling recovery_ceiling(const std::vector<CeilingCandidate>& candidates, int truth,
                                 const std::vector<double>& truth_change, int draws, std::uint64_t seed,
                                 const NamingRule& rule) {
  if (candidates.empty()) throw std::invalid_argument("recovery_ceiling: no candidates");
  const std::size_t n = candidates.front().change.size();
  for (const auto& c : candidates) {
    if (c.change.size() != n)
      throw std::invalid_argument("recovery_ceiling: candidate '" + c.name + "' has " +
                                  std::to_string(c.change.size()) + " outputs, expected " +
                                  std::to_string(n));
    if (!(c.amplitude_min <= c.amplitude_max))
      throw std::invalid_argument("recovery_ceiling: candidate '" + c.name + "': empty amplitude range [" +
                                  std::to_string(c.amplitude_min) + ", " + std::to_string(c.amplitude_max) +
                                  "]");
  }
  if (!truth_change.empty() && truth_change.size() != n)
    throw std::invalid_argument("recovery_ceiling: the truth's change has " +
                                std::to_string(truth_change.size()) + " outputs, expected " +
                                std::to_string(n));
  if (truth < -1 || truth >= int(candidates.size()))
    throw std::invalid_argument("recovery_ceiling: truth index " + std::to_string(truth) +
                                " out of range [-1, " + std::to_string(candidates.size() - 1) + "]");
  const int m = int(candidates.size());
  std::vector<double> norm2(std::size_t(m), 0.0);
  for (int c = 0; c < m; ++c)
    for (double v : candidates[std::size_t(c)].change) norm2[std::size_t(c)] += v * v;
  std::vector<int> k(std::size_t(m), 1);
  std::vector<bool> on_bound;
  for (const auto& c : candidates) on_bound.push_back(c.on_bound_null);

  RecoveryCeiling out;
  out.draws = draws;
  out.named.assign(std::size_t(m), 0);
  NormalStream noise(seed);
  std::vector<double> y(n), chi2(static_cast<std::size_t>(m));
  for (int d = 0; d < draws; ++d) {
    double chi2_0 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      y[i] = (truth_change.empty() ? 0.0 : truth_change[i]) + noise.next();
      chi2_0 += y[i] * y[i];
    }
    for (int c = 0; c < m; ++c) {
      const auto& s = candidates[std::size_t(c)].change;
      double sy = 0.0;
      for (std::size_t i = 0; i < n; ++i) sy += s[i] * y[i];
      // |y - a s|² is smallest at a = s·y / |s|², kept inside the amplitude range.
      const double a = norm2[std::size_t(c)] > 0
                           ? std::clamp(sy / norm2[std::size_t(c)], candidates[std::size_t(c)].amplitude_min,
                                        candidates[std::size_t(c)].amplitude_max)
                           : 0.0;
      chi2[std::size_t(c)] = chi2_0 - (2.0 * a * sy - a * a * norm2[std::size_t(c)]);
    }
    const NamingDecision dec = naming_decision(chi2_0, 0, chi2, k, on_bound, int(n), rule);
    if (dec.named >= 0) {
      ++out.named[std::size_t(dec.named)];
    } else if (dec.passing.empty()) {
      ++out.none;
    } else if (truth >= 0 &&
               std::find(dec.ambiguous.begin(), dec.ambiguous.end(), truth) != dec.ambiguous.end()) {
      ++out.ambiguous_with_truth;
    } else {
      ++out.ambiguous_without_truth;
    }
  }
  return out;
}

}  // namespace traction
