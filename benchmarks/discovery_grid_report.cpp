// Outcomes and the confusion-matrix report of the hidden-effect benchmark.
#include "discovery_grid_report.hpp"

#include "report/report_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

namespace traction::bench {

namespace {

std::string num(double v, int prec = 2) { return report::fixed(v, prec); }

/// Wilson score interval (95%) of k successes in n, in percent.
std::string wilson(int k, int n) {
  if (n == 0) return "–";
  const double z = 1.959963984540054, p = double(k) / n, z2 = z * z;
  const double c = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double h = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return num(100 * std::max(0.0, c - h), 0) + "–" + num(100 * std::min(1.0, c + h), 0) + "%";
}

std::string pct(int k, int n) { return n ? num(100.0 * k / n, 0) + "%" : "–"; }

std::string cell_key(const RunOutcome& r) {
  return r.truth == "none" ? std::string("none") : r.truth + " @ " + num(r.lambda_target, 0);
}

struct Tally {
  int runs = 0, correct = 0, wrong = 0, amb_in = 0, amb_out = 0, none = 0, extra = 0, omnibus = 0,
      short_fits = 0;
  double shortfall_max = 0.0;
  std::map<std::string, int> named;
  double lambda_actual = 0;
  void add(const RunOutcome& r) {
    ++runs;
    lambda_actual = r.lambda_actual;
    extra += !r.later.empty();
    omnibus += r.omnibus_consistent;
    short_fits += r.fit_shortfall > 0.5;
    shortfall_max = std::max(shortfall_max, r.fit_shortfall);
    if (r.first == "ambiguous")
      (r.truth_in_ambiguity_set ? amb_in : amb_out)++;
    else if (r.first == "none")
      ++none;
    else if (r.first == r.truth)
      ++correct;
    else
      ++wrong;
    if (r.first != "ambiguous" && r.first != "none") named[r.first]++;
  }
};

}  // namespace

RunOutcome outcome_of(const DiscoveryResult& r, const std::string& truth) {
  RunOutcome o;
  o.truth = truth;
  o.first = "none";
  o.value_fit = NAN;
  o.evaluations = r.evaluations;
  o.wall_s = r.wall_time_s;
  o.chi2_before = r.chi2_before;
  o.omnibus_consistent = r.chi2_before <= chi2_quantile(0.95, r.n);
  if (!r.rounds.empty()) {
    const Round& rd = r.rounds[0];
    o.phi = rd.dispersion;
    if (!rd.named.empty()) {
      o.first = rd.named;
    } else if (!rd.ambiguous.empty()) {
      o.first = "ambiguous";
      o.ambiguity_set = rd.ambiguous;
      o.truth_in_ambiguity_set =
          std::find(rd.ambiguous.begin(), rd.ambiguous.end(), truth) != rd.ambiguous.end();
    }
    const auto& c = rd.candidates;
    if (!c.empty()) o.best = c[0].effect, o.best_gain = c[0].gain;
    if (c.size() > 1) o.runner_up = c[1].effect, o.delta_aicc = c[1].aicc - c[0].aicc;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].effect == o.first && !c[i].values.empty()) o.value_fit = c[i].values[0];
      if (c[i].effect != truth) continue;
      o.truth_rank = int(i) + 1;
      o.truth_p_holm = c[i].p_holm;
      o.truth_value = c[i].values.empty() ? NAN : c[i].values[0];
      o.truth_gain = c[i].gain;
    }
  }
  for (const auto& n : r.named)
    if (n.round > 1) o.later.push_back(n.effect + (n.dropped ? " (dropped)" : ""));
  return o;
}

