// The seated static equilibrium of a placed model, computed in the core
// (docs/theory.md "Start at rest"), so that a trial can start its engine at
// rest instead of settling from the reference pose.
//
// Unknowns: the model's generalised coordinates q, every joint DOF that is not
// locked (the locked ones keep their values in the start poses); poses from q
// by forward kinematics. Equations: the generalised forces of everything that
// acts at rest vanish,
//   Q_i(q) = sum_b  F_b · dp_b/dq_i + tau_b · dtheta_b/dq_i = 0,
// with (F_b, tau_b) the body wrenches of the ForceModel at zero velocity (joint
// laws, ligaments, contacts with their friction anchors, halter pre-tension,
// muscles, tone) plus m_b g at each CoM. A shear/axial DOF of joint j moves the
// child's subtree along R(theta_parent) e_i; a theta DOF turns it about the
// child's anchor, so Q_i is the subtree's force along that axis or its moment
// about the anchor.
//
// Method: pseudo-transient continuation (Kelley & Keyes 1998, SIAM J Numer
// Anal 35:508): implicit Euler steps of the overdamped flow D q' = Q(q),
//   (D / dtau + K) dq = Q,   K = -dQ/dq (central differences of Q),
// D = diag(|K_ii|), with dtau at least doubled after every accepted step and
// grown by the merit's ratio (switched evolution relaxation) until the steps
// are Newton steps (quadratic convergence at the end); each coordinate moves
// at most 1 cm or 0.1 rad per step. A step is taken when the forces do
// positive work along it (Simpson's rule: the potential falls, also over a
// hump where the residual rises), or, while that work is rounding (forces
// below the tolerance along it, the last Newton steps), when the merit |W Q|
// (W_i = 1/|K_ii| at the start: each force as the displacement that would
// balance it) is below the largest of the last 8; else it is retried with a
// 4x smaller dtau. Going downhill only, it ends at a stable rest (a minimum
// of the potential where there is one), not at a saddle or a hump's top that
// a plain Newton iteration could reach.
// Deterministic: the same arithmetic in the same order on every run.
//
// Friction: the ForceModel's law at zero velocity, with the anchors fixed at
// their values in `forces`: the tangential force is the anchor spring's,
// capped at mu N. A contact that ends at the cap is one the settle would have
// made slide; the anchors returned are those the ForceModel's commit() sets at
// the solution (at the cap, a = s + f_t / k), so an engine started there sees
// the same forces. With friction the rest pose of a settle depends on its path
// (an overshoot can leave a contact below the cap); this solve gives the
// quasi-static one. docs/performance.md measures the difference.
#pragma once
#include <string>
#include <vector>

#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/loads.hpp"

namespace traction {

struct EquilibriumOptions {
  int max_iterations = 200;
  /// Converged when every generalised force is below this (N; moments are
  /// divided by kMomentArm, 0.1 m, so that 1e-9 N·m/0.1 m counts as 1e-8 N)...
  double force_tolerance = 1e-9;
  /// ... or a Newton step (dtau at its cap) moved no coordinate more than this
  /// (m, rad) with every generalised force below floor_tolerance (N): the
  /// rounding floor of a sum of forces of hundreds of newtons.
  double step_tolerance = 1e-13;
  double floor_tolerance = 1e-6;
};

/// The result of solve_equilibrium.
struct Equilibrium {
  bool converged = false;
  int iterations = 0;
  int coordinates = 0;                 ///< generalised coordinates solved for
  double residual = 0.0;               ///< largest |Q_i| at the solution (moments / kMomentArm), N
  double last_step = 0.0;              ///< largest |dq_i| of the last step, m or rad
  std::vector<Pose2> poses;            ///< every body (the base included), world
  std::vector<double> anchors;         ///< friction anchor per contact (tangent coordinate, m)
  std::vector<ContactState> contacts;  ///< contact states at the solution
  std::string message;                 ///< why it stopped, for warnings
};

/// Length that turns a moment into a force in the residual norm, m.
inline constexpr double kMomentArm = 0.1;

/// Static equilibrium of forces' model in forces' scene with forces' current
/// traction force and friction anchors, starting from the poses of `start`
/// (velocities ignored). Does not change `forces`.
Equilibrium solve_equilibrium(const ForceModel& forces, const std::vector<Pose2>& start,
                              const EquilibriumOptions& opt = {});

/// The generalised forces Q(q) of solve_equilibrium at the poses `poses`
/// (velocities zero), in the order of its coordinates: per joint (the model's
/// order), per unlocked DOF (shear, axial, theta). N and N·m. For tests and
/// for checking a rest pose.
std::vector<double> generalised_forces(const ForceModel& forces, const std::vector<Pose2>& poses);

}  // namespace traction
