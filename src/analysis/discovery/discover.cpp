// The discrepancy workflow, steps 1–6 of docs/discovery.md, as the sequence of
// its steps (each in its own file of src/analysis/discovery/). See
// include/traction/analysis/discrepancy.hpp for the cost model.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "discovery_steps.hpp"

namespace traction {

namespace discovery {

DiscoveryResult start_result(const ModelSpec& base, const std::vector<FitPoint>& points,
                             const DiscoveryOptions& o) {
  DiscoveryResult R;
  R.base = base.name;
  R.noise_mm = o.noise_mm;
  R.seed = o.seed;
  R.points = points;
  R.n = int(R.points.size());
  if (R.n == 0) throw std::invalid_argument("discover: no data points");
  if (o.point_sigmas) {
    double s2 = 0;
    for (const auto& p : R.points) {
      if (!(p.sigma > 0) || !std::isfinite(p.sigma))
        throw std::invalid_argument("discover: the sigma of " + p.device + " " + p.side + " " + p.segment +
                                    " must be finite and > 0");
      s2 += p.sigma * p.sigma;
    }
    R.noise_mm = std::sqrt(s2 / R.n) * 1e3;  // RMS, for the report
    R.sigma_rule = o.sigma_rule.empty() ? "per-value sigmas given with the data" : o.sigma_rule;
  } else {
    if (!(o.noise_mm > 0)) throw std::invalid_argument("discover: the noise (noise_mm) must be > 0");
    for (auto& p : R.points) p.sigma = o.noise_mm * 1e-3;
  }
  R.estimated_dispersion = o.estimate_dispersion;
  return R;
}

std::string noise_words(const DiscoveryResult& R) {
  if (R.sigma_rule.empty()) return "noise " + fmt(R.noise_mm, 2) + " mm per value";
  return "per-value sigmas from the data, RMS " + fmt(R.noise_mm, 3) + " mm";
}

}  // namespace discovery

using namespace discovery;

namespace {

std::string label_of(const State& s) {
  std::string l = "base";
  for (auto* t : s.cur)
    if (t->effect) l += " + " + t->label;
  return l;
}

std::string mm3(double v_m) { return fmt(v_m * 1e3, 3); }

/// The held-out rule: the named candidate must also lower the held-out χ² of
/// the current model, in every scheme run. Records both checks in R.holdout and the verdict in
/// rd; `current` caches the current model's check between rounds.
bool passes_holdout(const ModelSpec& base, const State& s, const Candidate& win,
                    const std::vector<HoldoutFold>& folds, const DiscoveryOptions& o, Round& rd,
                    DiscoveryResult& R, std::optional<HoldoutSummary>& current) {
  if (!current) {
    current = holdout(base, R.points, s.cur, s.x, folds, o, label_of(s));
    R.holdout.push_back(*current);
  }
  const HoldoutSummary with =
      holdout(base, R.points, win.terms, win.fit.x, folds, o, label_of(s) + " + " + win.term->label);
  R.holdout.push_back(with);
  // Every scheme run must improve: a gain in one does not buy a loss in another.
  bool better = true;
  std::string w;
  if (with.chi2_angle >= 0) {
    better = better && with.chi2_angle < current->chi2_angle;
    w += "leave-one-angle-out χ² " + fmt(current->chi2_angle, 1) + " -> " + fmt(with.chi2_angle, 1) +
         " (RMSE " + mm3(current->rmse_angle) + " -> " + mm3(with.rmse_angle) + " mm)";
  }
  if (with.chi2_device >= 0) {
    better = better && with.chi2_device < current->chi2_device;
    w += std::string(w.empty() ? "" : ", ") + "cross-device χ² " + fmt(current->chi2_device, 1) + " -> " +
         fmt(with.chi2_device, 1) + " (RMSE " + mm3(current->rmse_device) + " -> " + mm3(with.rmse_device) +
         " mm)";
  }
  rd.holdout = w + (better ? ": kept" : ": no better held out, rejected");
  if (o.log) o.log("  held-out rule on " + win.term->label + ": " + rd.holdout);
  if (better) {
    current = with;
    return true;
  }
  rd.heldout_rejected = win.term->label;
  rd.decision = "the in-sample rule names " + win.term->label + ", but it does not improve the held-out " +
                "prediction (" + w + "): not named";
  R.stop_reason = "the held-out rule rejects " + win.term->label;
  return false;
}

/// Step 5 and 6 for a named candidate: its record (values, bounds, bootstrap,
/// interval), the round's decision in words, the state moved to it and the
/// backward check.
void add_named(Evaluator& ev, State& s, Screen& sc, const NamingDecision& dec, int round,
               const DiscoveryOptions& o, Round& rd, DiscoveryResult& R) {
  const int q = int(s.x.size());
  auto& win = sc.cands[dec.named];
  NamedEffect ne;
  ne.effect = win.term->label;
  ne.parameters = win.term->names;
  ne.values.assign(win.fit.x.data() + q, win.fit.x.data() + win.fit.x.size());
  ne.round = round;
  for (int j = 0; j < win.term->size(); ++j) {
    const double v = ne.values[j], lo = win.term->lo[j], hi = win.term->hi[j], span = hi - lo;
    const int side = v <= lo + 1e-3 * span ? -1 : v >= hi - 1e-3 * span ? 1 : 0;
    ne.on_bound.push_back(side != 0);
    ne.bound_side.push_back(side);
  }
  ne.bootstrap_frequency = bootstrap_frequency(ev, s, sc, dec, round, o);
  ne.intervals = profile_intervals(ev, win, dec.phi, q, o);
  double runner_up = 1e300;
  for (std::size_t i = 0; i < sc.cands.size(); ++i)
    if (int(i) != dec.named) runner_up = std::min(runner_up, dec.aicc[i]);
  rd.named = ne.effect;
  rd.decision =
      "named " + ne.effect + " (adjusted p " + fmt(dec.p_holm[dec.named], 4) + ", leads by ΔAICc " +
      fmt(runner_up - dec.aicc[dec.named], 1) + ", bootstrap " + fmt(100 * ne.bootstrap_frequency, 0) + "%" +
      (ne.bootstrap_frequency < o.bootstrap_min ? ", below the 60% check: treat as tentative" : "") + ")";
  if (o.log) o.log("  " + rd.decision);
  // Step 6: add, then the backward check.
  s.included.insert(ne.effect);
  s.cur = win.terms;
  s.x = win.fit.x;
  s.r = win.fit.r;
  R.named.push_back(ne);
  if (round >= 2) {
    const std::string dropped = backward_check(ev, s, win, ne.effect, dec.phi, o);
    if (!dropped.empty()) {
      rd.dropped.push_back(dropped);
      for (auto& nn : R.named)
        if (nn.effect == dropped) nn.dropped = true;
    }
  }
}

/// A round without a name: why, in words, and the stop reason.
void no_name(const Screen& sc, const NamingDecision& dec, const std::vector<int>& order,
             const DiscoveryOptions& o, Round& rd, DiscoveryResult& R) {
  for (int c : dec.ambiguous) rd.ambiguous.push_back(sc.cands[c].term->label);
  if (dec.passing.empty()) {
    rd.decision =
        "nothing passes the Holm-corrected likelihood-ratio test (best: " + sc.cands[order[0]].term->label +
        ", adjusted p " + fmt(dec.p_holm[order[0]], 3) + ")";
    R.stop_reason = "no candidate passes the naming test";
  } else {
    std::string s;
    for (auto& a : rd.ambiguous) s += (s.empty() ? "" : ", ") + a;
    rd.decision = "ambiguous: " + s + " fit about equally well (ΔAICc < " + fmt(o.min_delta_aicc, 0) +
                  "); the data cannot tell them apart";
    R.stop_reason = "ambiguity: no effect leads by ΔAICc >= " + fmt(o.min_delta_aicc, 0);
    R.ambiguous = rd.ambiguous;
  }
}

/// The RMSE per angle of a prediction.
std::map<double, double> rmse_by_angle(const std::vector<FitPoint>& pts, const std::vector<double>& pred) {
  std::map<double, std::pair<double, int>> acc;
  for (std::size_t i = 0; i < pts.size(); ++i)
    acc[pts[i].angle_deg].first += std::pow(pred[i] - pts[i].measured, 2), acc[pts[i].angle_deg].second++;
  std::map<double, double> out;
  for (auto& [a, v] : acc) out[a] = std::sqrt(v.first / v.second);
  return out;
}

std::vector<double> as_vector(const Vec& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

DiscoveryResult discover(const ModelSpec& base_in, const std::vector<FitPoint>& points_in,
                         const DiscoveryOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  DiscoveryOptions o = options;
  if (!o.holdout.empty() && !o.cache) o.cache = std::make_shared<EvaluationCache>();  // shared by the folds
  DiscoveryResult R = start_result(base_in, points_in, o);
  const std::vector<HoldoutFold> folds = holdout_folds(R.points, o.holdout);
  std::optional<HoldoutSummary> current;  // the current model's held-out check
  const int n = R.n;
  std::vector<EffectPtr> effects;
  if (o.effects.empty())
    effects = effect_registry().all();
  else
    for (const auto& e : o.effects) effects.push_back(effect_registry().get(e));
  std::vector<Term> base_terms, eff_terms;
  for (const auto& f : o.free) base_terms.push_back(free_term(free_parameter(base_in, f)));
  for (const auto& e : effects) eff_terms.push_back(effect_term(e));

  Evaluator ev(base_in, R.points, o);
  State s;
  for (auto& t : base_terms) s.cur.push_back(&t);
  s.x = concat_vec(s.cur, &Term::neutral);
  s.r = ev.r(s.cur, s.x);  // before: the base as given
  R.predicted_before = as_vector(ev.to_mu(s.r));
  R.chi2_before = s.r.squaredNorm();
  R.rmse_before = rmse(R.points, R.predicted_before);
  recalibrate(ev, s, o, R);  // step 1
  R.predicted_recalibrated = as_vector(ev.to_mu(s.r));
  // Step 2: locate the disagreement.
  R.disagreement_before = locate_disagreement(R.points, R.predicted_recalibrated);
  R.disagreement_words = describe_disagreement(R.disagreement_before);
  {
    std::ostringstream w;
    w << "overall: χ² " << fmt(s.r.squaredNorm(), 1) << " on " << n - s.x.size() << " degrees of freedom ("
      << noise_words(R) << ")";
    R.disagreement_words.push_back(w.str());
  }
  std::vector<std::string> not_applicable;
  for (int round = 1;; ++round) {
    const int q = int(s.x.size());
    const double chi2_cur = s.r.squaredNorm(), consistent = chi2_quantile(0.95, std::max(1, n - q));
    // Step 6's stop rule applies after an effect has been added: round 1 always
    // screens (the omnibus χ² has far less power than the targeted LRT: at
    // λ = 20 on 80 values it stays below its 95% point about half the time).
    if (!s.included.empty() && chi2_cur <= consistent) {
      R.stop_reason = "the fit is consistent with the noise (χ² " + fmt(chi2_cur, 1) +
                      " <= " + fmt(consistent, 1) + ", the 95% point on " + std::to_string(n - q) + " df)";
      break;
    }
    if (int(s.included.size()) >= o.max_effects) {
      R.stop_reason = "the maximum of " + std::to_string(o.max_effects) + " effects is reached";
      break;
    }
    Round rd;
    rd.index = round, rd.chi2 = chi2_cur, rd.parameters = q;
    rd.included.assign(s.included.begin(), s.included.end());
    if (o.log) o.log("round " + std::to_string(round) + ": screening (χ² " + fmt(chi2_cur, 1) + ")");
    Screen sc = screen(ev, s, eff_terms, round, o, rd, not_applicable);  // step 3
    if (sc.cands.empty()) {
      R.stop_reason = "no candidate effects left";
      break;
    }
    const std::vector<int> order = refine(ev, s, sc, o);  // step 4
    const NamingDecision dec = decide(ev, s, sc, o);      // step 5
    rd.dispersion = dec.phi;
    bool named = dec.named >= 0;
    if (named && o.holdout_rule && !folds.empty())
      named = passes_holdout(base_in, s, sc.cands[dec.named], folds, o, rd, R, current);
    if (named) {
      add_named(ev, s, sc, dec, round, o, rd, R);  // steps 5–6
      if (!rd.holdout.empty()) R.named.back().holdout_note = rd.holdout;
      if (!rd.dropped.empty()) current.reset();
    } else if (rd.heldout_rejected.empty()) {
      no_name(sc, dec, order, o, rd, R);
    }
    rd.candidates = by_aicc(sc.table);
    R.rounds.push_back(rd);
    if (!named) break;
  }
  for (auto& w : not_applicable) R.disagreement_words.push_back("not screened: " + w);
  std::stable_partition(R.named.begin(), R.named.end(), [](const NamedEffect& e) { return !e.dropped; });
  R.predicted_after = as_vector(ev.to_mu(s.r));
  R.chi2_after = s.r.squaredNorm();
  R.rmse_after = rmse(R.points, R.predicted_after);
  R.rmse_angle_before = rmse_by_angle(R.points, R.predicted_before);
  R.rmse_angle_after = rmse_by_angle(R.points, R.predicted_after);
  R.disagreement_after = locate_disagreement(R.points, R.predicted_after);
  R.final_spec = ev.spec(s.cur, s.x);
  R.parameters_after = int(s.x.size());
  if (!folds.empty()) {
    if (!current) {  // the final model's check (also when the rule is off)
      current = holdout(base_in, R.points, s.cur, s.x, folds, o, label_of(s));
      R.holdout.push_back(*current);
    } else if (R.holdout.empty() || R.holdout.back().model != current->model) {
      R.holdout.push_back(*current);
    }
  }
  R.evaluations = ev.count();
  for (const auto& h : R.holdout) R.evaluations += h.evaluations;
  R.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return R;
}

}  // namespace traction
