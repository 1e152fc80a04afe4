// Joint coordinates from body states, and loads as body wrenches.
#include "traction/mechanics/kinematics.hpp"

namespace traction {

JointCoords joint_coords(const Model& m, int j, const BodyState& parent, const BodyState& child) {
  const Vec2 ap_local = m.anchor_in_parent(j), ac_local = m.anchor_in_child(j);
  const Vec2 a_p = parent.pose.to_world(ap_local);
  const Vec2 a_c = child.pose.to_world(ac_local);
  const Vec2 d = rotate(-parent.pose.theta, a_c - a_p);
  // Rate of R^T r: R^T (v_child(a_c) - v_parent(a_c)), the velocity of the
  // child's anchor relative to the parent's material point at the same place.
  const Vec2 v_c = child.v + omega_cross(child.omega, a_c - child.pose.p);
  const Vec2 v_p = parent.v + omega_cross(parent.omega, a_c - parent.pose.p);
  const Vec2 dd = rotate(-parent.pose.theta, v_c - v_p);
  JointCoords c;
  c.q = {d.x(), d.y(), child.pose.theta - parent.pose.theta};
  c.qd = {dd.x(), dd.y(), child.omega - parent.omega};
  return c;
}

JointCoords joint_coords(const Model& m, int j, const SimState& s) {
  return joint_coords(m, j, s.bodies[m.joint_parent(j)], s.bodies[m.joint_child(j)]);
}

std::vector<Pose2> forward_kinematics(const Model& m, const Pose2& base,
                                      const std::vector<std::array<double, 3>>& q) {
  std::vector<Pose2> poses(m.body_count());
  poses[m.base_body()] = base;
  for (int j : m.joint_order()) {
    const Pose2& P = poses[m.joint_parent(j)];
    const Vec2 a_p = P.to_world(m.anchor_in_parent(j));
    const Vec2 a_c = a_p + rotate(P.theta, Vec2(q[j][0], q[j][1]));
    Pose2 C;
    C.theta = P.theta + q[j][2];
    C.p = a_c - rotate(C.theta, m.anchor_in_child(j));
    poses[m.joint_child(j)] = C;
  }
  return poses;
}

BodyState child_state(const Model& m, int j, const BodyState& parent, const std::array<double, 3>& q,
                      const std::array<double, 3>& qd) {
  const Pose2& P = parent.pose;
  const Vec2 a = P.to_world(m.anchor_in_parent(j) + Vec2(q[0], q[1]));
  const Vec2 a_v = parent.v + omega_cross(parent.omega, a - P.p) + rotate(P.theta, Vec2(qd[0], qd[1]));
  BodyState c;
  c.pose.theta = P.theta + q[2];
  c.omega = parent.omega + qd[2];
  c.pose.p = a - rotate(c.pose.theta, m.anchor_in_child(j));
  c.v = a_v + omega_cross(c.omega, c.pose.p - a);
  return c;
}

void add_point_force(const SimState& s, int b, const Vec2& p_W, const Vec2& f_W, std::vector<Wrench>& w) {
  w[b].force += f_W;
  w[b].torque += cross(p_W - s.bodies[b].pose.p, f_W);
}

void add_joint_wrenches(const Model& m, int j, const SimState& s, const std::array<double, 3>& f,
                        std::vector<Wrench>& w) {
  const int p = m.joint_parent(j), c = m.joint_child(j);
  const Vec2 a_c = s.bodies[c].pose.to_world(m.anchor_in_child(j));
  const Vec2 F = rotate(s.bodies[p].pose.theta, Vec2(f[0], f[1]));
  add_point_force(s, c, a_c, F, w);
  add_point_force(s, p, a_c, -F, w);
  w[c].torque += f[2];
  w[p].torque -= f[2];
}

}  // namespace traction
