// Effect sizes and signature cosines of the hidden-effect benchmark (see the header).
#include "discovery_grid_size.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace traction::bench {

double noncentrality(const std::vector<double>& y, const std::vector<double>& y0, double sigma) {
  if (y.size() != y0.size()) throw std::invalid_argument("noncentrality: grids of different size");
  double l = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) l += std::pow((y[i] - y0[i]) / sigma, 2);
  return l;
}

namespace {

struct Probe {
  double u = 0.0, lambda = 0.0;  // u = |v - neutral|
  std::vector<double> y;
};

}  // namespace

EffectSize calibrate_effect_size(const ModelSpec& base, const Effect& e, const std::vector<double>& y0,
                                 double sigma, double lambda_target, const GridPredictor& predict,
                                 double tolerance, int max_evaluations) {
  const auto ps = e.parameters();
  if (ps.empty()) throw std::invalid_argument("effect '" + e.name() + "' has no parameter");
  const EffectParameter& p = ps[0];  // the benchmark sizes the first parameter; others stay neutral
  const double dir = p.step > 0 ? 1.0 : -1.0;
  const double bound = dir > 0 ? p.upper : p.lower;
  const double u_max = std::abs(bound - p.neutral);
  EffectSize r;
  r.effect = e.name();
  r.lambda_target = lambda_target;
  r.bound = bound;
  auto probe = [&](double u) {
    std::vector<double> v = neutral_values(e);
    v[0] = u >= u_max ? bound : p.neutral + dir * u;
    ModelSpec s = base;
    apply_effect(s, e, v);
    Probe q;
    q.u = u;
    q.y = predict(s);
    q.lambda = noncentrality(q.y, y0, sigma);
    ++r.evaluations;
    return q;
  };
  auto done = [&](const Probe& q) {
    r.value = q.u >= u_max ? bound : p.neutral + dir * q.u;
    r.lambda_actual = q.lambda;
    r.y = q.y;
    r.reachable = std::abs(q.lambda / lambda_target - 1.0) <= tolerance;
    return r;
  };
  const Probe at_bound = probe(u_max);
  r.lambda_at_bound = at_bound.lambda;
  if (at_bound.lambda < lambda_target * (1.0 - tolerance)) return done(at_bound);
  if (std::abs(at_bound.lambda / lambda_target - 1.0) <= tolerance) return done(at_bound);

  // Bracket: lambda(lo) < target < lambda(hi); lo = 0 (the base, lambda 0) to begin with.
  Probe lo, hi = at_bound;
  Probe prev = probe(std::min(std::abs(p.step), u_max));  // the signature step
  Probe best = prev;
  auto f = [&](const Probe& q) { return std::log(std::max(q.lambda, 1e-300) / lambda_target); };
  auto update = [&](const Probe& q) {
    if (q.lambda < lambda_target) {
      if (q.u > lo.u) lo = q;
    } else if (q.u < hi.u) {
      hi = q;
    }
    if (std::abs(f(q)) < std::abs(f(best))) best = q;
  };
  update(prev);
  // First guess: lambda ~ u^2 from the signature step.
  double u = prev.u * std::sqrt(lambda_target / std::max(prev.lambda, 1e-300));
  while (std::abs(best.lambda / lambda_target - 1.0) > tolerance && r.evaluations < max_evaluations) {
    if (!(u > lo.u && u < hi.u)) u = lo.u > 0 ? std::sqrt(lo.u * hi.u) : 0.5 * hi.u;  // bisection
    const Probe q = probe(u);
    update(q);
    // Secant on (log u, log lambda) through the newest two probes.
    const double slope = (f(q) - f(prev)) / (std::log(q.u) - std::log(prev.u));
    u = (std::isfinite(slope) && slope > 0) ? q.u * std::exp(-f(q) / slope) : -1.0;
    prev = q;
  }
  return done(best);
}

std::vector<double> signature(const ModelSpec& base, const Effect& e, const std::vector<double>& y0,
                              double sigma, const GridPredictor& predict) {
  std::vector<double> v = neutral_values(e);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] += e.parameters()[i].step;
  ModelSpec s = base;
  apply_effect(s, e, v);
  const std::vector<double> y = predict(s);
  std::vector<double> d(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) d[i] = (y[i] - y0[i]) / sigma;
  return d;
}

