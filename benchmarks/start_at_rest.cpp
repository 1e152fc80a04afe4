// Start at rest against settling from the reference pose (docs/performance.md,
// "Start at rest"): for every model x device x angle x engine, one ch45 trial
// (148 N) each way, and what changed:
//   traction_start_at_rest [--reps N] [--engines a,b] [--models a,b] [--devices a,b] [--angles 10,20]
//                          [--poses]
// Columns: the settle time of each (s), the largest difference of the rest
// poses (body CoM, um; body angle, urad), of the trial results (every
// segment's and C2-C7's anterior and posterior change, mm), the thread CPU
// time of each trial (median of --reps runs, s), and the static solve's
// iterations, residual and wall time. 0 = Protocol::start_at_rest off (the reference
// pose, at least 2 s, until at rest), 1 = on (the static equilibrium, at
// least 0.5 s, until at rest); the default (auto, since 2026-12-21) is 1 in
// every device (before, frictionless: 1 in the sitting device, 0 elsewhere).
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "program_common.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/trial.hpp"

using namespace traction;
using traction::bench::split_list;
using traction::bench::thread_cpu;

namespace {

struct Timed {
  TrialResult r;
  double cpu = 0.0;  ///< median, s
};

Timed run(const TrialSpec& t, int reps) {
  Timed out;
  std::vector<double> cpu;
  for (int i = 0; i < reps; ++i) {
    const double c0 = thread_cpu();
    out.r = run_trial(t);
    cpu.push_back(thread_cpu() - c0);
  }
  std::sort(cpu.begin(), cpu.end());
  out.cpu = cpu[cpu.size() / 2];
  return out;
}

/// Largest |difference| of every segment's and C2-C7's changes, m.
double result_difference(const TrialResult& a, const TrialResult& b) {
  double d = std::max(std::abs(a.changes.c2c7.anterior - b.changes.c2c7.anterior),
                      std::abs(a.changes.c2c7.posterior - b.changes.c2c7.posterior));
  for (std::size_t i = 0; i < a.changes.segments.size(); ++i)
    d = std::max({d, std::abs(a.changes.segments[i].anterior - b.changes.segments[i].anterior),
                  std::abs(a.changes.segments[i].posterior - b.changes.segments[i].posterior)});
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  register_builtin_backends();
  int reps = 1;
  bool poses = false;  // --poses: every body's rest pose both ways
  std::vector<std::string> engines = fixed_step_backends();
  std::vector<std::string> models = {"model1", "model1-ch5",        "model1-modified",
                                     "model2", "model2-calibrated", "model3-elements",
                                     "model3", "model3-discovered"};
  std::vector<std::string> devices = {"sitting", "inclined", "supine"};
  std::vector<double> angles = {10, 20, 30, 40};
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--poses") {
      poses = true;
      --i;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", k.c_str());
      return 2;
    }
    const std::string v = argv[i + 1];
    if (k == "--reps") {
      reps = std::stoi(v);
    } else if (k == "--engines") {
      engines = split_list(v);
    } else if (k == "--models") {
      models = split_list(v);
    } else if (k == "--devices") {
      devices = split_list(v);
    } else if (k == "--angles") {
      angles.clear();
      for (const auto& a : split_list(v)) angles.push_back(std::stod(a));
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::printf("%-18s %-9s %5s %-7s | %8s %8s | %9s %9s | %10s | %8s %8s | %4s %9s %8s | %s\n", "model",
              "device", "angle", "engine", "settle0", "settle1", "pose um", "ang urad", "result mm", "cpu0 s",
              "cpu1 s", "iter", "resid N", "solve ms", "notes");
  for (const auto& model : models) {
    const ModelPtr m = load_model(model);
    for (const auto& device : devices)
      for (double angle : angles)
        for (const auto& engine : engines) {
          TrialSpec t;
          t.model = m;
          t.device = load_device(device);
          t.angle = deg2rad(angle);
          t.force = 148;
          t.engine = engine;
          t.series_stride = 0;
          t.protocol = protocol_by_name("ch45");
          t.protocol.start_at_rest = StartAtRest::on;
          TrialSpec t0 = t;
          t0.protocol.start_at_rest = StartAtRest::off;
          std::string notes;
          Timed a, b;
          try {
            a = run(t0, reps);
            b = run(t, reps);
          } catch (const std::exception& e) {
            std::printf("%-18s %-9s %5.0f %-7s | error: %s\n", model.c_str(), device.c_str(), angle,
                        engine.c_str(), e.what());
            std::fflush(stdout);
            continue;
          }
          double dp = 0.0, dth = 0.0;
          for (std::size_t i = 0; i < a.r.poses_baseline.size(); ++i) {
            dp = std::max(dp, (a.r.poses_baseline[i].p - b.r.poses_baseline[i].p).norm());
            dth = std::max(dth, std::abs(a.r.poses_baseline[i].theta - b.r.poses_baseline[i].theta));
          }
          if (poses)
            for (std::size_t i = 0; i < a.r.poses_baseline.size(); ++i)
              std::printf("   %-14s ref (%+.6f %+.6f %+.6f) rest (%+.6f %+.6f %+.6f) d %.3f um %.3f urad\n",
                          m->body(i).name.c_str(), a.r.poses_baseline[i].p.x(), a.r.poses_baseline[i].p.y(),
                          a.r.poses_baseline[i].theta, b.r.poses_baseline[i].p.x(),
                          b.r.poses_baseline[i].p.y(), b.r.poses_baseline[i].theta,
                          (a.r.poses_baseline[i].p - b.r.poses_baseline[i].p).norm() * 1e6,
                          std::abs(a.r.poses_baseline[i].theta - b.r.poses_baseline[i].theta) * 1e6);
          if (!a.r.settled) notes += "ref not at rest; ";
          if (!b.r.settled) notes += "rest not at rest; ";
          if (!b.r.rest_solve.used) notes += "solve failed; ";
          for (const auto& w : b.r.warnings) notes += w + "; ";
          std::printf(
              "%-18s %-9s %5.0f %-7s | %8.4f %8.4f | %9.4f %9.4f | %10.3e | %8.4f %8.4f | %4d %9.2e %8.2f | "
              "%s\n",
              model.c_str(), device.c_str(), angle, engine.c_str(), a.r.settle_time_s, b.r.settle_time_s,
              dp * 1e6, dth * 1e6, result_difference(a.r, b.r) * 1e3, a.cpu, b.cpu, b.r.rest_solve.iterations,
              b.r.rest_solve.residual, b.r.rest_solve.wall_s * 1e3, notes.c_str());
          std::fflush(stdout);
        }
  }
}
