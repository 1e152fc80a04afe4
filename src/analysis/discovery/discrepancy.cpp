// The discrepancy workflow, steps 1–6 of shared/spec/discrepancy-workflow.md.
// See include/traction/discrepancy.hpp for the cost model.
#include "traction/analysis/discrepancy.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "discrepancy_fit.hpp"
#include "traction/analysis/naming.hpp"

namespace traction {

using namespace discovery;

namespace {

NamingRule naming_rule(const DiscoveryOptions& o) {
  NamingRule r;
  r.alpha = o.alpha;
  r.min_delta_aicc = o.min_delta_aicc;
  return r;
}

std::string fmt(double v, int prec = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}
std::string fmts(double v, int prec = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%+.*f", prec, v);
  return b;
}

double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  if (n < 2) return 0;
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n,
               my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

}  // namespace

// ---- step 2 ----------------------------------------------------------------------

std::vector<DisagreementRow> locate_disagreement(const std::vector<FitPoint>& pts,
                                                 const std::vector<double>& pred) {
  std::vector<DisagreementRow> rows;
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& p : pts)
    if (std::find(keys.begin(), keys.end(), std::make_pair(p.device, p.side)) == keys.end())
      keys.emplace_back(p.device, p.side);
  for (const auto& [dev, side] : keys) {
    DisagreementRow r;
    r.device = dev, r.side = side;
    std::map<double, std::pair<double, double>> by_angle;  // model sum, data sum
    std::map<std::string, std::pair<double, int>> by_seg;
    double sum = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (pts[i].device != dev || pts[i].side != side) continue;
      const double res = (pts[i].measured - pred[i]) * 1e3;
      sum += res;
      r.chi2 += std::pow((pts[i].measured - pred[i]) / pts[i].sigma, 2);
      ++r.n;
      by_angle[pts[i].angle_deg].first += pred[i] * 1e3;
      by_angle[pts[i].angle_deg].second += pts[i].measured * 1e3;
      by_seg[pts[i].segment].first += std::abs(res);
      by_seg[pts[i].segment].second++;
    }
    r.mean_residual_mm = r.n ? sum / r.n : 0;
    std::vector<double> a, m, d;
    for (const auto& [ang, v] : by_angle) a.push_back(ang), m.push_back(v.first), d.push_back(v.second);
    r.slope_model = slope(a, m);
    r.slope_data = slope(a, d);
    std::vector<std::pair<double, std::string>> segs;
    for (const auto& [s, v] : by_seg) segs.emplace_back(v.first / v.second, s);
    std::sort(segs.rbegin(), segs.rend());
    for (std::size_t i = 0; i < segs.size() && i < 2; ++i) r.worst_segments.push_back(segs[i].second);
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::string> describe_disagreement(const std::vector<DisagreementRow>& rows) {
  std::vector<std::string> out;
  for (const auto& r : rows) {
    std::string s = r.side + ", " + r.device + ": the model's C2–C7 slope against angle is " +
                    fmts(r.slope_model, 3) + " mm/deg, the data's " + fmts(r.slope_data, 3) +
                    " mm/deg; the data are on average " + fmts(r.mean_residual_mm, 2) +
                    " mm per segment from the model";
    if (!r.worst_segments.empty()) {
      s += "; the gap is largest at ";
      for (std::size_t i = 0; i < r.worst_segments.size(); ++i) s += (i ? " and " : "") + r.worst_segments[i];
    }
    s += " (χ² " + fmt(r.chi2, 1) + " on " + std::to_string(r.n) + " values).";
    out.push_back(s);
  }
  return out;
}

// ---- the workflow ------------------------------------------------------------------

DiscoveryResult discover(const ModelSpec& base_in, const std::vector<FitPoint>& points_in,
                         const DiscoveryOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto log = [&](const std::string& s) {
    if (o.log) o.log(s);
  };
  DiscoveryResult R;
  R.base = base_in.name;
  R.noise_mm = o.noise_mm;
  R.seed = o.seed;
  R.points = points_in;
  for (auto& p : R.points) p.sigma = o.noise_mm * 1e-3;
  const int n = int(R.points.size());
  R.n = n;
  if (n == 0) throw std::invalid_argument("discover: no data points");
  if (!(o.noise_mm > 0)) throw std::invalid_argument("discover: --noise-mm must be > 0");

  // Candidate and base terms.
  std::vector<EffectPtr> effects;
  if (o.effects.empty())
    effects = effect_registry().all();
  else
    for (const auto& e : o.effects) effects.push_back(effect_registry().get(e));
  std::vector<Term> base_terms;
  for (const auto& f : o.free) base_terms.push_back(free_term(free_parameter(base_in, f)));
  std::vector<Term> eff_terms;
  for (const auto& e : effects) eff_terms.push_back(effect_term(e));

  Evaluator ev(base_in, R.points, o);
  Terms cur;
  for (auto& t : base_terms) cur.push_back(&t);
  Vec x = concat_vec(cur, &Term::neutral);

  // Before: the base as given.
  Vec r = ev.r(cur, x);
  {
    const Vec m0 = ev.to_mu(r);
    R.predicted_before.assign(m0.data(), m0.data() + n);
  }
  R.chi2_before = r.squaredNorm();
  R.rmse_before = rmse(R.points, R.predicted_before);

  // Step 1: recalibrate the base's free parameters.
  if (!cur.empty()) {
    log("step 1: recalibrating " + std::to_string(cur.size()) + " base parameter(s)");
    const Vec lo = concat_vec(cur, &Term::lo), hi = concat_vec(cur, &Term::hi),
              st = concat_vec(cur, &Term::step);
    Fit f;
    f.x = x, f.r = r;
    f.J = jacobian(ev, cur, x, r, st, lo, hi);
    f = fit_terms(ev, cur, f, lo, hi, st.cwiseAbs(), o.recalibration_evaluations);
    x = f.x, r = f.r;
    for (auto* t : cur) R.recalibrated.push_back(t->label);
    R.recalibrated_values = std::vector<double>(x.data(), x.data() + x.size());
  }
  {
    const Vec m1 = ev.to_mu(r);
    R.predicted_recalibrated.assign(m1.data(), m1.data() + n);
  }

  // Step 2: locate the disagreement.
  R.disagreement_before = locate_disagreement(R.points, R.predicted_recalibrated);
  R.disagreement_words = describe_disagreement(R.disagreement_before);
  {
    std::ostringstream s;
    s << "overall: χ² " << fmt(r.squaredNorm(), 1) << " on " << n - x.size() << " degrees of freedom (noise "
      << fmt(o.noise_mm, 2) << " mm per value)";
    R.disagreement_words.push_back(s.str());
  }

  std::set<std::string> included;
  std::vector<std::string> not_applicable;
  for (int round = 1;; ++round) {
    const int q = int(x.size());
    const double chi2_cur = r.squaredNorm();
    const double consistent = chi2_quantile(0.95, std::max(1, n - q));
    // Step 6's stop rule applies after an effect has been added: round 1 always
    // screens (the omnibus χ² has far less power than the targeted LRT: at
    // λ = 20 on 80 values it stays below its 95% point about half the time).
    if (!included.empty() && chi2_cur <= consistent) {
      R.stop_reason = "the fit is consistent with the noise (χ² " + fmt(chi2_cur, 1) +
                      " <= " + fmt(consistent, 1) + ", the 95% point on " + std::to_string(n - q) + " df)";
      break;
    }
    if (int(included.size()) >= o.max_effects) {
      R.stop_reason = "the maximum of " + std::to_string(o.max_effects) + " effects is reached";
      break;
    }
    Round rd;
    rd.index = round;
    rd.chi2 = chi2_cur;
    rd.parameters = q;
    for (const auto& t : included) rd.included.push_back(t);
    log("round " + std::to_string(round) + ": screening (χ² " + fmt(chi2_cur, 1) + ")");

    // Step 3: signatures at the current point.
    const Vec lo_c = concat_vec(cur, &Term::lo), hi_c = concat_vec(cur, &Term::hi),
              st_c = concat_vec(cur, &Term::step);
    const Mat Jc = jacobian(ev, cur, x, r, st_c, lo_c, hi_c);
    Mat Q;
    if (q > 0) {
      Eigen::HouseholderQR<Mat> qr(Jc);
      Q = qr.householderQ() * Mat::Identity(n, q);
    }
    auto project = [&](const Vec& v) -> Vec { return q > 0 ? Vec(v - Q * (Q.transpose() * v)) : v; };
    const Vec rt = project(r);

    struct Cand {
      const Term* term;
      Mat S;
      Mat St;  // projected
      Fit fit;
      Terms terms;
      Vec lo, hi, scale;
    };
    std::vector<Cand> cands;
    for (auto& t : eff_terms) {
      if (included.count(t.label)) continue;
      const std::string why = t.effect->applicable(ev.spec(cur, x));
      if (!why.empty()) {
        if (round == 1) not_applicable.push_back(t.label + ": " + why);
        continue;
      }
      Cand c;
      c.term = &t;
      c.terms = cur;
      c.terms.push_back(&t);
      Vec xc(q + t.size());
      xc << x, Eigen::Map<const Vec>(t.neutral.data(), t.size());
      c.lo.resize(q + t.size()), c.hi.resize(q + t.size()), c.scale.resize(q + t.size());
      c.lo << lo_c, Eigen::Map<const Vec>(t.lo.data(), t.size());
      c.hi << hi_c, Eigen::Map<const Vec>(t.hi.data(), t.size());
      c.S.resize(n, t.size());
      try {
        for (int j = 0; j < t.size(); ++j) {
          if (round == 1) {
            // The step is adapted to the noise once, at the (recalibrated) base,
            // and kept for the later rounds (discrepancy_fit.hpp).
            const SignatureColumn sc =
                adapted_signature(ev, c.terms, xc, r, q + j, t.step[j], t.lo[j], t.hi[j], o.signature_lambda);
            t.step[j] = sc.step;
            c.S.col(j) = sc.column;
          } else {
            Vec xp = xc;
            xp[q + j] += t.step[j];
            c.S.col(j) = (r - ev.r(c.terms, xp)) / t.step[j];
          }
        }
      } catch (const std::exception& ex) {
        if (round == 1)
          not_applicable.push_back(t.label + ": its signature simulation failed (" + ex.what() + ")");
        continue;
      }
      c.scale << st_c.cwiseAbs(), Eigen::Map<const Vec>(t.step.data(), t.size()).cwiseAbs();
      c.St = c.S;
      for (int j = 0; j < t.size(); ++j) c.St.col(j) = project(c.S.col(j));
      c.fit.x = xc;
      c.fit.r = r;
      c.fit.J.resize(n, q + t.size());
      c.fit.J << Jc, c.S;
      cands.push_back(std::move(c));
    }
    if (cands.empty()) {
      R.stop_reason = "no candidate effects left";
      break;
    }
    // Score statistics, linearised fits, indistinguishable pairs.
    std::vector<CandidateFit> cf(cands.size());
    for (std::size_t i = 0; i < cands.size(); ++i) {
      auto& c = cands[i];
      auto& f = cf[i];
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
      const Vec d = bounded_ls(c.fit.J, r, c.fit.x, c.lo, c.hi);
      c.fit.x = c.fit.x + d;
      c.fit.r = r - c.fit.J * d;
      c.fit.chi2 = c.fit.r.squaredNorm();
    }
    for (std::size_t a = 0; a < cands.size(); ++a)
      for (std::size_t b = a + 1; b < cands.size(); ++b) {
        const Vec sa = cands[a].St.col(0), sb = cands[b].St.col(0);
        if (sa.norm() == 0 || sb.norm() == 0) continue;
        const double cs = sa.dot(sb) / (sa.norm() * sb.norm());
        if (std::abs(cs) > o.cosine_flag)
          rd.indistinguishable.push_back({cands[a].term->label, cands[b].term->label, cs});
      }
    // Step 4: refine the most promising fits with real evaluations, until the
    // refine_top best by the current estimate (real where refined, linearised
    // otherwise) are all real fits: the decision then compares real fits only,
    // whichever way a linearisation erred.
    std::vector<int> order(cands.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<bool> tried(cands.size(), false);
    auto by_chi2 = [&] {
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return cands[a].fit.chi2 < cands[b].fit.chi2; });
    };
    for (by_chi2();; by_chi2()) {
      int next = -1;
      for (int i = 0; i < int(order.size()) && i < o.refine_top; ++i)
        if (!tried[order[i]]) {
          next = order[i];
          break;
        }
      if (next < 0) break;
      tried[next] = true;
      auto& c = cands[next];
      const double d_lin =
          c.fit.x[q] - c.term->neutral[0];  // the linearised fit's move of the first parameter
      Fit f;
      f.x = Vec(q + c.term->size());
      f.x << x, Eigen::Map<const Vec>(c.term->neutral.data(), c.term->size());
      f.r = r;
      f.chi2 = chi2_cur;
      f.J = Mat(n, q + c.term->size());
      f.J << Jc, c.S;
      if (!(c.fit.chi2 < chi2_cur - 1e-9)) {  // no linearised gain: the neutral value is the fit (exact)
        c.fit = f;
        continue;
      }
      log("  fitting " + c.term->label);
      c.fit = c.term->size() == 1 ? fit_one_parameter(ev, c.terms, f, c.lo, c.hi, c.scale, d_lin,
                                                      o.fit_evaluations, c.term->step[0])
                                  : fit_terms(ev, c.terms, f, c.lo, c.hi, c.scale, o.fit_evaluations);
    }
    // Step 5: the naming test.
    std::vector<double> chi2s;
    std::vector<int> ks;
    std::vector<bool> ob;
    for (auto& c : cands) {
      chi2s.push_back(c.fit.chi2);
      ks.push_back(c.term->size());
      ob.push_back(c.term->on_bound_null);
    }
    const NamingDecision dec = naming_decision(chi2_cur, q, chi2s, ks, ob, n, naming_rule(o));
    rd.dispersion = dec.phi;
    double wsum = std::exp(
        -0.5 * (aicc(chi2_cur / dec.phi, q, n) - *std::min_element(dec.aicc.begin(), dec.aicc.end())));
    for (std::size_t i = 0; i < cands.size(); ++i) {
      auto& f = cf[i];
      auto& c = cands[i];
      f.refined = c.fit.refined;
      f.evaluations = c.fit.evals;
      f.values.assign(c.fit.x.data() + q, c.fit.x.data() + c.fit.x.size());
      f.chi2 = c.fit.chi2;
      f.gain = chi2_cur - c.fit.chi2;
      f.lrt = dec.lrt[i];
      f.p = dec.p[i];
      f.p_holm = dec.p_holm[i];
      f.aicc = dec.aicc[i];
      f.bic = c.fit.chi2 / dec.phi + (q + c.term->size()) * std::log(double(n));
      f.passes = dec.p_holm[i] <= o.alpha;
      for (int j = 0; j < c.term->size(); ++j) {
        const double span = c.term->hi[j] - c.term->lo[j];
        f.on_bound = f.on_bound || f.values[j] <= c.term->lo[j] + 1e-3 * span ||
                     f.values[j] >= c.term->hi[j] - 1e-3 * span;
      }
      const Vec mu = ev.to_mu(c.fit.r);
      f.predicted.assign(mu.data(), mu.data() + n);
      wsum += std::exp(-0.5 * (f.aicc - *std::min_element(dec.aicc.begin(), dec.aicc.end())));
    }
    for (auto& f : cf)
      f.weight = std::exp(-0.5 * (f.aicc - *std::min_element(dec.aicc.begin(), dec.aicc.end()))) / wsum;

    if (dec.named < 0) {
      for (int c : dec.ambiguous) rd.ambiguous.push_back(cands[c].term->label);
      if (dec.passing.empty()) {
        rd.decision =
            "nothing passes the Holm-corrected likelihood-ratio test (best: " + cands[order[0]].term->label +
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
      std::vector<int> idx(cf.size());
      std::iota(idx.begin(), idx.end(), 0);
      std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return cf[a].aicc < cf[b].aicc; });
      for (int i : idx) rd.candidates.push_back(cf[i]);
      R.rounds.push_back(rd);
      break;
    }

