// The static equilibrium solve (solve_equilibrium) against closed forms:
// a two-body spring chain under gravity (linear: exact), a pendulum held by a
// torsion spring (transcendental: solved here by Newton's method), a block on
// a spring resting on a plane (the contact shares the weight), a block held
// on an inclined plane by friction (sticking: the anchor spring carries the
// slope's pull; beyond mu the cap carries mu N and a spring the rest), and a
// slope steeper than friction can hold with nothing else (no rest: not
// converged). Every case is engine-free; tests/sim/test_start_at_rest.cpp
// checks that engines started at the solution stay there.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fixtures/spec_builders.hpp"
#include "traction/mechanics/equilibrium.hpp"
#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"

namespace traction {
namespace {

using test_support::body;
using test_support::planar_joint;

constexpr double kG = 9.81;  // |scene.gravity_W|

DofSpec locked() { return {}; }
DofSpec linear(double k) { return test_support::spring(std::make_shared<LinearLaw>(k, 0.1 * k)); }
DofSpec free_dof() {
  DofSpec d;
  d.mode = DofMode::free;
  return d;
}

/// A base "ground" at the origin, the bodies and joints, the halter on the last body.
ModelSpec spec_of(const std::string& name, std::vector<BodySpec> bodies, std::vector<JointSpec> joints) {
  return test_support::grounded_spec(name, std::move(bodies), std::move(joints));
}

/// A device with the given planes, vertex at the origin; `reclined`: the
/// chair turned back by the angle.
DeviceSpec device(std::vector<PlaneSpec> planes = {}, bool reclined = false) {
  DeviceSpec d;
  d.name = "test";
  d.recline_by_angle = reclined;
  d.pull = PullMode::vertical;
  d.vertex_ref = {0, 0};
  d.pulley_distance = 0.0;
  d.planes = std::move(planes);
  return d;
}

PlaneSpec plane(const std::string& name, Vec2 point, Vec2 normal, double k, double mu) {
  PlaneSpec p;
  p.name = name;
  p.point = point;
  p.normal = normal;
  p.stiffness = k;
  p.damping = 100.0;
  p.friction = mu;
  return p;
}

ContactPointSpec contact(const std::string& body_name, Vec2 point, const std::string& plane_name) {
  ContactPointSpec c;
  c.name = "foot";
  c.body = body_name;
  c.point_ref = point;
  c.plane = plane_name;
  return c;
}

struct Solved {
  ModelPtr model;
  Scene scene;
  Equilibrium eq;
  JointCoords coords(int j) const {
    SimState s;
    s.bodies.resize(eq.poses.size());
    for (std::size_t b = 0; b < eq.poses.size(); ++b) s.bodies[b].pose = eq.poses[b];
    return joint_coords(*model, j, s);
  }
};

Solved solve(ModelSpec spec, const DeviceSpec& dev, double angle = 0.0) {
  Solved s;
  s.model = Model::compile(std::move(spec));
  s.scene = place(*s.model, dev, angle);
  ForceModel f(s.model, s.scene);
  s.eq = solve_equilibrium(f, s.scene.initial_poses);
  return s;
}

TEST(Equilibrium, TwoBodySpringChainCarriesTheWeightAboveEachJoint) {
  // ground -axial k1- A -axial k2- B, shear and theta locked:
  //   q1 = -(mA + mB) g / k1,  q2 = -mB g / k2.
  const double mA = 1.2, mB = 0.7, k1 = 3e4, k2 = 1.1e4;
  const Solved s =
      solve(spec_of("chain", {body("A", mA, 0.01, {0, 0.1}), body("B", mB, 0.004, {0.02, 0.2})},
                    {planar_joint("j1", "ground", "A", {0, 0.05}, locked(), linear(k1), locked()),
                     planar_joint("j2", "A", "B", {0.01, 0.15}, locked(), linear(k2), locked())}),
            device());
  ASSERT_TRUE(s.eq.converged) << s.eq.message;
  EXPECT_EQ(s.eq.coordinates, 2);
  // Linear: Newton is exact to rounding (1e-12 m of 0.6 mm).
  EXPECT_NEAR(s.coords(0)[Dof::axial], -(mA + mB) * kG / k1, 1e-12);
  EXPECT_NEAR(s.coords(1)[Dof::axial], -mB * kG / k2, 1e-12);
  EXPECT_NEAR(s.coords(0)[Dof::shear], 0.0, 1e-15);
  EXPECT_LE(s.eq.residual, 1e-9);
}

TEST(Equilibrium, PendulumOnATorsionSpringBalancesGravityMoment) {
  // A body whose CoM is l in front of its hinge (reference pose horizontal),
  // torsion spring k: gravity's moment about the hinge is -m g l cos(theta),
  // so at rest k theta = -m g l cos(theta). theta ~ -0.35 rad: nonlinear.
  const double m = 1.0, l = 0.2, k = 5.0;
  const Solved s =
      solve(spec_of("pendulum", {body("arm", m, 0.003, {l, 0.5})},
                    {planar_joint("hinge", "ground", "arm", {0.0, 0.5}, locked(), locked(), linear(k))}),
            device());
  ASSERT_TRUE(s.eq.converged) << s.eq.message;
  double th = 0.0;  // Newton on g(th) = k th + m g l cos th
  for (int i = 0; i < 50; ++i) th -= (k * th + m * kG * l * std::cos(th)) / (k - m * kG * l * std::sin(th));
  EXPECT_LT(th, -0.3);
  EXPECT_NEAR(s.coords(0)[Dof::theta], th, 1e-12);
  // The pose follows from the angle: the CoM on the circle of radius l.
  const Vec2 com = s.eq.poses[1].p;
  EXPECT_NEAR(com.x(), l * std::cos(th), 1e-12);
  EXPECT_NEAR(com.y(), 0.5 + l * std::sin(th), 1e-12);
}

TEST(Equilibrium, TheFlowEndsAtTheStableRestNotTheUnstableOne) {
  // A pendulum on a free hinge, CoM l below it: rests at theta = 0 (hanging,
  // stable) and theta = pi (balanced on top, unstable). Started 0.14 rad from
  // the top, Newton's method would converge to the top; the overdamped flow
  // falls to the bottom.
  const double m = 1.0, l = 0.2;
  ModelSpec spec =
      spec_of("hanging", {body("arm", m, 0.003, {0.0, 0.5 - l})},
              {planar_joint("hinge", "ground", "arm", {0.0, 0.5}, locked(), locked(), free_dof())});
  const ModelPtr model = Model::compile(spec);
  const Scene sc = place(*model, device(), 0.0);
  ForceModel f(model, sc);
  const std::vector<std::array<double, 3>> q{{0.0, 0.0, 3.0}};
  const std::vector<Pose2> start = forward_kinematics(*model, sc.initial_poses[0], q);
  const Equilibrium eq = solve_equilibrium(f, start);
  ASSERT_TRUE(eq.converged) << eq.message;
  EXPECT_NEAR(eq.poses[1].theta, 0.0, 1e-9) << "ended at " << eq.poses[1].theta << " rad";
  EXPECT_NEAR(eq.poses[1].p.y(), 0.5 - l, 1e-12);
}

TEST(Equilibrium, ABlockOnASpringAndAPlaneSharesItsWeight) {
  // A block on an axial spring k_s whose contact point starts on a floor of
  // stiffness k_c: both compress by d, (k_s + k_c) d = m g.
  const double m = 2.0, ks = 5e3, kc = 2e4;
  ModelSpec spec =
      spec_of("on-floor", {body("block", m, 0.01, {0.0, 0.3})},
              {planar_joint("slider", "ground", "block", {0.0, 0.3}, locked(), linear(ks), locked())});
  spec.contacts = {contact("block", {0.0, 0.25}, "floor")};
  const Solved s = solve(spec, device({plane("floor", {0.0, 0.25}, {0, 1}, kc, 0.0)}));
  ASSERT_TRUE(s.eq.converged) << s.eq.message;
  const double d = m * kG / (ks + kc);
  EXPECT_NEAR(s.coords(0)[Dof::axial], -d, 1e-12);
  ASSERT_EQ(s.eq.contacts.size(), 1u);
  EXPECT_TRUE(s.eq.contacts[0].touching);
  EXPECT_NEAR(s.eq.contacts[0].normal_force, kc * d, 1e-8);
}

/// A block on free shear and axial sliders (theta locked) resting on a floor,
/// the chair reclined by `angle`: gravity has a component m g sin(angle) along
/// the floor. With a shear spring `ks` (0: none).
ModelSpec block_on_slope(double m, double ks) {
  ModelSpec spec = spec_of("slope", {body("block", m, 0.01, {0.0, 0.3})},
                           {planar_joint("slider", "ground", "block", {0.0, 0.3},
                                         ks > 0 ? linear(ks) : free_dof(), free_dof(), locked())});
  spec.contacts = {contact("block", {0.0, 0.25}, "floor")};
  return spec;
}

TEST(Equilibrium, FrictionHoldsABlockOnASlopeWithItsAnchorSpring) {
  // tan(a) < mu: it sticks. The normal carries m g cos a (penetration
  // m g cos a / k), the friction anchor spring (k_t = k) m g sin a, so the
  // block moves m g sin a / k down the slope; the anchor stays where it was.
  const double m = 2.0, k = 2e4, mu = 0.5, a = deg2rad(20);
  const Solved s =
      solve(block_on_slope(m, 0.0), device({plane("floor", {0.0, 0.25}, {0, 1}, k, mu)}, true), a);
  ASSERT_TRUE(s.eq.converged) << s.eq.message;
  // The sliders are in the reclined base's frame: shear along the floor, axial normal to it.
  EXPECT_NEAR(s.coords(0)[Dof::axial], -m * kG * std::cos(a) / k, 1e-12);
  EXPECT_NEAR(s.coords(0)[Dof::shear], -m * kG * std::sin(a) / k, 1e-12);
  ASSERT_EQ(s.eq.contacts.size(), 1u);
  EXPECT_FALSE(s.eq.contacts[0].sliding);
  ForceModel placed(s.model, s.scene);
  EXPECT_DOUBLE_EQ(s.eq.anchors[0], placed.friction_anchors()[0]);
}

TEST(Equilibrium, BeyondTheFrictionLimitTheCapCarriesMuNAndTheAnchorMoves) {
  // tan(a) > mu with a shear spring ks: friction carries mu m g cos a (the
  // cap), the spring the rest: ks x = m g (sin a - mu cos a). The anchor is
  // where commit() puts a sliding contact's: the elastic force is the cap.
  const double m = 2.0, k = 2e4, ks = 3e3, mu = 0.3, a = deg2rad(35);
  const Solved s =
      solve(block_on_slope(m, ks), device({plane("floor", {0.0, 0.25}, {0, 1}, k, mu)}, true), a);
  ASSERT_TRUE(s.eq.converged) << s.eq.message;
  const double N = m * kG * std::cos(a);
  EXPECT_NEAR(s.coords(0)[Dof::axial], -N / k, 1e-12);
  EXPECT_NEAR(s.coords(0)[Dof::shear], -m * kG * (std::sin(a) - mu * std::cos(a)) / ks, 1e-12);
  ASSERT_EQ(s.eq.contacts.size(), 1u);
  EXPECT_NEAR(std::abs(s.eq.contacts[0].tangent_force), mu * N, 1e-9);
  // Started with those anchors, the law gives the cap from the elastic part alone.
  Scene at_rest = s.scene;
  at_rest.initial_poses = s.eq.poses;
  at_rest.initial_anchors = s.eq.anchors;
  ForceModel f(s.model, at_rest);
  SimState st;
  st.bodies.resize(s.eq.poses.size());
  for (std::size_t b = 0; b < s.eq.poses.size(); ++b) st.bodies[b].pose = s.eq.poses[b];
  for (double Qi : generalised_forces(f, s.eq.poses)) EXPECT_NEAR(Qi, 0.0, 1e-9);
}

TEST(Equilibrium, WithoutARestItSaysSo) {
  // tan(a) > mu and nothing else along the slope: the block slides for ever.
  const double m = 2.0, k = 2e4, mu = 0.3, a = deg2rad(35);
  const Solved s =
      solve(block_on_slope(m, 0.0), device({plane("floor", {0.0, 0.25}, {0, 1}, k, mu)}, true), a);
  EXPECT_FALSE(s.eq.converged);
  EXPECT_FALSE(s.eq.message.empty());
  EXPECT_GT(s.eq.residual, 1e-3);
}

TEST(Equilibrium, TheSceneCarriesTheAnchorsIntoTheForceModel) {
  ModelSpec spec = block_on_slope(2.0, 0.0);
  const ModelPtr model = Model::compile(spec);
  Scene sc = place(*model, device({plane("floor", {0.0, 0.25}, {0, 1}, 2e4, 0.5)}, true), 0.2);
  sc.initial_anchors = {0.125};
  EXPECT_DOUBLE_EQ(ForceModel(model, sc).friction_anchors()[0], 0.125);
  sc.initial_anchors = {0.1, 0.2};
  try {
    ForceModel f(model, sc);
    FAIL() << "no error for 2 anchors on 1 contact";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 initial friction anchors for a model of 1 contacts"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace traction
