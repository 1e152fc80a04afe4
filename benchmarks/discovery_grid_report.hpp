// Outcomes and the confusion-matrix report of the hidden-effect benchmark
// (benchmarks/discovery_grid.cpp).
#pragma once
#include <string>
#include <vector>

#include "discovery_grid_size.hpp"
#include "traction/analysis/discrepancy.hpp"

namespace traction::bench {

/// One discover() run on one noisy data set.
struct RunOutcome {
  std::string truth;  ///< hidden effect ("none" for a null run)
  double lambda_target = 0, lambda_actual = 0, value = 0;
  int rep = 0;
  std::uint64_t seed = 0;
  /// Round 1's decision: an effect name, "ambiguous" or "none".
  std::string first;
  bool truth_in_ambiguity_set = false;
  std::vector<std::string> ambiguity_set;
  std::vector<std::string> later;  ///< effects named in later rounds (extra names)
  double value_fit = 0.0;          ///< round 1's fitted value of the named effect (NaN if none)
  // Round 1's candidate table, for the reasons of a miss.
  std::string best, runner_up;  ///< by AICc
  double delta_aicc = 0.0;      ///< runner-up minus best
  int truth_rank = 0;           ///< 1 = best AICc (0: null run or not screened)
  double truth_p_holm = 1.0, truth_value = 0.0, truth_gain = 0.0, best_gain = 0.0, phi = 1.0;
  /// The data's χ² against the base, and whether it is below the 95% point of
  /// χ²_n (the omnibus test would call the base consistent with the noise).
  double chi2_before = 0.0;
  bool omnibus_consistent = false;
  /// χ² gain the hidden effect's own value gives (data minus the truth is the
  /// noise, so no simulation is needed): a least-squares fit of the truth must
  /// gain at least this much; fit_shortfall = gain_at_truth - truth_gain > 0
  /// is a fit that missed the optimum.
  double gain_at_truth = 0.0, fit_shortfall = 0.0;
  int evaluations = 0;
  double wall_s = 0.0;
};

/// Summarises a discover() result for the benchmark.
RunOutcome outcome_of(const DiscoveryResult& r, const std::string& truth);

/// Settings the report states.
struct GridSettings {
  std::string base, engine, protocol, command;
  std::vector<double> angles, forces, lambdas;
  double noise_mm = 0, signature_lambda = 0;
  int reps = 0, null_reps = 0, bootstrap = 0, points = 0;
  double wall_s = 0;
  int evaluations = 0;
};

/// confusion.md: settings, the effect sizes, the cosines between the effects'
/// changes at the calibrated sizes (cosines[l]: at lambdas[l]), the confusion
/// matrix, per-cell and overall rates, each beside the naming rule's ceiling
/// on this grid (`ceilings`, from recovery_ceilings()).
std::string confusion_markdown(const GridSettings& g, const std::vector<EffectSize>& sizes,
                               const std::vector<std::string>& effects,
                               const std::vector<std::vector<std::vector<double>>>& cosines,
                               const Ceilings& ceilings, const std::vector<RunOutcome>& runs);
/// confusion.csv: truth, lambda, outcome, count.
std::string confusion_csv(const std::vector<RunOutcome>& runs);
/// runs.csv: one row per run.
std::string runs_csv(const std::vector<RunOutcome>& runs);
/// sizes.csv: the effect-size calibration per effect and lambda.
std::string sizes_csv(const std::vector<EffectSize>& sizes);

}  // namespace traction::bench
