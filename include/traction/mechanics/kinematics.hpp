// Engine-free kinematics: joint coordinates and points from body states, so
// every engine measures the same way.
#pragma once
#include <array>
#include <vector>

#include "traction/model/geometry.hpp"
#include "traction/model/model.hpp"

namespace traction {

/// State of all bodies, indexed as the model's bodies (the base included).
struct SimState {
  double t = 0.0;
  std::vector<BodyState> bodies;
};

/// Coordinates of one joint (docs/model-spec.md §1) and their rates.
struct JointCoords {
  std::array<double, 3> q{0, 0, 0};   ///< shear (m), axial (m), theta (rad)
  std::array<double, 3> qd{0, 0, 0};  ///< their rates
  double operator[](Dof d) const { return q[static_cast<int>(d)]; }
};

/// Coordinates of joint j from the states of its parent and child.
JointCoords joint_coords(const Model& m, int j, const BodyState& parent, const BodyState& child);
JointCoords joint_coords(const Model& m, int j, const SimState& s);

/// Body poses from joint coordinates (forward kinematics), starting from a
/// given base pose: the inverse of joint_coords for positions. `q[j]` per joint.
std::vector<Pose2> forward_kinematics(const Model& m, const Pose2& base,
                                      const std::vector<std::array<double, 3>>& q);

/// The state of joint j's child from its parent's state and the joint's
/// coordinates q and rates qd (shear, axial, theta): the inverse of
/// joint_coords for positions and velocities. The child's anchor is the
/// parent's material point a_P + (shear, axial), sliding along the parent's
/// axes at (shear rate, axial rate); the child turns by theta about it.
BodyState child_state(const Model& m, int j, const BodyState& parent, const std::array<double, 3>& q,
                      const std::array<double, 3>& qd);

/// A body wrench in world coordinates: force at the CoM and torque about +x.
struct Wrench {
  Vec2 force{0, 0};
  double torque = 0.0;
  Wrench& operator+=(const Wrench& o) {
    force += o.force;
    torque += o.torque;
    return *this;
  }
};

/// Adds to `w` the body wrenches that realise generalised forces `f`
/// (shear, axial, theta) on joint j: a force R(theta_parent) (f_shear, f_axial)
/// applied at the child's anchor on the child and opposite on the parent at the
/// same point, and a couple f_theta on the child, opposite on the parent.
/// Its virtual work equals f·dq exactly.
void add_joint_wrenches(const Model& m, int j, const SimState& s, const std::array<double, 3>& f,
                        std::vector<Wrench>& w);

/// Adds a force applied at world point p_W on body b (with the moment about its CoM).
void add_point_force(const SimState& s, int b, const Vec2& p_W, const Vec2& f_W, std::vector<Wrench>& w);

}  // namespace traction
