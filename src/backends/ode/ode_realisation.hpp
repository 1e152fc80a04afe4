// How each force element is realised in ODE, and the step it needs.
//
// Implicit element: a spring-damper on one coordinate q realised as an ODE
// soft constraint (joint stops set equal, or a DBall joint's distance) whose
// force over a step h is
//     f = f_el(q_n) - k (q_{n+1} - q_n) - c qd_{n+1}
// with (f_el, k, c) the core's law evaluated at the current state: rest =
// q_n + f_el/k, ERP = h k/(h k + c), CFM = 1/(h k + c). Backward Euler in the
// tangent, so unconditionally stable; at rest the force is f_el(q), so the
// equilibrium is the core law's whatever k is. Explicit element: the core's
// force applied as a body wrench (symplectic Euler, no numerical damping, but
// only stable for soft elements).
#pragma once
#include <string>

#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/stability.hpp"
#include "traction/model/device.hpp"
#include "traction/model/force_laws.hpp"
#include "traction/model/model.hpp"

namespace traction::ode_detail {

/// ODE soft-constraint parameters for a linearised spring-damper.
struct SoftConstraint {
  double offset = 0.0;  ///< rest - q, in the coordinate's unit
  double erp = 0.0;
  double cfm = 0.0;
};
/// k > 0 or c > 0 required. With `with_elastic` false the elastic force is
/// left to the caller (offset 0).
SoftConstraint soft_constraint(double f_elastic, double k, double c, double h, bool with_elastic = true);

/// Inverse effective mass, for a force along unit u at world point p_W on body
/// b, of the body alone (unjointed): 1/m + (r x u)^2 / I. 0 for the base.
/// Joints only raise effective masses, so this bounds an element's frequency.
double free_inverse_mass(const Model& m, const SimState& s, int b, const Vec2& p_W, const Vec2& u);
double free_inverse_inertia(const Model& m, int b);

/// The stable-step rule is the core's explicit_stable (traction/mechanics/stability.hpp),
/// with each law's bounds over all q (ForceLaw::bounds).
using traction::explicit_stable;

/// Margins: an explicit joint law or ligament must pass with margin 8 (several
/// can act on one body); a contact point with margin 2.
inline constexpr double kElementMargin = 8.0;
inline constexpr double kContactMargin = 2.0;

/// Internal steps per trial step so that every contact point (explicit in any
/// case) is stable with kContactMargin, at most 64. `why` says which limited it.
int contact_substeps(const Model& m, const Scene& scene, const SimState& s, double dt, std::string* why);

}  // namespace traction::ode_detail
