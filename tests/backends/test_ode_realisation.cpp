// ODE-specific checks of how the adapter realises the core's laws (see
// docs/engines.md, "ODE"): implicit joint springs (equal stops with ERP/CFM
// from the law linearised each step), the bilinear side, the moment curve,
// the ligament as a DBall joint while taut, one internal step at the trial's
// dt, and independent worlds on threads. Each equilibrium is compared with the
// one the core's law defines, solved here without any engine.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "fixtures/spec_builders.hpp"
#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"

namespace traction {
namespace {

bool ode_built() {
  register_builtin_backends();
  const auto v = available_backends();
  return std::find(v.begin(), v.end(), "ode") != v.end();
}

#define REQUIRE_ODE() \
  if (!ode_built()) GTEST_SKIP() << "built without ODE"

// ---- small models built in code ---------------------------------------------

using test_support::body;
using test_support::spring;

JointSpec joint(const std::string& name, const std::string& parent, const std::string& child, Vec2 anchor,
                DofSpec shear, DofSpec axial, DofSpec theta) {
  return test_support::planar_joint(name, parent, child, anchor, std::move(shear), std::move(axial),
                                    std::move(theta));
}

ModelSpec base_spec(const std::string& name) {
  ModelSpec s;
  s.name = name;
  BodySpec ground = body("ground", 1.0, 1.0, {0, 0});
  ground.is_base = true;
  s.bodies.push_back(ground);
  return s;
}

ModelPtr finish(ModelSpec s, const std::string& halter_body) {
  s.halter.body = halter_body;
  const Vec2 c = s.find_body(halter_body)->com_ref;
  s.halter.chin_ref = c + Vec2(0.01, 0.0);
  s.halter.occiput_ref = c + Vec2(-0.01, 0.0);
  s.halter.apex_ref = c + Vec2(0.0, 0.1);
  return Model::compile(std::move(s));
}

/// The spec's exponential moment curve (docs/model-spec.md §4), tabulated every 0.5 deg
/// from 0 out to the flexion and extension ranges (and at the ranges).
std::shared_ptr<CurveLaw> moment_curve(double flex_deg, double ext_deg, double M_R, double c, double scale) {
  std::vector<double> deg{0.0};
  for (int i = 1; 0.5 * i < flex_deg; ++i) deg.insert(deg.begin(), -0.5 * i);
  deg.insert(deg.begin(), -flex_deg);
  for (int i = 1; 0.5 * i < ext_deg; ++i) deg.push_back(0.5 * i);
  deg.push_back(ext_deg);
  std::vector<double> q, M;
  const double beta = 2.0;
  for (double d : deg) {
    const double range = d < 0 ? flex_deg : ext_deg;
    const double mag = M_R * (std::exp(beta * std::abs(d) / range) - 1) / (std::exp(beta) - 1);
    q.push_back(deg2rad(d));
    M.push_back(d < 0 ? -mag : mag);
  }
  return std::make_shared<CurveLaw>(q, M, c, scale);
}

/// A scene with the base at rest at the reference, no planes, gravity g.
Scene bare_scene(const Model& m, Vec2 g) {
  Scene sc;
  sc.gravity_W = g;
  sc.pulley_distance = 0.0;
  for (int b = 0; b < m.body_count(); ++b) sc.initial_poses.push_back({m.body(b).com_ref, 0.0});
  return sc;
}

struct OdeRun {
  ModelPtr model;
  Scene scene;
  std::unique_ptr<ForceModel> forces;
  std::unique_ptr<Simulation> sim;
  OdeRun(ModelPtr m, Scene sc, BackendOptions opt = {}) : model(std::move(m)), scene(std::move(sc)) {
    forces = std::make_unique<ForceModel>(model, scene);
    sim = make_backend("ode")->create(model, scene, *forces, opt);
  }
  void advance(double seconds) {
    const int n = static_cast<int>(std::lround(seconds * 360.0));
    for (int i = 0; i < n; ++i) sim->step(*forces);
  }
  JointCoords coords(int j) const { return joint_coords(*model, j, sim->state()); }
  double max_speed() const {
    double v = 0;
    for (const auto& b : sim->state().bodies) v = std::max(v, b.v.norm());
    return v;
  }
};

/// Generalised static force on every free DOF at state s: the virtual work of
/// the core's loads (velocities set to zero, so dampers do not count) and of
/// gravity per unit change of the DOF, by central differences of forward
/// kinematics. Zero at a static equilibrium of the core's laws.
std::vector<double> static_residual(const Model& m, const ForceModel& f, SimState s, Vec2 g) {
  for (auto& b : s.bodies) {
    b.v = Vec2(0, 0);
    b.omega = 0.0;
  }
  std::vector<Wrench> W = f.evaluate(s).wrenches(m, s);
  for (int b = 0; b < m.body_count(); ++b)
    if (!m.body(b).is_base) W[b].force += m.body(b).mass * g;
  std::vector<std::array<double, 3>> q(m.joint_count());
  for (int j = 0; j < m.joint_count(); ++j) q[j] = joint_coords(m, j, s).q;
  const Pose2 base = s.bodies[m.base_body()].pose;
  std::vector<double> r;
  const double eps = 1e-7;
  for (int j = 0; j < m.joint_count(); ++j)
    for (Dof d : kAllDofs) {
      if (m.joint(j).dof(d).mode == DofMode::locked) continue;
      auto qp = q, qm = q;
      qp[j][static_cast<int>(d)] += eps;
      qm[j][static_cast<int>(d)] -= eps;
      const auto P = forward_kinematics(m, base, qp), M = forward_kinematics(m, base, qm);
      double work = 0.0;
      for (int b = 0; b < m.body_count(); ++b)
        work += W[b].force.dot(P[b].p - M[b].p) + W[b].torque * (P[b].theta - M[b].theta);
      r.push_back(work / (2 * eps));
    }
  return r;
}

double max_abs(const std::vector<double>& v) {
  double x = 0;
  for (double e : v) x = std::max(x, std::abs(e));
  return x;
}

/// Root of f on [a, b] by bisection (f(a), f(b) of opposite signs).
double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (a + b), fm = f(mid);
    if ((fm < 0) == (fa < 0)) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
    }
  }
  return 0.5 * (a + b);
}

