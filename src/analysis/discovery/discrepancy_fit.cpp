// Fitting pieces of the discrepancy workflow: terms, bounded least squares,
// Gauss–Newton/Broyden fits with real evaluations (see discrepancy_fit.hpp).
#include "discrepancy_fit.hpp"

#include <algorithm>
#include <cmath>

namespace traction::discovery {

namespace {
/// The one-parameter fit's polish stops when a secant step predicts a fall of
/// the profile χ² smaller than this [chosen]: one unit of χ² is the 68%
/// profile interval's half-width, below what the naming tests resolve.
constexpr double kPolishChi2 = 1.0;
}  // namespace

Term effect_term(const EffectPtr& e) {
  Term t;
  t.label = e->name();
  t.effect = e;
  for (const auto& p : e->parameters()) {
    t.names.push_back(e->name() + "." + p.name);
    t.lo.push_back(p.lower);
    t.hi.push_back(p.upper);
    t.neutral.push_back(p.neutral);
    t.step.push_back(p.step);
    t.on_bound_null = t.on_bound_null || p.neutral_on_bound();
  }
  return t;
}

Term free_term(const FreeParameter& f) {
  Term t;
  t.label = f.name;
  t.free = f;
  t.names = {f.name};
  t.lo = {f.lower};
  t.hi = {f.upper};
  t.neutral = {f.initial};
  double st = f.step != 0 ? f.step : 0.05 * (f.upper - f.lower);
  if (f.initial + st > f.upper) st = -st;
  t.step = {st};
  return t;
}

Vec bounded_ls(const Mat& J, const Vec& r, const Vec& x, const Vec& lo, const Vec& hi) {
  const int p = int(J.cols());
  if (p == 0) return Vec();
  std::vector<int> state(p, 0);
  Vec d = Vec::Zero(p);
  const double ridge = 1e-10 * std::max(1e-30, (J.transpose() * J).diagonal().maxCoeff());
  for (int it = 0; it < 4 * p + 4; ++it) {
    Vec fixed = Vec::Zero(p);
    std::vector<int> F;
    for (int j = 0; j < p; ++j) {
      if (state[j] < 0)
        fixed[j] = lo[j] - x[j];
      else if (state[j] > 0)
        fixed[j] = hi[j] - x[j];
      else
        F.push_back(j);
    }
    d = fixed;
    if (!F.empty()) {
      Mat JF(J.rows(), F.size());
      for (std::size_t a = 0; a < F.size(); ++a) JF.col(a) = J.col(F[a]);
      const Vec rr = r - J * fixed;
      Mat A = JF.transpose() * JF;
      A.diagonal().array() += ridge;
      const Vec dF = A.ldlt().solve(JF.transpose() * rr);
      for (std::size_t a = 0; a < F.size(); ++a) d[F[a]] = dF[a];
    }
    bool changed = false;
    for (int j : F) {
      if (x[j] + d[j] < lo[j] - 1e-15)
        state[j] = -1, changed = true;
      else if (x[j] + d[j] > hi[j] + 1e-15)
        state[j] = 1, changed = true;
    }
    if (changed) continue;
    const Vec g = J.transpose() * (r - J * d);
    for (int j = 0; j < p; ++j)
      if ((state[j] < 0 && g[j] > 1e-12) || (state[j] > 0 && g[j] < -1e-12)) state[j] = 0, changed = true;
    if (!changed) break;
  }
  for (int j = 0; j < p; ++j) d[j] = std::clamp(x[j] + d[j], lo[j], hi[j]) - x[j];
  return d;
}

Fit fit_terms(Evaluator& ev, const Terms& ts, Fit f, const Vec& lo, const Vec& hi, const Vec& scale,
              int max_evals) {
  f.chi2 = f.r.squaredNorm();
  double tau = 1.0;
  for (int e = 0; e < max_evals; ++e) {
    Vec d = bounded_ls(f.J, f.r, f.x, lo, hi) * tau;
    const Vec dn = (d.array() / scale.array()).matrix();
    if (dn.norm() < 1e-4) break;
    const Vec xn = f.x + d;
    Vec rn;
    try {
      rn = ev.r(ts, xn);
    } catch (const std::exception&) {  // an invalid or diverging model: a rejected step
      ++f.evals;
      tau *= 0.35;
      continue;
    }
    ++f.evals;
    f.refined = true;
    // Broyden in normalised coordinates: r(x + d) ~ r(x) - J d.
    Mat Jn = f.J * scale.asDiagonal();
    Jn += ((f.r - rn) - Jn * dn) * dn.transpose() / dn.squaredNorm();
    f.J = Jn * scale.cwiseInverse().asDiagonal();
    const double c2 = rn.squaredNorm();
    if (c2 < f.chi2) {
      const double gain = f.chi2 - c2;
      f.x = xn, f.r = rn, f.chi2 = c2;
      tau = std::min(1.0, 2 * tau);
      if (gain < 1e-4 * (1.0 + c2)) break;
    } else {
      tau *= 0.35;
    }
  }
  return f;
}

Mat jacobian(Evaluator& ev, const Terms& ts, const Vec& x, const Vec& r0, const Vec& step, const Vec& lo,
             const Vec& hi) {
  Mat J(r0.size(), x.size());
  for (int j = 0; j < x.size(); ++j) {
    Vec xp = x;
    double h = step[j];
    if (xp[j] + h > hi[j] || xp[j] + h < lo[j]) h = -h;
    xp[j] += h;
    J.col(j) = (r0 - ev.r(ts, xp)) / h;
  }
  return J;
}

SignatureColumn adapted_signature(Evaluator& ev, const Terms& ts, const Vec& x, const Vec& r0, int col,
                                  double declared, double lo, double hi, double lambda, int max_extra) {
  const double dir = declared > 0 ? 1.0 : -1.0;
  const double room = dir > 0 ? hi - x[col] : x[col] - lo;  // distance to the bound in the step's direction
  const double h_min = std::abs(declared) / 20.0, h_max = std::max(room, h_min);
  SignatureColumn best;
  double best_miss = 1e300, h_prev = 0.0, l_prev = 0.0;
  double h = std::abs(declared);
  for (int k = 0; k <= max_extra; ++k) {
    Vec xp = x;
    xp[col] += dir * h;
    Vec rp;
    try {
      rp = ev.r(ts, xp);
    } catch (const std::exception&) {
      if (k == 0) throw;  // the declared step itself fails: the caller reports it
      break;              // keep the best step so far
    }
    ++best.evaluations;
    const Vec c = (r0 - rp) / (dir * h);
    const double l = (r0 - rp).squaredNorm();
    const double miss = l > 0 && lambda > 0 ? std::abs(std::log(l / lambda)) : 1e300;
    if (k == 0 || miss < best_miss) best_miss = miss, best.step = dir * h, best.column = c;
    if (lambda <= 0 || miss <= std::log(2.0)) break;
    // Next step: secant on log l against log h (l ~ h^2 for a linear response).
    double expo = 2.0;
    if (k > 0 && l > 0 && l_prev > 0 && h != h_prev) expo = std::log(l / l_prev) / std::log(h / h_prev);
    if (!(expo > 0.2)) expo = 2.0;
    const double hn = l > 0 ? std::clamp(h * std::pow(lambda / l, 1.0 / expo), h_min, h_max) : h_max;
    if (std::abs(hn - h) <= 1e-9 * h_max) break;  // at a limit of the step range
    h_prev = h, l_prev = l, h = hn;
  }
  return best;
}

Fit fit_one_parameter(Evaluator& ev, const Terms& ts, const Fit& start, const Vec& lo, const Vec& hi,
                      const Vec& scale, double d_lin, int max_evals, double sig_step) {
  const int q = int(start.x.size()) - 1;
  const double th0 = start.x[q];
  const Vec& r0 = start.r;
  const Mat Jc = start.J.leftCols(q);
  Mat Q;
  if (q > 0) {
    Eigen::HouseholderQR<Mat> qr(Jc);
    Q = qr.householderQ() * Mat::Identity(r0.size(), q);
  }
  auto project = [&](const Vec& v) -> Vec { return q > 0 ? Vec(v - Q * (Q.transpose() * v)) : v; };
  const Vec pr0 = project(r0);
  Fit f = start;
  f.chi2 = r0.squaredNorm();
  const double dir = d_lin > 0 ? 1.0 : -1.0;
  const double u_max = dir > 0 ? hi[q] - th0 : th0 - lo[q];
  if (d_lin == 0.0 || !(u_max > 0)) return f;
  const int search = q > 0 ? std::max(1, max_evals - 2) : max_evals;  // the rest polishes the joint fit
  struct Probe {
    double theta;
    Vec r;  // real residual
  };
  std::vector<Probe> probes{{th0, r0}};
  Vec x_best = start.x, r_best_real = r0;
  double chi2_best = f.chi2;  // of the profile (current parameters moved linearly)
  double u = std::min(std::abs(d_lin), u_max), u_lo = 0.0, u_hi = 1e300;
  double prev_u = -1.0, prev_lw = 0.0;
  if (sig_step * dir > 0) {
    // The signature's evaluation is a probe on this side: r(theta0 + h) = r0 - J_q h.
    const Vec rs = r0 - start.J.col(q) * sig_step;
    probes.push_back({th0 + sig_step, rs});
    const Vec D = project(r0 - rs);
    const double w = D.squaredNorm() > 0 ? pr0.dot(D) / D.squaredNorm() : 0.0;
    if (w > 0) prev_u = std::abs(sig_step), prev_lw = std::log(w);
    (w > 1.0 ? u_lo : u_hi) = std::abs(sig_step);
  }
  // One real evaluation at theta: kept as a probe, and as the best when its
  // profile χ² (the current parameters moved linearly, within their bounds)
  // is the lowest seen. False when the model is invalid or diverges there.
  int used = 0;
  auto evaluate = [&](const Vec& xt, Vec& rt) -> bool {
    ++f.evals, ++used;
    try {
      rt = ev.r(ts, xt);
    } catch (const std::exception&) {
      return false;
    }
    f.refined = true;
    probes.push_back({xt[q], rt});
    Vec rp = rt;
    Vec dx;
    if (q > 0) {
      dx = bounded_ls(Jc, rt, start.x.head(q), lo.head(q), hi.head(q));
      rp = rt - Jc * dx;
    }
    const double c2 = rp.squaredNorm();
    if (c2 < chi2_best) {
      chi2_best = c2;
      x_best = xt;
      if (q > 0) x_best.head(q) += dx;
      r_best_real = rt;
      f.x = x_best, f.r = rp, f.chi2 = c2;
    }
    return true;
  };
  auto nearest_to_best = [&]() -> const Probe* {
    const Probe* other = nullptr;
    for (const auto& p : probes)
      if (p.theta != x_best[q] &&
          (!other || std::abs(p.theta - x_best[q]) < std::abs(other->theta - x_best[q])))
        other = &p;
    return other;
  };
  while (used < search) {
    Vec xt = start.x;
    xt[q] = th0 + dir * u;
    if (u >= u_max) xt[q] = dir > 0 ? hi[q] : lo[q];
    Vec rt;
    if (!evaluate(xt, rt)) {  // an invalid or diverging model: look closer to the neutral value
      u_hi = std::min(u_hi, u);
      u = u_lo > 0 ? std::sqrt(u_lo * u) : u / 3.0;
      continue;
    }
    const Vec D = project(r0 - rt);
    const double dd = D.squaredNorm();
    const double w = dd > 0 ? pr0.dot(D) / dd : 0.0;
    if (w > 1.0)
      u_lo = std::max(u_lo, u);
    else
      u_hi = std::min(u_hi, u);
    if (w > 0 && std::abs(std::log(w)) < 0.05) break;  // the change matches the data's demand within 5%
    if (u >= u_max && w > 1.0) break;                  // the optimum is on (or beyond) the bound
    double un = -1.0;
    if (w > 0) {
      const double lw = std::log(w);
      double slope = -1.0;  // w ~ 1/u for a linear response
      if (prev_u > 0 && prev_u != u) {
        const double s = (lw - prev_lw) / (std::log(u) - std::log(prev_u));
        if (s < -0.05) slope = s;
      }
      un = u * std::exp(-lw / slope);
      prev_u = u, prev_lw = lw;
    }
    un = std::min(un, u_max);
    if (!(un > u_lo && un < u_hi))
      un = u_hi < 1e300 ? (u_lo > 0 ? std::sqrt(u_lo * u_hi) : u_hi / 3.0) : u_max;
    if (std::abs(un - u) <= 1e-6 * u_max) break;
    u = un;
  }
  // Polish on the profile χ² itself. w = 1 says the chord from the neutral
  // value matches the data's demand, which is the least-squares optimum only
  // for a response linear in theta: a saturating one (a follower preload does
  // most of its work in the first 30 N of 120) stops far short. Secant
  // Gauss–Newton steps through the best probe and its nearest neighbour,
  // inside the bounds, while they predict a fall of at least kPolishChi2.
  // Beyond a saturating response's knee the secant through the knee is too
  // steep and its steps too short, so after a step that lowered χ² by at
  // least kPolishChi2 the next one the same way is at least twice as long (an
  // expanding search), but never past a probe on that side: a worse probe
  // there brackets the optimum. The polish has its own budget of max_evals:
  // it spends it only while χ² still falls.
  double last_step = 0.0;  // the previous polish step, if it lowered χ² by kPolishChi2 or more
  for (int k = 0; k < max_evals; ++k) {
    const Probe* nb = nearest_to_best();
    if (!nb) break;
    const double tb = x_best[q];
    const Vec g = project((nb->r - r_best_real) / (nb->theta - tb));  // d(residual)/d(theta)
    const Vec pb = project(r_best_real);
    const double gg = g.squaredNorm(), gr = g.dot(pb);
    const bool newton = gg > 0 && gr * gr / gg >= kPolishChi2;
    double step = newton ? -gr / gg : 0.0;
    if (last_step != 0.0 && step * last_step >= 0 && std::abs(step) < 2.0 * std::abs(last_step)) {
      step = 2.0 * last_step;
      for (const auto& p : probes)  // halfway to a probe beyond, at most
        if ((p.theta - tb) * step > 0 && std::abs(step) > 0.5 * std::abs(p.theta - tb))
          step = 0.5 * (p.theta - tb);
    }
    if (step == 0.0) break;
    Vec xt = start.x;
    xt[q] = std::clamp(tb + step, lo[q], hi[q]);
    if (xt[q] == tb) break;  // the step points out of the bounds
    bool seen = false;
    for (const auto& p : probes) seen = seen || p.theta == xt[q];
    Vec rt;
    const double before = chi2_best;
    if (seen || !evaluate(xt, rt)) break;
    last_step = chi2_best <= before - kPolishChi2 ? xt[q] - tb : 0.0;
  }
  if (const Probe* other = nearest_to_best())
    f.J.col(q) = (other->r - r_best_real) / (x_best[q] - other->theta);
  if (q > 0 && f.refined) {
    // Polish for real: from the best probe with the current parameters where they were.
    Fit g = f;
    g.x = start.x;
    g.x[q] = x_best[q];
    g.r = r_best_real;
    g.evals = 0;
    g = fit_terms(ev, ts, g, lo, hi, scale, std::max(1, max_evals - search));
    g.evals += f.evals;
    g.refined = true;
    return g;
  }
  return f;
}

}  // namespace traction::discovery
