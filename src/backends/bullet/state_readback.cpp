// Body states from the multibody's joint coordinates.
//
// The link layout (multibody_builder.cpp) makes Bullet's coordinates the
// core's joint coordinates (shear, axial, theta; a locked DOF is absent and
// stays at 0). So the body states follow by the planar forward kinematics of
// the core's JointSpec, from the base outwards: the child's anchor at
// a_P + R(theta_P) (q_shear, q_axial), its angle theta_P + q_theta, and the
// rates by differentiating those. This gives the same states as Bullet's own
// forwardKinematics + compTreeLinkVelocities (to round-off, checked by
// BulletStateReader.MatchesBulletsForwardKinematics) at about a third of the
// cost: no quaternions, no spatial transforms. The step per joint is the
// core's child_state (traction/mechanics/kinematics.hpp), which the ODE
// adapter's projection uses too.
#include "bullet_internal.hpp"
#include "traction/mechanics/kinematics.hpp"

namespace traction::bullet {

StateReader::StateReader(const Model& m, const LinkMap& map, const Pose2& base_pose)
    : model_(m), map_(map), base_pose_(base_pose) {}

void StateReader::read(const btMultiBody& mb, SimState& out) const {
  const Model& m = model_;
  out.bodies.resize(m.body_count());
  BodyState& base = out.bodies[m.base_body()];
  base = BodyState{};
  base.pose = base_pose_;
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
    out.bodies[m.joint_child(j)] = child_state(m, j, out.bodies[m.joint_parent(j)], q, qd);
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