// A C45-like disc: axial bilinear 66.8 N/mm tension / 784.6 N/mm compression,
// shear bilinear 62 / 50 N/mm, 1 N·s/mm damping, on a 0.23 kg vertebra
// (I = 0.9 kg·cm²). omega h at 1/360 s is ~5: far beyond explicit stability.
constexpr double kTension = 66.8e3, kCompression = 784.6e3, kAnterior = 62e3, kPosterior = 50e3;
constexpr double kDiscDamping = 1000.0, kVertebraMass = 0.23, kVertebraI = 0.9e-4;

ModelPtr disc_model(bool shear_free, bool axial_free) {
  ModelSpec s = base_spec("disc");
  s.bodies.push_back(body("C4", kVertebraMass, kVertebraI, {0.0, 0.02}));
  DofSpec sh, ax;
  if (shear_free) sh = spring(std::make_shared<BilinearLaw>(kAnterior, kPosterior, kDiscDamping));
  if (axial_free) ax = spring(std::make_shared<BilinearLaw>(kTension, kCompression, kDiscDamping));
  s.joints.push_back(joint("C45", "ground", "C4", {0.0, 0.01}, sh, ax, {}));
  return finish(std::move(s), "C4");
}

// ---- joint springs ----------------------------------------------------------

TEST(OdeRealisation, StiffSpringDamperDofIsImplicitAndReachesTheLawsEquilibrium) {
  REQUIRE_ODE();
  ModelPtr m = disc_model(false, true);
  OdeRun r(m, bare_scene(*m, {0.0, -9.81}));
  EXPECT_EQ(r.sim->substeps(), 1);  // implicit: one step per 1/360 s
  EXPECT_NE(r.sim->describe().find("1 DOFs implicit"), std::string::npos) << r.sim->describe();
  r.advance(1.0);  // c/k = 1.3 ms: ~800 time constants
  const double q = r.coords(0)[Dof::axial];
  // The law's equilibrium: k_neg q = -m g (compression side).
  EXPECT_NEAR(q, -kVertebraMass * 9.81 / kCompression, 1e-13);
  EXPECT_NEAR(max_abs(static_residual(*m, *r.forces, r.sim->state(), r.scene.gravity_W)), 0.0, 1e-6);
  EXPECT_LT(r.max_speed(), 1e-9);
}

