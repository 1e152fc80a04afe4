// Hidden-effect tests of the physiology candidates (follower
// preload, co-contraction, extensor co-contraction, head support, halter pre-tension, occiput position,
// ligament slack, hip range, trunk tone, anterior-posterior COR shift,
// rotational scale, lordosis and its shape, neutral zone, extension tone)
// on the ODE engine: zero-noise synthetic data from `model2-calibrated` with one
// hidden effect (the quick protocol, 10° and 40°, or 10-40° where two angles
// cannot tell the candidate from a rival; both devices), then the
// workflow, restricted to the hidden effect and two physically close rivals,
// must name it and recover its value. Kept small for CI: three candidates per
// run, one effect named, few bootstrap resamples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "fixtures/quick_discovery.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/analysis/effects.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/model/device.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/trial.hpp"

using namespace traction;

namespace {

// The physiology candidates are not in the default registry yet
// (effects.hpp, physiology_effects()); this program screens them.
const bool physiology_registered = [] {
  for (auto& e : physiology_effects()) effect_registry().add(e);
  return true;
}();

using test::have_ode;
PredictOptions quick() { return test::quick_ode(); }

const char* kBase = "model2-calibrated";

const ModelSpec& base() {
  static const ModelSpec b = load_model_spec(kBase);
  return b;
}

std::shared_ptr<EvaluationCache> shared_cache() {
  static auto c = std::make_shared<EvaluationCache>();
  return c;
}

std::vector<FitPoint> synth(const std::string& effect, const std::vector<double>& values,
                            const std::vector<double>& angles_deg = {10, 40}) {
  SynthOptions o;
  o.model = kBase;
  if (!effect.empty()) o.effects = {{effect, values}};
  o.noise_mm = 0.0;
  o.seed = 1;
  o.angles_deg = angles_deg;
  o.predict = quick();
  return fit_points(synthesize(o));
}

struct Hidden {
  const char* effect;
  std::vector<double> values;
  double tolerance;  ///< on the first value
  std::vector<std::string> rivals;
  std::vector<double> angles_deg = {10, 40};  ///< of the synthetic data
};

}  // namespace

#define REQUIRE_ODE() \
  if (!have_ode()) GTEST_SKIP() << "ODE backend not built"

/// Every physiology candidate, by name (one list for the tests that go through them all).
constexpr const char* kPhysiologyNames[] = {
    "follower_preload",  "co_contraction",   "extensor_co_contraction", "head_support",
    "halter_pretension", "occiput_position", "ligament_slack",          "hip_range",
    "trunk_tone",        "ap_cor_shift",     "rotational_scale",        "lordosis",
    "lordosis_shape",    "neutral_zone",     "extension_tone"};

TEST(PhysiologyEffects, ShippedWithBoundsSourcesAndUnits) {
  for (const char* n : kPhysiologyNames) {
    const EffectPtr e = effect_registry().find(n);
    ASSERT_TRUE(e) << n;
    EXPECT_FALSE(e->source().empty()) << n;
    EXPECT_FALSE(e->summary().empty()) << n;
    for (const auto& p : e->parameters()) {
      EXPECT_LE(p.lower, p.neutral) << n;
      EXPECT_GE(p.upper, p.neutral) << n;
      EXPECT_GE(p.upper, p.neutral + p.step) << n;
      EXPECT_LE(p.lower, p.neutral + p.step) << n;
    }
  }
  // The halter's chin share spans its whole range [0, 1].
  const auto hs = effect_registry().get("halter_split")->parameters().at(0);
  EXPECT_EQ(hs.lower, -1.0);
  EXPECT_EQ(hs.upper, 1.0);
}

