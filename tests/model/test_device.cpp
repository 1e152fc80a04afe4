// Device placement (docs/model-spec.md §6): the inclined device rotates the reference
// geometry by the angle about the vertex; the pull is at the angle to the body.
#include <gtest/gtest.h>

#include "fixtures/chain_fixture.hpp"
#include "traction/model/device.hpp"

using namespace traction;

TEST(Device, SittingKeepsTheReferenceGeometryAndTiltsThePull) {
  const ModelPtr m = Model::compile(test::chain_spec());
  const double a = deg2rad(25);
  const Scene s = place(*m, test::chain_device(false), a);
  EXPECT_DOUBLE_EQ(s.recline, 0.0);
  for (int b = 0; b < m->body_count(); ++b) {
    EXPECT_NEAR((s.initial_poses[b].p - m->body(b).com_ref).norm(), 0.0, 1e-15);
    EXPECT_DOUBLE_EQ(s.initial_poses[b].theta, 0.0);
  }
  EXPECT_NEAR(s.pull_dir_W[0], std::sin(a), 1e-15);  // forward (+y)
  EXPECT_NEAR(s.pull_dir_W[1], std::cos(a), 1e-15);
}

TEST(Device, InclinedRotatesAboutTheVertexByTheAngle) {
  const ModelPtr m = Model::compile(test::chain_spec());
  const DeviceSpec d = test::chain_device(true);
  for (double deg : {10.0, 20.0, 30.0, 40.0}) {
    const double a = deg2rad(deg);
    const Scene s = place(*m, d, a);
    EXPECT_DOUBLE_EQ(s.recline, a);
    for (int b = 0; b < m->body_count(); ++b) {
      const Vec2 r0 = m->body(b).com_ref - d.vertex_ref;
      const Vec2 r1 = s.initial_poses[b].p - d.vertex_ref;
      EXPECT_NEAR(r1.norm(), r0.norm(), 1e-14);  // distance to the vertex kept
      EXPECT_NEAR(r1[0], std::cos(a) * r0[0] - std::sin(a) * r0[1], 1e-14);
      EXPECT_NEAR(r1[1], std::sin(a) * r0[0] + std::cos(a) * r0[1], 1e-14);
      EXPECT_DOUBLE_EQ(s.initial_poses[b].theta, a);
    }
    // A point above the vertex moves backward (-y): reclining is +x rotation.
    EXPECT_LT(s.chair_to_world(d.vertex_ref + Vec2(0, 1))[0], d.vertex_ref[0]);
    // Pull vertical in the world, hence at the angle forward of the chair's axis.
    EXPECT_NEAR(s.pull_dir_W[0], 0.0, 1e-15);
    EXPECT_NEAR(s.pull_dir_W[1], 1.0, 1e-15);
    const Vec2 chair_up = rotate(s.recline, Vec2(0, 1));
    EXPECT_NEAR(std::acos(chair_up.dot(s.pull_dir_W)), a, 1e-12);
    // The plane turned with the chair.
    EXPECT_NEAR(s.planes[0].normal_W.dot(rotate(a, Vec2(1, 0))), 1.0, 1e-15);
    EXPECT_NEAR((s.world_to_chair(s.chair_to_world({0.3, -0.2})) - Vec2(0.3, -0.2)).norm(), 0, 1e-15);
  }
}

TEST(Device, ContactOnAMissingPlaneIsAnError) {
  const ModelPtr m = Model::compile(test::chain_spec());
  DeviceSpec d = test::chain_device(false);
  d.planes.clear();
  try {
    place(*m, d, 0.3);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("contact 'back'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("backrest"), std::string::npos) << e.what();
  }
}
