// The Bullet adapter's state reader: body states by the core's planar forward
// kinematics from Bullet's joint coordinates, against Bullet's own
// forwardKinematics + compTreeLinkVelocities, on model 2 (a 22-DOF chain with
// 3-DOF discs, a fixed C7-T1 link and 1-DOF arms) moved to an arbitrary
// configuration with arbitrary rates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../../src/backends/bullet/bullet_internal.hpp"  // the adapter's internals (not installed)
#include "traction/model/device.hpp"
#include "traction/parse/model_io.hpp"

namespace traction::bullet {
namespace {

TEST(BulletStateReader, MatchesBulletsForwardKinematics) {
  const ModelPtr model = load_model("model2");
  const Scene scene = place(*model, load_device("inclined"), 30.0 * kPi / 180.0);
  const LinkMap map = map_links(*model);
  auto mb = build_multibody(*model, scene, map);
  // Every free coordinate away from zero, every rate nonzero: shears and
  // axials of a few mm, angles of a few degrees, rates of 0.1 m/s and 2 rad/s.
  for (int j = 0; j < model->joint_count(); ++j)
    for (int i = 0; i < 3; ++i) {
      const int link = map.dof_link[j][i];
      if (link < 0) continue;
      const double s = std::sin(1.7 * link + 0.3 * i + 0.5);
      mb->setJointPos(link, i == 2 ? 0.06 * s : 0.004 * s);
      mb->setJointVel(link, i == 2 ? 2.0 * std::cos(link + 0.1) : 0.1 * std::cos(2.3 * link));
    }
  const Pose2& base_pose = scene.initial_poses.at(model->base_body());
  SimState mine, bullets;
  StateReader(*model, map, base_pose).read(*mb, mine);
  read_with_bullets_kinematics(*mb, *model, map, base_pose, bullets);
  ASSERT_EQ(mine.bodies.size(), bullets.bodies.size());
  double dp = 0, dth = 0, dv = 0, dw = 0, moved = 0;
  for (std::size_t b = 0; b < mine.bodies.size(); ++b) {
    const BodyState &x = mine.bodies[b], &y = bullets.bodies[b];
    dp = std::max(dp, (x.pose.p - y.pose.p).norm());
    dth = std::max(dth, std::abs(x.pose.theta - y.pose.theta));
    dv = std::max(dv, (x.v - y.v).norm());
    dw = std::max(dw, std::abs(x.omega - y.omega));
    moved = std::max(moved, x.v.norm());
  }
  std::printf("largest difference: position %.3g m, angle %.3g rad, velocity %.3g m/s, rate %.3g rad/s\n", dp,
              dth, dv, dw);
  EXPECT_GT(moved, 0.5);  // the rates add up down the chain: the test moves the bodies
  EXPECT_LT(dp, 1e-14);
  EXPECT_LT(dth, 1e-14);
  EXPECT_LT(dv, 1e-13);
  EXPECT_LT(dw, 1e-13);
}

}  // namespace
}  // namespace traction::bullet
