// Shared pieces of the benchmarks.
#pragma once
#include <benchmark/benchmark.h>

#include <string>

#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/trial.hpp"

namespace traction::bench {

/// Model 2 (or `model`) in `device` at 30° and 148 N with protocol `protocol`.
inline TrialSpec standard_trial(const std::string& engine, const std::string& device,
                                const std::string& protocol = "ch45", const std::string& model = "model2") {
  static const ModelPtr m2 = load_model("model2");
  TrialSpec t;
  t.model = model == "model2" ? m2 : load_model(model);
  t.device = load_device(device);
  t.angle = deg2rad(30);
  t.force = 148;
  t.protocol = protocol_by_name(protocol);
  t.engine = engine;
  return t;
}

/// Time steps a trial ran (its settle, which lasts until at rest, + traction).
inline double steps_of(const TrialSpec& t, const TrialResult& r) {
  return (r.settle_time_s + t.protocol.profile.duration()) / t.protocol.dt;
}

/// 0.5 s settle, 1 s ramp, 0.5 s hold (as tests/backends/test_batch.cpp).
inline Protocol short_protocol() { return fixed_settle_protocol("short", 0.5, 0.1, 0.1, 1.0, 0.5); }

}  // namespace traction::bench
