// Body states from the multibody.
#include "bullet_internal.hpp"

namespace traction::bullet {

StateReader::StateReader(const Model& m, const LinkMap& map, const Pose2& base_pose)
    : model_(m), map_(map), base_pose_(base_pose), omega_(map.links + 1), vel_(map.links + 1) {}

void StateReader::read(btMultiBody& mb, SimState& out) {
  const Model& m = model_;
  out.bodies.resize(m.body_count());
  // Index 0 of Bullet's arrays is the base, i + 1 is link i.
  mb.forwardKinematics(world_to_local_, local_origin_);
  mb.compTreeLinkVelocities(omega_.data(), vel_.data());

  BodyState& base = out.bodies[m.base_body()];
  base = BodyState{};
  base.pose = base_pose_;
  for (int j : m.joint_order()) {
    const int c = m.joint_child(j);
    const int k = map_.body_link[c] + 1;
    const btQuaternion local_to_world = world_to_local_[k].inverse();
    BodyState& B = out.bodies[c];
    B.pose.p = from_bt(local_origin_[k]);
    const int rev = map_.dof_link[j][static_cast<int>(Dof::theta)];
    B.pose.theta = out.bodies[m.joint_parent(j)].pose.theta + (rev >= 0 ? mb.getJointPos(rev) : 0.0);
    B.v = from_bt(quatRotate(local_to_world, vel_[k]));
    B.omega = quatRotate(local_to_world, omega_[k]).x();
  }
}

}  // namespace traction::bullet
