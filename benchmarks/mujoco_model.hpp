// A MuJoCo model of the same size as a traction model (docs/performance.md,
// "Against MuJoCo"): the same bodies (masses, inertias, reference positions),
// the same joints (one MuJoCo joint per free or spring DOF: slide y, slide z,
// hinge x at the anchor), the DOFs' range-of-motion limits as MuJoCo joint
// limits, the DOF laws as joint springs and dampers (their tangent at q = 0),
// the ligaments as tension-only limited tendons, the chair contacts as
// sphere-plane pairs with friction, gravity in the chair's frame. For the cost
// comparison only: MuJoCo's passive springs are explicit, so stiffnesses that
// would be unstable at the step are capped (how many is reported), which does
// not change MuJoCo's work per step.
#pragma once
#include <string>

#include "traction/model/device.hpp"
#include "traction/model/model.hpp"

namespace traction::bench {

/// MJCF text of `m` placed in `scene` (chair frame; gravity rotated into it),
/// time step `dt`, Euler integrator.
std::string mujoco_mjcf(const Model& m, const Scene& scene, double dt);

}  // namespace traction::bench