TEST(OdeRealisation, BilinearDofTakesTheStiffnessOfTheSideItIsOn) {
  REQUIRE_ODE();
  ModelPtr m = disc_model(true, false);
  for (double gy : {+20.0, -20.0}) {  // a side load on the vertebra, both ways
    OdeRun r(m, bare_scene(*m, {gy, -9.81}));
    r.advance(1.0);
    const double k = gy > 0 ? kAnterior : kPosterior;
    EXPECT_NEAR(r.coords(0)[Dof::shear], kVertebraMass * gy / k, 1e-13) << "g_y = " << gy;
  }
}

TEST(OdeRealisation, ImplicitMomentCurveReachesTheAppliedMoment) {
  REQUIRE_ODE();
  // A head-like body on a C0-C1-like hinge with the model's stiffening curve
  // (x10, as model 2's rotational scale) and a horizontal load: equilibrium
  // where scale * M(theta) equals the load's moment about the anchor.
  ModelSpec s = base_spec("curve");
  const double mass = 4.69, I = 469e-4, arm = 0.1;
  s.bodies.push_back(body("C0", mass, I, {0.0, arm}));
  auto curve = moment_curve(11.1, 8.9, 6.0, 1.49, 10.0);  // 0.026 N·m·s/deg
  s.joints.push_back(joint("C01", "ground", "C0", {0.0, 0.0}, {}, {}, spring(curve)));
  ModelPtr m = finish(std::move(s), "C0");
  for (double gy : {+30.0, -30.0}) {
    const Vec2 g(gy, -9.81);
    OdeRun r(m, bare_scene(*m, g));
    r.advance(3.0);
    auto load_moment = [&](double th) { return cross(rotate(th, Vec2(0, arm)), mass * g); };
    const double th_law =
        bisect([&](double th) { return curve->evaluate(th, 0.0).elastic + load_moment(th); }, -1.0, 1.0);
    const double th = r.coords(0)[Dof::theta];
    EXPECT_NEAR(th, th_law, 1e-10) << "g_y = " << gy;
    // The curve's moment at the reached angle equals the applied moment.
    EXPECT_NEAR(curve->scale * curve->moment(th), load_moment(th), 1e-7);
    EXPECT_GT(std::abs(th), deg2rad(2));  // well into the curve's stiffening part
  }
}

// ---- ligament ---------------------------------------------------------------

// Two C56-like vertebrae on 3-DOF discs with model 2's laws and a posterior
// ligament (84.86 N/mm x 0.75, 1 N·s/mm) between spinous tips 64 and 77 mm
// behind the bodies; a forward load flexes the column and stretches it.
ModelPtr ligament_model(double lig_k, bool with_ligaments = true) {
  ModelSpec s = base_spec("ligament");
  s.bodies.push_back(body("C6", 0.24, 1.3e-4, {0.0, 0.0175}));
  s.bodies.push_back(body("C5", 0.23, 1.0e-4, {0.0, 0.0350}));
  auto disc = [&](const std::string& n, const std::string& p, const std::string& c, Vec2 a) {
    return joint(n, p, c, a, spring(std::make_shared<BilinearLaw>(kAnterior, kPosterior, kDiscDamping)),
                 spring(std::make_shared<BilinearLaw>(kTension, kCompression, kDiscDamping)),
                 spring(moment_curve(11.1, 8.9, 6.0, 1.49, 10.0)));
  };
  s.joints.push_back(disc("C67", "ground", "C6", {0.0, 0.0090}));
  s.joints.push_back(disc("C56", "C6", "C5", {0.0, 0.0265}));
  auto lig = [&](const std::string& n, const std::string& a, const std::string& b, Vec2 pa, Vec2 pb) {
    LigamentSpec l;
    l.name = n;
    l.body_a = a;
    l.body_b = b;
    l.point_a_ref = pa;
    l.point_b_ref = pb;
    l.stiffness = lig_k;
    l.damping = 1000.0;
    return l;
  };
  if (with_ligaments) {
    s.ligaments.push_back(lig("PL67", "C6", "ground", {-0.077, 0.0175}, {-0.075, 0.0}));
    s.ligaments.push_back(lig("PL56", "C5", "C6", {-0.064, 0.0350}, {-0.077, 0.0175}));
  }
  return finish(std::move(s), "C5");
}

