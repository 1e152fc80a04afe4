// Step 5 of the discrepancy workflow as a function, and the ceiling it puts on
// recovery (docs/discovery.md, "Name" and "Tests on hidden
// effects"; docs/discovery.md).
//
// naming_decision() is the rule discover() applies to one round's fits: an
// effect is named only when it passes a likelihood-ratio test corrected for a
// null value on a bound (Self & Liang 1987: ½χ²₀ + ½χ²₁) and for the number of
// candidates (Holm 1979), has the lowest AICc, and leads the runner-up by
// ΔAICc >= min_delta_aicc; else the ambiguity set is returned.
//
// recovery_ceiling() asks how often that rule can name the truth at all on a
// given data grid: it draws standardised data y = Δy_truth + N(0, I) and fits
// every candidate exactly and linearly along its own change Δy_c (amplitude
// within the candidate's bounds), then applies naming_decision(). No simulation:
// the fits are the best any fitting procedure could do if the effects were
// linear, so the rate is the rule's ceiling on that grid. Two effects whose
// changes have |cos| = c share all but (1 - c²) of the truth's noncentrality λ,
// so the truth's expected AICc lead is about λ (1 - c²): the ceiling shows what
// that costs in recovery.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace traction {

/// What the naming rule decided on one round's fits (indices into the candidates).
struct NamingDecision {
  int named = -1;              ///< -1: nothing named
  std::vector<int> passing;    ///< pass the Holm-corrected LRT, by AICc
  std::vector<int> ambiguous;  ///< the ambiguity set when nothing is named but something passes
  double phi = 1.0;            ///< dispersion φ = max(1, χ²_best / df_best) (1 unless estimated)
  std::vector<double> p, p_holm, aicc, lrt;  ///< per candidate
};

struct NamingRule {
  double alpha = 0.05;          ///< family-wise level of the LRT (Holm)
  double min_delta_aicc = 2.0;  ///< lead over the runner-up needed to name
  /// Scale χ² by the dispersion φ of the best fit (quasi-likelihood: guards
  /// against an understated noise level). discover() does.
  bool estimate_dispersion = true;
};

/// The rule on one round: `chi2_0` of the model being tested (with `q`
/// parameters), `chi2[c]` after adding candidate c with `k[c]` parameters whose
/// null value is on a bound when `on_bound[c]`; `n` data points.
NamingDecision naming_decision(double chi2_0, int q, const std::vector<double>& chi2,
                               const std::vector<int>& k, const std::vector<bool>& on_bound, int n,
                               const NamingRule& rule = {});

/// A candidate of the ceiling: its change of the standardised outputs (Δy/σ)
/// at a reference value, and the amplitudes (multiples of that change) its
/// bounds allow, linearised: a ∈ [amplitude_min, amplitude_max].
struct CeilingCandidate {
  std::string name;
  std::vector<double> change;  ///< Δy/σ at the reference value
  double amplitude_min = 0.0, amplitude_max = 1.0;
  bool on_bound_null = false;  ///< the neutral value lies on a bound (½χ²₀ + ½χ²₁)
};

struct RecoveryCeiling {
  int draws = 0;
  std::vector<int> named;  ///< per candidate: draws in which the rule named it
  int ambiguous_with_truth = 0, ambiguous_without_truth = 0, none = 0;
  /// Fraction of draws naming candidate `truth` (the false-name rate when truth < 0).
  double rate(int truth) const;
};

/// How often naming_decision() names each candidate when the data are
/// `truth_change` (Δy/σ; empty or zero: no effect) plus standard normal noise
/// and every candidate is fitted exactly and linearly. `truth` is the index of
/// the true candidate (-1: none), used to count ambiguity sets holding it.
/// Deterministic for a seed. Throws std::invalid_argument when the changes'
/// lengths differ or an amplitude range is empty.
RecoveryCeiling recovery_ceiling(const std::vector<CeilingCandidate>& candidates, int truth,
                                 const std::vector<double>& truth_change, int draws, std::uint64_t seed,
                                 const NamingRule& rule = {});

}  // namespace traction
