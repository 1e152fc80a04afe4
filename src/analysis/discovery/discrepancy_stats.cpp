// Statistics of the discrepancy workflow: chi-square tails and quantiles, the
// boundary-corrected LRT (Self & Liang 1987), Holm's step-down, AICc; and the
// deterministic normal stream of the synthetic data.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "traction/analysis/discrepancy.hpp"
#include "traction/model/geometry.hpp"

namespace traction {

namespace {

// Regularised lower incomplete gamma P(a, x) (series / continued fraction).
double gamma_p(double a, double x) {
  if (x <= 0) return 0.0;
  const double gln = std::lgamma(a);
  if (x < a + 1.0) {
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < 1000; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return sum * std::exp(-x + a * std::log(x) - gln);
  }
  double b = x + 1.0 - a, c = 1.0 / 1e-300, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return 1.0 - std::exp(-x + a * std::log(x) - gln) * h;
}

}  // namespace

double chi2_sf(double x, int k) {
  if (!(x > 0)) return 1.0;
  if (k <= 0) return 0.0;
  if (k == 1) return std::erfc(std::sqrt(x / 2.0));
  return std::clamp(1.0 - gamma_p(0.5 * k, 0.5 * x), 0.0, 1.0);
}

double chi2_quantile(double p, int k) {
  double lo = 0.0, hi = std::max(10.0, 10.0 * k);
  while (1.0 - chi2_sf(hi, k) < p) hi *= 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (1.0 - chi2_sf(mid, k) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double lrt_p_value(double t, int k, bool on_bound) {
  if (!(t > 0)) return 1.0;
  if (!on_bound) return chi2_sf(t, k);
  const double lower = k - 1 <= 0 ? 0.0 : chi2_sf(t, k - 1);  // χ²_0 is a point mass at 0
  return 0.5 * lower + 0.5 * chi2_sf(t, k);
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> adj(m, 1.0);
  double run = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    run = std::max(run, std::min(1.0, double(m - i) * p[order[i]]));
    adj[order[i]] = run;
  }
  return adj;
}

std::vector<bool> holm_reject(const std::vector<double>& p, double alpha) {
  const auto adj = holm_adjust(p);
  std::vector<bool> r(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) r[i] = adj[i] <= alpha;
  return r;
}

double aicc(double chi2, int k, int n) {
  const double corr = (n - k - 1 > 0) ? 2.0 * k * (k + 1) / double(n - k - 1) : 1e9;
  return chi2 + 2.0 * k + corr;
}

double NormalStream::uniform() {
  s_ += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = s_;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (double(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double NormalStream::next() {
  if (has_) {
    has_ = false;
    return spare_;
  }
  const double u1 = uniform(), u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1)), t = 2.0 * kPi * u2;
  spare_ = r * std::sin(t);
  has_ = true;
  return r * std::cos(t);
}

}  // namespace traction