TEST(PhysiologyEffects, LordosisRecentresEveryDiscJointOnItsRestAngle) {
  // Each C2-C7 disc joint's theta law and range of motion, moved by the rest
  // angle a: the law at a + d is the base's law at d (every d), and the range
  // moves with it; the other joints are unchanged.
  const ModelSpec b = load_model_spec("model2");
  ModelSpec s = b;
  apply_effect(s, *effect_registry().get("lordosis"), {3.0});
  const double a = deg2rad(3.0);
  int moved = 0;
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    const DofSpec& d0 = b.joints[i].dof(Dof::theta);
    const DofSpec& d1 = s.joints[i].dof(Dof::theta);
    bool disc = b.joints[i].group == "spine";
    disc = disc && std::any_of(b.sensors.begin(), b.sensors.end(),
                               [&](const auto& x) { return x.name == b.joints[i].name; });
    if (!disc || !d0.law) {
      EXPECT_EQ(d0.law, d1.law) << b.joints[i].name;
      continue;
    }
    ++moved;
    for (double dq : {-0.2, -0.05, 0.0, 0.01, 0.1}) {
      const double f0 = d0.law->evaluate(dq, 0.0).force;
      EXPECT_NEAR(d1.law->evaluate(a + dq, 0.0).force, f0, 1e-12 * (1 + std::abs(f0)))
          << b.joints[i].name << " at " << dq;
    }
    ASSERT_TRUE(d1.rom && d0.rom);
    EXPECT_NEAR(d1.rom->q_min, d0.rom->q_min + a, 1e-15);
    EXPECT_NEAR(d1.rom->q_max, d0.rom->q_max + a, 1e-15);
  }
  EXPECT_EQ(moved, 5);  // C2-C3 ... C6-C7
}

TEST(PhysiologyEffects, FollowerRunsThroughEveryCentreOfRotation) {
  ModelSpec s = load_model_spec("model2");
  apply_effect(s, *effect_registry().get("co_contraction"), {0.5});
  apply_effect(s, *effect_registry().get("follower_preload"), {100.0});
  ASSERT_EQ(s.muscles.size(), 1u);  // both act on the one follower line
  const MuscleSpec& m = s.muscles[0];
  EXPECT_EQ(m.gain, 0.5);
  EXPECT_EQ(m.preload, 100.0);
  ASSERT_EQ(m.via.size(), 8u);  // C0 ... C7
  EXPECT_EQ(m.via.front().body, "C0");
  EXPECT_EQ(m.via.back().body, "C7");
  for (const auto& v : m.via) {
    const JointSpec* below = nullptr;
    for (const auto& j : s.joints)
      if (j.child == v.body) below = &j;
    ASSERT_TRUE(below) << v.body;
    EXPECT_EQ((v.point_ref - below->anchor_ref).norm(), 0.0) << v.body;
  }
  EXPECT_NO_THROW(Model::compile(s));
  // Scaling the ligament group leaves the follower alone.
  ModelSpec t = s;
  scale_group(t, "ligament", 3.0);
  EXPECT_EQ(t.muscles[0].preload, 100.0);
  EXPECT_EQ(t.muscles[0].gain, 0.5);
}

