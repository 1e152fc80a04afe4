// The discrepancy workflow's statistics and logic, without a physics engine:
// chi-square helpers, the boundary LRT, Holm, the effect library's nesting, and
// the workflow on a fake (instant) predictor.
#include <gtest/gtest.h>

#include <cmath>

#include "traction/analysis/discrepancy.hpp"
#include "traction/parse/model_io.hpp"

using namespace traction;

TEST(DiscrepancyStats, ChiSquare) {
  EXPECT_NEAR(chi2_sf(3.841458820694124, 1), 0.05, 1e-9);
  EXPECT_NEAR(chi2_sf(5.991464547107979, 2), 0.05, 1e-9);
  EXPECT_NEAR(chi2_quantile(0.95, 1), 3.841458820694124, 1e-6);
  EXPECT_NEAR(chi2_quantile(0.95, 30), 43.77297182574219, 1e-5);
  // Self & Liang: half the chi2_1 tail on a bound.
  EXPECT_NEAR(lrt_p_value(3.841458820694124, 1, true), 0.025, 1e-9);
  EXPECT_EQ(lrt_p_value(0.0, 1, true), 1.0);
  EXPECT_NEAR(lrt_p_value(3.841458820694124, 1, false), 0.05, 1e-9);
}

TEST(DiscrepancyStats, Holm) {
  const auto adj = holm_adjust({0.01, 0.04, 0.03, 0.5});
  EXPECT_NEAR(adj[0], 0.04, 1e-12);
  EXPECT_NEAR(adj[2], 0.09, 1e-12);
  EXPECT_NEAR(adj[1], 0.09, 1e-12);
  EXPECT_NEAR(adj[3], 0.5, 1e-12);
  const auto rej = holm_reject({0.01, 0.04, 0.03, 0.5}, 0.05);
  EXPECT_TRUE(rej[0]);
  EXPECT_FALSE(rej[1]);
}

TEST(Effects, LibraryShipsTheDesignsEffects) {
  for (const char* n : {"posterior_ligaments", "shear_freedom", "nonlinear_rotation", "compression_stiffness",
                        "disc_stiffness_scale", "hip_stiffness", "rom_scale", "halter_split", "cor_shift"}) {
    auto e = effect_registry().find(n);
    ASSERT_TRUE(e) << n;
    for (const auto& p : e->parameters()) {
      EXPECT_LE(p.lower, p.neutral) << n;
      EXPECT_GE(p.upper, p.neutral) << n;
      EXPECT_GE(p.upper, p.neutral + p.step) << n;
      EXPECT_LE(p.lower, p.neutral + p.step) << n;
    }
    EXPECT_FALSE(e->source().empty());
  }
}

TEST(Effects, NeutralIsTheBaseAndEveryEffectCompiles) {
  for (const char* model : {"model1-ch5", "model2"}) {
    const ModelSpec base = load_model_spec(model);
    for (const auto& e : effect_registry().all()) {
      ModelSpec s = base;
      apply_effect(s, *e, neutral_values(*e));
      EXPECT_EQ(s.ligaments.size(), base.ligaments.size());
      EXPECT_EQ(s.halter.chin_fraction, base.halter.chin_fraction);
      if (!e->applicable(base).empty()) continue;
      std::vector<double> v;
      for (const auto& p : e->parameters()) v.push_back(p.neutral + p.step);
      ModelSpec t = base;
      apply_effect(t, *e, v);
      EXPECT_NO_THROW(Model::compile(t)) << model << " " << e->name();
    }
  }
  ModelSpec m1 = load_model_spec("model1-ch5");
  apply_effect(m1, *effect_registry().get("posterior_ligaments"), {0.75});
  ASSERT_EQ(m1.ligaments.size(), 5u);
  EXPECT_NEAR(m1.ligaments[0].stiffness, 0.75 * 91.74e3, 1e-6);
}

namespace {
// A fake, instant predictor: outputs linear in a few spec features.
std::vector<double> fake_predict(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  double lig = 0;
  for (const auto& l : s.ligaments) lig += l.stiffness / 91.74e3 / 5;
  double shear = 0;
  for (const auto& j : s.joints)
    if (j.name == "C45" && j.dof(Dof::shear).mode == DofMode::spring)
      if (auto* l = dynamic_cast<const LinearLaw*>(j.dof(Dof::shear).law.get())) shear = 1.0 / l->k * 1e3;
  const double chin = s.halter.chin_fraction - 0.5;
  std::vector<double> y;
  for (const auto& p : pts) {
    const double a = p.angle_deg / 40.0, side = p.side == "posterior" ? 1 : -1,
                 dev = p.device == "inclined" ? 1 : 0.5;
    const double seg = (p.segment[1] - '0') / 6.0;
    y.push_back(1e-3 * (0.2 * side * dev + lig * side * a * 2.0 + shear * 40 * seg * (1 - a) +
                        chin * 3 * a * a * dev));
  }
  return y;
}
std::vector<FitPoint> grid(const ModelSpec& s, double noise_mm, std::uint64_t seed) {
  SynthOptions o;
  o.noise_mm = noise_mm;
  o.seed = seed;
  o.predictor = fake_predict;
  return fit_points(synthesize(s, o));
}
DiscoveryOptions fake_opts() {
  DiscoveryOptions o;
  o.effects = {"posterior_ligaments", "shear_freedom", "halter_split"};
  o.predictor = fake_predict;
  o.noise_mm = 0.1;
  o.bootstrap = 100;
  return o;
}
}  // namespace

