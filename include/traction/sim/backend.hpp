// Physics backends: an engine integrates the model; the core computes the loads.
// A backend is chosen by name at run time ("bullet", "ode", "simbody").
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "traction/mechanics/kinematics.hpp"
#include "traction/mechanics/loads.hpp"
#include "traction/model/device.hpp"
#include "traction/model/model.hpp"

namespace traction {

struct BackendOptions {
  double dt = 1.0 / 360.0;  ///< the trial's step, s
  int substeps = 0;         ///< 0 = the backend derives it from the model
  /// Integration scheme, for backends that offer more than one: "implicit"
  /// (linearly implicit Euler), "explicit" (symplectic Euler with substeps
  /// derived from the model), or "" for the backend's default. A backend with
  /// one scheme ignores it. docs/engines.md says what each backend offers.
  std::string integrator;
  /// Relative accuracy of an error-controlled backend ("simbody"); 0 = the
  /// backend's default (docs/engines.md). Fixed-step backends ignore it.
  double accuracy = 0.0;
};

/// One engine instance simulating one placed model.
class Simulation {
 public:
  virtual ~Simulation() = default;
  /// Advances the state by one trial step dt. The backend evaluates `forces`
  /// as often as it needs (every internal step for explicit integration) and
  /// calls forces.commit(state, h) after every internal step.
  virtual void step(ForceModel& forces) = 0;
  /// The current state (all bodies; the base included).
  virtual const SimState& state() const = 0;
  virtual int substeps() const = 0;
  virtual std::string engine() const = 0;
  /// A few lines: how each element is realised, the substep and why.
  virtual std::string describe() const = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  virtual std::unique_ptr<Simulation> create(ModelPtr model, const Scene& scene, const ForceModel& forces,
                                             const BackendOptions& opt) const = 0;
};

using BackendFactory = std::function<std::unique_ptr<Backend>()>;

/// What a caller may need to know of a backend without making one.
struct BackendTraits {
  /// Integrates with a fixed step (the trial's dt, split into substeps), so a
  /// model trial costs a fraction of a second. False for an error-controlled
  /// (variable-step) reference integrator, whose model trial costs minutes
  /// (docs/engines.md): `compare-engines` and the tests that run whole trials
  /// on every engine leave those out unless named.
  bool fixed_step = true;
  /// The file the backend is loaded from the first time it is made (a module,
  /// e.g. Simbody's lib/traction/traction-simbody.so); empty when linked in.
  std::string module;
};

/// The engine every command, study, fit and options struct uses unless told
/// otherwise: Bullet, the faster of the two fixed-step engines (docs/engines.md;
/// ODE agrees with it to 0.04 µm on every shipped model in both chairs). One name, so that a
/// study, the fit it rests on and the trial it reproduces run on the same engine.
inline constexpr const char* kDefaultEngine = "bullet";

/// Registers a backend under `name` (replacing one of that name).
void register_backend(const std::string& name, BackendFactory factory, BackendTraits traits = {});
/// The backend called `name`. Throws std::runtime_error naming the known
/// backends if there is none; a backend compiled out throws its own message
/// ("traction was built without ODE ...").
std::unique_ptr<Backend> make_backend(const std::string& name);
/// Names of the registered backends that are built (not stubs).
std::vector<std::string> available_backends();
/// Names of every registered backend, stubs included.
std::vector<std::string> registered_backends();
/// The built backends whose traits say fixed_step, by name: the default set
/// of whatever runs a trial on "every engine".
std::vector<std::string> fixed_step_backends();
/// The traits `name` was registered with (a stub's are the defaults). Throws
/// std::runtime_error naming the known backends if there is none.
BackendTraits backend_traits(const std::string& name);
/// Registers a stub that throws `message` when used.
void register_unavailable_backend(const std::string& name, const std::string& message);

/// Registers the backends compiled into this build (and stubs for the others).
/// Defined in traction::backends; idempotent.
void register_builtin_backends();

}  // namespace traction