std::string effect_curve(const ModelSpec& base, const Effect& e, const std::vector<double>& y0, double sigma,
                         const GridPredictor& predict, int points) {
  const EffectParameter p = e.parameters()[0];
  const double dir = p.step > 0 ? 1.0 : -1.0, bound = dir > 0 ? p.upper : p.lower;
  const double u_max = std::abs(bound - p.neutral), u_min = std::abs(p.step) / 20;
  auto dy = [&](double u) {
    std::vector<double> v = neutral_values(e);
    v[0] = u >= u_max ? bound : p.neutral + dir * u;
    ModelSpec s = base;
    apply_effect(s, e, v);
    std::vector<double> y = predict(s);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = (y[i] - y0[i]) / sigma;
    return y;
  };
  const std::vector<double> sig = signature(base, e, y0, sigma, predict);
  char b[200];
  std::string out = e.name() +
                    ": value, lambda, local exponent, |cos| with the signature, |cos| local direction vs "
                    "signature\n";
  double prev_u = 0, prev_l = 0;
  for (int i = 0; i < points; ++i) {
    const double u = u_min * std::pow(u_max / u_min, double(i) / (points - 1));
    const auto d = dy(u);
    const auto d2 = dy(std::min(u_max, u * 1.05));
    std::vector<double> local(d.size());
    for (std::size_t k = 0; k < d.size(); ++k) local[k] = d2[k] - d[k];
    double l = 0;
    for (double x : d) l += x * x;
    const double ex = i ? std::log(l / prev_l) / std::log(u / prev_u) : NAN;
    std::snprintf(b, sizeof b, "%12.6g %12.4g %8.2f %8.3f %8.3f\n", p.neutral + dir * u, l, ex,
                  abs_cosine(d, sig), abs_cosine(local, sig));
    out += b;
    prev_u = u, prev_l = l;
  }
  return out;
}

Ceilings recovery_ceilings(const std::vector<EffectSize>& sizes, const std::vector<std::string>& effects,
                           std::size_t n_lambdas, const std::vector<double>& y0, double sigma, int draws,
                           std::uint64_t seed, const NamingRule& rule) {
  if (sizes.size() != effects.size() * n_lambdas)
    throw std::invalid_argument("recovery_ceilings: " + std::to_string(sizes.size()) + " sizes for " +
                                std::to_string(effects.size()) + " effects x " + std::to_string(n_lambdas) +
                                " lambdas");
  auto candidates = [&](std::size_t l) {
    std::vector<CeilingCandidate> cs;
    for (std::size_t i = 0; i < effects.size(); ++i) {
      const EffectSize& z = sizes[i * n_lambdas + l];
      const auto ps = effect_registry().get(effects[i])->parameters();
      if (ps.size() != 1)
        throw std::invalid_argument("recovery_ceilings: effect '" + effects[i] + "' has " +
                                    std::to_string(ps.size()) + " parameters (one-parameter effects only)");
      const EffectParameter& p = ps[0];
      CeilingCandidate c;
      c.name = effects[i];
      for (std::size_t k = 0; k < y0.size(); ++k) c.change.push_back((z.y[k] - y0[k]) / sigma);
      const double u = z.value - p.neutral;  // the change is at amplitude 1
      const double a = (p.lower - p.neutral) / u, b = (p.upper - p.neutral) / u;
      c.amplitude_min = std::min(a, b), c.amplitude_max = std::max(a, b);
      c.on_bound_null = p.neutral_on_bound();
      cs.push_back(c);
    }
    return cs;
  };
  Ceilings out;
  out.draws = draws;
  for (std::size_t l = 0; l < n_lambdas; ++l) {
    const auto cs = candidates(l);
    out.at.emplace_back();
    for (std::size_t i = 0; i < effects.size(); ++i)
      out.at.back().push_back(
          sizes[i * n_lambdas + l].reachable
              ? recovery_ceiling(cs, int(i), cs[i].change, draws, seed + 7919 * (l * 97 + i), rule)
              : RecoveryCeiling{});
  }
  if (n_lambdas > 0) out.null = recovery_ceiling(candidates(n_lambdas - 1), -1, {}, draws, seed, rule);
  return out;
}

double abs_cosine(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    ab += a[i] * b[i], aa += a[i] * a[i], bb += b[i] * b[i];
  return aa > 0 && bb > 0 ? std::abs(ab) / std::sqrt(aa * bb) : 0.0;
}

}  // namespace traction::bench