TEST(DiscoveryLogic, RecoversAHiddenEffect) {
  ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec truth = base;
  apply_effect(truth, *effect_registry().get("posterior_ligaments"), {0.6});
  const auto r = discover(base, grid(truth, 0.0, 1), fake_opts());
  ASSERT_EQ(r.named.size(), 1u);
  EXPECT_EQ(r.named[0].effect, "posterior_ligaments");
  EXPECT_NEAR(r.named[0].values[0], 0.6, 0.01);
  EXPECT_LT(r.rmse_after.overall, 0.1 * r.rmse_before.overall);
  EXPECT_GE(r.named[0].bootstrap_frequency, 0.6);
  EXPECT_LE(r.named[0].intervals[0].lower, 0.6);
  EXPECT_GE(r.named[0].intervals[0].upper, 0.6);
}

TEST(DiscoveryLogic, NoHiddenEffectNamesNothing) {
  ModelSpec base = load_model_spec("model1-ch5");
  int named = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    named += !discover(base, grid(base, 0.1, seed), fake_opts()).named.empty();
  EXPECT_LE(named, 2);  // nominal 5% family-wise
}

TEST(DiscoveryLogic, ShuffledLabelsNameNothing) {
  ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec truth = base;
  apply_effect(truth, *effect_registry().get("posterior_ligaments"), {0.6});
  auto pts = grid(truth, 0.0, 1);
  const auto y0 = fake_predict(base, pts);
  std::vector<double> d(pts.size());
  double mean = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) mean += (d[i] = pts[i].measured - y0[i]) / pts.size();
  NormalStream ns(7);
  for (std::size_t i = d.size() - 1; i > 0; --i) std::swap(d[i], d[std::size_t(ns.uniform() * (i + 1))]);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i].measured = y0[i] + d[i] - mean;
  EXPECT_TRUE(discover(base, pts, fake_opts()).named.empty());
}

namespace {
// As fake_predict, but the shear term grows with the cube of the compliance (a
// strongly nonlinear response, like unlocking shear on the engines: the change
// grows like c^2 to c^5 near c = 0; docs/discovery.md).
std::vector<double> fake_cubic_shear(const ModelSpec& s, const std::vector<FitPoint>& pts) {
  ModelSpec lin = s;
  double c = 0;  // mm/N
  for (auto& j : lin.joints)
    if (j.group == "spine" && j.dof(Dof::shear).mode == DofMode::spring)
      if (auto* l = dynamic_cast<const LinearLaw*>(j.dof(Dof::shear).law.get())) {
        c = 1.0 / l->k * 1e3;
        j.dof(Dof::shear).mode = DofMode::locked;  // fake_predict then sees no shear
      }
  std::vector<double> y = fake_predict(lin, pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double a = pts[i].angle_deg / 40.0, seg = (pts[i].segment[1] - '0') / 6.0;
    y[i] += 1e-3 * 0.1 * std::pow(c / 0.02, 3) * seg * (1 - a);
  }
  return y;
}
}  // namespace

TEST(DiscoveryLogic, FitsAStronglyNonlinearEffect) {
  // Shear at c = 0.02 mm/N: the declared signature step (0.005) sees 1/64 of
  // the change, so a linearised fit from it lands near the bound; the
  // one-parameter amplitude root-find recovers the value.
  ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec truth = base;
  apply_effect(truth, *effect_registry().get("shear_freedom"), {0.02});
  SynthOptions so;
  so.predictor = fake_cubic_shear;
  DiscoveryOptions o = fake_opts();
  o.predictor = fake_cubic_shear;
  for (double lambda : {10.0, 0.0}) {  // adapted and declared signature steps
    o.signature_lambda = lambda;
    const auto r = discover(base, fit_points(synthesize(truth, so)), o);
    ASSERT_FALSE(r.named.empty()) << "signature_lambda " << lambda << ": " << r.stop_reason;
    EXPECT_EQ(r.named[0].effect, "shear_freedom");
    EXPECT_NEAR(r.named[0].values[0], 0.02, 0.001) << "signature_lambda " << lambda;
  }
}