std::string confusion_markdown(const GridSettings& g, const std::vector<EffectSize>& sizes,
                               const std::vector<std::string>& effects,
                               const std::vector<std::vector<std::vector<double>>>& cosines,
                               const Ceilings& ceilings, const std::vector<RunOutcome>& runs) {
  // The ceiling of effect i at λ (NaN: not computed or unreachable).
  auto ceiling = [&](const std::string& e, double l) {
    for (std::size_t li = 0; li < g.lambdas.size() && li < ceilings.at.size(); ++li)
      if (g.lambdas[li] == l)
        for (std::size_t i = 0; i < effects.size() && i < ceilings.at[li].size(); ++i)
          if (effects[i] == e && ceilings.at[li][i].draws > 0) return ceilings.at[li][i].rate(int(i));
    return std::nan("");
  };
  // The mean ceiling at λ over the effects `include` accepts that have one (NaN: none).
  auto mean_ceiling = [&](double l, const std::function<bool(const std::string&)>& include) {
    double sum = 0;
    int n = 0;
    for (const auto& e : effects)
      if (include(e) && std::isfinite(ceiling(e, l))) sum += ceiling(e, l), ++n;
    return n ? sum / n : std::nan("");
  };
  auto percent = [](double fraction, int prec) {
    return std::isfinite(fraction) ? num(100.0 * fraction, prec) + "%" : "–";
  };
  std::ostringstream md;
  md << "# Discovery benchmark: confusion matrix\n\n"
     << "Command: `" << g.command << "`\n\n"
     << "Base `" << g.base << "`, engine " << g.engine << ", protocol `" << g.protocol << "`, angles";
  for (double a : g.angles) md << " " << num(a, 0);
  md << "° × both devices";
  if (g.forces.size() > 1) {
    md << " × pull forces";
    for (double f : g.forces) md << " " << num(f, 0);
    md << " N";
  } else if (!g.forces.empty()) {
    md << " at " << num(g.forces[0], 0) << " N";
  }
  md << " (" << g.points << " segment values), noise " << num(g.noise_mm, 3) << " mm, " << g.reps
     << " noise resamples per cell (" << g.null_reps << " null runs), " << g.bootstrap
     << " (linearised) bootstrap resamples per named effect, signature steps adapted to λ ≈ "
     << num(g.signature_lambda, 0) << " (0: the declared steps), "
     << "no base parameter free (H = 0). " << g.evaluations << " grid simulations, wall time "
     << num(g.wall_s / 60.0, 1) << " min.\n\n";
  md << "Outcome = round 1's decision (the first effect named); \"ambiguous\" = nothing named, the ambiguity "
        "set is reported (counted separately when it holds the truth); \"extra\" = a run that named a "
        "further "
        "effect in round 2.\n\n";

  md << "## Effect sizes\n\nThe value with λ = ‖Δy‖²/σ² within 5% of the target (bracketed secant on the "
        "simulated λ); \"unreachable\": even the bound in the signature's direction gives less.\n\n"
        "| effect | λ target | value | λ actual | λ at the bound (value) | simulations "
        "|\n|---|---|---|---|---|---|\n";
  for (const auto& s : sizes)
    md << "| " << s.effect << " | " << num(s.lambda_target, 0) << " | "
       << (s.reachable ? num(s.value, 4) : "unreachable") << " | " << num(s.lambda_actual, 1) << " | "
       << num(s.lambda_at_bound, 1) << " (" << num(s.bound, 3) << ") | " << s.evaluations << " |\n";

  md << "\n## Cosines between the effects\n\n|cos| between the effects' changes Δy at the sizes above (at "
        "the "
        "bound where the target is unreachable). In the linear picture the runner-up's gain is λ cos², so "
        "the "
        "expected AICc lead of the truth is λ (1 − cos²) with a standard deviation of about 2 √λ √(1 − "
        "cos²): "
        "a lead ≥ 2 in 95% of runs needs about cos < 0.8 at λ = 40.\n";
  for (std::size_t l = 0; l < cosines.size() && l < g.lambdas.size(); ++l) {
    md << "\nλ = " << num(g.lambdas[l], 0) << ":\n\n|  |";
    for (std::size_t j = 0; j < effects.size(); ++j) md << " " << j + 1 << " |";
    md << "\n|---|";
    for (std::size_t j = 0; j < effects.size(); ++j) md << "---|";
    md << "\n";
    for (std::size_t i = 0; i < effects.size(); ++i) {
      md << "| " << i + 1 << " " << effects[i] << " |";
      for (std::size_t j = 0; j < effects.size(); ++j)
        md << " " << (i == j ? "–" : num(cosines[l][i][j], 2)) << " |";
      md << "\n";
    }
  }

  md << "\n## The naming rule's ceiling on this grid\n\nHow often the naming rule names the truth when every "
        "candidate is fitted exactly and linearly along its change Δy above, its amplitude kept inside its "
        "bounds "
        "(traction::recovery_ceiling: "
     << ceilings.draws
     << " draws of N(0, σ²) noise per cell, no simulation). No fitting procedure can do better under the "
        "rule, "
        "except where an effect's nonlinearity separates it from its twin; the gap to 100% is the price of "
        "the "
        "cosines above.\n\n| effect |";
  for (double l : g.lambdas) md << " λ " << num(l, 0) << " |";
  md << "\n|---|";
  for (std::size_t l = 0; l < g.lambdas.size(); ++l) md << "---|";
  md << "\n";
  for (const auto& e : effects) {
    md << "| " << e << " |";
    for (double l : g.lambdas) {
      const double c = ceiling(e, l);
      md << " " << (std::isfinite(c) ? num(100.0 * c, 1) + "%" : "unreachable") << " |";
    }
    md << "\n";
  }
  md << "| mean over the reachable effects |";
  for (double l : g.lambdas)
    md << " " << percent(mean_ceiling(l, [](const std::string&) { return true; }), 1) << " |";
  md << "\n\nNo hidden effect: a false name in "
     << (ceilings.null.draws ? num(100.0 * ceilings.null.rate(-1), 1) : "–") << "% of the draws.\n";

  std::map<std::string, Tally> cells;
  std::vector<std::string> order;
  for (const auto& r : runs) {
    const std::string k = cell_key(r);
    if (!cells.count(k)) order.push_back(k);
    cells[k].add(r);
  }
  md << "\n## Confusion matrix\n\nRows: hidden effect @ λ; columns: round 1's decision.\n\n| truth @ λ | "
        "runs |";
  for (std::size_t j = 0; j < effects.size(); ++j) md << " " << j + 1 << " |";
  md << " ambiguous, truth in set | ambiguous, truth not in set | none | extra |\n|---|---|";
  for (std::size_t j = 0; j < effects.size() + 4; ++j) md << "---|";
  md << "\n";
  for (const auto& k : order) {
    const Tally& t = cells[k];
    md << "| " << k << " | " << t.runs << " |";
    for (const auto& e : effects) {
      const int c = t.named.count(e) ? t.named.at(e) : 0;
      const bool diag = k.rfind(e + " @", 0) == 0;
      md << " " << (c ? (diag ? "**" + std::to_string(c) + "**" : std::to_string(c)) : ".") << " |";
    }
    md << " " << t.amb_in << " | " << t.amb_out << " | " << t.none << " | " << t.extra << " |\n";
  }

  md << "\n## Rates\n\n\"Ceiling\": the rule's ceiling above, averaged over the cells run.\n\n"
        "| λ | runs | correct name | (95% CI) | ceiling | truth in ambiguity set | wrong name | ambiguous "
        "without truth | none |\n|---|---|---|---|---|---|---|---|---|\n";
  std::map<double, Tally> by_lambda;
  Tally null;
  for (const auto& r : runs) (r.truth == "none" ? null : by_lambda[r.lambda_target]).add(r);
  for (const auto& [l, t] : by_lambda) {
    const double c =
        mean_ceiling(l, [&](const std::string& e) { return cells.count(e + " @ " + num(l, 0)) > 0; });
    md << "| " << num(l, 0) << " | " << t.runs << " | " << t.correct << " (" << pct(t.correct, t.runs)
       << ") | " << wilson(t.correct, t.runs) << " | " << percent(c, 0) << " | " << t.amb_in << " | "
       << t.wrong << " | " << t.amb_out << " | " << t.none << " |\n";
  }
  md << "\nRuns whose data the omnibus test calls consistent with the base (χ² below the 95% point of χ²_n; "
        "a "
        "stop rule that applied before round 1 would have screened nothing in them):";
  for (const auto& [l, t] : by_lambda)
    md << " λ " << num(l, 0) << ": " << t.omnibus << " / " << t.runs << ";";
  md << " no effect: " << null.omnibus << " / " << null.runs << ".\n";
  md << "\nFits of the hidden effect that gained less than its true value would (shortfall > 0.5 in χ²: the "
        "fit missed the optimum):";
  for (const auto& [l, t] : by_lambda)
    md << " λ " << num(l, 0) << ": " << t.short_fits << " / " << t.runs << " (largest "
       << num(t.shortfall_max, 1) << ");";
  md << "\n";
  md << "\nRuns with a further effect named in round 2 (\"extra\"):";
  for (const auto& [l, t] : by_lambda) md << " λ " << num(l, 0) << ": " << t.extra << " / " << t.runs << ";";
  md << " no effect: " << null.extra << " / " << null.runs << ".\n";
  const int false_names = null.wrong;  // for a null run every name is wrong
  md << "\nNo hidden effect: false name in " << false_names << " / " << null.runs << " ("
     << pct(false_names, null.runs) << ", 95% CI " << wilson(false_names, null.runs) << "); ambiguous "
     << null.amb_out << ", none " << null.none
     << "; the rule's ceiling: " << (ceilings.null.draws ? num(100.0 * ceilings.null.rate(-1), 1) + "%" : "–")
     << ".\n\nPer effect (correct / runs at each λ, and the rule's ceiling):\n\n| effect |";
  for (const auto& [l, t] : by_lambda) md << " λ " << num(l, 0) << " |";
  md << " misses |\n|---|";
  for (std::size_t j = 0; j <= by_lambda.size(); ++j) md << "---|";
  md << "\n";
  for (const auto& e : effects) {
    md << "| " << e << " |";
    std::string misses;
    for (const auto& [l, t0] : by_lambda) {
      (void)t0;
      const std::string k = e + " @ " + num(l, 0);
      if (!cells.count(k)) {
        md << " – |";
        continue;
      }
      const Tally& t = cells[k];
      const double c = ceiling(e, l);
      md << " " << t.correct << "/" << t.runs
         << (std::isfinite(c) ? " (ceiling " + num(100.0 * c, 0) + "%)" : "") << " |";
      std::string m;
      for (const auto& [n, count] : t.named)
        if (n != e) m += n + " " + std::to_string(count) + ", ";
      if (t.amb_in) m += "ambiguous(with truth) " + std::to_string(t.amb_in) + ", ";
      if (t.amb_out) m += "ambiguous(without) " + std::to_string(t.amb_out) + ", ";
      if (t.none) m += "none " + std::to_string(t.none) + ", ";
      if (!m.empty()) misses += "λ" + num(l, 0) + ": " + m.substr(0, m.size() - 2) + "; ";
    }
    md << " " << (misses.empty() ? "" : misses.substr(0, misses.size() - 2)) << " |\n";
  }
  return md.str();
}

