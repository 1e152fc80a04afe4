// Effect sizes of the hidden-effect benchmark (docs/discovery.md,
// "Tests on hidden effects"): the effect value whose simulated change of the data
// grid has noncentrality lambda = |(I - H) dy(v)|^2 / sigma^2 (H: the hat matrix
// of the base's free parameters; the benchmark frees none, so H = 0), found by a
// bracketed secant root-find on the real simulated lambda; and the signature
// cosines between effects on the benchmark grid.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "traction/analysis/effects.hpp"
#include "traction/analysis/naming.hpp"

namespace traction::bench {

/// Simulates the data grid for a spec (the benchmark's predictor, memoised by it).
using GridPredictor = std::function<std::vector<double>(const ModelSpec&)>;

struct EffectSize {
  std::string effect;
  double lambda_target = 0.0;
  double lambda_actual = 0.0;    ///< at `value`, from the real simulation
  double value = 0.0;            ///< effect parameter
  double lambda_at_bound = 0.0;  ///< the largest lambda the bound in the step's direction gives
  double bound = 0.0;
  bool reachable = false;  ///< |lambda_actual / lambda_target - 1| <= tolerance
  int evaluations = 0;     ///< grid simulations spent
  std::vector<double> y;   ///< the grid with the effect at `value` (m)
};

/// lambda of a simulated grid `y` against the base grid `y0` (H = 0).
double noncentrality(const std::vector<double>& y, const std::vector<double>& y0, double sigma);

/// Finds v in (neutral, bound] (the direction of the parameter's signature step)
/// with lambda(v) within `tolerance` (relative) of `lambda_target`: secant steps
/// on log lambda against log |v - neutral| (lambda ~ |v - neutral|^2 for a linear
/// effect), kept inside the bracket by bisection. When even the bound gives less
/// than the target, returns the bound with reachable = false.
EffectSize calibrate_effect_size(const ModelSpec& base, const Effect& e, const std::vector<double>& y0,
                                 double sigma, double lambda_target, const GridPredictor& predict,
                                 double tolerance = 0.05, int max_evaluations = 24);

/// Signature of effect `e` on the grid: (y(neutral + step) - y0) / sigma.
std::vector<double> signature(const ModelSpec& base, const Effect& e, const std::vector<double>& y0,
                              double sigma, const GridPredictor& predict);

/// A table along the effect's range (neutral to the bound in the step's
/// direction, geometric in |v - neutral|): lambda, the local exponent
/// d log lambda / d log |v - neutral| (2 for a linear effect), and the |cos|
/// of dy(v) with the signature and with the finite difference at v (the local
/// direction). Shows where an effect is nonlinear or noisy.
std::string effect_curve(const ModelSpec& base, const Effect& e, const std::vector<double>& y0, double sigma,
                         const GridPredictor& predict, int points = 12);

/// The naming rule's recovery ceiling on the benchmark grid (traction/naming.hpp):
/// at each λ every effect is a candidate along its change at its calibrated size
/// (at the bound where λ is unreachable), its amplitude bounds linearised from
/// the parameter's bounds. at[l][i]: the truth is effect i at lambdas[l] (empty
/// for an unreachable size); null: no effect (candidates at the largest λ).
struct Ceilings {
  std::vector<std::vector<RecoveryCeiling>> at;
  RecoveryCeiling null;
  int draws = 0;
};
/// `sizes` as calibrate_effect_size() gives them, effect-major
/// (sizes[i * n_lambdas + l]); `effects` their names in that order. Throws
/// std::invalid_argument for an effect with more than one parameter.
Ceilings recovery_ceilings(const std::vector<EffectSize>& sizes, const std::vector<std::string>& effects,
                           std::size_t n_lambdas, const std::vector<double>& y0, double sigma, int draws,
                           std::uint64_t seed, const NamingRule& rule = {});

/// |cos| between two vectors (0 if either is zero).
double abs_cosine(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace traction::bench