TEST(PhysiologyEffects, ExtensorRunsBehindEveryCentreOfRotationAndExtendsEachSegmentByTensionTimesOffset) {
  ModelSpec s = load_model_spec("model2");
  apply_effect(s, *effect_registry().get("extensor_co_contraction"), {0.5});
  ASSERT_EQ(s.muscles.size(), 1u);
  const MuscleSpec& mu = s.muscles[0];
  EXPECT_EQ(mu.name, "extensor");
  EXPECT_EQ(mu.gain, 0.5);
  EXPECT_EQ(mu.preload, 0.0);
  ASSERT_EQ(mu.via.size(), 8u);  // C0 ... C7
  constexpr double d = 0.030;    // m behind each centre of rotation (-x: posterior)
  for (const auto& v : mu.via) {
    const JointSpec* below = nullptr;
    for (const auto& j : s.joints)
      if (j.child == v.body) below = &j;
    ASSERT_TRUE(below) << v.body;
    EXPECT_NEAR(v.point_ref.x() - below->anchor_ref.x(), -d, 1e-15) << v.body;
    EXPECT_EQ(v.point_ref.y(), below->anchor_ref.y()) << v.body;
  }
  // Closed form at the upright reference pose (sitting chair, column vertical):
  // the guide points are collinear, so the inner pieces' pulls cancel on each
  // vertebra and every disc carries the tension T = gain x pull as compression
  // and T x d as an extension moment (+: counter-clockwise, the head back).
  const ModelPtr m = Model::compile(s);
  const Scene scene = place(*m, load_device("sitting"), deg2rad(10));
  SimState st;
  for (const auto& p : scene.initial_poses) st.bodies.push_back({p, {0, 0}, 0});
  ForceModel f(m, scene);
  f.fix_pulley(st);
  f.set_traction_force(100.0);
  const LoadSet with = f.evaluate(st);
  ModelSpec s0 = s;
  s0.muscles.clear();
  ForceModel f0(Model::compile(s0), scene);
  f0.fix_pulley(st);
  f0.set_traction_force(100.0);
  const std::size_t n0 = f0.evaluate(st).points.size();
  ASSERT_EQ(with.points.size(), n0 + 14);  // 7 pieces x 2 ends, after the contacts and the halter
  const std::vector<PointLoad> muscle(with.points.begin() + static_cast<std::ptrdiff_t>(n0),
                                      with.points.end());
  const double T = 0.5 * 100.0;
  int checked = 0;
  for (const char* joint : {"C01", "C12", "C23", "C34", "C45", "C56", "C67"}) {
    const int j = m->joint_index(joint);
    const Vec2 cor = scene.initial_poses[m->joint_parent(j)].to_world(m->anchor_in_parent(j));
    // The loads on the bodies above the joint: the child and its own children up to C0.
    std::vector<bool> above(m->body_count(), false);
    for (int b = m->joint_child(j);;) {
      above[b] = true;
      int up = -1;
      for (int k = 0; k < m->joint_count(); ++k)
        if (m->joint_parent(k) == b && m->joint(k).group == "spine") up = m->joint_child(k);
      if (up < 0) break;
      b = up;
    }
    Vec2 F{0, 0};
    double M = 0.0;
    for (const auto& p : muscle)
      if (above[p.body]) {
        F += p.f_W;
        M += cross(p.p_W - cor, p.f_W);
      }
    EXPECT_NEAR(F.x(), 0.0, 1e-9) << joint;
    EXPECT_NEAR(F.y(), -T, 1e-9) << joint;  // compression
    EXPECT_NEAR(M, T * d, 1e-9) << joint;   // extension
    ++checked;
  }
  EXPECT_EQ(checked, 7);
  // Neutral adds nothing.
  ModelSpec n = load_model_spec("model2");
  apply_effect(n, *effect_registry().get("extensor_co_contraction"), {0.0});
  EXPECT_TRUE(n.muscles.empty());
}

TEST(PhysiologyEffects, NeutralIsTheBaseBitForBit) {
  REQUIRE_ODE();
  const auto pts = synth("", {});
  const auto y0 = predict(base(), pts, quick());
  for (const char* name : kPhysiologyNames) {
    const EffectPtr e = effect_registry().get(name);
    ModelSpec s = base();
    apply_effect(s, *e, neutral_values(*e));
    const auto y = predict(s, pts, quick());
    ASSERT_EQ(y.size(), y0.size());
    for (std::size_t i = 0; i < y.size(); ++i) ASSERT_EQ(y[i], y0[i]) << name;
  }
}

TEST(PhysiologyEffects, LordosisShapeTiltsTheRestAnglesDownTheNeckAroundZero) {
  // gradient g: C2-C3 (the top disc) +g, C3-C4 +g/2, C4-C5 0, C5-C6 -g/2,
  // C6-C7 -g: each law at its new rest + d is the base's law at d, and the
  // range moves with it; the angles sum to zero (the lordosis keeps its size).
  ModelSpec b = load_model_spec("model2");
  ModelSpec s = b;
  apply_effect(s, *effect_registry().get("lordosis_shape"), {2.0});
  const std::map<std::string, double> expected = {
      {"C23", 2.0}, {"C34", 1.0}, {"C45", 0.0}, {"C56", -1.0}, {"C67", -2.0}};
  double sum = 0;
  for (const auto& [name, deg] : expected) {
    const JointSpec* j0 = b.find_joint(name);
    const JointSpec* j1 = s.find_joint(name);
    ASSERT_TRUE(j0 && j1) << name;
    const double a = deg2rad(deg);
    sum += a;
    for (double dq : {-0.2, -0.05, 0.0, 0.01, 0.1}) {
      const double f0 = j0->dof(Dof::theta).law->evaluate(dq, 0.0).force;
      EXPECT_NEAR(j1->dof(Dof::theta).law->evaluate(a + dq, 0.0).force, f0, 1e-12 * (1 + std::abs(f0)))
          << name << " at " << dq;
    }
    EXPECT_NEAR(j1->dof(Dof::theta).rom->q_min, j0->dof(Dof::theta).rom->q_min + a, 1e-15) << name;
    EXPECT_NEAR(j1->dof(Dof::theta).rom->q_max, j0->dof(Dof::theta).rom->q_max + a, 1e-15) << name;
  }
  EXPECT_NEAR(sum, 0.0, 1e-15);
  // The joints without sensors (C0-C1, C1-C2) are not disc joints: unchanged.
  for (const char* name : {"C01", "C12"}) {
    const JointSpec* j = b.find_joint(name);
    ASSERT_TRUE(j) << name;
    EXPECT_EQ(j->dof(Dof::theta).law, s.find_joint(name)->dof(Dof::theta).law) << name;
  }
}

