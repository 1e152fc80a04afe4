// Closed-form cases on every built engine. One fixture, parameterised by the
// engine's name; the list is whatever register_builtin_backends() built, so a
// new engine joins by registering itself.
//
// The models are built in code: a fixed base and one or two bodies on joints
// whose DOFs are set per case, no files. Tolerances are bounds on what a
// correct first-order integrator (symplectic Euler in Bullet, implicit Euler
// in ODE) at the engine's own internal step can be off by, each argued where
// it is used; none is widened to make an engine pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fixtures/spec_builders.hpp"
#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"
#include "traction/sim/backend.hpp"

namespace traction {
namespace {

constexpr double kG = 9.81;  // |scene.gravity_W|, m/s^2

std::vector<std::string> built_engines() {
  register_builtin_backends();
  return available_backends();
}

// ---- building small models --------------------------------------------------

struct DofSetup {
  DofMode mode = DofMode::locked;
  double k = 0.0, c = 0.0;  ///< linear law (spring mode)
};

DofSpec dof_spec(const DofSetup& d) {
  DofSpec s;
  s.mode = d.mode;
  if (d.mode == DofMode::spring) s.law = std::make_shared<LinearLaw>(d.k, d.c);
  return s;
}

using test_support::body;

JointSpec joint(const std::string& name, const std::string& parent, const std::string& child, Vec2 anchor,
                DofSetup shear, DofSetup axial, DofSetup theta) {
  return test_support::planar_joint(name, parent, child, anchor, dof_spec(shear), dof_spec(axial),
                                    dof_spec(theta));
}

/// A base "ground" (CoM at the origin) and the given bodies and joints; the
/// halter on `halter_body`.
ModelPtr make_model(const std::string& name, std::vector<BodySpec> bodies, std::vector<JointSpec> joints,
                    const std::string& halter_body) {
  return Model::compile(test_support::grounded_spec(name, std::move(bodies), std::move(joints), halter_body));
}

/// A device with no planes and a fixed pull direction (pulley distance 0),
/// vertex at the origin; `reclined`: the chair (and base) turned back by the
/// angle, pull vertical.
DeviceSpec bare_device(bool reclined = false) {
  DeviceSpec d;
  d.name = reclined ? "test-reclined" : "test-upright";
  d.recline_by_angle = reclined;
  d.pull = reclined ? PullMode::vertical : PullMode::rotated_forward;
  d.vertex_ref = {0, 0};
  d.pulley_distance = 0.0;
  return d;
}

// ---- running ----------------------------------------------------------------

/// One engine simulating one placed model.
struct EngineRun {
  ModelPtr model;
  Scene scene;
  BackendOptions opt;
  std::unique_ptr<ForceModel> forces;
  std::unique_ptr<Simulation> sim;