    // Named: bootstrap and profile interval.
    auto& win = cands[dec.named];
    NamedEffect ne;
    ne.effect = win.term->label;
    ne.parameters = win.term->names;
    ne.values.assign(win.fit.x.data() + q, win.fit.x.data() + win.fit.x.size());
    ne.round = round;
    {
      NormalStream ns(o.seed * 1000003ull + round);
      const Vec mu_w = ev.to_mu(win.fit.r);
      const Vec mu_0 = ev.to_mu(r);
      int hits = 0;
      for (int b = 0; b < o.bootstrap; ++b) {
        Vec eps(n);
        for (int i = 0; i < n; ++i) eps[i] = ns.next();
        auto refit = [&](const Vec& mu_m, const Mat& J, const Vec& xm, const Vec& lo, const Vec& hi) {
          const Vec rs = ((mu_w - mu_m).array() / ev.sigma().array()).matrix() + eps;
          if (J.cols() == 0) return rs.squaredNorm();
          const Vec d = bounded_ls(J, rs, xm, lo, hi);
          return (rs - J * d).squaredNorm();
        };
        const double c0 = refit(mu_0, Jc, x, lo_c, hi_c);
        std::vector<double> cs;
        for (auto& c : cands) cs.push_back(refit(ev.to_mu(c.fit.r), c.fit.J, c.fit.x, c.lo, c.hi));
        hits += naming_decision(c0, q, cs, ks, ob, n, naming_rule(o)).named == dec.named;
      }
      ne.bootstrap_frequency = o.bootstrap > 0 ? double(hits) / o.bootstrap : 1.0;
    }
    {
      const double target = chi2_quantile(0.95, 1) * dec.phi;
      const int k = win.term->size();
      const int P = q + k;
      const Mat& J = win.fit.J;
      const Mat H = J.transpose() * J;
      const Mat Hi = H.ldlt().solve(Mat::Identity(P, P));
      for (int j = 0; j < k; ++j) {
        Interval iv;
        const int jj = q + j;
        const double th = win.fit.x[jj], lo = win.term->lo[j], hi = win.term->hi[j];
        const double se = std::sqrt(std::max(0.0, Hi(jj, jj)) * target);
        double ends[2] = {th - se, th + se};
        if (k == 1 && o.profile_evaluations > 0) {
          // Profile: refit the others linearly at real evaluations of theta.
          std::vector<int> others;
          for (int a = 0; a < P; ++a)
            if (a != jj) others.push_back(a);
          Mat Jo(n, others.size());
          for (std::size_t a = 0; a < others.size(); ++a) Jo.col(a) = J.col(others[a]);
          Vec lo_o(others.size()), hi_o(others.size()), x_o(others.size());
          for (std::size_t a = 0; a < others.size(); ++a)
            lo_o[a] = win.lo[others[a]], hi_o[a] = win.hi[others[a]], x_o[a] = win.fit.x[others[a]];
          for (int side = 0; side < 2; ++side) {
            double e = std::clamp(ends[side], lo, hi);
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
              const double ne_ = std::clamp(th + (e - th) * std::sqrt(target / rise), lo, hi);
              if (std::abs(ne_ - e) < 1e-3 * (hi - lo)) {
                e = ne_;
                break;
              }
              e = ne_;
            }
            ends[side] = e;
          }
        }
        iv.lower = std::clamp(std::min(ends[0], ends[1]), lo, hi);
        iv.upper = std::clamp(std::max(ends[0], ends[1]), lo, hi);
        iv.touches_lower = iv.lower <= lo + 1e-3 * (hi - lo);
        iv.touches_upper = iv.upper >= hi - 1e-3 * (hi - lo);
        ne.intervals.push_back(iv);
      }
    }
    rd.named = ne.effect;
    rd.decision =
        "named " + ne.effect + " (adjusted p " + fmt(dec.p_holm[dec.named], 4) + ", leads by ΔAICc " +
        fmt(
            [&] {
              double best2 = 1e300;
              for (std::size_t i = 0; i < cands.size(); ++i)
                if (int(i) != dec.named) best2 = std::min(best2, dec.aicc[i]);
              return best2 - dec.aicc[dec.named];
            }(),
            1) +
        ", bootstrap " + fmt(100 * ne.bootstrap_frequency, 0) + "%" +
        (ne.bootstrap_frequency < o.bootstrap_min ? ", below the 60% check: treat as tentative" : "") + ")";
    log("  " + rd.decision);
    // Step 6: add, then the backward check.
    included.insert(ne.effect);
    cur = win.terms;
    x = win.fit.x;
    r = win.fit.r;
    R.named.push_back(ne);
    if (round >= 2) {
      const Mat& J = win.fit.J;
      int off = 0;
      for (std::size_t ti = 0; ti < cur.size(); ++ti) {
        const Term* t = cur[ti];
        const int k = t->size();
        if (t->effect && t->label != ne.effect) {
          Vec xd = x;
          for (int j = 0; j < k; ++j) xd[off + j] = t->neutral[j];
          const Vec rd0 = ev.r(cur, xd);
          std::vector<int> others;
          for (int a = 0; a < int(x.size()); ++a)
            if (a < off || a >= off + k) others.push_back(a);
          Mat Jo(n, others.size());
          Vec lo_o(others.size()), hi_o(others.size()), x_o(others.size());
          const Vec lo_all = concat_vec(cur, &Term::lo), hi_all = concat_vec(cur, &Term::hi);
          for (std::size_t a = 0; a < others.size(); ++a)
            Jo.col(a) = J.col(others[a]), lo_o[a] = lo_all[others[a]], hi_o[a] = hi_all[others[a]],
            x_o[a] = xd[others[a]];
          const Vec d = bounded_ls(Jo, rd0, x_o, lo_o, hi_o);
          const double c_drop = (rd0 - Jo * d).squaredNorm();
          const double p = lrt_p_value((c_drop - r.squaredNorm()) / dec.phi, k, t->on_bound_null);
          if (p > o.alpha) {
            log("  backward check drops " + t->label);
            rd.dropped.push_back(t->label);
            for (auto& nn : R.named)
              if (nn.effect == t->label) nn.dropped = true;
            included.erase(t->label);
            Vec xn(x.size() - k);
            for (std::size_t a = 0; a < others.size(); ++a) xn[a] = x_o[a] + d[a];
            cur.erase(cur.begin() + ti);
            x = xn;
            r = ev.r(cur, x);
            break;  // one drop per round
          }
        }
        off += k;
      }
    }
    std::vector<int> idx(cf.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return cf[a].aicc < cf[b].aicc; });
    for (int i : idx) rd.candidates.push_back(cf[i]);
    R.rounds.push_back(rd);
  }
  for (auto& s : not_applicable) R.disagreement_words.push_back("not screened: " + s);
  std::stable_partition(R.named.begin(), R.named.end(), [](const NamedEffect& e) { return !e.dropped; });
  const Vec mu = ev.to_mu(r);
  R.predicted_after.assign(mu.data(), mu.data() + n);
  R.chi2_after = r.squaredNorm();
  R.rmse_after = rmse(R.points, R.predicted_after);
  std::map<double, std::pair<double, int>> ab, aa;
  for (int i = 0; i < n; ++i) {
    const double a = R.points[i].angle_deg;
    ab[a].first += std::pow(R.predicted_before[i] - R.points[i].measured, 2), ab[a].second++;
    aa[a].first += std::pow(R.predicted_after[i] - R.points[i].measured, 2), aa[a].second++;
  }
  for (auto& [a, v] : ab) R.rmse_angle_before[a] = std::sqrt(v.first / v.second);
  for (auto& [a, v] : aa) R.rmse_angle_after[a] = std::sqrt(v.first / v.second);
  R.disagreement_after = locate_disagreement(R.points, R.predicted_after);
  R.final_spec = ev.spec(cur, x);
  R.evaluations = ev.count();
  R.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return R;
}

}  // namespace traction
