// Body states from the multibody's joint coordinates.
//
// The link layout (multibody_builder.cpp) makes Bullet's coordinates the
// core's joint coordinates (shear, axial, theta; a locked DOF is absent and
// stays at 0). So the body states follow by the planar forward kinematics of
// the core's JointSpec, from the base outwards: the child's anchor at
// a_P + R(theta_P) (q_shear, q_axial), its angle theta_P + q_theta, and the
// rates by differentiating those. This gives the same states as Bullet's own
// forwardKinematics + compTreeLinkVelocities (to round-off, checked by
// BulletStateReader.MatchesBulletsForwardKinematics) at about a quarter of the
// cost (callgrind, model 2: 118.6 -> 31.6 M instructions per inclined trial):
// no quaternions, one sine and cosine per body.
#include <cmath>

#include "bullet_internal.hpp"

namespace traction::bullet {

StateReader::StateReader(const Model& m, const LinkMap& map, const Pose2& base_pose)
    : model_(m), map_(map), base_pose_(base_pose) {}

namespace {

/// R(theta) v, with (cos theta, sin theta) given: the same expression as rotate().
Vec2 turn(const Vec2& cs, const Vec2& v) {
  return {cs[0] * v[0] - cs[1] * v[1], cs[1] * v[0] + cs[0] * v[1]};
}
Vec2 cos_sin(double theta) { return {std::cos(theta), std::sin(theta)}; }

}  // namespace

void StateReader::read(const btMultiBody& mb, SimState& out) {
  const Model& m = model_;
  out.bodies.resize(m.body_count());
  cs_.resize(m.body_count());
  BodyState& base = out.bodies[m.base_body()];
  base = BodyState{};
  base.pose = base_pose_;
  cs_[m.base_body()] = cos_sin(base_pose_.theta);
  // The rates of the links' DOFs follow the base's 6 (a fixed link has none).
  const btScalar* vel = mb.getVelocityVector() + 6;
  for (int j : m.joint_order()) {
    std::array<double, 3> q{0, 0, 0}, qd{0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      const int link = map_.dof_link[j][i];
      if (link < 0) continue;
      const btMultibodyLink& L = mb.getLink(link);
      q[i] = L.m_jointPos[0];
      qd[i] = vel[L.m_dofOffset];
    }
    const int p = m.joint_parent(j), c = m.joint_child(j);
    const BodyState& P = out.bodies[p];
    BodyState& C = out.bodies[c];
    const Vec2& RP = cs_[p];
    // The child's anchor: a point of the parent frame at a_P + (shear, axial),
    // sliding along the parent's axes at (shear rate, axial rate).
    const Vec2 r_pa = turn(RP, m.anchor_in_parent(j) + Vec2(q[0], q[1]));
    const Vec2 a = P.pose.p + r_pa;
    const Vec2 a_v = P.v + omega_cross(P.omega, r_pa) + turn(RP, Vec2(qd[0], qd[1]));
    C.pose.theta = P.pose.theta + q[2];
    C.omega = P.omega + qd[2];
    cs_[c] = cos_sin(C.pose.theta);
    const Vec2 r_ac = -turn(cs_[c], m.anchor_in_child(j));
    C.pose.p = a + r_ac;
    C.v = a_v + omega_cross(C.omega, r_ac);
  }
}

void read_with_bullets_kinematics(btMultiBody& mb, const Model& m, const LinkMap& map, const Pose2& base_pose,
                                  SimState& out) {
  out.bodies.resize(m.body_count());
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  std::vector<btVector3> omega(map.links + 1), vel(map.links + 1);
  // Index 0 of Bullet's arrays is the base, i + 1 is link i.
  mb.forwardKinematics(world_to_local, local_origin);
  mb.compTreeLinkVelocities(omega.data(), vel.data());
  BodyState& base = out.bodies[m.base_body()];
  base = BodyState{};
  base.pose = base_pose;
  for (int j : m.joint_order()) {
    const int c = m.joint_child(j);
    const int k = map.body_link[c] + 1;
    const btQuaternion local_to_world = world_to_local[k].inverse();
    BodyState& B = out.bodies[c];
    B.pose.p = from_bt(local_origin[k]);
    const int rev = map.dof_link[j][static_cast<int>(Dof::theta)];
    B.pose.theta = out.bodies[m.joint_parent(j)].pose.theta + (rev >= 0 ? mb.getJointPos(rev) : 0.0);
    B.v = from_bt(quatRotate(local_to_world, vel[k]));
    B.omega = quatRotate(local_to_world, omega[k]).x();
  }
}

}  // namespace traction::bullet
