// The Simbody backend (Simbody 3.7, Runge-Kutta-Merson with error control).
// See docs/engines.md, section "Simbody", for how each model element is realised.
#pragma once
#include <memory>

#include "traction/sim/backend.hpp"

namespace traction {

/// Accuracy used when neither BackendOptions::accuracy nor the environment
/// variable TRACTION_SIMBODY_ACCURACY sets one [chosen].
constexpr double kSimbodyDefaultAccuracy = 1e-6;

/// The "simbody" backend: one MultibodySystem per Simulation, integrated by
/// RungeKuttaMersonIntegrator at a relative accuracy (BackendOptions::accuracy,
/// else TRACTION_SIMBODY_ACCURACY, else kSimbodyDefaultAccuracy).
std::unique_ptr<Backend> make_simbody_backend();

}  // namespace traction
