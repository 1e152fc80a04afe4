// The one-parameter fit of the discrepancy workflow on a saturating response:
// a fake (instant) predictor whose change does most of its work before a knee
// and then grows slowly, as a follower preload's does (its first 30 N of 120
// give most of the change). A fit that stops where the chord from the neutral
// value matches the data's demand stops at the knee; a least-squares fit must
// go on to the truth.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/analysis/discrepancy.hpp"
#include "traction/parse/model_io.hpp"

using namespace traction;

namespace {

/// The strength the posterior_ligaments effect added to model1-ch5 (which has
/// no ligaments): the mean ligament stiffness over seed T12's C2-C3 value.
double strength(const ModelSpec& s) {
  double f = 0;
  for (const auto& l : s.ligaments) f += l.stiffness / 91.74e3 / 5;
  return f;
}

/// Saturating in the strength x: 2 (1 - exp(-x / 0.08)) + 0.5 x, which reaches
/// 92% of its value at the knee x = 0.2 of the truth's 1.2 and then creeps,
/// times a pattern over the points (posterior opens, anterior closes, more
/// at the lower segments), plus a constant the base already misses.
std::vector<double> saturating(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  const double x = strength(s);
  const double amp = 2.0 * (1.0 - std::exp(-x / 0.08)) + 0.5 * x;
  std::vector<double> y;
  for (const auto& p : pts) {
    const double side = p.side == "posterior" ? 1.0 : -1.0;
    const double seg = double(p.segment[1] - '0') - 4.0;
    y.push_back(1e-3 * (0.1 + amp * side * (1.0 + 0.2 * seg)));
  }
  return y;
}

}  // namespace

TEST(OneParameterFit, GoesPastTheKneeOfASaturatingResponse) {
  const ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec truth = base;
  apply_effect(truth, *effect_registry().get("posterior_ligaments"), {1.2});
  const double x_truth = strength(truth);
  ASSERT_GT(x_truth, 1.0);  // the strength is the effect's value (ligaments are new here)
  DiscoveryOptions o;
  o.effects = {"posterior_ligaments"};
  o.predictor = saturating;
  o.noise_mm = 0.01;
  o.bootstrap = 0;
  o.max_effects = 1;
  SynthOptions so;
  so.noise_mm = 0.0;
  so.predictor = o.predictor;
  const auto pts = fit_points(synthesize(truth, so));
  const auto r = discover(base, pts, o);
  ASSERT_EQ(r.named.size(), 1u) << r.stop_reason;
  EXPECT_EQ(r.named[0].effect, "posterior_ligaments");
  // Zero noise: the least-squares value is the truth. Measured 2026-12-21:
  // 1.2000 with the polish on the profile χ², 1.107 without (the search on
  // the chord's amplitude alone stops where the chord matches the demand).
  EXPECT_NEAR(r.named[0].values[0], 1.2, 0.01);
  EXPECT_LT(r.rmse_after.overall, 0.05e-3);
}
