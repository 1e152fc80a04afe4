// Joint coordinates, forward kinematics and joint wrenches against their definitions.
#include <gtest/gtest.h>

#include <random>

#include "fixtures/chain_fixture.hpp"
#include "traction/mechanics/kinematics.hpp"

using namespace traction;

namespace {

SimState state_from(const std::vector<Pose2>& poses) {
  SimState s;
  for (const auto& p : poses) s.bodies.push_back({p, {0, 0}, 0});
  return s;
}

class Kinematics : public ::testing::Test {
 protected:
  ModelPtr m = Model::compile(test::chain_spec());
  std::mt19937 rng{42};
  double u(double a) { return std::uniform_real_distribution<double>(-a, a)(rng); }
  std::vector<std::array<double, 3>> random_q() {
    return {{u(0.003), u(0.003), u(0.2)}, {u(0.003), u(0.003), u(0.2)}};
  }
};

TEST_F(Kinematics, ReferencePoseHasZeroCoordinates) {
  SimState s;
  for (int b = 0; b < m->body_count(); ++b) s.bodies.push_back({{m->body(b).com_ref, 0.0}, {0, 0}, 0});
  for (int j = 0; j < m->joint_count(); ++j)
    for (double q : joint_coords(*m, j, s).q) EXPECT_NEAR(q, 0.0, 1e-15);
}

TEST_F(Kinematics, ForwardKinematicsInvertsJointCoords) {
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = random_q();
    const Pose2 base{{u(0.1), u(0.1)}, u(0.5)};
    const SimState s = state_from(forward_kinematics(*m, base, q));
    for (int j = 0; j < m->joint_count(); ++j)
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(joint_coords(*m, j, s).q[i], q[j][i], 1e-13);
  }
}

TEST_F(Kinematics, HandBuiltPose) {
  // Body a rotated by 0.1 rad about its anchor (0, 0.05) and lifted 1 mm along
  // the base's z: shear 0, axial 1 mm, theta 0.1.
  SimState s;
  for (int b = 0; b < m->body_count(); ++b) s.bodies.push_back({{m->body(b).com_ref, 0.0}, {0, 0}, 0});
  const Vec2 anchor{0.0, 0.05};
  BodyState& a = s.bodies[m->body_index("a")];
  a.pose.theta = 0.1;
  a.pose.p = anchor + Vec2(0, 0.001) + rotate(0.1, m->body(1).com_ref - anchor);
  const JointCoords c = joint_coords(*m, m->joint_index("j1"), s);
  EXPECT_NEAR(c[Dof::shear], 0.0, 1e-15);
  EXPECT_NEAR(c[Dof::axial], 0.001, 1e-15);
  EXPECT_NEAR(c[Dof::theta], 0.1, 1e-15);
}

TEST_F(Kinematics, RatesMatchFiniteDifferenceOfCoordinates) {
  const auto q = random_q();
  SimState s = state_from(forward_kinematics(*m, {{0, 0}, 0.2}, q));
  for (int b = 1; b < m->body_count(); ++b) {
    s.bodies[b].v = {u(0.5), u(0.5)};
    s.bodies[b].omega = u(2.0);
  }
  const double e = 1e-6;
  auto moved = [&](double h) {
    SimState t = s;
    for (auto& b : t.bodies) {
      b.pose.p += h * b.v;
      b.pose.theta += h * b.omega;
    }
    return t;
  };
  const SimState sp = moved(e), sm = moved(-e);
  for (int j = 0; j < m->joint_count(); ++j) {
    const auto qd = joint_coords(*m, j, s).qd;
    for (int i = 0; i < 3; ++i) {
      const double fd = (joint_coords(*m, j, sp).q[i] - joint_coords(*m, j, sm).q[i]) / (2 * e);
      EXPECT_NEAR(qd[i], fd, 1e-7 * std::max(1.0, std::abs(fd))) << "joint " << j << " dof " << i;
    }
  }
}

TEST_F(Kinematics, JointWrenchPowerEqualsGeneralisedPower) {
  // Virtual work: sum over bodies of F·v + tau·omega must equal f·qd.
  const auto q = random_q();
  SimState s = state_from(forward_kinematics(*m, {{0.01, -0.02}, -0.3}, q));
  for (int b = 1; b < m->body_count(); ++b) {
    s.bodies[b].v = {u(0.5), u(0.5)};
    s.bodies[b].omega = u(2.0);
  }
  for (int j = 0; j < m->joint_count(); ++j) {
    const std::array<double, 3> f{u(100), u(100), u(5)};
    std::vector<Wrench> w(m->body_count());
    add_joint_wrenches(*m, j, s, f, w);
    double p_bodies = 0;
    for (int b = 0; b < m->body_count(); ++b)
      p_bodies += w[b].force.dot(s.bodies[b].v) + w[b].torque * s.bodies[b].omega;
    const auto qd = joint_coords(*m, j, s).qd;
    const double p_joint = f[0] * qd[0] + f[1] * qd[1] + f[2] * qd[2];
    EXPECT_NEAR(p_bodies, p_joint, 1e-10 * (1 + std::abs(p_joint)));
    // Internal: no net force, no net moment about the origin.
    Vec2 F{0, 0};
    double M = 0;
    for (int b = 0; b < m->body_count(); ++b) {
      F += w[b].force;
      M += w[b].torque + cross(s.bodies[b].pose.p, w[b].force);
    }
    EXPECT_NEAR(F.norm(), 0.0, 1e-10);
    EXPECT_NEAR(M, 0.0, 1e-10);
  }
}

}  // namespace
