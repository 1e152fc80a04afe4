// The short protocol the study tests run (they test the studies' plumbing,
// not the physics): a fixed 1 s settle, 2 s ramp, 1 s hold, long enough for
// the sitting trunk to lean.
#pragma once
#include "traction/trial.hpp"

namespace traction::test_support {

inline Protocol short_study_protocol() {
  Protocol p = protocol_by_name("ch45");
  p.name = "short";
  p.settle_s = 1.0;
  p.settle_max_s = p.settle_s;  // a fixed settle (short, for speed)
  p.baseline_window_s = 0.1;
  p.measure_window_s = 0.2;
  p.profile.ramp_s = 2.0;
  p.profile.hold_s = 1.0;
  return p;
}

}  // namespace traction::test_support
