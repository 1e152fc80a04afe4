// Step 3 of the discrepancy workflow: screen the candidates. Each effect's
// signature (finite difference of all outputs, the step adapted to the noise
// in round 1), projected off what the current parameters absorb; the score
// statistic (1-df modification index); a linearised bounded fit; signature
// cosines that flag pairs the data cannot tell apart.
#include <Eigen/Dense>
#include <cmath>

#include "discovery_steps.hpp"

namespace traction::discovery {
namespace {

/// The candidate with its signature columns; false when it is skipped.
bool signature(Evaluator& ev, const State& s, Term& t, int round, const DiscoveryOptions& o, const Screen& sc,
               Candidate& c, std::vector<std::string>& not_applicable) {
  const int n = int(s.r.size()), q = int(s.x.size());
  c.term = &t;
  c.terms = s.cur;
  c.terms.push_back(&t);
  Vec xc(q + t.size());
  xc << s.x, Eigen::Map<const Vec>(t.neutral.data(), t.size());
  c.lo.resize(q + t.size()), c.hi.resize(q + t.size()), c.scale.resize(q + t.size());
  c.lo << sc.lo, Eigen::Map<const Vec>(t.lo.data(), t.size());
  c.hi << sc.hi, Eigen::Map<const Vec>(t.hi.data(), t.size());
  c.S.resize(n, t.size());
  try {
    for (int j = 0; j < t.size(); ++j) {
      if (round == 1) {
        // The step is adapted to the noise once, at the (recalibrated) base,
        // and kept for the later rounds (discrepancy_fit.hpp).
        const SignatureColumn col =
            adapted_signature(ev, c.terms, xc, s.r, q + j, t.step[j], t.lo[j], t.hi[j], o.signature_lambda);
        t.step[j] = col.step;
        c.S.col(j) = col.column;
      } else {
        Vec xp = xc;
        xp[q + j] += t.step[j];
        c.S.col(j) = (s.r - ev.r(c.terms, xp)) / t.step[j];
      }
    }
  } catch (const std::exception& ex) {
    if (round == 1)
      not_applicable.push_back(t.label + ": its signature simulation failed (" + ex.what() + ")");
    return false;
  }
  c.scale << sc.step.cwiseAbs(), Eigen::Map<const Vec>(t.step.data(), t.size()).cwiseAbs();
  c.fit.x = xc;
  c.fit.r = s.r;
  c.fit.J.resize(n, q + t.size());
  c.fit.J << sc.Jc, c.S;
  return true;
}

}  // namespace

Screen screen(Evaluator& ev, const State& s, std::vector<Term>& eff_terms, int round,
              const DiscoveryOptions& o, Round& rd, std::vector<std::string>& not_applicable) {
  const int n = int(s.r.size()), q = int(s.x.size());
  Screen sc;
  sc.lo = concat_vec(s.cur, &Term::lo), sc.hi = concat_vec(s.cur, &Term::hi);
  sc.step = concat_vec(s.cur, &Term::step);
  sc.Jc = jacobian(ev, s.cur, s.x, s.r, sc.step, sc.lo, sc.hi);
  Mat Q;
  if (q > 0) {
    Eigen::HouseholderQR<Mat> qr(sc.Jc);
    Q = qr.householderQ() * Mat::Identity(n, q);
  }
  auto project = [&](const Vec& v) -> Vec { return q > 0 ? Vec(v - Q * (Q.transpose() * v)) : v; };
  const Vec rt = project(s.r);
  for (auto& t : eff_terms) {
    if (s.included.count(t.label)) continue;
    const std::string why = t.effect->applicable(ev.spec(s.cur, s.x));
    if (!why.empty()) {
      if (round == 1) not_applicable.push_back(t.label + ": " + why);
      continue;
    }
    Candidate c;
    if (!signature(ev, s, t, round, o, sc, c, not_applicable)) continue;
    c.St = c.S;
    for (int j = 0; j < t.size(); ++j) c.St.col(j) = project(c.S.col(j));
    sc.cands.push_back(std::move(c));
  }
  // Score statistics and linearised fits.
  sc.table.resize(sc.cands.size());
  for (std::size_t i = 0; i < sc.cands.size(); ++i) {
    auto& c = sc.cands[i];
    auto& f = sc.table[i];
    f.effect = c.term->label;
    f.parameters = c.term->names;
    f.lower = c.term->lo, f.upper = c.term->hi, f.neutral = c.term->neutral;
    const Mat A = c.St.transpose() * c.St;
    const Vec g = c.St.transpose() * rt;
    f.signature_norm = std::sqrt(A.trace());
    f.score = A.trace() > 0 ? double(g.transpose() * A.ldlt().solve(g)) : 0.0;
    if (c.term->size() == 1 && c.term->on_bound_null) {
      // The score direction must point into the bounds.
      const double dir = g[0] * (c.term->step[0] > 0 ? 1 : -1);
      if (dir <= 0) f.score = 0.0;
    }
    const Vec d = bounded_ls(c.fit.J, s.r, c.fit.x, c.lo, c.hi);
    c.fit.x = c.fit.x + d;
    c.fit.r = s.r - c.fit.J * d;
    c.fit.chi2 = c.fit.r.squaredNorm();
  }
  for (std::size_t a = 0; a < sc.cands.size(); ++a)
    for (std::size_t b = a + 1; b < sc.cands.size(); ++b) {
      const Vec sa = sc.cands[a].St.col(0), sb = sc.cands[b].St.col(0);
      if (sa.norm() == 0 || sb.norm() == 0) continue;
      const double cs = sa.dot(sb) / (sa.norm() * sb.norm());
      if (std::abs(cs) > o.cosine_flag)
        rd.indistinguishable.push_back({sc.cands[a].term->label, sc.cands[b].term->label, cs});
    }
  return sc;
}

}  // namespace traction::discovery
