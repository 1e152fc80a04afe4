// The ODE backend (Open Dynamics Engine 0.16, double precision). See
// docs/engines.md, section "ODE", for how each model element is realised.
#pragma once
#include <memory>

#include "traction/sim/backend.hpp"

namespace traction {

/// The "ode" backend: one dWorld per Simulation, stepped with dWorldStep.
std::unique_ptr<Backend> make_ode_backend();

}  // namespace traction
