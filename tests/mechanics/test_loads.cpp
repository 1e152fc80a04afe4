// The ForceModel's elements against hand calculations.
#include <gtest/gtest.h>

#include "fixtures/chain_fixture.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/sim/trial.hpp"

using namespace traction;

namespace {

SimState at_rest(const Scene& s) {
  SimState st;
  for (const auto& p : s.initial_poses) st.bodies.push_back({p, {0, 0}, 0});
  return st;
}

struct Loads : ::testing::Test {
  ModelPtr m = Model::compile(test::chain_spec());
  Scene scene = place(*m, test::chain_device(false), deg2rad(20));
};

TEST_F(Loads, AtTheReferencePoseNothingPushes) {
  ForceModel f(m, scene);
  const SimState s = at_rest(scene);
  const LoadSet ls = f.evaluate(s);
  for (const auto& d : ls.dofs) EXPECT_NEAR(d.eval.force, 0.0, 1e-12);
  for (const auto& l : ls.lines) EXPECT_NEAR(l.tension(), 0.0, 1e-12);
  EXPECT_TRUE(ls.points.empty());  // no penetration, no traction
}

TEST_F(Loads, LigamentPullsOnlyWhenStretched) {
  ForceModel f(m, scene);
  SimState s = at_rest(scene);
  const int head = m->body_index("head");
  s.bodies[head].pose.p[1] += 0.002;  // stretch the ligament by ~2 mm (it is vertical-ish)
  LineLoad l = f.evaluate(s).lines.at(0);
  const double L0 = (Vec2(-0.04, 0.20) - Vec2(-0.05, 0.10)).norm();
  EXPECT_NEAR(l.tension(), 5e3 * (l.length - L0), 1e-9);
  EXPECT_GT(l.tension(), 0);
  s.bodies[head].pose.p[1] -= 0.004;  // now shorter than slack
  l = f.evaluate(s).lines.at(0);
  EXPECT_EQ(l.tension(), 0.0);
}

TEST_F(Loads, ContactNormalForceAndStaticFriction) {
  ForceModel f(m, scene);
  SimState s = at_rest(scene);
  const int a = m->body_index("a");
  s.bodies[a].pose.p[0] -= 0.001;  // 1 mm into the backrest (normal +y)
  LoadSet ls = f.evaluate(s);
  ASSERT_EQ(ls.points.size(), 1u);
  EXPECT_NEAR(ls.points[0].f_W[0], 20e3 * 0.001, 1e-9);  // N = k d = 20 N
  EXPECT_NEAR(ls.points[0].f_W[1], 0.0, 1e-12);
  f.commit(s, 1e-3);
  // Slide 0.2 mm up the backrest: the anchor spring resists with k_t * 0.2 mm = 4 N < mu N = 10 N.
  s.bodies[a].pose.p[1] += 0.0002;
  ls = f.evaluate(s);
  const Vec2 t = rotate(kPi / 2, Vec2(1, 0));  // tangent of the backrest: (0, 1)
  EXPECT_NEAR(ls.points[0].f_W.dot(t), -4.0, 1e-9);
  // Slide 1 mm: the elastic part (20 N) exceeds mu N, the force is the limit, and the contact slides.
  s.bodies[a].pose.p[1] += 0.0008;
  ls = f.evaluate(s);
  EXPECT_NEAR(ls.points[0].f_W.dot(t), -10.0, 1e-9);
  f.commit(s, 1e-3);
  EXPECT_TRUE(f.contact_states()[0].sliding);
  // After sliding, the anchor sits mu N / k_t behind the point: holding still keeps -mu N.
  ls = f.evaluate(s);
  EXPECT_NEAR(ls.points[0].f_W.dot(t), -10.0, 1e-9);
}

TEST_F(Loads, SplitHalterPullsWithTheForceAlongThePullLine) {
  ForceModel f(m, scene);
  SimState s = at_rest(scene);
  f.fix_pulley(s);
  f.set_traction_force(148);
  const LoadSet ls = f.evaluate(s);
  Vec2 F{0, 0};
  for (const auto& p : ls.points) F += p.f_W;
  EXPECT_NEAR((F - 148 * scene.pull_dir_W).norm(), 0.0, 1e-9);
}

TEST_F(Loads, SlingHalterStrapsBalanceThePull) {
  ModelSpec spec = test::chain_spec();
  spec.halter.mode = HalterMode::sling;
  ModelPtr ms = Model::compile(spec);
  for (double deg : {0.0, 20.0, 40.0, 70.0}) {
    Scene sc = place(*ms, test::chain_device(false), deg2rad(deg));
    ForceModel f(ms, sc);
    SimState s = at_rest(sc);
    f.fix_pulley(s);
    f.set_traction_force(100);
    const LoadSet ls = f.evaluate(s);
    Vec2 F{0, 0};
    for (const auto& p : ls.points) F += p.f_W;
    // The straps carry the whole pull (the apex is massless), in the pull's direction.
    EXPECT_NEAR(F.norm(), 100.0, 1e-6) << deg;
    EXPECT_GT(F.normalized().dot(f.pull_direction_W(s)), 0.999) << deg;
  }
}

TEST_F(Loads, InternalLoadsBalance) {
  ForceModel f(m, scene);
  SimState s = at_rest(scene);
  s.bodies[1].pose.p += Vec2(0.001, 0.0005);
  s.bodies[2].pose.theta += 0.05;
  s.bodies[2].v = {0.01, -0.02};
  LoadSet ls = f.evaluate(s);
  ls.points.clear();  // contacts are external
  ls.dofs.erase(
      std::remove_if(ls.dofs.begin(), ls.dofs.end(), [&](const DofLoad& d) { return d.joint == 0; }),
      ls.dofs.end());  // j1 acts on the base
  const auto w = ls.wrenches(*m, s);
  Vec2 F{0, 0};
  double M = 0;
  for (int b = 0; b < m->body_count(); ++b) {
    F += w[b].force;
    M += w[b].torque + cross(s.bodies[b].pose.p, w[b].force);
  }
  EXPECT_NEAR(F.norm(), 0.0, 1e-9);
  EXPECT_NEAR(M, 0.0, 1e-9);
}

// ---- muscle / follower line, postural tone, halter pre-tension ------

namespace {
ModelPtr chain_with_physiology(double preload, double gain, double tone_k, double tone_c, double pretension) {
  ModelSpec spec = test::chain_spec();
  MuscleSpec mu;
  mu.name = "follower";
  mu.via = {{"head", {0.01, 0.15}, {}}, {"a", {0.0, 0.05}, {}}, {"ground", {0.0, 0.0}, {}}};
  mu.preload = preload;
  mu.gain = gain;
  spec.muscles.push_back(mu);
  ToneSpec t;
  t.name = "tone";
  t.body = "head";
  t.reference = "a";
  t.stiffness = tone_k;
  t.damping = tone_c;
  spec.tones.push_back(t);
  spec.halter.pretension = pretension;
  return Model::compile(spec);
}
}  // namespace

TEST_F(Loads, MuscleTensionIsPreloadPlusGainTimesThePull) {
  const ModelPtr mm = chain_with_physiology(50, 0.5, 1.0, 0.0, 0.0);
  ForceModel f(mm, scene);
  SimState s = at_rest(scene);
  s.bodies[2].pose.theta += 0.1;  // bend: the line still pulls the guide points together
  f.fix_pulley(s);
  for (double F : {0.0, 100.0}) {
    f.set_traction_force(F);
    const LoadSet ls = f.evaluate(s);
    // Points: halter (2, when pulling), muscle (2 per piece x 2 pieces), tone couples (4).
    const std::size_t halter = F > 0 ? 2 : 0;
    ASSERT_EQ(ls.points.size(), halter + 4 + 4);
    const double T = 50 + 0.5 * F;
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(ls.points[halter + k].f_W.norm(), T, 1e-9);
    // Each piece pulls its two ends toward each other (compression of the column).
    const Vec2 pa = ls.points[halter].p_W, pb = ls.points[halter + 1].p_W;
    EXPECT_GT(ls.points[halter].f_W.dot(pb - pa), 0.0);
    EXPECT_LT(ls.points[halter + 1].f_W.dot(pb - pa), 0.0);
  }
}

TEST_F(Loads, ToneIsAPureCoupleMinusKTimesTheRelativeAngle) {
  const double k = 3.0, c = 0.4;
  const ModelPtr mm = chain_with_physiology(0, 0, k, c, 0.0);
  ForceModel f(mm, scene);
  SimState s = at_rest(scene);
  const int head = mm->body_index("head"), a = mm->body_index("a");
  s.bodies[head].pose.theta += 0.07;
  s.bodies[head].omega = 0.5;
  s.bodies[a].omega = 0.1;
  LoadSet ls = f.evaluate(s);
  ASSERT_EQ(ls.points.size(), 4u);  // the tone's two couples only (no contact, no pull)
  ls.dofs.clear();                  // the joints' and the ligament's loads are not the tone's
  ls.lines.clear();
  const auto w = ls.wrenches(*mm, s);
  const double tau = -k * 0.07 - c * (0.5 - 0.1);
  EXPECT_NEAR(w[head].torque, tau, 1e-12);
  EXPECT_NEAR(w[a].torque, -tau, 1e-12);
  EXPECT_NEAR(w[head].force.norm(), 0.0, 1e-12);
  EXPECT_NEAR(w[a].force.norm(), 0.0, 1e-12);
}

TEST(ToneTorque, OneSidedActsOnlyOnItsSideAndNeverPullsPastRest) {
  Model::Tone t{0, 1, 3.0, 0.4, 0.0, ToneSide::both};
  // Two-sided: the spring-damper everywhere.
  EXPECT_DOUBLE_EQ(tone_torque(t, 0.07, 0.4), -3.0 * 0.07 - 0.4 * 0.4);
  EXPECT_DOUBLE_EQ(tone_torque(t, -0.07, 0.0), 3.0 * 0.07);
  t.resists = ToneSide::extension;
  EXPECT_DOUBLE_EQ(tone_torque(t, 0.07, 0.4), -3.0 * 0.07 - 0.4 * 0.4);   // extended, extending further
  EXPECT_DOUBLE_EQ(tone_torque(t, 0.07, -0.1), -3.0 * 0.07 + 0.4 * 0.1);  // extended, coming back slowly
  EXPECT_DOUBLE_EQ(tone_torque(t, 0.07, -2.0), 0.0);  // coming back fast: the damper would pull, it does not
  EXPECT_DOUBLE_EQ(tone_torque(t, -0.07, 0.4), 0.0);  // flexed: no tone
  EXPECT_DOUBLE_EQ(tone_torque(t, -0.07, -0.4), 0.0);
  EXPECT_DOUBLE_EQ(tone_torque(t, 0.0, 1.0), 0.0);  // at the rest angle
  t.resists = ToneSide::flexion;                    // the mirror image
  EXPECT_DOUBLE_EQ(tone_torque(t, -0.07, -0.4), 3.0 * 0.07 + 0.4 * 0.4);
  EXPECT_DOUBLE_EQ(tone_torque(t, -0.07, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(tone_torque(t, 0.07, 0.0), 0.0);
}

TEST_F(Loads, OneSidedToneIsTheSameCouplePathOnlyWhenEngaged) {
  ModelSpec spec = test::chain_spec();
  ToneSpec t;
  t.name = "support";
  t.body = "head";
  t.reference = "a";
  t.stiffness = 3.0;
  t.damping = 0.4;
  t.resists = ToneSide::extension;
  spec.tones.push_back(t);
  const ModelPtr mm = Model::compile(spec);
  ForceModel f(mm, scene);
  const int head = mm->body_index("head");
  for (double dtheta : {0.07, -0.07}) {
    SimState s = at_rest(scene);
    s.bodies[head].pose.theta += dtheta;
    LoadSet ls = f.evaluate(s);
    ls.dofs.clear();
    ls.lines.clear();
    const auto w = ls.wrenches(*mm, s);
    EXPECT_NEAR(w[head].torque, dtheta > 0 ? -3.0 * dtheta : 0.0, 1e-12) << dtheta;
    EXPECT_EQ(ls.points.size(), dtheta > 0 ? 4u : 0u) << dtheta;
  }
}

TEST_F(Loads, PhysiologyLoadsAreInternal) {
  const ModelPtr mm = chain_with_physiology(80, 0.7, 2.0, 0.3, 0.0);
  ForceModel f(mm, scene);
  SimState s = at_rest(scene);
  s.bodies[1].pose.p += Vec2(0.001, 0.0005);
  s.bodies[2].pose.theta += 0.05;
  f.set_traction_force(120);
  LoadSet ls = f.evaluate(s);
  LoadSet muscle_and_tone;
  const std::size_t halter = 2;  // no contact touches at this state
  ASSERT_EQ(ls.points.size(), halter + 4 + 4);
  muscle_and_tone.points.assign(ls.points.begin() + halter, ls.points.end());
  // The last via is on the base; summed over every body (the base too) the muscle and the tone balance.
  const auto w = muscle_and_tone.wrenches(*mm, s);
  Vec2 F{0, 0};
  double M = 0;
  for (int b = 0; b < mm->body_count(); ++b) {
    F += w[b].force;
    M += w[b].torque + cross(s.bodies[b].pose.p, w[b].force);
  }
  EXPECT_NEAR(F.norm(), 0.0, 1e-9);
  EXPECT_NEAR(M, 0.0, 1e-9);
}

TEST_F(Loads, HalterPretensionActsBeforeTheRampAndIsAFloor) {
  const ModelPtr mm = chain_with_physiology(0, 0, 1.0, 0.0, 20.0);
  ForceModel f(mm, scene);
  SimState s = at_rest(scene);
  f.fix_pulley(s);
  auto pull = [&](double F) {
    f.set_traction_force(F);
    Vec2 sum{0, 0};
    const LoadSet ls = f.evaluate(s);
    EXPECT_EQ(ls.points.size(), 2u);  // at rest: no tone couple, no muscle tension
    for (const auto& p : ls.points) sum += p.f_W;
    return sum.norm();
  };
  EXPECT_NEAR(pull(0.0), 20.0, 1e-9);
  EXPECT_NEAR(pull(10.0), 20.0, 1e-9);
  EXPECT_NEAR(pull(148.0), 148.0, 1e-9);
}

TEST(StiffnessEstimate, SingleSpringMassMatchesClosedForm) {
  ModelSpec s;
  s.name = "spring-mass";
  BodySpec base;
  base.name = "ground";
  base.is_base = true;
  BodySpec b;
  b.name = "mass";
  b.mass = 2.0;
  b.inertia = {1, 1, 1};
  b.com_ref = {0, 0.1};
  s.bodies = {base, b};
  JointSpec j;
  j.name = "slider";
  j.parent = "ground";
  j.child = "mass";
  j.anchor_ref = {0, 0.1};
  j.dof(Dof::axial) = {DofMode::spring, std::make_shared<LinearLaw>(800.0, 12.0), std::nullopt, {}};
  s.joints = {j};
  s.halter.body = "mass";
  ModelPtr m = Model::compile(s);
  DeviceSpec d;
  d.name = "none";
  const Scene sc = place(*m, d, 0.0);
  ForceModel f(m, sc);
  SimState st = at_rest(sc);
  const StiffnessEstimate e = estimate_stiffness(f, st);
  EXPECT_NEAR(e.omega_max, std::sqrt(800.0 / 2.0), 1e-6);
  EXPECT_NEAR(e.gamma_max, 12.0 / 2.0, 1e-6);
  // h^2 w^2 + 2 h g = 4 at the critical step.
  const double h = e.max_step(1.0);
  EXPECT_NEAR(h * h * 400 + 2 * h * 6, 4.0, 1e-9);
}

TEST(LoadProfile, RampHoldAndIntermittent) {
  LoadProfile p;  // 10 s ramp, 5 s hold
  EXPECT_DOUBLE_EQ(p.fraction(-1), 0.0);
  EXPECT_DOUBLE_EQ(p.fraction(5), 0.5);
  EXPECT_DOUBLE_EQ(p.fraction(10), 1.0);
  EXPECT_DOUBLE_EQ(p.fraction(14.9), 1.0);
  EXPECT_DOUBLE_EQ(p.duration(), 15.0);
  const Protocol ip = protocol_by_name("intermittent");
  EXPECT_DOUBLE_EQ(ip.profile.fraction(1.0), 0.5);   // ramping up (2 s ramp)
  EXPECT_DOUBLE_EQ(ip.profile.fraction(5.0), 1.0);   // on
  EXPECT_DOUBLE_EQ(ip.profile.fraction(12.0), 0.0);  // off (10 s on in 15 s)
  EXPECT_DOUBLE_EQ(ip.profile.fraction(16.0), 0.5);  // second cycle
  EXPECT_THROW(protocol_by_name("weekly"), std::invalid_argument);
}

}  // namespace
