// Step 5's interval: the 95% profile-likelihood interval of a named effect's
// parameter (Raue et al. 2009), from real evaluations at the interval ends
// (secant on the quadratic model); Wald for several parameters.
#include <algorithm>
#include <cmath>

#include "discovery_steps.hpp"

namespace traction::discovery {
namespace {

/// One end of the profile interval of parameter jj, from the Wald end `e`.
double profile_end(Evaluator& ev, const Candidate& win, int jj, double e, double target,
                   const DiscoveryOptions& o) {
  const Mat& J = win.fit.J;
  const int P = int(win.fit.x.size()), n = int(J.rows());
  const int j = jj - (P - win.term->size());
  const double th = win.fit.x[jj], lo = win.term->lo[j], hi = win.term->hi[j];
  // Profile: refit the others linearly at real evaluations of theta.
  std::vector<int> others;
  for (int a = 0; a < P; ++a)
    if (a != jj) others.push_back(a);
  Mat Jo(n, others.size());
  for (std::size_t a = 0; a < others.size(); ++a) Jo.col(a) = J.col(others[a]);
  Vec lo_o(others.size()), hi_o(others.size()), x_o(others.size());
  for (std::size_t a = 0; a < others.size(); ++a)
    lo_o[a] = win.lo[others[a]], hi_o[a] = win.hi[others[a]], x_o[a] = win.fit.x[others[a]];
  e = std::clamp(e, lo, hi);
  for (int it = 0; it < o.profile_evaluations && std::abs(e - th) > 1e-12; ++it) {
    Vec xe = win.fit.x;
    // linear guess of the others for theta = e
    Vec rg = win.fit.r - J.col(jj) * (e - th);
    Vec dO = others.empty() ? Vec() : bounded_ls(Jo, rg, x_o, lo_o, hi_o);
    for (std::size_t a = 0; a < others.size(); ++a) xe[others[a]] += dO[a];
    xe[jj] = e;
    const Vec re = ev.r(win.terms, xe);
    Vec x_oe(others.size());
    for (std::size_t a = 0; a < others.size(); ++a) x_oe[a] = xe[others[a]];
    const Vec d2 = others.empty() ? Vec() : bounded_ls(Jo, re, x_oe, lo_o, hi_o);
    const double c2 = others.empty() ? re.squaredNorm() : (re - Jo * d2).squaredNorm();
    const double rise = c2 - win.fit.chi2;
    if (rise <= 0) {
      e = std::clamp(th + 2.0 * (e - th), lo, hi);
      continue;
    }
    const double ne = std::clamp(th + (e - th) * std::sqrt(target / rise), lo, hi);
    if (std::abs(ne - e) < 1e-3 * (hi - lo)) {
      e = ne;
      break;
    }
    e = ne;
  }
  return e;
}

}  // namespace

std::vector<Interval> profile_intervals(Evaluator& ev, const Candidate& win, double phi, int q,
                                        const DiscoveryOptions& o) {
  const double target = chi2_quantile(0.95, 1) * phi;
  const int k = win.term->size(), P = q + k;
  const Mat& J = win.fit.J;
  const Mat H = J.transpose() * J;
  const Mat Hi = H.ldlt().solve(Mat::Identity(P, P));
  std::vector<Interval> out;
  for (int j = 0; j < k; ++j) {
    Interval iv;
    const int jj = q + j;
    const double th = win.fit.x[jj], lo = win.term->lo[j], hi = win.term->hi[j];
    const double se = std::sqrt(std::max(0.0, Hi(jj, jj)) * target);
    double ends[2] = {th - se, th + se};
    if (k == 1 && o.profile_evaluations > 0)
      for (double& e : ends) e = profile_end(ev, win, jj, e, target, o);
    iv.lower = std::clamp(std::min(ends[0], ends[1]), lo, hi);
    iv.upper = std::clamp(std::max(ends[0], ends[1]), lo, hi);
    iv.touches_lower = iv.lower <= lo + 1e-3 * (hi - lo);
    iv.touches_upper = iv.upper >= hi - 1e-3 * (hi - lo);
    out.push_back(iv);
  }
  return out;
}

}  // namespace traction::discovery
