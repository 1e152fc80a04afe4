// Hidden-effect tests of the discrepancy workflow on the ODE engine (the CI
// version, kept small): the reduced "quick" protocol (1 s settle, 2 s ramp, 1 s
// hold), the two outer angles 10° and 40°, both devices (4 trials per grid
// simulation), base model1-ch5. On Model 1 two effects barely move the disc
// spaces (hip stiffness x0.3: ~1e-4 mm; COR shift -12 mm: ~1e-2 mm), so their
// zero-noise recovery is checked at a correspondingly small sigma; with
// realistic noise they are not detectable on this model (docs/discovery.md). Simulations are shared between
// the tests through one EvaluationCache (the base's signatures are computed once).
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/quick_discovery.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/sim/backend.hpp"

using namespace traction;

namespace {

using test::have_ode;
PredictOptions quick() { return test::quick_ode(); }

std::shared_ptr<EvaluationCache> shared_cache() {
  static auto c = std::make_shared<EvaluationCache>();
  return c;
}

std::vector<FitPoint> synth(const std::vector<std::pair<std::string, std::vector<double>>>& effects,
                            double noise, std::uint64_t seed) {
  SynthOptions o;
  o.model = "model1-ch5";
  o.effects = effects;
  o.noise_mm = noise;
  o.seed = seed;
  o.angles_deg = {10, 40};
  o.predict = quick();
  return fit_points(synthesize(o));
}

DiscoveryOptions opts() {
  DiscoveryOptions o;
  o.predict = quick();
  o.noise_mm = 0.01;  // the likelihood's sigma for zero-noise data: 0.01 mm per value
  o.bootstrap = 100;
  o.max_effects = 2;
  o.cache = shared_cache();
  return o;
}

const ModelSpec& base() {
  static const ModelSpec b = load_model_spec("model1-ch5");
  return b;
}

struct Hidden {
  const char* effect;
  double value, tolerance;
  double sigma_mm = 0.01;  ///< the likelihood's sigma for the zero-noise data
};

}  // namespace

#define REQUIRE_ODE() \
  if (!have_ode()) GTEST_SKIP() << "ODE backend not built"

TEST(Discovery, NeutralParameterReproducesTheBase) {
  REQUIRE_ODE();
  std::vector<FitPoint> pts = synth({}, 0.0, 1);
  const auto y0 = predict(base(), pts, quick());
  for (const auto& e : effect_registry().all()) {
    ModelSpec s = base();
    apply_effect(s, *e, neutral_values(*e));
    const auto y = predict(s, pts, quick());
    for (std::size_t i = 0; i < y.size(); ++i) ASSERT_LE(std::abs(y[i] - y0[i]), 1e-12) << e->name();
  }
}

class HiddenEffect : public ::testing::TestWithParam<Hidden> {};

TEST_P(HiddenEffect, IsNamedAndRecovered) {
  REQUIRE_ODE();
  const Hidden h = GetParam();
  const auto pts = synth({{h.effect, {h.value}}}, 0.0, 1);
  DiscoveryOptions o = opts();
  o.noise_mm = h.sigma_mm;
  const DiscoveryResult r = discover(base(), pts, o);
  ASSERT_FALSE(r.named.empty()) << h.effect << ": " << r.stop_reason
                                << (r.ambiguous.empty() ? "" : " ambiguous with " + r.ambiguous.back());
  EXPECT_EQ(r.named[0].effect, h.effect);
  EXPECT_NEAR(r.named[0].values[0], h.value, h.tolerance);
  EXPECT_LT(r.rmse_after.overall, 0.5 * r.rmse_before.overall);
}

INSTANTIATE_TEST_SUITE_P(
    EveryShippedEffect, HiddenEffect,
    ::testing::Values(Hidden{"posterior_ligaments", 0.6, 0.1}, Hidden{"shear_freedom", 0.02, 0.006},
                      Hidden{"nonlinear_rotation", 0.7, 0.15}, Hidden{"compression_stiffness", 4.0, 1.0},
                      Hidden{"disc_stiffness_scale", 1.5, 0.15}, Hidden{"hip_stiffness", 0.4, 0.1, 1e-5},
                      Hidden{"rom_scale", 1.5, 0.2}, Hidden{"halter_split", 0.2, 0.05},
                      Hidden{"cor_shift", -10.0, 1.5, 1e-3}),
    [](const auto& test_info) { return std::string(test_info.param.effect); });

TEST(Discovery, NoHiddenEffectNamesNothing) {
  REQUIRE_ODE();
  const DiscoveryResult r = discover(base(), synth({}, 0.0, 1), opts());
  EXPECT_TRUE(r.named.empty());
}

TEST(Discovery, ShuffledLabelsNameNothing) {
  REQUIRE_ODE();
  // The discrepancy of data with a hidden effect, centred (a common shift is a
  // real structure any stiffness effect explains) and its labels shuffled over
  // the grid: unstructured disagreement of the same size must name nothing.
  auto pts = synth({{"posterior_ligaments", {0.6}}}, 0.0, 1);
  const auto y0 = predict(base(), pts, quick());
  std::vector<double> d(pts.size());
  double mean = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) mean += (d[i] = pts[i].measured - y0[i]) / pts.size();
  NormalStream ns(11);
  for (std::size_t i = d.size() - 1; i > 0; --i) std::swap(d[i], d[std::size_t(ns.uniform() * (i + 1))]);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i].measured = y0[i] + d[i] - mean;
  const DiscoveryResult r = discover(base(), pts, opts());
  EXPECT_TRUE(r.named.empty()) << r.named[0].effect;
}

TEST(Discovery, FixedSeedMiniBenchmark) {
  REQUIRE_ODE();
  // Noise 0.02 mm (known) on the 40 values; two effects and two null runs.
  int correct = 0, false_names = 0;
  const std::vector<std::pair<std::string, double>> cases = {{"posterior_ligaments", 0.6},
                                                             {"shear_freedom", 0.02}};
  std::uint64_t seed = 100;
  DiscoveryOptions o = opts();
  o.noise_mm = 0.02;
  for (const auto& [e, v] : cases) {
    const auto r = discover(base(), synth({{e, {v}}}, 0.02, seed++), o);
    correct += !r.named.empty() && r.named[0].effect == e;
  }
  for (int k = 0; k < 2; ++k) false_names += !discover(base(), synth({}, 0.02, seed++), o).named.empty();
  EXPECT_EQ(correct, 2);
  EXPECT_EQ(false_names, 0);
}
