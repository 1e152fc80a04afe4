// The discrepancy workflow (docs/discovery.md, docs/discovery.md):
// recalibrate the base, locate the disagreement, screen the candidate effects by
// score statistic with finite-difference signatures, fit each within its bounds,
// name an effect only when a boundary-corrected, Holm-corrected likelihood-ratio
// test and ΔAICc >= 2 say so (else report the ambiguity set), check it by a
// parametric bootstrap and a profile-likelihood interval, add it and repeat with
// a backward check.
//
// Cost model: one "evaluation" = one simulation of the data grid (one trial per
// device × angle, run in parallel by traction::predict). Signatures cost one to
// four evaluations per parameter (the step is adapted to the noise in round 1);
// fits are linearised from the signatures, then the best few refined with a few
// real evaluations (one parameter: a root-find of the effect's amplitude;
// several: Gauss–Newton with Broyden secant updates); the bootstrap is
// linearised around each candidate's fit (no simulation).
// Evaluations are memoised by parameter values.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "traction/analysis/calibration.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/analysis/holdout.hpp"
#include "traction/parse/model_io.hpp"

namespace traction {

// ---- statistics helpers --------------------------------------------------------

/// Upper tail P(chi2_k > x) (k >= 1; 1 for x <= 0).
double chi2_sf(double x, int k);
/// Quantile: the x with P(chi2_k <= x) = p.
double chi2_quantile(double p, int k);
/// p-value of a likelihood-ratio statistic t for k added parameters; with
/// `on_bound` the null value lies on a bound and the null distribution is the
/// Self & Liang mixture ½χ²_{k-1} + ½χ²_k (½χ²_0 + ½χ²_1 for k = 1).
double lrt_p_value(double t, int k, bool on_bound);
/// Holm step-down: which of `p` are rejected at family-wise level alpha.
std::vector<bool> holm_reject(const std::vector<double>& p, double alpha);
/// Holm-adjusted p-values.
std::vector<double> holm_adjust(const std::vector<double>& p);
/// AICc for a chi-square objective with `k` parameters and `n` points.
double aicc(double chi2, int k, int n);

// ---- options and results -------------------------------------------------------

/// Simulations shared between runs on the same base, grid layout, engine and
/// protocol (e.g. the hidden-effect tests); keyed by the parameter values.
struct EvaluationCache {
  std::mutex mu;
  std::map<std::string, std::vector<double>> values;
};

struct DiscoveryOptions {
  std::vector<std::string> effects;  ///< candidate names (empty: every registered effect)
  std::vector<std::string> free;  ///< base parameters to recalibrate (calibration's free_parameter() names)
  double noise_mm = 0.3;          ///< noise SD per segment value
  /// Each point keeps its own sigma (FitPoint::sigma, e.g. set by
  /// apply_spread_sigmas(), noise.hpp); noise_mm is then not used.
  bool point_sigmas = false;
  std::string sigma_rule;       ///< how the points' sigmas were set, in words (for the report)
  double alpha = 0.05;          ///< family-wise level of the naming test
  double min_delta_aicc = 2.0;  ///< lead over the runner-up needed to name
  /// Scale χ² by the dispersion φ = max(1, χ²_best / df_best) (quasi-likelihood;
  /// the default). False: the points' sigmas are taken as known (φ = 1), as
  /// when they are the subjects' measured spread (--noise-from-data); then a
  /// systematic misfit no longer dilutes every later test, and the held-out
  /// rule is what guards against over-fitting (docs/discovery.md).
  bool estimate_dispersion = true;
  double cosine_flag = 0.95;  ///< signature cosines above this: indistinguishable
  int max_effects = 3;
  int refine_top = 4;           ///< candidates refined with real evaluations per round
  int fit_evaluations = 5;      ///< real evaluations per refined fit
  int profile_evaluations = 2;  ///< per interval end
  int recalibration_evaluations = 16;
  /// Signature steps are adapted (round 1, at the base) so that the step's change
  /// of the outputs has noncentrality |Δy|²/σ² within a factor 2 of this value
  /// [chosen: about the smallest change the naming test detects; the Holm-corrected
  /// 5% point of ½χ²₀+½χ²₁ over 9 candidates is 6.4]; 0: the effects' declared steps.
  double signature_lambda = 10.0;
  int bootstrap = 200;  ///< parametric (linearised) bootstrap resamples
  double bootstrap_min = 0.6;
  std::uint64_t seed = 1;
  /// Held-out schemes ("angle", "device"; holdout.hpp): reported for the base and
  /// every model tested; with holdout_rule, a named effect is kept only if it
  /// also lowers the pooled held-out χ² (the held-out rule).
  std::vector<std::string> holdout;
  bool holdout_rule = true;
  /// When the held-out rule rejects a round's winner, the next candidate the
  /// in-sample rule names among the rest (having passed the Holm-corrected
  /// test in the full family) gets the held-out check, and so on.
  bool next_after_holdout_rejection = true;
  /// Step 5b (docs/discovery.md "Pairs"): when a round names no single effect,
  /// every pair of its candidates is fitted jointly, and a pair is named when
  /// the rule names it among the pairs, it leads every single fit by ΔAICc >=
  /// min_delta_aicc and each member adds to the other by the LRT.
  bool pairs = false;
  /// Real fits of pairs per pair step (best linearised first, only those that
  /// could still beat the best real one).
  int pair_refits = 8;
  /// After the last round, simulate the final model once more and list its
  /// trials still moving at their end (DiscoveryResult::moving_at_end; not
  /// counted in `evaluations`). Only without a custom `predictor` (which has
  /// no trials to check). The hidden-effect benchmark turns it off.
  bool check_final_rest = true;
  /// Step 6's joint refit after each name: every free parameter (the base's
  /// and the named effects') refitted together with this many real
  /// evaluations (0: off, the default: the named fit's values are kept).
  int refit_evaluations = 0;
  int holdout_evaluations = 6;  ///< real evaluations per fold's refit
  PredictOptions predict;       ///< engine, protocol, jobs (<= 2 on shared machines)
  /// Replaces traction::predict (tests use fakes; other engines/caches can plug in).
  std::function<std::vector<double>(const ModelSpec&, const std::vector<FitPoint>&)> predictor;
  std::function<void(const std::string&)> log;  ///< progress lines
  std::shared_ptr<EvaluationCache> cache;       ///< optional, shared between runs
};

struct CandidateFit {
  std::string effect;
  std::vector<std::string> parameters;
  std::vector<double> values, lower, upper, neutral;
  bool refined = false;  ///< fitted with real evaluations (else: linearised)
  int evaluations = 0;
  double score = 0.0;           ///< score statistic (1-df modification index), projected
  double signature_norm = 0.0;  ///< |projected signature| per unit parameter (standardised)
  double chi2 = 0.0, gain = 0.0, lrt = 0.0, p = 1.0, p_holm = 1.0, aicc = 0.0, bic = 0.0, weight = 0.0;
  bool passes = false;            ///< passes the Holm-corrected LRT
  bool on_bound = false;          ///< a fitted value is on a bound
  std::string note;               ///< e.g. "not applicable: ..."
  std::vector<double> predicted;  ///< m, per point
};

struct Interval {
  double lower = 0.0, upper = 0.0;
  bool touches_lower = false, touches_upper = false;
};

struct NamedEffect {
  std::string effect;
  std::vector<std::string> parameters;
  std::vector<double> values;  ///< the final model's (later rounds and the joint refit move them)
  /// The values when the effect was named: the intervals are profiled about
  /// these, so a value that later fits moved may lie outside its interval.
  std::vector<double> values_at_naming;
  std::vector<Interval> intervals;  ///< 95% profile likelihood (Wald for >1 parameter), at naming
  double bootstrap_frequency = 0.0;
  int round = 0;
  bool dropped = false;  ///< removed by a later backward check
  /// Per parameter: the value sits on a bound (within 1e-3 of the range), and
  /// which (-1 lower, +1 upper, 0 none).
  std::vector<bool> on_bound;
  std::vector<int> bound_side;
  std::string holdout_note;  ///< the held-out check's verdict in words (empty: not run)
};

/// True when a later round or the joint refit moved a value of `e` since it
/// was named (by more than 1e-6 relative): its interval then lies about the
/// naming values, not the final ones, and the reports say so.
inline bool moved_since_naming(const NamedEffect& e) {
  if (e.values_at_naming.size() != e.values.size()) return false;
  for (std::size_t j = 0; j < e.values.size(); ++j)
    if (std::abs(e.values[j] - e.values_at_naming[j]) > 1e-6 * std::max(1.0, std::abs(e.values_at_naming[j])))
      return true;
  return false;
}

struct DisagreementRow {
  std::string device, side;
  double mean_residual_mm = 0.0;               ///< data - model, per segment value
  double slope_model = 0.0, slope_data = 0.0;  ///< of the C2–C7 sum, mm/deg
  std::vector<std::string> worst_segments;
  double chi2 = 0.0;
  int n = 0;
};

struct Round {
  int index = 0;
  std::vector<std::string> included;  ///< effects in the model being tested
  double chi2 = 0.0;                  ///< of the model being tested
  int parameters = 0;
  double dispersion = 1.0;               ///< φ = max(1, χ²_best / df_best) (quasi-likelihood scale)
  std::vector<CandidateFit> candidates;  ///< ranked by AICc
  struct Pair {
    std::string a, b;
    double cosine;
  };
  std::vector<Pair> indistinguishable;
  std::string named;  ///< empty: nothing named this round
  std::vector<std::string> ambiguous;
  std::vector<std::string> dropped;  ///< by the backward check
  std::string decision;              ///< in words
  std::string holdout;               ///< the held-out rule's verdict in words (empty: not run)
  std::string heldout_rejected;      ///< named by the in-sample rule, rejected by the held-out rule (", ")
  std::vector<CandidateFit> pair_candidates;  ///< step 5b's pairs (the 10 best by AICc; empty: not run)
  std::string pair_decision;                  ///< step 5b's verdict in words
};

struct DiscoveryResult {
  std::string base;
  std::vector<FitPoint> points;
  double noise_mm = 0.0;
  std::string sigma_rule;  ///< how the per-value sigmas were set, in words (empty: noise_mm for all)
  bool estimated_dispersion = true;  ///< options.estimate_dispersion (false: sigmas known, φ = 1)
  std::uint64_t seed = 0;
  std::vector<std::string> recalibrated;    ///< base free parameters
  std::vector<double> recalibrated_values;  ///< after step 1
  std::vector<double> final_base_values;    ///< the same parameters in the final model (later fits move them)
  std::vector<double> predicted_before, predicted_recalibrated, predicted_after;  ///< m
  RmseTable rmse_before, rmse_after;
  /// RMSE (m) per traction angle, before and after.
  std::map<double, double> rmse_angle_before, rmse_angle_after;
  double chi2_before = 0.0, chi2_after = 0.0;
  int n = 0;
  std::vector<DisagreementRow> disagreement_before, disagreement_after;
  std::vector<std::string> disagreement_words;  ///< step 2, in words (before)
  std::vector<Round> rounds;
  std::vector<NamedEffect> named;      ///< final (not dropped) ones first
  std::vector<std::string> ambiguous;  ///< the last round's ambiguity set
  std::string stop_reason;
  int parameters_after = 0;  ///< fitted parameters of the final model (for χ²/dof)
  /// Held-out checks (options.holdout): the base first, then every model the
  /// held-out rule tested, the final model last.
  std::vector<HoldoutSummary> holdout;
  int evaluations = 0;  ///< simulations of the grid
  double wall_time_s = 0.0;
  ModelSpec final_spec;
  /// The final model's trials still moving at their end (trials_in_motion;
  /// options.check_final_rest): their values are read in motion.
  std::vector<std::string> moving_at_end;
};

/// Runs the workflow on `base` (its name is used for the report) against `points`.
DiscoveryResult discover(const ModelSpec& base, const std::vector<FitPoint>& points,
                         const DiscoveryOptions& opt);

/// The held-out checks (options.holdout, or "angle" and "device" when empty)
/// of `base` with the free parameters options.free fitted (none: the base as
/// it is) on the workflow's sigmas; each fold refits them from the all-data fit.
HoldoutSummary validate_holdout(const ModelSpec& base, const std::vector<FitPoint>& points,
                                const DiscoveryOptions& options);

/// Step 2 alone: the disagreement table of a prediction and sentences saying it.
std::vector<DisagreementRow> locate_disagreement(const std::vector<FitPoint>& points,
                                                 const std::vector<double>& predicted);
std::vector<std::string> describe_disagreement(const std::vector<DisagreementRow>& rows);

/// A reduced protocol for tests and quick looks [chosen]: settle 1 s (baseline
/// over its last 0.25 s), ramp 2 s, hold 1 s (measured over its last 0.25 s).
/// About a quarter of the cost of "ch45"; its numbers differ from ch45's, so
/// data and model must use the same protocol.
Protocol quick_protocol();
/// "quick" or any protocol_by_name() name.
Protocol discovery_protocol(const std::string& name);

// ---- synthetic "measured" data ----------------------------------------------------

struct SynthOptions {
  std::string model = "model1-ch5";
  std::vector<std::pair<std::string, std::vector<double>>> effects;  ///< applied in order
  double noise_mm = 0.0;
  std::uint64_t seed = 1;
  std::vector<std::string> devices{"inclined", "sitting"};
  std::vector<double> angles_deg{10, 20, 30, 40};
  std::vector<std::string> segments{"C23", "C34", "C45", "C56", "C67"};
  PredictOptions predict;
  std::function<std::vector<double>(const ModelSpec&, const std::vector<FitPoint>&)> predictor;
};

/// The model `o.model` with the effects applied, simulated on the grid, plus
/// N(0, noise) per segment value (deterministic for a seed, portable: own
/// generator). Totals C27 are the sums of the noisy segments. Values in m.
MeasuredData synthesize(const SynthOptions& o);
/// The same, for an already built spec.
MeasuredData synthesize(const ModelSpec& spec, const SynthOptions& o);
/// The experiment CSV layout (position,side,segment,angle_deg,change_mm).
std::string measured_csv(const MeasuredData& d);
/// Deterministic standard normal stream (splitmix64 + Box–Muller).
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : s_(seed) {}
  double next();
  double uniform();

 private:
  std::uint64_t s_;
  bool has_ = false;
  double spare_ = 0.0;
};

}  // namespace traction