TEST(OdeRealisation, LigamentIsAnImplicitDBallAndTheColumnReachesTheCoresEquilibrium) {
  REQUIRE_ODE();
  ModelPtr m = ligament_model(84.86e3 * 0.75);
  const Vec2 g(400.0, -9.81);  // ~100 N forward on each vertebra: flexion
  OdeRun r(m, bare_scene(*m, g));
  EXPECT_EQ(r.sim->substeps(), 1);
  EXPECT_NE(r.sim->describe().find("ligaments: 2 implicit"), std::string::npos) << r.sim->describe();
  r.advance(3.0);
  ASSERT_TRUE(std::isfinite(r.coords(1)[Dof::theta]));
  const LoadSet loads = r.forces->evaluate(r.sim->state());
  ASSERT_EQ(loads.lines.size(), 2u);
  for (const auto& l : loads.lines) EXPECT_GT(l.tension(), 1.0) << "ligament " << l.index << " slack";
  // Every free DOF in equilibrium under the core's laws: residual below
  // 1e-6 N (N·m) against joint loads of ~100 N and ligament tensions of ~40 N.
  const auto res = static_residual(*m, *r.forces, r.sim->state(), g);
  std::printf("[ ode ] two-vertebra column with ligaments: static residual %.2e, largest speed %.2e m/s\n",
              max_abs(res), r.max_speed());
  EXPECT_LT(max_abs(res), 1e-6);
  EXPECT_LT(r.max_speed(), 1e-9);
}

TEST(OdeRealisation, SlackLigamentCarriesNothing) {
  REQUIRE_ODE();
  // Loaded backward (extension) the ligaments go slack: the equilibrium is the
  // same as without them.
  const Vec2 g(-400.0, -9.81);
  ModelPtr with = ligament_model(84.86e3 * 0.75), without = ligament_model(84.86e3 * 0.75, false);
  OdeRun a(with, bare_scene(*with, g)), b(without, bare_scene(*without, g));
  a.advance(3.0);
  b.advance(3.0);
  for (const auto& l : a.forces->evaluate(a.sim->state()).lines) EXPECT_EQ(l.tension(), 0.0);
  for (int j = 0; j < 2; ++j)
    for (Dof d : kAllDofs) EXPECT_NEAR(a.coords(j)[d], b.coords(j)[d], 1e-12) << j << " " << dof_name(d);
}

// ---- step and threads -------------------------------------------------------

TEST(OdeRealisation, OneStepPerTrialStepMatchesFineSubsteps) {
  REQUIRE_ODE();
  // The implicit realisation's equilibrium does not depend on the step: one
  // step of 1/360 s and 16 substeps reach the same static state. What is
  // left is the direct solver's round-off (~1e-9 of the joint loads, from the
  // 1e-6 kg intermediate bodies next to 0.23 kg vertebrae), which keeps the
  // bodies moving at ~1e-10 m/s and moves the coordinates by < 1e-11.
  ModelPtr m = ligament_model(84.86e3 * 0.75);
  const Vec2 g(400.0, -9.81);
  BackendOptions fine;
  fine.substeps = 16;
  OdeRun a(m, bare_scene(*m, g)), b(m, bare_scene(*m, g), fine);
  EXPECT_EQ(b.sim->substeps(), 16);
  a.advance(4.0);
  b.advance(4.0);
  for (int j = 0; j < 2; ++j)
    for (Dof d : kAllDofs) EXPECT_NEAR(a.coords(j)[d], b.coords(j)[d], 1e-10) << j << " " << dof_name(d);
}

