// The model's bodies and joints as an ODE world (see docs/engines.md, "ODE").
//
// The model is planar and ODE is not, so ODE needs rows for the three
// out-of-plane directions of every body (x, and rotations about y and z) only
// where nothing else keeps them at zero. Nothing moves them: every body starts
// at x = 0 with its rotation about x, every load, axis and anchor lies in the
// plane, and the inertias are diagonal, so every out-of-plane term ODE computes
// (Jacobian couplings, right-hand sides, gyroscopic torques, quaternion
// updates) is an exact zero of IEEE arithmetic, and the out-of-plane motion
// stays exactly zero without a row for it. The chains use that symmetry
// wherever ODE has a joint that leaves out-of-plane directions free:
//   theta only:            ball (3 rows) + user-mode angular motor about x
//                          (a row only while its stops are on)
//   axial + theta,
//   shear + theta:         PU (3 rows: slide along the parent's axis, turn
//                          about x at the anchor; the universal's second axis
//                          lies in the plane and never turns)
//   shear + axial + theta: parent -PU(slide along shear, axes y and z: the
//                          turn about x locked)- I1 -PU(axial, theta)- child
// (a hinge has 5 rows, a slider 5, a PR 4; dWorldStep's factorisation is
// O(rows³), docs/performance.md). Every other joint (a parent that is the
// static environment with more than theta free, one translation only, or
// none) keeps the chain that constrains the plane itself:
//     parent -slider(parent y)- I1 -PR(slide along parent z, turn about x at the anchor)- child
// with the locked DOFs skipped (all locked: a fixed joint), and slider(parent
// z) - I2 - hinge(x) where axial or theta is locked or the PR's parent side
// would be the static environment. I1 and I2 are near-massless intermediate
// bodies (1e-6 kg, gravity off). ODE's PR and PU joints fix their prismatic
// axis in body1 and their turning anchor in body2, so they have body1 on the
// parent side, with the prismatic axis and the turning axis reversed so that
// position and angle increase with the core's coordinate; sliders, hinges,
// balls and motors have body1 on the child side. The chain is built with
// every joint coordinate at zero, so ODE's measures are the core's (shear,
// axial, theta) of JointSpec; the bodies are then moved to the scene's initial
// poses, and the constructor checks that every ODE measure equals the core's
// coordinate there.
//
// Two of ODE's joints do not apply their forces where the joint acts, and
// OdeSimulation adds the couple that moves them there, from the force of the
// step before (exact at rest; seeded before the first step with the force at
// rest): a PR applies its prismatic limit's force (the implicit axial spring)
// at the midpoint of its two bodies' centres (pr_limit_couple()); a PU
// applies its perpendicular rows at each body's own anchor, which the slide
// separates (pu_lever_couple()). A PU's prismatic limit ODE applies at the two
// anchors, exactly.
#pragma once
#include <ode/ode.h>

#include <array>
#include <functional>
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
  enum class Kind { slider, hinge, pr_slide, pr_turn, pu_slide, pu_turn, amotor_turn };
  Dof dof = Dof::theta;
  Kind kind = Kind::hinge;
  dJointID joint = nullptr;  ///< slider, hinge, PR or PU joint, or the angular motor
  /// The angular motor's bodies (child, parent; nullptr: the static environment).
  dBodyID body1 = nullptr, body2 = nullptr;
  double base_angle = 0.0;  ///< rad: the base's fixed rotation, where body2 is the static environment
  /// ODE's measure of the coordinate (slider position, hinge angle, PR or PU
  /// position or angle; for the user-mode angular motor, the bodies' relative
  /// rotation about x, which set_stops() hands to the motor).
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
  /// The PU joints (ode_chain.hpp: their lever correction) and ODE's feedback
  /// of the forces each applied in the last step.
  std::vector<dJointID> pus;
  std::vector<std::unique_ptr<dJointFeedback>> pu_feedback;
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
  /// The chains that leave the out-of-plane directions to the plane's exact
  /// symmetry (ode_chain.hpp); false where it has none for `free`.
  bool create_planar_chain(JointChain& chain, const std::vector<Dof>& free, dBodyID parent_body,
                           dBodyID child_body, double theta_parent, const Vec2& anchor_W,
                           const std::function<void(Dof, DofLink::Kind, dJointID)>& add_link);
  void move_to(const Scene& scene);
};

/// The couple (N·m about x) that moves the force of `chain`'s PR limit in
/// ODE's last step from the midpoint of the PR's two bodies to its anchor:
/// (anchor − midpoint) × F, F the limit force on body1 (ODE's feedback along
/// the prismatic axis; no other PR row has a component along it). Add it to
/// the parent side and subtract it from the child. 0 without a PR.
double pr_limit_couple(const JointChain& chain);

/// The couple (N·m about x) that moves the force of a PU joint's constraint
/// rows on its body1 in ODE's last step from body1's anchor point to body2's:
/// ODE's PU applies the rows perpendicular to its prismatic axis at each
/// body's own anchor, which the slide s separates, so the pair is not
/// collinear and the two bodies together receive a couple s × F that a real
/// joint does not transmit. Returns (A2 − A1) × F with F = `fb`.f1 (the slide
/// is along the prismatic axis, so the prismatic limit's force, which ODE
/// applies at the two anchors exactly, drops out). Add it to body1.
double pu_lever_couple(dJointID pu, const dJointFeedback& fb);

/// Sets an ODE body's pose (x = 0) and zero velocity.
void set_body_pose(dBodyID b, const Pose2& pose);

}  // namespace traction::ode_detail