TEST(PhysiologyEffects, TrunkToneIsAOneSidedSpringAcrossTheHip) {
  // One tone across the hip joint (its child, the trunk, held to its parent,
  // the lower body) that resists flexion (forward lean) only, k in Nm/rad
  // from Nm/deg, damping 0.2 s x k; applied twice it adds up; the seed's hip
  // law is unchanged.
  ModelSpec b = load_model_spec("model2");
  ModelSpec s = b;
  const EffectPtr e = effect_registry().get("trunk_tone");
  apply_effect(s, *e, {2.0});
  ASSERT_EQ(s.tones.size(), b.tones.size() + 1);
  const ToneSpec& t = s.tones.back();
  EXPECT_EQ(t.name, "trunk_tone");
  EXPECT_EQ(t.body, "trunk");
  EXPECT_EQ(t.reference, "lower_body");
  EXPECT_EQ(t.resists, ToneSide::flexion);
  EXPECT_NEAR(t.stiffness, 2.0 / deg2rad(1.0), 1e-12);
  EXPECT_NEAR(t.damping, 0.2 * t.stiffness, 1e-12);
  EXPECT_EQ(t.rest, 0.0);
  apply_effect(s, *e, {1.0});
  EXPECT_EQ(s.tones.size(), b.tones.size() + 1);
  EXPECT_NEAR(s.tones.back().stiffness, 3.0 / deg2rad(1.0), 1e-12);
  const JointSpec* hip0 = b.find_joint("hip");
  const JointSpec* hip1 = s.find_joint("hip");
  ASSERT_TRUE(hip0 && hip1);
  EXPECT_EQ(hip0->dof(Dof::theta).law, hip1->dof(Dof::theta).law);
  EXPECT_NO_THROW(Model::compile(s));
}

TEST(PhysiologyEffects, TrunkToneKeepsTheSittingTrunkOffItsHipStop) {
  // model2-calibrated sitting at 40 deg, 148 N: without tone the trunk is
  // pulled onto the hip's 20 deg flexion stop (lean 23.8 deg, ODE); 5 Nm/deg
  // of tone holds it to about 9 deg, and the inclined trunk (on its backrest)
  // is hardly moved by it.
  REQUIRE_ODE();
  const auto lean_deg = [](const ModelSpec& m, const char* device) {
    TrialSpec t;
    t.model = Model::compile(m);
    t.device = load_device(device);
    t.angle = deg2rad(40);
    t.force = 148;
    t.protocol = quick().protocol;
    t.engine = "ode";
    t.series_stride = 0;
    return rad2deg(run_trial(t).movement.trunk_lean);
  };
  ModelSpec s = base();
  const double sit0 = lean_deg(s, "sitting"), inc0 = lean_deg(s, "inclined");
  apply_effect(s, *effect_registry().get("trunk_tone"), {5.0});
  const double sit1 = lean_deg(s, "sitting"), inc1 = lean_deg(s, "inclined");
  EXPECT_LT(sit0, -19.0);
  EXPECT_GT(sit1, -12.0);
  EXPECT_LT(sit1, 0.0);
  EXPECT_NEAR(inc1, inc0, 0.5);
}