TEST(OdeRealisation, SimulationsOnSeparateThreadsAreIndependent) {
  REQUIRE_ODE();
  ModelPtr m = ligament_model(84.86e3 * 0.75);
  auto run = [&](Vec2 g) {
    OdeRun r(m, bare_scene(*m, g));
    r.advance(0.5);
    return r.sim->state();
  };
  const SimState seq1 = run({400.0, -9.81}), seq2 = run({-300.0, -9.81});
  SimState par1, par2;
  std::thread t1([&] { par1 = run({400.0, -9.81}); });
  std::thread t2([&] { par2 = run({-300.0, -9.81}); });
  t1.join();
  t2.join();
  for (std::size_t b = 0; b < seq1.bodies.size(); ++b) {
    EXPECT_EQ(seq1.bodies[b].pose.p, par1.bodies[b].pose.p);
    EXPECT_EQ(seq1.bodies[b].pose.theta, par1.bodies[b].pose.theta);
    EXPECT_EQ(seq2.bodies[b].pose.p, par2.bodies[b].pose.p);
    EXPECT_EQ(seq2.bodies[b].v, par2.bodies[b].v);
  }
}

// ---- the shipped model ------------------------------------------------------

/// Model 2 in the inclined chair at 30°, or why its files could not be read.
struct ShippedScene {
  ModelPtr model;
  Scene scene;
  std::string missing;
};
ShippedScene model2_inclined_30() {
  ShippedScene s;
  try {
    s.model = load_model("model2");
    s.scene = place(*s.model, load_device("inclined"), deg2rad(30));
  } catch (const std::exception& e) {
    s.missing = e.what();
  }
  return s;
}

#define REQUIRE_MODEL2(s) \
  if (!(s).missing.empty()) GTEST_SKIP() << "model files not available: " << (s).missing

TEST(OdeRealisation, Model2UnderTractionSettlesToTheCoresEquilibrium) {
  REQUIRE_ODE();
  const ShippedScene shipped = model2_inclined_30();
  REQUIRE_MODEL2(shipped);
  const ModelPtr& m = shipped.model;
  const Scene& sc = shipped.scene;
  OdeRun r(m, sc);
  EXPECT_EQ(r.sim->substeps(), 1);
  r.advance(2.0);
  r.forces->fix_pulley(r.sim->state());
  r.forces->set_traction_force(148.0);
  r.advance(8.0);
  // At rest under 148 N: every free DOF's static residual is what the
  // remaining motion leaves (dampers of 1 N·s/mm times the last speeds).
  const double speed = r.max_speed();
  EXPECT_LT(speed, 1e-5);
  const auto res = static_residual(*m, *r.forces, r.sim->state(), sc.gravity_W);
  std::printf("[ ode ] model2 inclined 30 deg at 148 N: static residual %.2e, largest speed %.2e m/s\n%s\n",
              max_abs(res), speed, r.sim->describe().c_str());
  EXPECT_LT(max_abs(res), std::max(1e-6, 1e4 * speed)) << "max speed " << speed << " m/s";
}

TEST(OdeRealisation, Model2LeavesTheOutOfPlaneDirectionsToThePlanesExactSymmetry) {
  REQUIRE_ODE();
  const ShippedScene shipped = model2_inclined_30();
  REQUIRE_MODEL2(shipped);
  const ModelPtr& m = shipped.model;
  const Scene& sc = shipped.scene;
  // Every theta-only joint (hip, shoulders, elbows, C0-C1, C1-C2) is a ball
  // with an angular motor, every 3-DOF disc (C2-C3 ... C6-C7) two PU joints,
  // and no PR or hinge is left: about 81 rows where the slider-PR chains had 110.
  OdeRun r(m, sc);
  const std::string d = r.sim->describe();
  EXPECT_NE(d.find("7 theta-only joints as ball + angular motor about x, 10 PU joints"), std::string::npos)
      << d;
  EXPECT_NE(d.find("(0 PR joints"), std::string::npos) << d;
  // Nothing moves a body out of the plane: the adapter checks every body's
  // x, x-velocity, y and z angular velocities and off-plane rotation entries
  // for an exact zero after every step and throws otherwise (ode_chain.cpp),
  // here through the settle, the ramp to 148 N and the friction of the chair.
  r.forces->fix_pulley(r.sim->state());
  for (double F : {0.0, 50.0, 100.0, 148.0}) {
    r.forces->set_traction_force(F);
    EXPECT_NO_THROW(r.advance(0.5)) << F << " N";
  }
  EXPECT_TRUE(std::isfinite(r.coords(0)[Dof::theta]));
}

}  // namespace
}  // namespace traction
