// Registers the backends compiled into this build, and a stub for each one
// compiled out that says so when it is asked for.
#include <mutex>

#include "traction/sim/backend.hpp"

#ifdef TRACTION_HAVE_BULLET
#include "bullet/bullet_backend.hpp"
#endif
#ifdef TRACTION_HAVE_ODE
#include "ode/ode_backend.hpp"
#endif
#ifdef TRACTION_HAVE_SIMBODY
#include "simbody/simbody_backend.hpp"
#endif

namespace traction {

void register_builtin_backends() {
  static std::once_flag once;
  std::call_once(once, [] {
#ifdef TRACTION_HAVE_BULLET
    register_backend("bullet", [] { return make_bullet_backend(); });
#else
    register_unavailable_backend(
        "bullet", "traction was built without Bullet (configure with -DTRACTION_WITH_BULLET=ON)");
#endif
#ifdef TRACTION_HAVE_ODE
    register_backend("ode", [] { return make_ode_backend(); });
#else
    register_unavailable_backend(
        "ode", "traction was built without ODE (configure with -DTRACTION_WITH_ODE=ON)");
#endif
#ifdef TRACTION_HAVE_SIMBODY
    // Error-controlled: the reference, minutes per model trial (docs/engines.md).
    register_backend(
        "simbody", [] { return make_simbody_backend(); }, BackendTraits{.fixed_step = false});
#else
    register_unavailable_backend(
        "simbody", "traction was built without Simbody (configure with -DTRACTION_WITH_SIMBODY=ON)");
#endif
  });
}

}  // namespace traction
