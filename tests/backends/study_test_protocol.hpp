// The short protocol the study tests run (they test the studies' plumbing,
// not the physics): a fixed 1 s settle, 2 s ramp, 1 s hold, long enough for
// the sitting trunk to lean.
#pragma once
#include "traction/trial.hpp"

namespace traction::test_support {

inline Protocol short_study_protocol() { return fixed_settle_protocol("short", 1.0, 0.1, 0.2, 2.0, 1.0); }

}  // namespace traction::test_support
