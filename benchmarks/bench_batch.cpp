// Many trials: the ch3-sweep study (64 trials of the 60 s Chapter 3 protocol)
// per engine with 2 jobs, and how a batch's cost grows with the number of
// trials and the number of jobs.
#include <benchmark/benchmark.h>

#include "bench_common.hpp"
#include "traction/sim/batch.hpp"

#if __has_include("study_ch3_sweep.hpp")
#include "studies/ch3_sweep.hpp"
#define TRACTION_BENCH_CH3_STUDY 1
#endif

namespace traction::bench {
namespace {

/// The ch3-sweep study's numbers (its compute step; no report files).
void BM_Ch3Sweep(benchmark::State& st, const std::string& engine) {
  const int jobs = static_cast<int>(st.range(0));
  int trials = 0;
  for (auto _ : st) {
#ifdef TRACTION_BENCH_CH3_STUDY
    report::Ch3SweepOptions o;
    o.engine = engine;
    o.jobs = jobs;
    o.write_trials = false;
    const auto r = report::compute_ch3_sweep(o);
    trials = static_cast<int>(r.cells.size());
    benchmark::DoNotOptimize(r);
#else
    // The same grid without the study: model1, 2 devices x 4 angles x 8 forces, ch3.
    std::vector<TrialSpec> v;
    const ModelPtr m = load_model("model1");
    for (const char* d : {"inclined", "sitting"})
      for (double a : {10, 20, 30, 40})
        for (double f = 60; f <= 200; f += 20) {
          TrialSpec t = standard_trial(engine, d, "ch3");
          t.model = m;
          t.angle = deg2rad(a);
          t.force = f;
          v.push_back(t);
        }
    BatchOptions o;
    o.jobs = jobs;
    const auto r = run_trials_or_throw(v, o);
    trials = static_cast<int>(r.size());
    benchmark::DoNotOptimize(r);
#endif
  }
  st.counters["trials"] = trials;
#ifdef TRACTION_BENCH_CH3_STUDY
  st.SetLabel("report::compute_ch3_sweep");
#else
  st.SetLabel("run_trials (study not built)");
#endif
}

/// range(0) short trials (2 s simulated, Model 2, inclined) with range(1) jobs.
void BM_ShortBatch(benchmark::State& st, const std::string& engine) {
  std::vector<TrialSpec> v;
  for (int i = 0; i < st.range(0); ++i) {
    TrialSpec t = standard_trial(engine, i % 2 ? "sitting" : "inclined");
    t.protocol = short_protocol();
    t.angle = deg2rad(10 + 30.0 * i / std::max<int64_t>(1, st.range(0) - 1));
    v.push_back(t);
  }
  BatchOptions o;
  o.jobs = static_cast<int>(st.range(1));
  for (auto _ : st) benchmark::DoNotOptimize(run_trials_or_throw(v, o));
  st.counters["trials"] = static_cast<double>(v.size());
  st.counters["s_per_trial"] =
      benchmark::Counter(static_cast<double>(v.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

bool registered = [] {
  register_builtin_backends();
  for (const auto& e : available_backends()) {
    benchmark::RegisterBenchmark(("ch3_sweep_64/" + e).c_str(), BM_Ch3Sweep, e)
        ->Arg(2)
        ->ArgName("jobs")
        ->Unit(benchmark::kSecond)
        ->MeasureProcessCPUTime()  // cpu = every thread's
        ->UseRealTime()
        ->Iterations(1);
    benchmark::RegisterBenchmark(("batch_short/" + e).c_str(), BM_ShortBatch, e)
        ->ArgsProduct({{1, 4, 16}, {1, 2}})
        ->ArgNames({"trials", "jobs"})
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()
        ->UseRealTime()
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
}  // namespace traction::bench