TEST(PhysiologyEffects, NeutralZoneStretchesTheCurvesNearRestOnlyGradedDownTheNeck) {
  // widths upper 2, lower 0 deg: C2-C3 2, C3-C4 1.5, C4-C5 1, C5-C6 0.5,
  // C6-C7 0 (its law untouched). Each curve point q moves to
  // q + w (1 - q/q_end) on its side: the moment at the rest and at both table
  // ends is the base's, the moment near the rest needs w more rotation, and
  // the range of motion does not move.
  ModelSpec b = load_model_spec("model2");
  ModelSpec s = b;
  apply_effect(s, *effect_registry().get("neutral_zone"), {2.0, 0.0});
  const std::map<std::string, double> width = {
      {"C23", 2.0}, {"C34", 1.5}, {"C45", 1.0}, {"C56", 0.5}, {"C67", 0.0}};
  for (const auto& [name, deg] : width) {
    const DofSpec& d0 = b.find_joint(name)->dof(Dof::theta);
    const DofSpec& d1 = s.find_joint(name)->dof(Dof::theta);
    if (deg == 0.0) {
      EXPECT_EQ(d0.law, d1.law) << name;
      continue;
    }
    const auto* c0 = dynamic_cast<const CurveLaw*>(d0.law.get());
    const auto* c1 = dynamic_cast<const CurveLaw*>(d1.law.get());
    ASSERT_TRUE(c0 && c1) << name;
    const double w = deg2rad(deg), lo = c0->q_table().front(), hi = c0->q_table().back();
    EXPECT_EQ(c1->q_table().front(), lo) << name;
    EXPECT_EQ(c1->q_table().back(), hi) << name;
    EXPECT_EQ(c1->evaluate(c1->q0, 0.0).force, c0->evaluate(c0->q0, 0.0).force) << name;
    for (double x : {-0.5 * deg2rad(1.0), 0.3 * hi, 0.8 * hi, 0.5 * lo}) {
      const double moved = x > 0 ? x + w * (1 - x / hi) : x - w * (1 - x / lo);
      const double f0 = c0->evaluate(c0->q0 + x, 0.0).force;
      EXPECT_NEAR(c1->evaluate(c1->q0 + moved, 0.0).force, f0, 1e-9 * (1 + std::abs(f0))) << name << " " << x;
    }
    // laxer near the rest: at +w/2 the moment is smaller than the base's
    EXPECT_LT(std::abs(c1->evaluate(c1->q0 + 0.5 * w, 0.0).force),
              std::abs(c0->evaluate(c0->q0 + 0.5 * w, 0.0).force))
        << name;
    ASSERT_TRUE(d0.rom && d1.rom);
    EXPECT_EQ(d1.rom->q_min, d0.rom->q_min) << name;
    EXPECT_EQ(d1.rom->q_max, d0.rom->q_max) << name;
  }
  // Model 1's linear theta laws have no curve: not applicable.
  EXPECT_FALSE(effect_registry().get("neutral_zone")->applicable(load_model_spec("model1")).empty());
}

TEST(PhysiologyEffects, ExtensionToneAddsAOneSidedSpringOnTheExtensionSideOfEveryDiscCurve) {
  // k = 2 Nm/deg: every C2-C7 theta law is the base's plus k (q - q0) for
  // q > q0 (extension) and the base's for q <= q0; the range is unchanged and
  // the joints above C2 are untouched.
  ModelSpec b = load_model_spec("model2");
  ModelSpec s = b;
  apply_effect(s, *effect_registry().get("extension_tone"), {2.0});
  const double k = 2.0 / deg2rad(1.0);
  for (const char* name : {"C23", "C34", "C45", "C56", "C67"}) {
    const DofSpec& d0 = b.find_joint(name)->dof(Dof::theta);
    const DofSpec& d1 = s.find_joint(name)->dof(Dof::theta);
    for (double dq : {-0.15, -0.03, -0.001, 0.0, 0.001, 0.02, 0.1, 0.3}) {
      const double f0 = d0.law->evaluate(dq, 0.0).force;
      const double extra = dq > 0 ? -k * dq : 0.0;  // a restoring moment: force = -dM
      EXPECT_NEAR(d1.law->evaluate(dq, 0.0).force, f0 + extra, 1e-9 * (1 + std::abs(f0)))
          << name << " " << dq;
    }
    ASSERT_TRUE(d0.rom && d1.rom);
    EXPECT_EQ(d1.rom->q_min, d0.rom->q_min) << name;
    EXPECT_EQ(d1.rom->q_max, d0.rom->q_max) << name;
  }
  for (const char* name : {"C01", "C12"})
    EXPECT_EQ(b.find_joint(name)->dof(Dof::theta).law, s.find_joint(name)->dof(Dof::theta).law) << name;
}

