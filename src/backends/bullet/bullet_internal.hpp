// Internals of the Bullet adapter, shared by its .cpp files (not installed).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <LinearMath/btAlignedObjectArray.h>
#include <Eigen/Dense>

#include "traction/sim/backend.hpp"

// The adapter is written for Bullet's double-precision build (bullet-float64).
// A single-precision btScalar here means the define and the libraries are
// mixed, which corrupts memory silently (bullet3 #2636).
static_assert(sizeof(btScalar) == 8,
              "traction's Bullet adapter needs BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace traction::bullet {

/// Where each model element lives in the btMultiBody. Each joint (in the
/// model's joint order) becomes a chain of links from its parent body to its
/// child body: one link per DOF that is not locked, in the order shear
/// (prismatic along the parent's y), axial (prismatic along z), theta
/// (revolute about x through the anchor); the last link is the child body. A
/// joint with every DOF locked becomes one fixed link.
struct LinkMap {
  std::vector<int> body_link;                ///< per body: its Bullet link, -1 for the base
  std::vector<std::array<int, 3>> dof_link;  ///< per joint, per Dof: the link realising it, -1 if locked
  int links = 0, prismatic = 0, revolute = 0, fixed = 0;
};

/// The link layout of model m (no Bullet objects yet).
LinkMap map_links(const Model& m);

/// Builds the multibody: base fixed at the scene's initial base pose, links
/// as `map`, zero-mass intermediate links, the child's mass and Ixx/Iyy/Izz
/// on each joint's last link; no damping, no sleeping, no velocity cap.
std::unique_ptr<btMultiBody> build_multibody(const Model& m, const Scene& scene, const LinkMap& map);

/// Sets the joint coordinates (and rates) so that the multibody is in state s
/// (the core's joint_coords). Throws std::invalid_argument if s moves a
/// locked DOF, which the multibody cannot represent.
void set_configuration(btMultiBody& mb, const Model& m, const LinkMap& map, const SimState& s);

/// Applies loads computed by the core at state s for the next internal step:
/// each DofLoad as a generalised force on its DOF's link (addJointTorque),
/// everything else (ligaments, contacts, halter) as the core's body wrenches
/// at the centres of mass, in world (addLinkForce / addLinkTorque).
void apply_loads(btMultiBody& mb, const Model& m, const LinkMap& map, const SimState& s, LoadSet loads);

/// Reads body states back from the multibody.
class StateReader {
 public:
  StateReader(const Model& m, const LinkMap& map, const Pose2& base_pose);
  /// Fills out.bodies (out.t is left to the caller) from the joint
  /// coordinates and rates alone, by the core's planar forward kinematics
  /// (state_readback.cpp): Bullet's coordinates are the core's, so no
  /// quaternion or spatial transform is needed. Angles are the base angle
  /// plus the revolute coordinates along the chain, so they never wrap.
  void read(const btMultiBody& mb, SimState& out) const;

 private:
  const Model& model_;
  const LinkMap& map_;
  Pose2 base_pose_;
};

/// The same states from Bullet's own forwardKinematics and
/// compTreeLinkVelocities (the reader before 2026-12-21): kept for the test
/// that the two agree, and as the reference if the link layout changes.
void read_with_bullets_kinematics(btMultiBody& mb, const Model& m, const LinkMap& map, const Pose2& base_pose,
                                  SimState& out);

/// How the adapter integrates (BackendOptions::integrator, else the
/// environment variable TRACTION_BULLET_INTEGRATOR, else implicit).
enum class Integrator {
  implicit,  ///< linearly implicit (backward) Euler in joint space, one step per dt by default
  explicit_  ///< symplectic Euler, every law explicit, substeps from estimate_stiffness
};
/// "implicit" | "explicit" from the options or the environment; throws
/// std::invalid_argument on anything else.
Integrator choose_integrator(const BackendOptions& opt);
const char* integrator_name(Integrator i);

/// The linearly implicit step (implicit_step.cpp, docs/engines.md "Bullet").
/// Per internal step of length h, with the core's loads f already applied to
/// the multibody (addJointTorque / link wrenches, gravity):
///   1. Bullet's articulated-body pass at (q, v): v_e = v + h M^-1 (f + bias);
///   2. the joint-space M at q from the core's kinematics (the subtrees'
///      composite mass, moments and inertia);
///   3. joint-space K and C of the implicit elements (the core's tangent
///      stiffness and damping, through J = dcoordinate/dq of the core's
///      kinematics), added into A = M + h C + h^2 K;
///   4. A dv = M (v_e - v) - h^2 K v (Cholesky), v' = v + dv;
/// the caller then steps the positions with v' (stepPositionsMultiDof). This is
/// backward Euler on the linearisation of every implicit element's law at the
/// start of the step: f(q + h v', v') ~ f - K h v' - C (v' - v).
class ImplicitStep {
 public:
  /// Classifies every element at step h from the multibody in its current
  /// configuration (it runs one articulated-body pass with dt = 0, which
  /// changes nothing but Bullet's caches). An element is explicit when
  /// symplectic Euler is stable for it alone with margin 8 (as ODE decides;
  /// contacts with margin 2, as ODE's substep rule for them):
  /// 8 h c w < 2 and 8 (h^2 k w + 2 h c w) < 4, with k, c its stiffest values
  /// over the span a trial can reach and w = J M^-1 J^T its inverse effective
  /// mass in joint space; otherwise it is implicit.
  ImplicitStep(const Model& m, const Scene& sc, const LinkMap& map, btMultiBody& mb, const SimState& s,
               double h);
  /// Steps 1-4 above at state s (= the multibody's state) with `loads` (the
  /// core's LoadSet at s, the same that was applied).
  void advance_velocities(btMultiBody& mb, const SimState& s, const LoadSet& loads, double h);
  /// One line for describe().
  std::string summary() const;
  bool any_implicit() const { return any_implicit_; }

 private:
  const Model& model_;
  const LinkMap& map_;
  int n_ = 0;                                  ///< Bullet DOFs (= free joint DOFs)
  std::vector<std::array<int, 3>> dof_index_;  ///< per joint, per Dof: Bullet DOF index, -1 if locked
  std::vector<int> parent_joint_;              ///< per body
  std::vector<Scene::Plane> contact_plane_;    ///< per contact, the plane it touches
  std::vector<std::array<bool, 3>> dof_implicit_;
  std::vector<bool> line_implicit_;
  std::vector<std::array<bool, 2>> contact_implicit_;  ///< normal, tangent
  bool any_implicit_ = false;
  int count_dofs_ = 0, count_dofs_implicit_ = 0, count_lines_implicit_ = 0, count_contacts_implicit_ = 0;
  // Scratch, sized once.
  Eigen::MatrixXd minv_, M_, A_;               ///< A = M + h C + h^2 K (lower triangle)
  Eigen::VectorXd v0_, dve_, rhs_, row_, kv_;  ///< kv_ = K v0
  std::vector<btScalar> unit_, out_, delta_;
  std::vector<Vec2> pivot_W_;                      ///< per joint, the child's anchor, world
  std::vector<Vec2> shear_axis_W_, axial_axis_W_;  ///< per joint, the parent's y and z, world
  btAlignedObjectArray<btScalar> scratch_r_;
  btAlignedObjectArray<btVector3> scratch_v_;
  btAlignedObjectArray<btMatrix3x3> scratch_m_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;  ///< only if A is not positive definite
  Eigen::VectorXd dv_;

  /// M^-1 at the configuration of the last articulated-body pass (Bullet's,
  /// one column per DOF: used once, to classify the elements).
  void inverse_mass(btMultiBody& mb);
  /// M_ = sum over bodies of m Jv^T Jv + Ixx Jw^T Jw at s, from the core's
  /// kinematics in the multibody's coordinates (needs prepare_pivots(s)),
  /// on its lower triangle (as A_ each step): by the subtrees'
  /// composite mass, moments and inertia (implicit_step.cpp).
  void mass_matrix(const SimState& s);
  /// A joint's subtree (its child and everything below): mass, first and
  /// second moments of mass about the joint's pivot (world), inertia about x.
  struct Composite {
    double m = 0, s2 = 0, inertia = 0;
    Vec2 s1 = Vec2::Zero();
  };
  std::vector<Composite> composite_;            ///< per joint, at the last mass_matrix
  std::vector<std::vector<int>> child_joints_;  ///< per body, the joints whose parent it is
  /// The world axis a joint's shear or axial DOF moves its subtree along.
  const Vec2& slider_axis(int j, Dof d) const {
    return d == Dof::shear ? shear_axis_W_[j] : axial_axis_W_[j];
  }
  /// row_ += d(u . p)/dq for world point p on body b (sign +1) or its negative,
  /// at the state of the last prepare_pivots.
  void add_point_row(const SimState& s, int b, const Vec2& p_W, const Vec2& u, double sign);
  void prepare_pivots(const SimState& s);
  /// A_ += (h c + h^2 k) row_ row_^T, kv_ += k row_ (row_ . v0_).
  void add_rank_one(double k, double c, double h);
  /// The DOFs row_ is nonzero on (a Jacobian row touches only the DOFs on a
  /// body's path to the base): row_at marks them, clear_row zeroes them.
  double& row_at(int q) {
    if (!row_mark_[q]) {
      row_mark_[q] = 1;
      row_nz_.push_back(q);
    }
    return row_(q);
  }
  void clear_row();
  /// A += w row_ row_^T (on the marked DOFs; sorts them).
  void add_outer(Eigen::MatrixXd& A, double w);
  std::vector<char> row_mark_;
  std::vector<int> row_nz_;
};

/// The substep count and the reasons, for describe().
struct SubstepChoice {
  int n = 1;
  bool from_caller = false;
  StiffnessEstimate estimate;  ///< filled when derived
  double max_step = 0.0;       ///< s, the estimate's stable step with its safety
  std::string why;             ///< one line
};

/// The rule (docs/engines.md, "Bullet"): the caller's count if given, else
/// n = ceil(dt / max_step), max_step = estimate_stiffness(forces, s).max_step(kSafety).
SubstepChoice choose_substeps(const ForceModel& forces, const SimState& s, const BackendOptions& opt,
                              Integrator integrator);
/// Safety factor on the symplectic-Euler stability limit (see substep_rule.cpp).
constexpr double kSubstepSafety = 0.5;

/// btVector3 <-> planar (y, z); Bullet's x is the lateral axis.
inline btVector3 to_bt(const Vec2& v) { return btVector3(0.0, v.x(), v.y()); }
inline Vec2 from_bt(const btVector3& v) { return Vec2(v.y(), v.z()); }

}  // namespace traction::bullet
