// The stable-step rule every engine uses to choose how it realises an element
// (docs/engines.md, "Implicit or explicit, per element"), and the span of the
// coordinates over which it takes each law's stiffest values.
#pragma once
#include "traction/model/force_laws.hpp"

namespace traction {

/// The span of a joint coordinate a trial can reach, for stiffness bounds:
/// |q| <= 0.2 rad (rotations) or 5 mm (translations), beyond every
/// range-of-motion bound of the shipped models, so their limits count.
constexpr double kTrialSpanRad = 0.2;
constexpr double kTrialSpanM = 0.005;

/// law.bounds over the trial span of a rotational or translational DOF.
LawBounds trial_span_bounds(const ForceLaw& law, bool rotational);

/// Symplectic Euler is stable, with the safety `margin`, for one element of
/// stiffness k and damping c acting on inverse effective mass w at step h:
///   margin h c w < 2   and   margin (h^2 k w + 2 h c w) < 4
/// (per mode, h^2 w^2 + 2 h g < 4 and h g < 2). False when k or c is not finite.
bool explicit_stable(double k, double c, double w, double h, double margin);

}  // namespace traction
