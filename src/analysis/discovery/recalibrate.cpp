// Step 1 of the discrepancy workflow: recalibrate the base's free parameters,
// so that a mis-set existing parameter is not mistaken for a missing effect.
#include <cstdio>

#include "discovery_steps.hpp"

namespace traction::discovery {

NamingRule naming_rule(const DiscoveryOptions& o) {
  NamingRule r;
  r.alpha = o.alpha;
  r.min_delta_aicc = o.min_delta_aicc;
  r.estimate_dispersion = o.estimate_dispersion;
  return r;
}

std::string fmt(double v, int prec) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}

std::string fmt_p(double p) {
  if (!(p < 1e-4)) return fmt(p, 4);
  char b[48];
  std::snprintf(b, sizeof b, "%.1e", p);
  return b;
}

void recalibrate(Evaluator& ev, State& s, const DiscoveryOptions& o, DiscoveryResult& R) {
  if (s.cur.empty()) return;
  if (o.log) o.log("step 1: recalibrating " + std::to_string(s.cur.size()) + " base parameter(s)");
  const Vec lo = concat_vec(s.cur, &Term::lo), hi = concat_vec(s.cur, &Term::hi),
            st = concat_vec(s.cur, &Term::step);
  Fit f;
  f.x = s.x, f.r = s.r;
  f.J = jacobian(ev, s.cur, s.x, s.r, st, lo, hi);
  f = fit_terms(ev, s.cur, f, lo, hi, st.cwiseAbs(), o.recalibration_evaluations);
  s.x = f.x, s.r = f.r;
  for (auto* t : s.cur) R.recalibrated.push_back(t->label);
  R.recalibrated_values = std::vector<double>(s.x.data(), s.x.data() + s.x.size());
}

}  // namespace traction::discovery
