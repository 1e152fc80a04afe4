// Step 5b of the discrepancy workflow: effects that only help together.
//
// A round names nothing when no single candidate passes the naming rule, when
// several are ambiguous, or when the held-out rule rejects every one that
// passes. Two effects can each do little alone and much together: one opens a
// gap the other closes (a head support that stops the settling sag removes the
// artefact that a stiffer spine had been fitting; an occipital halter gives
// the flexing couple that then shows the stiffness). Forward selection one
// effect at a time cannot reach such a pair (Mantel 1970, Technometrics
// 12:621, on forward against backward selection; Miller 2002, "Subset
// Selection in Regression", §3.4, on exhaustive search over small subsets).
//
// The pair step (DiscoveryOptions::pairs): every pair of the round's
// candidates is fitted jointly on the signatures already computed (a bounded
// linear fit, no simulation); the pairs that could lead are refitted with
// real evaluations, best linearised first (at most DiscoveryOptions::
// pair_refits; discover.cpp); the naming rule is applied to the pairs (Holm
// over the pairs tried — a second family beside the round's singles, so the
// round's family-wise error can reach about 2 alpha —, ΔAICc lead over the
// runner-up pair); and the winning pair is named
// only when each member earns its place: the pair must beat each member's
// single fit by the likelihood-ratio test at alpha (on the same dispersion)
// and the best single fit by ΔAICc >= min_delta_aicc. The held-out rule
// applies to the pair as to a single effect.
#include <algorithm>
#include <numeric>

#include "discovery_steps.hpp"

namespace traction::discovery {
namespace {

/// Two effects applied one after the other, as one effect with the
/// parameters of both (the first's, then the second's).
class JointEffect final : public Effect {
 public:
  JointEffect(EffectPtr a, EffectPtr b) : a_(std::move(a)), b_(std::move(b)) {}
  std::string name() const override { return a_->name() + "+" + b_->name(); }
  std::string summary() const override { return a_->summary() + "; and " + b_->summary(); }
  std::string source() const override { return a_->source() + "; " + b_->source(); }
  std::vector<EffectParameter> parameters() const override {
    auto p = a_->parameters();
    for (auto& q : b_->parameters()) p.push_back(q);
    return p;
  }
  bool smooth() const override { return a_->smooth() && b_->smooth(); }
  std::string applicable(const ModelSpec& s) const override {
    if (std::string w = a_->applicable(s); !w.empty()) return w;
    // b is applied after a, so it is checked on the spec a makes: at a's
    // neutral value plus one step (inside its bounds), where a changes the
    // model's structure if it ever does (a curve law that becomes a sum).
    ModelSpec t = s;
    std::vector<double> va;
    for (const auto& p : a_->parameters()) va.push_back(std::clamp(p.neutral + p.step, p.lower, p.upper));
    try {
      apply_effect(t, *a_, va);
    } catch (const std::exception& e) {
      return a_->name() + " at one step from neutral: " + e.what();
    }
    if (std::string w = b_->applicable(t); !w.empty()) return "after " + a_->name() + ": " + w;
    return {};
  }
  void apply(ModelSpec& s, const std::vector<double>& v) const override {
    const std::size_t ka = a_->parameters().size();
    apply_effect(s, *a_, std::vector<double>(v.begin(), v.begin() + long(ka)));
    apply_effect(s, *b_, std::vector<double>(v.begin() + long(ka), v.end()));
  }

