// The Bullet backend ("bullet"): the model as one btMultiBody (Featherstone,
// double precision), integrated linearly implicitly (backward Euler on the
// core's tangent stiffness and damping, one step per dt; the default) or
// explicitly with substeps; every force law is the core's, applied as joint
// forces and link wrenches. See docs/engines.md.
#pragma once
#include <memory>

#include "traction/sim/backend.hpp"

namespace traction {

std::unique_ptr<Backend> make_bullet_backend();

}  // namespace traction