namespace {
// Zero-noise synthetic data from model2-calibrated with the effect hidden at
// `values`, screened against the effect and two physically close rivals: the
// effect must be named, its first value recovered within the tolerance, and
// the RMSE at least halved.
void named_and_recovered(const Hidden& h) {
  const auto pts = synth(h.effect, h.values, h.angles_deg);
  DiscoveryOptions o;
  o.predict = quick();
  o.noise_mm = 0.01;
  o.bootstrap = 50;
  o.max_effects = 1;
  o.cache = shared_cache();
  o.effects = h.rivals;
  o.effects.push_back(h.effect);
  const DiscoveryResult r = discover(base(), pts, o);
  ASSERT_FALSE(r.named.empty()) << h.effect << ": " << r.stop_reason
                                << (r.ambiguous.empty() ? "" : " ambiguous with " + r.ambiguous.back());
  EXPECT_EQ(r.named[0].effect, h.effect);
  EXPECT_NEAR(r.named[0].values[0], h.values[0], h.tolerance);
  std::printf("%s: named %s, %.4g for %.4g; RMSE %.4f -> %.4f mm\n", h.effect, r.named[0].effect.c_str(),
              r.named[0].values[0], h.values[0], 1e3 * r.rmse_before.overall, 1e3 * r.rmse_after.overall);
  EXPECT_LT(r.rmse_after.overall, 0.5 * r.rmse_before.overall);
}
std::string effect_name(const ::testing::TestParamInfo<Hidden>& i) { return i.param.effect; }
}  // namespace

class HiddenPhysiology : public ::testing::TestWithParam<Hidden> {};

TEST_P(HiddenPhysiology, IsNamedAndRecovered) {
  REQUIRE_ODE();
  named_and_recovered(GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    EveryPhysiologyEffect, HiddenPhysiology,
    ::testing::Values(
        Hidden{"co_contraction", {0.6}, 0.1, {"follower_preload", "disc_stiffness_scale"}},
        Hidden{"extensor_co_contraction", {0.5}, 0.1, {"co_contraction", "rotational_scale"}},
        Hidden{"occiput_position", {10.0, 0.0}, 4.0, {"halter_split", "ap_cor_shift"}},
        Hidden{"ligament_slack", {1.0}, 0.3, {"posterior_ligaments", "rotational_scale"}},
        Hidden{"hip_range", {0.4}, 0.1, {"hip_stiffness", "halter_split"}},
        Hidden{"ap_cor_shift", {3.0}, 1.0, {"cor_shift", "halter_split"}},
        Hidden{"rotational_scale", {1.6}, 0.25, {"disc_stiffness_scale", "compression_stiffness"}},
        Hidden{"lordosis", {3.0}, 0.75, {"rotational_scale", "ap_cor_shift"}},
        Hidden{"lordosis_shape", {2.0}, 0.5, {"lordosis", "rotational_scale"}},
        Hidden{"trunk_tone", {5.0}, 1.25, {"hip_range", "hip_stiffness"}, {10, 20, 30, 40}},
        Hidden{"neutral_zone", {2.0, 0.5}, 0.5, {"rotational_scale", "lordosis"}},
        Hidden{"extension_tone", {1.0}, 0.3, {"rotational_scale", "head_support"}},
        // halter_pretension and head_support both hold the head while it
        // settles; from 10 and 40 deg alone head_support is named
        // (a known failure until 2026-12-21); the 20 and 30 deg
        // trials tell them apart.
        Hidden{"halter_pretension", {20.0}, 5.0, {"head_support", "follower_preload"}, {10, 20, 30, 40}},
        Hidden{"follower_preload", {120.0}, 25.0, {"co_contraction", "compression_stiffness"}},
        Hidden{"head_support", {1.0}, 0.3, {"halter_pretension", "rotational_scale"}}),
    effect_name);
