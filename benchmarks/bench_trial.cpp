// One trial: Model 2, Chapter 4–5 protocol (settle until at rest, 10 s ramp, 5 s hold),
// 148 N, 30°, per engine and device; and its cost against the time step.
#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace traction::bench {
namespace {

void set_counters(benchmark::State& st, const TrialSpec& t, const TrialResult& r) {
  const double steps = steps_of(t, r);
  st.counters["steps"] = steps;
  st.counters["substeps"] = r.substeps;
  // Per iteration, divided by the wall time (UseRealTime).
  st.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["c2c7_post_mm"] = r.changes.c2c7.posterior * 1e3;
}

/// Arguments: engine, device.
void BM_Model2Trial(benchmark::State& st, const std::string& engine, const std::string& device) {
  const TrialSpec t = standard_trial(engine, device);
  TrialResult r;
  for (auto _ : st) {
    r = run_trial(t);
    benchmark::DoNotOptimize(r);
  }
  set_counters(st, t, r);
}

/// The same trial (inclined) at another time step: dt = 1/(range(0)) s.
void BM_Model2TrialTimeStep(benchmark::State& st, const std::string& engine) {
  TrialSpec t = standard_trial(engine, "inclined");
  t.protocol.dt = 1.0 / static_cast<double>(st.range(0));
  TrialResult r;
  for (auto _ : st) {
    r = run_trial(t);
    benchmark::DoNotOptimize(r);
  }
  set_counters(st, t, r);
}

bool registered = [] {
  register_builtin_backends();
  for (const auto& e : available_backends()) {
    for (const char* d : {"inclined", "sitting"})
      benchmark::RegisterBenchmark(("trial/model2_ch45_148N_30deg/" + e + "/" + d).c_str(), BM_Model2Trial, e,
                                   std::string(d))
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(2.0);
    benchmark::RegisterBenchmark(("trial_dt/model2_ch45_inclined/" + e).c_str(), BM_Model2TrialTimeStep, e)
        ->Arg(180)
        ->Arg(360)
        ->Arg(720)
        ->Arg(1440)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
}  // namespace traction::bench