TEST(DiscoveryLogic, ScreensEvenWhenTheOmnibusChi2LooksConsistent) {
  // A hidden effect with lambda ~ 25 on 80 values, no noise: chi2 = 25 is far
  // below the 95% point of chi2_80 (101.9), yet the targeted LRT names it.
  ModelSpec base = load_model_spec("model1-ch5");
  ModelSpec truth = base;
  apply_effect(truth, *effect_registry().get("posterior_ligaments"), {0.6});
  const auto pts = grid(truth, 0.0, 1);
  const auto y0 = fake_predict(base, pts);
  double l = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) l += std::pow((pts[i].measured - y0[i]) / 1e-4, 2);
  DiscoveryOptions o = fake_opts();
  o.noise_mm = 0.1 * std::sqrt(l / 25.0);  // lambda = 25 at this sigma
  ASSERT_LT(25.0, chi2_quantile(0.95, int(pts.size())));
  const auto r = discover(base, pts, o);
  ASSERT_FALSE(r.named.empty()) << r.stop_reason;
  EXPECT_EQ(r.named[0].effect, "posterior_ligaments");
}

TEST(Synth, DeterministicGivenTheSeed) {
  ModelSpec base = load_model_spec("model1-ch5");
  SynthOptions o;
  o.noise_mm = 0.3;
  o.seed = 42;
  o.predictor = fake_predict;
  EXPECT_EQ(measured_csv(synthesize(base, o)), measured_csv(synthesize(base, o)));
  o.seed = 43;
  const auto a = synthesize(base, o);
  o.seed = 42;
  EXPECT_NE(measured_csv(a), measured_csv(synthesize(base, o)));
}

TEST(Effects, NonlinearRotationIsCentredOnTheRestAngle) {
  // Regression: on a theta law with a rest angle q0 != 0 (a lordosis) the
  // blend was refused (linear law) or its curve table, built in absolute
  // angles, failed the curve law's M(0) = 0 check (bilinear law). It is the
  // base's blend moved to q0: the law at q0 + d is the one at d without the
  // rest angle, for every d.
  EffectPtr lordosis;
  for (const auto& e : physiology_effects())
    if (e->name() == "lordosis") lordosis = e;
  ASSERT_TRUE(lordosis);
  const EffectPtr nr = effect_registry().get("nonlinear_rotation");
  for (const bool bilinear : {true, false}) {
    ModelSpec base = load_model_spec("model1-ch5");
    if (bilinear)
      for (auto& j : base.joints)
        if (auto* l = dynamic_cast<const LinearLaw*>(j.dof(Dof::theta).law.get()); l && j.group == "spine")
          j.dof(Dof::theta).law = std::make_shared<BilinearLaw>(l->k, l->k, l->c, 0.0);
    ModelSpec plain = base, moved = base;
    apply_effect(plain, *nr, {0.5});
    apply_effect(moved, *lordosis, {3.0});
    ASSERT_TRUE(nr->applicable(moved).empty()) << nr->applicable(moved);
    apply_effect(moved, *nr, {0.5});
    int n = 0;
    for (std::size_t i = 0; i < base.joints.size(); ++i) {
      const auto& l0 = plain.joints[i].dof(Dof::theta).law;
      const auto& l1 = moved.joints[i].dof(Dof::theta).law;
      if (l0 == base.joints[i].dof(Dof::theta).law) continue;  // not a disc joint
      ++n;
      const auto* sum = dynamic_cast<const SumLaw*>(l1.get());
      ASSERT_TRUE(sum) << l1->describe(true);
      const auto* lin = dynamic_cast<const LinearLaw*>(sum->parts().at(0).get());
      ASSERT_TRUE(lin);
      const double a = lin->q0;  // the effect's 3 deg
      EXPECT_NEAR(a, 3.0 * M_PI / 180, 1e-15);
      for (double d : {-0.3, -0.1, -0.01, 0.0, 0.02, 0.1, 0.25}) {
        const LawEval e0 = l0->evaluate(d, 0.1), e1 = l1->evaluate(a + d, 0.1);
        EXPECT_NEAR(e1.force, e0.force, 1e-9 * (1 + std::abs(e0.force))) << bilinear << " " << d;
        EXPECT_NEAR(e1.stiffness, e0.stiffness, 1e-9 * (1 + std::abs(e0.stiffness))) << bilinear << " " << d;
        EXPECT_NEAR(l1->energy(a + d), l0->energy(d), 1e-9 * (1 + std::abs(l0->energy(d)))) << d;
      }
    }
    EXPECT_EQ(n, 5) << bilinear;
  }
}
