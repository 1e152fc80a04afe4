// The model's bodies and joints as a Simbody matter subsystem: each joint's
// free DOFs as mobilisers whose coordinates are exactly the core's (shear,
// axial, theta) of JointSpec (docs/engines.md, "Simbody").
//
// Simbody's frames: the world's sagittal plane (y anterior, z up) is
// Simbody's X-Y plane and the world's x (the rotation axis) is Simbody's Z:
// (X, Y, Z) = (y, z, x), a right-handed cyclic relabelling, so a rotation by
// theta about +x is Simbody's rotation by theta about +Z.
#pragma once
#include <Simbody.h>

#include <array>
#include <memory>
#include <vector>

#include "traction/mechanics/kinematics.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"

namespace traction::simbody_detail {

/// Where one joint DOF lives: a mobiliser and which of its coordinates.
struct DofSlot {
  SimTK::MobilizedBodyIndex mobod;
  int which = -1;  ///< -1: the DOF is locked (no coordinate)
  bool free() const { return which >= 0; }
};

/// The Simbody system of one placed model. Not copyable (the subsystems refer
/// to the system); build with make_chain().
struct SimbodyChain {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBodyIndex> body_mobod;  ///< per model body (the base: welded to ground)
  std::vector<std::array<DofSlot, 3>> dof_slot;       ///< per joint, indexed by Dof
  int planar = 0, chains = 0, welds = 0, intermediates = 0;
};

/// Builds the mobilisers of `m` placed by `scene` (gravity included, no other
/// force). A joint with all three DOFs free is one MobilizedBody::Planar
/// (q = theta, shear, axial); fewer free DOFs are a chain of one-DOF mobilisers
/// (Slider along the parent's y, Slider along its z, Pin about x, in that
/// order) through massless bodies; none free, a Weld.
std::unique_ptr<SimbodyChain> make_chain(const Model& m, const Scene& scene);

/// Sets `s`'s coordinates to the joint coordinates of scene.initial_poses (at
/// rest) and checks that the mobilisers reproduce every initial pose to 1e-9;
/// throws std::invalid_argument naming the joint if a locked DOF is displaced
/// or a pose is not reproduced.
void set_initial_state(const Model& m, const Scene& scene, const SimbodyChain& c, SimTK::State& s);

/// The bodies' states (realised to Velocity at least). Angles are the base
/// angle plus the theta coordinates down the chain (they never wrap).
void read_state(const Model& m, const Scene& scene, const SimbodyChain& c, const SimTK::State& s,
                SimState& out);

}  // namespace traction::simbody_detail
