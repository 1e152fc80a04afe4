// Prints one trial (ch45 protocol, 148 N) at full precision, for before/after checks:
//   traction_trial_digits ENGINE MODEL DEVICE ANGLE_DEG [REPS [DT_INVERSE [START_AT_REST]]]
// (START_AT_REST: off, frictionless, on or auto (the default); DT_INVERSE 0 keeps 360)
// (wall and thread-CPU time per run, settle time and steps on stderr)
#include <time.h>

#include <chrono>
#include <cstdio>
#include <string>
#include "traction/parse/model_io.hpp"
#include "traction/sim/backend.hpp"
#include "traction/sim/trial.hpp"
using namespace traction;
int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s ENGINE MODEL DEVICE ANGLE_DEG [REPS [DT_INVERSE [START_AT_REST]]]\n",
                 argv[0]);
    return 2;
  }
  register_builtin_backends();
  TrialSpec t;
  t.engine = argv[1];
  t.model = load_model(argv[2]);
  t.device = load_device(argv[3]);
  t.angle = deg2rad(std::stod(argv[4]));
  t.force = 148;
  t.protocol = protocol_by_name("ch45");
  const int reps = argc > 5 ? std::stoi(argv[5]) : 1;
  if (argc > 6 && std::stod(argv[6]) > 0) t.protocol.dt = 1.0 / std::stod(argv[6]);
  if (argc > 7) t.protocol.start_at_rest = start_at_rest_from_name(argv[7]);
  TrialResult r;
  for (int i = 0; i < reps; ++i) {
    timespec c0, c1;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    const auto t0 = std::chrono::steady_clock::now();
    r = run_trial(t);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    const double cpu = (c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec);
    const double steps = (r.settle_time_s + t.protocol.profile.duration()) / t.protocol.dt;
    std::fprintf(stderr, "wall %.4f s cpu %.4f s settle %.4f s steps %.0f\n", wall, cpu, r.settle_time_s,
                 steps);
  }
  std::printf("%s %s %s %s settle %.6f c2c7 %.12e %.12e", argv[1], argv[2], argv[3], argv[4], r.settle_time_s,
              r.changes.c2c7.anterior * 1e3, r.changes.c2c7.posterior * 1e3);
  for (const auto& p : r.poses_baseline) std::printf(" %.12e %.12e %.12e", p.p.x(), p.p.y(), p.theta);
  std::printf("\n");
}