  EngineRun(const std::string& engine, ModelPtr m, Scene sc, BackendOptions o = {})
      : model(std::move(m)), scene(std::move(sc)), opt(o) {
    forces = std::make_unique<ForceModel>(model, scene);
    sim = make_backend(engine)->create(model, scene, *forces, opt);
  }
  const SimState& state() const { return sim->state(); }
  JointCoords coords(int j) const { return joint_coords(*model, j, state()); }
  /// The engine's internal step.
  double h() const { return opt.dt / sim->substeps(); }
  int steps_for(double seconds) const { return static_cast<int>(std::lround(seconds / opt.dt)); }
  void advance(double seconds) {
    for (int i = 0, n = steps_for(seconds); i < n; ++i) sim->step(*forces);
  }
};

/// Initial poses with joint coordinates q (per joint) from the scene's base pose.
void displace(Scene& sc, const Model& m, const std::vector<std::array<double, 3>>& q) {
  sc.initial_poses = forward_kinematics(m, sc.initial_poses[m.base_body()], q);
}

/// Mean period of the upward crossings of `x(t) - level`, linearly
/// interpolated between trial steps (at a crossing the curvature of a
/// sinusoid vanishes, so the interpolation error is O(dt^3)).
double mean_period(EngineRun& r, double level, double seconds, const std::function<double()>& x) {
  std::vector<double> up;
  double t_prev = r.state().t, x_prev = x() - level;
  for (int i = 0, n = r.steps_for(seconds); i < n; ++i) {
    r.sim->step(*r.forces);
    const double t = r.state().t, xv = x() - level;
    if (x_prev < 0 && xv >= 0) up.push_back(t_prev + (t - t_prev) * (-x_prev) / (xv - x_prev));
    t_prev = t;
    x_prev = xv;
  }
  if (up.size() < 2) return NAN;
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

class ClosedForm : public ::testing::TestWithParam<std::string> {};

// ---- spring-mass ------------------------------------------------------------

// A body on an axial spring (shear and theta locked), in gravity.
ModelPtr spring_mass(double m, double k, double c) {
  return make_model("spring-mass", {body("mass", m, 0.01, {0.0, 0.3})},
                    {joint("spring", "ground", "mass", {0.0, 0.35}, {}, {DofMode::spring, k, c}, {})},
                    "mass");
}

TEST_P(ClosedForm, SpringMassStaticDeflectionIsMgOverK) {
  const double m = 2.0, k = 2000.0;
  const double c = 2 * 0.5 * std::sqrt(k * m);  // damping ratio 0.5: decays as exp(-15.8 t)
  ModelPtr model = spring_mass(m, k, c);
  EngineRun r(GetParam(), model, place(*model, bare_device(), 0.0));
  r.advance(3.0);  // 47 time constants: the transient is ~1e-20 of mg/k
  // At rest every consistent integrator holds the exact equilibrium; what is
  // left is rounding and, for constraint-based engines, the solver's residual
  // (ODE with CFM 1e-14: well below 1 nm). 1 nm is 1e-7 of the 9.8 mm deflection.
  EXPECT_NEAR(r.coords(0)[Dof::axial], -m * kG / k, 1e-9);
  EXPECT_NEAR(r.coords(0).qd[1], 0.0, 1e-9);
  EXPECT_NEAR(r.coords(0)[Dof::shear], 0.0, 1e-12);
  EXPECT_NEAR(r.coords(0)[Dof::theta], 0.0, 1e-12);
}

TEST_P(ClosedForm, SpringMassPeriodIsTwoPiSqrtMOverK) {
  const double m = 2.0, k = 500.0;  // omega = 15.8 rad/s, T = 0.397 s
  ModelPtr model = spring_mass(m, k, 0.0);
  EngineRun r(GetParam(), model, place(*model, bare_device(), 0.0));
  // Released at the reference: oscillates about -mg/k with amplitude mg/k.
  const double T = mean_period(r, -m * kG / k, 4.2, [&] { return r.coords(0)[Dof::axial]; });
  const double T_exact = 2 * kPi * std::sqrt(m / k);
  // First-order schemes shift the frequency by O((omega h)^2): symplectic
  // Euler by (omega h)^2 / 24, implicit Euler by (omega h)^2 / 3, the larger.
  const double wh = std::sqrt(k / m) * r.h();
  EXPECT_NEAR(T / T_exact, 1.0, wh * wh / 3 + 1e-6) << "omega h = " << wh;
}

// ---- contact ----------------------------------------------------------------

TEST_P(ClosedForm, BodyRestingOnAPlanePenetratesMgOverK) {
  // A body on a free vertical slider (no spring) whose contact point starts on
  // a floor plane: it sinks until the contact carries its weight.
  const double m = 2.0;
  ModelSpec s;
  {
    ModelPtr tmp =
        make_model("on-floor", {body("block", m, 0.01, {0.0, 0.3})},
                   {joint("slider", "ground", "block", {0.0, 0.3}, {}, {DofMode::free}, {})}, "block");
    s = tmp->spec();
  }
  ContactPointSpec cp;
  cp.name = "foot";
  cp.body = "block";
  cp.point_ref = {0.0, 0.25};
  cp.plane = "floor";
  s.contacts = {cp};
  ModelPtr model = Model::compile(s);
  DeviceSpec dev = bare_device();
  PlaneSpec floor;
  floor.name = "floor";
  floor.point = {0.0, 0.25};
  floor.normal = {0.0, 1.0};
  floor.stiffness = 2e4;  // the chair's: omega 100 rad/s
  floor.damping = 500.0;  // damping ratio 1.25: slow root 50 /s
  floor.friction = 0.0;
  dev.planes = {floor};
  EngineRun r(GetParam(), model, place(*model, dev, 0.0));
  r.advance(1.5);  // 75 time constants of the slow root
  // Exact at rest, as the spring's deflection (1 nm of 1 mm: 1e-6).
  EXPECT_NEAR(r.coords(0)[Dof::axial], -m * kG / floor.stiffness, 1e-9);
  ASSERT_EQ(r.forces->contact_states().size(), 1u);
  EXPECT_NEAR(r.forces->contact_states()[0].normal_force, m * kG, 1e-5);
}

// ---- two-body chain under a static load -------------------------------------

TEST_P(ClosedForm, TwoBodyChainUnderPullMatchesHandSolution) {
  // ground -j1- A -j2- B, shear and axial springs, theta locked (so every
  // joint frame is the reclined base's), the chair reclined 30 deg with a
  // vertical pull F on B (the halter, split between two points on B). Each
  // joint carries the load of everything above it:
  //   q_j2 = R(-r) (F d + m_B g) / k_2,   q_j1 = R(-r) (F d + (m_A + m_B) g) / k_1
  // componentwise (shear, axial), r the recline.
  const double mA = 1.0, mB = 0.5, F = 40.0;
  const DofSetup s1{DofMode::spring, 2e4, 100}, a1{DofMode::spring, 3e4, 100};
  const DofSetup s2{DofMode::spring, 1e4, 50}, a2{DofMode::spring, 1.5e4, 50};
  ModelPtr model = make_model(
      "chain2", {body("A", mA, 0.01, {0.0, 0.1}), body("B", mB, 0.004, {0.02, 0.2})},
      {joint("j1", "ground", "A", {0.0, 0.05}, s1, a1, {}), joint("j2", "A", "B", {0.01, 0.15}, s2, a2, {})},
      "B");
  const double recline = deg2rad(30);
  EngineRun r(GetParam(), model, place(*model, bare_device(true), recline));
  r.forces->fix_pulley(r.state());
  r.forces->set_traction_force(F);
  // Damping ~ (3.3-5)e-3 x stiffness on every DOF: each mode decays at
  // >= 1.6e-3 omega^2 /s, >= 10 /s for the slowest (omega > 80 rad/s), so after
  // 3 s the transient is ~1e-14 of the deflection.
  r.advance(3.0);
  const Vec2 g_W = r.scene.gravity_W, d_W = r.scene.pull_dir_W;
  ASSERT_NEAR(d_W.y(), 1.0, 1e-15);
  const Vec2 load2 = rotate(-recline, F * d_W + mB * g_W);
  const Vec2 load1 = rotate(-recline, F * d_W + (mA + mB) * g_W);
  // Exact at rest; 1 nm of deflections of 0.3-3 mm.
  EXPECT_NEAR(r.coords(1)[Dof::shear], load2.x() / s2.k, 1e-9);
  EXPECT_NEAR(r.coords(1)[Dof::axial], load2.y() / a2.k, 1e-9);
  EXPECT_NEAR(r.coords(0)[Dof::shear], load1.x() / s1.k, 1e-9);
  EXPECT_NEAR(r.coords(0)[Dof::axial], load1.y() / a1.k, 1e-9);
  EXPECT_NEAR(r.coords(0)[Dof::theta], 0.0, 1e-12);
  EXPECT_NEAR(r.coords(1)[Dof::theta], 0.0, 1e-12);
}

TEST_P(ClosedForm, TorsionSpringUnderOffsetPullMatchesMomentBalance) {
  // A body on a hinge with a torsion spring k, gravity off, pulled with a
  // fixed force F along d = (sin a, cos a) at a point r above the hinge (the
  // halter's two points coincide there); the CoM is elsewhere, so the pull
  // reaches the engine as a force and a moment about the CoM. At rest
  //   k theta = -F r sin(theta + a),
  // solved here by Newton's method.
  const double m = 1.0, Ic = 0.002, k = 10.0, F = 20.0, r = 0.1, a = deg2rad(30);
  const Vec2 hinge{0.0, 0.5}, com{0.01, 0.46};
  const double I_hinge = Ic + m * (com - hinge).squaredNorm();
  ModelSpec s = make_model("torsion", {body("arm", m, Ic, com)},
                           {joint("hinge", "ground", "arm", hinge, {}, {},
                                  {DofMode::spring, k, 2 * 0.7 * std::sqrt(k * I_hinge)})},
                           "arm")
                    ->spec();
  s.halter.chin_ref = s.halter.occiput_ref = hinge + Vec2(0.0, r);
  ModelPtr model = Model::compile(s);
  Scene sc = place(*model, bare_device(), a);
  sc.gravity_W = {0.0, 0.0};
  EngineRun run(GetParam(), model, sc);
  run.forces->fix_pulley(run.state());
  run.forces->set_traction_force(F);
  run.advance(3.0);  // damping ratio 0.7 at ~70 rad/s: decays as exp(-49 t)
  double th = 0.0;
  for (int i = 0; i < 50; ++i) th -= (k * th + F * r * std::sin(th + a)) / (k + F * r * std::cos(th + a));
  ASSERT_NEAR(k * th + F * r * std::sin(th + a), 0.0, 1e-14);
  // Exact at rest: 1e-9 rad of a 0.09 rad deflection.
  EXPECT_NEAR(run.coords(0)[Dof::theta], th, 1e-9);
}

// ---- hinge pendulum ---------------------------------------------------------

TEST_P(ClosedForm, HingePendulumSmallOscillationPeriod) {
  // A compound pendulum: CoM l below a frictionless hinge.
  //   T = 2 pi sqrt((I_c + m l^2) / (m g l))
  const double m = 1.5, Ic = 0.004, l = 0.12;
  ModelPtr model =
      make_model("pendulum", {body("bob", m, Ic, {0.0, 0.5})},
                 {joint("hinge", "ground", "bob", {0.0, 0.5 + l}, {}, {}, {DofMode::free})}, "bob");
  Scene sc = place(*model, bare_device(), 0.0);
  const double theta0 = 0.01;
  displace(sc, *model, {{0.0, 0.0, theta0}});
  EngineRun r(GetParam(), model, sc);
  const double T = mean_period(r, 0.0, 5.0, [&] { return r.coords(0)[Dof::theta]; });
  const double T_exact = 2 * kPi * std::sqrt((Ic + m * l * l) / (m * kG * l));
  // Integrator: (omega h)^2 / 3 as for the spring (omega = 8.6 rad/s); the
  // amplitude lengthens the period by theta0^2 / 16 = 6e-6.
  const double wh = 2 * kPi / T_exact * r.h();
  EXPECT_NEAR(T / T_exact, 1.0, wh * wh / 3 + theta0 * theta0 / 16 + 1e-6) << "omega h = " << wh;
  // The hinge holds: the anchor does not move (no translation DOF exists).
  EXPECT_NEAR(r.coords(0)[Dof::shear], 0.0, 1e-12);
  EXPECT_NEAR(r.coords(0)[Dof::axial], 0.0, 1e-12);
}

// ---- double pendulum --------------------------------------------------------

/// A compound double pendulum's absolute angles (phi1 = theta1, phi2 =
/// theta1 + theta2) after `seconds`, by RK4 on Lagrange's equations
///   M11 phi1'' + M12 phi2'' + M12' phi2'^2 = Q1
///   M12 phi1'' + M22 phi2'' - M12' phi1'^2 = Q2
/// with M11 = I1 + m1 |r1|^2 + m2 |d|^2, M22 = I2 + m2 |r2|^2,
/// M12 = m2 d . R(phi2 - phi1) r2, M12' its derivative by (phi2 - phi1),
/// Q the gravity torques; r1 = CoM1 - hinge1, d = hinge2 - hinge1,
/// r2 = CoM2 - hinge2 in the reference pose. Returns {phi1, phi2, energy drift}.
std::array<double, 3> double_pendulum(double m1, double I1, Vec2 r1, Vec2 d, double m2, double I2, Vec2 r2,
                                      Vec2 g, double phi1, double phi2, double seconds) {
  using S = std::array<double, 4>;  // phi1, phi2, w1, w2
  auto deriv = [&](const S& x) {
    const double D = x[1] - x[0];
    const double M11 = I1 + m1 * r1.squaredNorm() + m2 * d.squaredNorm(), M22 = I2 + m2 * r2.squaredNorm();
    const double M12 = m2 * d.dot(rotate(D, r2)), M12p = m2 * d.dot(rotate(D + kPi / 2, r2));
    const double Q1 = m1 * g.dot(rotate(x[0] + kPi / 2, r1)) + m2 * g.dot(rotate(x[0] + kPi / 2, d));
    const double Q2 = m2 * g.dot(rotate(x[1] + kPi / 2, r2));
    const double b1 = Q1 - M12p * x[3] * x[3], b2 = Q2 + M12p * x[2] * x[2];
    const double det = M11 * M22 - M12 * M12;
    return S{x[2], x[3], (M22 * b1 - M12 * b2) / det, (M11 * b2 - M12 * b1) / det};
  };
  auto energy = [&](const S& x) {
    const Vec2 v1 = x[2] * rotate(x[0] + kPi / 2, r1);
    const Vec2 v2 = x[2] * rotate(x[0] + kPi / 2, d) + x[3] * rotate(x[1] + kPi / 2, r2);
    const Vec2 p1 = rotate(x[0], r1), p2 = rotate(x[0], d) + rotate(x[1], r2);
    return 0.5 * (m1 * v1.squaredNorm() + I1 * x[2] * x[2] + m2 * v2.squaredNorm() + I2 * x[3] * x[3]) -
           m1 * g.dot(p1) - m2 * g.dot(p2);
  };
  S x{phi1, phi2, 0.0, 0.0};
  const double E0 = energy(x);
  const int n = 200000;
  const double h = seconds / n;
  for (int i = 0; i < n; ++i) {
    const S k1 = deriv(x);
    S t;
    for (int j = 0; j < 4; ++j) t[j] = x[j] + 0.5 * h * k1[j];
    const S k2 = deriv(t);
    for (int j = 0; j < 4; ++j) t[j] = x[j] + 0.5 * h * k2[j];
    const S k3 = deriv(t);
    for (int j = 0; j < 4; ++j) t[j] = x[j] + h * k3[j];
    const S k4 = deriv(t);
    for (int j = 0; j < 4; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return {x[0], x[1], energy(x) - E0};
}

TEST_P(ClosedForm, DoublePendulumConvergesToItsEquationsOfMotion) {
  // Two compound links on frictionless hinges, CoMs off the link lines, let
  // go from 1 rad / -0.5 rad: large swings, so the velocity-product
  // (centripetal, Coriolis) terms matter. The engine's angles must converge
  // to the RK4 solution as h -> 0: at h and h/2 the first-order error halves,
  // and at h/2 it is within twice the h-to-h/2 change (a modelling
  // difference would not shrink with h).
  const double m1 = 1.2, I1 = 0.010, m2 = 0.8, I2 = 0.006;
  const Vec2 hinge1(0.0, 1.0), com1(0.05, 0.88), hinge2(0.02, 0.75), com2(0.03, 0.60);
  ModelPtr model = make_model("double-pendulum", {body("upper", m1, I1, com1), body("lower", m2, I2, com2)},
                              {joint("j1", "ground", "upper", hinge1, {}, {}, {DofMode::free}),
                               joint("j2", "upper", "lower", hinge2, {}, {}, {DofMode::free})},
                              "lower");
  Scene sc = place(*model, bare_device(), 0.0);
  displace(sc, *model, {{0.0, 0.0, 1.0}, {0.0, 0.0, -0.5}});
  const double T = 0.4;
  const auto ref = double_pendulum(m1, I1, com1 - hinge1, hinge2 - hinge1, m2, I2, com2 - hinge2,
                                   sc.gravity_W, 1.0, 0.5, T);
  ASSERT_LT(std::abs(ref[2]), 1e-9) << "the reference itself conserves energy";
  auto run = [&](double dt) {
    BackendOptions opt;
    opt.dt = dt;
    opt.substeps = 1;
    EngineRun r(GetParam(), model, sc, opt);
    r.advance(T);
    const double p1 = r.coords(0)[Dof::theta];
    return std::array<double, 2>{p1, p1 + r.coords(1)[Dof::theta]};
  };
  const auto a = run(1e-3), b = run(5e-4);
  // Error = |d phi1| + |d phi2| (one angle's error can pass through zero).
  double ea = 0, eb = 0, change = 0;
  for (int i = 0; i < 2; ++i) {
    ea += std::abs(a[i] - ref[i]);
    eb += std::abs(b[i] - ref[i]);
    change += std::abs(a[i] - b[i]);
    std::printf("[ %s ] phi%d: ref %.9f, h %.9f, h/2 %.9f\n", GetParam().c_str(), i + 1, ref[i], a[i], b[i]);
  }
  std::printf("[ %s ] error h %.3e, h/2 %.3e\n", GetParam().c_str(), ea, eb);
  EXPECT_LT(eb, 0.75 * ea) << "the angles do not converge to the equations of motion";
  EXPECT_LT(eb, 2 * change) << "the error at h/2 is not what the step explains";
}

// ---- energy -----------------------------------------------------------------

/// Kinetic + gravitational + elastic energy of the run's state, J.
double total_energy(const EngineRun& r) {
  const Model& m = *r.model;
  const SimState& s = r.state();
  double E = 0.0;
  for (int b = 0; b < m.body_count(); ++b) {
    if (m.body(b).is_base) continue;
    const BodyState& B = s.bodies[b];
    E += 0.5 * m.body(b).mass * B.v.squaredNorm() + 0.5 * m.body(b).inertia.x() * B.omega * B.omega;
    E -= m.body(b).mass * r.scene.gravity_W.dot(B.pose.p);
  }
  for (int j = 0; j < m.joint_count(); ++j) {
    const JointCoords c = joint_coords(m, j, s);
    for (Dof d : kAllDofs)
      if (m.dof_law(j, d)) E += m.dof_law(j, d)->energy(c[d]);
  }
  return E;
}

/// Power dissipated by the laws' dampers at the run's state, W (>= 0).
double damper_power(const EngineRun& r) {
  double P = 0.0;
  for (const DofLoad& d : r.forces->evaluate(r.state()).dofs) P -= (d.eval.force - d.eval.elastic) * d.qd;
  return P;
}

TEST_P(ClosedForm, EnergyPlusDissipatedEnergyIsConserved) {
  // One body on all three DOFs (coupled: the CoM is off the anchor), started
  // away from equilibrium, every DOF damped at ratio ~0.5. E(t) + D(t), with D
  // the dampers' work, must stay E(0).
  const double m = 1.0, Ic = 0.01;
  const DofSetup sh{DofMode::spring, 5e3, 2 * 0.5 * std::sqrt(5e3 * m)};
  const DofSetup ax{DofMode::spring, 1e4, 2 * 0.5 * std::sqrt(1e4 * m)};
  const double I_anchor = Ic + m * 0.05 * 0.05;
  const DofSetup th{DofMode::spring, 20.0, 2 * 0.5 * std::sqrt(20.0 * I_anchor)};
  ModelPtr model = make_model("energy", {body("body", m, Ic, {0.0, 0.3})},
                              {joint("j", "ground", "body", {0.0, 0.35}, sh, ax, th)}, "body");
  Scene sc = place(*model, bare_device(), 0.0);
  displace(sc, *model, {{0.002, 0.003, 0.05}});
  BackendOptions opt;
  opt.dt = 1e-4;  // small, so that the first-order bound below is a sharp test
  EngineRun r(GetParam(), model, sc, opt);
  const double E0 = total_energy(r);
  double D = 0.0, P_prev = damper_power(r), worst = 0.0;
  for (int i = 0, n = r.steps_for(0.6); i < n; ++i) {  // > 10 decay times of the slowest DOF
    r.sim->step(*r.forces);
    const double P = damper_power(r);
    D += 0.5 * (P + P_prev) * opt.dt;  // trapezoid: O(dt^2), negligible here
    P_prev = P;
    worst = std::max(worst, std::abs(total_energy(r) + D - E0));
  }
  const double released = E0 - total_energy(r);  // what the transient had to lose
  ASSERT_GT(released, 0.0);
  // A first-order integrator misplaces energy by at most ~ omega h / (2 zeta)
  // of what is released (implicit Euler adds a numerical damping ratio of
  // omega h / 2; symplectic Euler's energy error oscillates with amplitude
  // omega h / 2). omega: the stiffest DOF in body coordinates, zeta = 0.5.
  const double omega = std::max({std::sqrt(ax.k / m), std::sqrt(sh.k / m), std::sqrt(th.k / Ic)});
  const double bound = omega * r.h() / (2 * 0.5);
  EXPECT_LE(worst / released, bound) << "released " << released << " J, omega h = " << omega * r.h();
  EXPECT_NEAR(D, released, bound * released);
}

// ---- determinism ------------------------------------------------------------

TEST_P(ClosedForm, IdenticalInputsGiveBitIdenticalResults) {
  const DofSetup s{DofMode::spring, 2e4, 100}, a{DofMode::spring, 3e4, 100}, t{DofMode::spring, 20, 0.1};
  ModelPtr model = make_model(
      "chain2", {body("A", 1.0, 0.01, {0.0, 0.1}), body("B", 0.5, 0.004, {0.02, 0.2})},
      {joint("j1", "ground", "A", {0.0, 0.05}, s, a, t), joint("j2", "A", "B", {0.01, 0.15}, s, a, t)}, "B");
  auto run = [&] {
    EngineRun r(GetParam(), model, place(*model, bare_device(), deg2rad(20)));
    r.forces->fix_pulley(r.state());
    r.forces->set_traction_force(30.0);
    r.advance(0.5);
    return r.state();
  };
  const SimState x = run(), y = run();
  ASSERT_EQ(x.bodies.size(), y.bodies.size());
  EXPECT_EQ(x.t, y.t);
  for (std::size_t b = 0; b < x.bodies.size(); ++b) {
    EXPECT_EQ(x.bodies[b].pose.p.x(), y.bodies[b].pose.p.x()) << b;
    EXPECT_EQ(x.bodies[b].pose.p.y(), y.bodies[b].pose.p.y()) << b;
    EXPECT_EQ(x.bodies[b].pose.theta, y.bodies[b].pose.theta) << b;
    EXPECT_EQ(x.bodies[b].v.x(), y.bodies[b].v.x()) << b;
    EXPECT_EQ(x.bodies[b].v.y(), y.bodies[b].v.y()) << b;
    EXPECT_EQ(x.bodies[b].omega, y.bodies[b].omega) << b;
  }
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ClosedForm);
INSTANTIATE_TEST_SUITE_P(Engines, ClosedForm, ::testing::ValuesIn(built_engines()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace traction