 private:
  EffectPtr a_, b_;
};

template <class T>
std::vector<T> joined(const std::vector<T>& a, const std::vector<T>& b) {
  std::vector<T> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

}  // namespace

Term pair_term(const Term& a, const Term& b) {
  Term t;
  t.effect = std::make_shared<JointEffect>(a.effect, b.effect);
  t.label = t.effect->name();
  t.names = joined(a.names, b.names);
  t.lo = joined(a.lo, b.lo), t.hi = joined(a.hi, b.hi);
  t.neutral = joined(a.neutral, b.neutral), t.step = joined(a.step, b.step);  // round 1's adapted steps
  // The plain χ²_k reference is used for a pair: with one null on a bound its
  // tail is larger than the ½χ²_(k-1) + ½χ²_k mixture's, so the test is
  // conservative (Self & Liang 1987).
  t.on_bound_null = false;
  return t;
}

std::vector<std::string> pair_members(const std::string& label) {
  const std::size_t plus = label.find('+');
  if (plus == std::string::npos) return {label};
  return {label.substr(0, plus), label.substr(plus + 1)};
}

Screen pair_screen(const State& s, const Screen& singles, std::vector<Term>& storage,
                   const ModelSpec& current) {
  const int n = int(s.r.size()), q = int(s.x.size());
  Screen ps;
  ps.Jc = singles.Jc, ps.lo = singles.lo, ps.hi = singles.hi, ps.step = singles.step;
  const auto& c = singles.cands;
  // Each pair in the candidates' order, or the other way round when the
  // second cannot follow the first on the current model (a curve law that
  // the first turns into a sum); neither: not tried.
  std::vector<std::pair<std::size_t, std::size_t>> order;
  storage.clear();
  storage.reserve(c.size() * (c.size() - 1) / 2);  // the candidates point into it
  for (std::size_t a = 0; a < c.size(); ++a)
    for (std::size_t b = a + 1; b < c.size(); ++b) {
      Term t = pair_term(*c[a].term, *c[b].term);
      if (t.effect->applicable(current).empty()) {
        order.emplace_back(a, b);
      } else {
        t = pair_term(*c[b].term, *c[a].term);
        if (!t.effect->applicable(current).empty()) continue;
        order.emplace_back(b, a);
      }
      storage.push_back(std::move(t));
    }
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto [a, b] = order[i];
    const Term& t = storage[i];
    const int k = t.size();
    Candidate p;
    p.term = &t;
    p.terms = s.cur;
    p.terms.push_back(&t);
    p.S.resize(n, k), p.St.resize(n, k);
    p.S << c[a].S, c[b].S;
    p.St << c[a].St, c[b].St;
    p.lo.resize(q + k), p.hi.resize(q + k), p.scale.resize(q + k);
    p.lo << ps.lo, Eigen::Map<const Vec>(t.lo.data(), k);
    p.hi << ps.hi, Eigen::Map<const Vec>(t.hi.data(), k);
    p.scale << ps.step.cwiseAbs(), Eigen::Map<const Vec>(t.step.data(), k).cwiseAbs();
    p.fit.x.resize(q + k);
    p.fit.x << s.x, Eigen::Map<const Vec>(t.neutral.data(), k);
    p.fit.J.resize(n, q + k);
    p.fit.J << ps.Jc, p.S;
    const Vec d = bounded_ls(p.fit.J, s.r, p.fit.x, p.lo, p.hi);  // linearised joint fit
    p.fit.x += d;
    p.fit.r = s.r - p.fit.J * d;
    p.fit.chi2 = p.fit.r.squaredNorm();
    CandidateFit f;
    f.effect = t.label;
    f.parameters = t.names;
    f.lower = t.lo, f.upper = t.hi, f.neutral = t.neutral;
    ps.cands.push_back(std::move(p));
    ps.table.push_back(std::move(f));
  }
  return ps;
}

PairVerdict members_earn_their_place(const State& s, const Screen& singles, const Screen& pairs,
                                     const NamingDecision& pair_dec, const DiscoveryOptions& o) {
  PairVerdict v;
  if (pair_dec.named < 0) return v;
  const int n = int(s.r.size()), q = int(s.x.size());
  const Candidate& win = pairs.cands[pair_dec.named];
  const auto members = pair_members(win.term->label);
  const double phi = pair_dec.phi;
  const double aicc_pair = aicc(win.fit.chi2 / phi, q + win.term->size(), n);
  double best_single = 1e300;
  for (const auto& c : singles.cands)
    best_single = std::min(best_single, aicc(c.fit.chi2 / phi, q + c.term->size(), n));
  v.lead_over_singles = best_single - aicc_pair;
  bool ok = v.lead_over_singles >= o.min_delta_aicc;
  // Each member must add to the other: the pair against the other's single fit.
  for (std::size_t m = 0; m < members.size(); ++m) {
    const Candidate* other = nullptr;
    for (const auto& c : singles.cands)
      if (c.term->label == members[1 - m]) other = &c;
    if (!other) return v;
    const int k_m = win.term->size() - other->term->size();
    v.p_adds.push_back(lrt_p_value(std::max(0.0, other->fit.chi2 - win.fit.chi2) / phi, k_m, false));
    v.other_refined.push_back(other->fit.refined);
    ok = ok && v.p_adds.back() <= o.alpha;
  }
  v.named = ok;
  return v;
}

}  // namespace traction::discovery
