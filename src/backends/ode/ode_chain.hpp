// The model's bodies and joints as an ODE world (see docs/engines.md, "ODE").
//
// Every joint is a chain
//     parent -slider(parent y)- I1 -PR(slide along parent z, turn about x at the anchor)- child
// with the locked DOFs skipped (all locked: a fixed joint). Where axial or theta
// is locked, or the PR's parent side would be the static environment, the pair
// is a slider(parent z) - I2 - hinge(x) instead. I1 and I2 are near-massless
// intermediate bodies (1e-6 kg, gravity off). ODE's PR joint fixes its
// prismatic axis in body1 and its rotoide anchor in body2, so a PR has body1 on
// the parent side, with both axes reversed (-z, -x) so that its position and
// angle increase with the core's axial and theta; sliders and hinges have body1
// on the child side. The chain is built with every joint coordinate at zero, so
// ODE's measures are the core's (shear, axial, theta) of JointSpec; the bodies
// are then moved to the scene's initial poses, and the constructor checks that
// every ODE measure equals the core's coordinate there.
//
// The PR joint has 4 constraint rows where slider + hinge have 10 and an
// intermediate body less: dWorldStep's factorisation is O(rows³)
// (docs/performance.md). ODE applies the force of a PR's prismatic limit (the
// implicit axial spring) at the midpoint of the two bodies' centres, not at the
// anchor where the core's law acts; OdeSimulation adds the couple that moves
// it there (pr_limit_couple()).
// The base is ODE's static environment (body 0), so the tree of y/z sliders and
// x hinges from it keeps every body in the sagittal plane.
#pragma once
#include <ode/ode.h>

#include <array>
#include <memory>
#include <vector>

#include "traction/mechanics/kinematics.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"

namespace traction::ode_detail {

inline constexpr double kIntermediateMass = 1e-6;      ///< kg (docs/engines.md: 1e-3 kg changes the dynamics)
inline constexpr double kIntermediateInertia = 1e-10;  ///< kg·m², 1e-6 kg at 1 cm

/// One free DOF of a joint and the ODE joint that carries it.
struct DofLink {
  enum class Kind { slider, hinge, pr_slide, pr_turn };
  Dof dof = Dof::theta;
  Kind kind = Kind::hinge;
  dJointID joint = nullptr;  ///< slider, hinge, or the PR joint carrying axial and theta
  /// ODE's measure of the coordinate (slider position, hinge angle, PR position or angle).
  double position() const;
  /// Sets the joint's stops and their ERP/CFM.
  void set_stops(double lo, double hi, double erp, double cfm) const;
  /// Removes the stops (a free DOF).
  void clear_stops() const;
};

/// The ODE realisation of one model joint.
struct JointChain {
  int joint = -1;
  std::vector<dBodyID> intermediates;
  std::vector<DofLink> links;  ///< the free DOFs, in the order shear, axial, theta
  dJointID fixed = nullptr;    ///< set when every DOF is locked
  /// The PR joint carrying axial and theta, if any, and ODE's feedback of the
  /// forces it applied in the last step (for the limit-force couple).
  dJointID pr = nullptr;
  std::unique_ptr<dJointFeedback> pr_feedback;
  std::array<int, 3> link_index{-1, -1, -1};  ///< per Dof, index into links or -1
  const DofLink* link(Dof d) const {
    const int i = link_index[static_cast<int>(d)];
    return i < 0 ? nullptr : &links[i];
  }
};

/// Owns one dWorld with the model's bodies and joints.
class OdeMultibody {
 public:
  OdeMultibody(const Model& m, const Scene& scene);
  ~OdeMultibody();
  OdeMultibody(const OdeMultibody&) = delete;
  OdeMultibody& operator=(const OdeMultibody&) = delete;

  dWorldID world() const { return world_; }
  /// The ODE body of model body b; nullptr (the static environment) for the base.
  dBodyID body(int b) const { return bodies_[b]; }
  const std::vector<JointChain>& chains() const { return chains_; }
  int intermediate_count() const;

  /// Reads every moving body's pose and velocity into s (the base is left as is).
  /// Angles are unwrapped against the values already in s.
  void read_state(SimState& s) const;

  /// Projects s (read from ODE's bodies) onto the joints' constraints: the
  /// free coordinates and rates are the core's joint_coords of s, the locked
  /// ones are held at their initial values, and every body is placed by
  /// forward kinematics from the base. Only s changes: ODE's bodies keep the
  /// small joint error its velocity-level constraints leave (O(h^2 omega^2 r)
  /// per step, a few nm; docs/engines.md), because that error is what ODE's ERP
  /// turns into the centripetal part of the constraint forces. Writing the
  /// projection back into ODE removed it: a double pendulum then left its
  /// equations of motion by 0.6 rad in 0.4 s, whatever the step
  /// (test_closed_form.cpp). The base's state in s must be its fixed pose.
  void project(SimState& s) const;

 private:
  const Model& model_;
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  std::vector<dBodyID> bodies_;
  std::vector<JointChain> chains_;
  std::vector<std::array<double, 3>> held_q_;  ///< per joint: coordinates at the initial poses

  void create_bodies(const std::vector<Pose2>& poses);
  void create_chain(int j, const std::vector<Pose2>& zero_poses);
  void move_to(const Scene& scene);
};

/// The couple (N·m about x) that moves the force of `chain`'s PR limit in
/// ODE's last step from the midpoint of the PR's two bodies to its anchor:
/// (anchor − midpoint) × F, F the limit force on body1 (ODE's feedback along
/// the prismatic axis; no other PR row has a component along it). Add it to
/// the parent side and subtract it from the child. 0 without a PR.
double pr_limit_couple(const JointChain& chain);

/// Sets an ODE body's pose (x = 0) and zero velocity.
void set_body_pose(dBodyID b, const Pose2& pose);

}  // namespace traction::ode_detail