std::string confusion_csv(const std::vector<RunOutcome>& runs) {
  std::map<std::pair<std::string, double>, std::map<std::string, int>> m;
  for (const auto& r : runs) {
    std::string o = r.first;
    if (o == "ambiguous")
      o = r.truth_in_ambiguity_set ? "ambiguous_truth_in_set" : "ambiguous_truth_not_in_set";
    m[{r.truth, r.lambda_target}][o]++;
  }
  std::ostringstream s;
  s << "truth,lambda_target,outcome,count\n";
  for (const auto& [k, row] : m)
    for (const auto& [o, c] : row) s << k.first << "," << k.second << "," << o << "," << c << "\n";
  return s.str();
}

std::string runs_csv(const std::vector<RunOutcome>& runs) {
  std::ostringstream s;
  s.precision(6);
  s << "truth,lambda_target,lambda_actual,value,rep,seed,outcome,truth_in_ambiguity_set,ambiguity_set,later_"
       "names,"
       "value_fit,best,runner_up,delta_aicc,truth_rank,truth_p_holm,truth_value,truth_gain,best_gain,phi,"
       "chi2_before,omnibus_consistent,gain_at_truth,fit_shortfall,evaluations,wall_s\n";
  auto join = [](const std::vector<std::string>& v) {
    std::string o;
    for (const auto& x : v) o += (o.empty() ? "" : ";") + x;
    return o;
  };
  for (const auto& r : runs)
    s << r.truth << "," << r.lambda_target << "," << r.lambda_actual << "," << r.value << "," << r.rep << ","
      << r.seed << "," << r.first << "," << r.truth_in_ambiguity_set << "," << join(r.ambiguity_set) << ","
      << join(r.later) << "," << r.value_fit << "," << r.best << "," << r.runner_up << "," << r.delta_aicc
      << "," << r.truth_rank << "," << r.truth_p_holm << "," << r.truth_value << "," << r.truth_gain << ","
      << r.best_gain << "," << r.phi << "," << r.chi2_before << "," << r.omnibus_consistent << ","
      << r.gain_at_truth << "," << r.fit_shortfall << "," << r.evaluations << "," << r.wall_s << "\n";
  return s.str();
}

std::string sizes_csv(const std::vector<EffectSize>& sizes) {
  std::ostringstream s;
  s.precision(8);
  s << "effect,lambda_target,value,lambda_actual,reachable,lambda_at_bound,bound,evaluations\n";
  for (const auto& z : sizes)
    s << z.effect << "," << z.lambda_target << "," << z.value << "," << z.lambda_actual << "," << z.reachable
      << "," << z.lambda_at_bound << "," << z.bound << "," << z.evaluations << "\n";
  return s.str();
}

}  // namespace traction::bench
