// How many internal steps per trial step (docs/engines.md, "Bullet").
//
// Implicit mode (the default): one, unless the caller sets a count (see the
// rule in choose_substeps and implicit_step.cpp). What follows is the
// explicit mode's rule.
//
// Bullet's multibody integrator is semi-implicit (symplectic) Euler and every
// force law is applied explicitly, so each mode must satisfy
// h^2 w^2 + 2 h g < 4 (w^2 = k/m, g = c/m). The core's estimate_stiffness
// bounds w and g from above for the whole trial: each law enters with its
// stiffest tangent stiffness and damping over the span a trial can reach
// (range-of-motion limits included), and every contact as if touching, in
// body coordinates (an upper bound on the jointed model's frequencies).
// What it leaves out, the pull's geometric stiffness (F/L, ~400 N/m at 200 N
// over 0.5 m), is negligible against the discs, and the geometry changes a
// trial makes (a few degrees) move the bound by a few percent, inside the
// safety factor 0.5 on h. So one estimate at the initial state holds for the
// trial and the count stays fixed (a fixed count keeps runs comparable).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bullet_internal.hpp"

namespace traction::bullet {

namespace {
/// Beyond this the run would take days; say so instead of starting it.
constexpr int kMaxSubsteps = 100000;
}  // namespace

SubstepChoice choose_substeps(const ForceModel& forces, const SimState& s, const BackendOptions& opt,
                              Integrator integrator) {
  if (!(opt.dt > 0)) throw std::invalid_argument("bullet: the time step must be > 0");
  SubstepChoice c;
  std::ostringstream why;
  if (opt.substeps > 0) {
    c.n = opt.substeps;
    c.from_caller = true;
    why << "set by the caller";
  } else if (integrator == Integrator::implicit) {
    if (opt.substeps < 0) throw std::invalid_argument("bullet: substeps must be >= 0");
    // Backward Euler is stable at any step for the elements it takes
    // implicitly, and those it leaves explicit are each stable at this step
    // with margin 8 (implicit_step.cpp), so one step per dt.
    c.n = 1;
    why << "implicit: one step per dt (stiff elements linearly implicit, the rest explicit-stable at h with "
           "margin 8)";
  } else {
    if (opt.substeps < 0) throw std::invalid_argument("bullet: substeps must be >= 0");
    c.estimate = estimate_stiffness(forces, s);
    c.max_step = c.estimate.max_step(kSubstepSafety);
    const double ratio = opt.dt / c.max_step;
    if (!(ratio <= kMaxSubsteps))
      throw std::invalid_argument("bullet: the model needs " + std::to_string(ratio) + " substeps per " +
                                  std::to_string(opt.dt) + " s step for explicit stability (more than " +
                                  std::to_string(kMaxSubsteps) + "); use an implicit engine or a smaller dt");
    // The small tolerance keeps an exact ratio (dt / max_step = 12) at 12.
    c.n = std::max(1, static_cast<int>(std::ceil(ratio * (1.0 - 1e-12))));
    why.precision(3);
    why << "derived: omega_max " << c.estimate.omega_max << " rad/s, gamma_max " << c.estimate.gamma_max
        << " 1/s -> stable step " << c.max_step << " s (safety " << kSubstepSafety
        << " x the step where h^2 w^2 + 2 h g = 4), fixed for the run";
  }
  c.why = why.str();
  return c;
}

}  // namespace traction::bullet
