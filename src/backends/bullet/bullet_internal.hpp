// Internals of the Bullet adapter, shared by its .cpp files (not installed).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <LinearMath/btAlignedObjectArray.h>

#include "traction/backend.hpp"

// The adapter is written for Bullet's double-precision build (bullet-float64).
// A single-precision btScalar here means the define and the libraries are
// mixed, which corrupts memory silently (bullet3 #2636).
static_assert(sizeof(btScalar) == 8, "traction's Bullet adapter needs BT_USE_DOUBLE_PRECISION (bullet-float64)");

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

/// Reads body states back from the multibody (scratch kept between calls).
class StateReader {
 public:
  StateReader(const Model& m, const LinkMap& map, const Pose2& base_pose);
  /// Fills out.bodies (out.t is left to the caller): CoM positions and
  /// velocities from Bullet's forward kinematics and tree velocities, angles
  /// as the base angle plus the revolute coordinates along the chain (so they
  /// never wrap), angular velocities from the tree velocities.
  void read(btMultiBody& mb, SimState& out);

 private:
  const Model& model_;
  const LinkMap& map_;
  Pose2 base_pose_;
  btAlignedObjectArray<btQuaternion> world_to_local_;
  btAlignedObjectArray<btVector3> local_origin_;
  std::vector<btVector3> omega_, vel_;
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
SubstepChoice choose_substeps(const ForceModel& forces, const SimState& s, const BackendOptions& opt);
/// Safety factor on the symplectic-Euler stability limit (see substep_rule.cpp).
constexpr double kSubstepSafety = 0.5;

/// btVector3 <-> planar (y, z); Bullet's x is the lateral axis.
inline btVector3 to_bt(const Vec2& v) { return btVector3(0.0, v.x(), v.y()); }
inline Vec2 from_bt(const btVector3& v) { return Vec2(v.y(), v.z()); }

}  // namespace traction::bullet
