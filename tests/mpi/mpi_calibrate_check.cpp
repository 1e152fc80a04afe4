// A small calibration (model2, the rotational scale, the inclined and sitting
// rows at 10 and 30 deg, a 2 s protocol) whose every number is printed
// exactly (%a): run plainly and under mpirun, the outputs must be the same
// (tests/cli/mpi_calibrate.sh). Under mpirun each objective evaluation's
// trials are spread over the ranks (traction/mpi/mpi.hpp).
//   traction_mpi_calibrate_check ENGINE [JOBS]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "traction/analysis/calibration.hpp"
#include "traction/analysis/discrepancy.hpp"
#include "traction/mpi/mpi.hpp"
#include "traction/parse/measured_data.hpp"
#include "traction/sim/backend.hpp"

using namespace traction;

int main(int argc, char** argv) {
  mpi::Session session(argc, argv);
  session.quiet_other_ranks();
  register_builtin_backends();
  const std::string engine = argc > 1 ? argv[1] : "ode";
  CalibrationProblem pb;
  pb.base = load_model_spec("model2");
  pb.free.push_back(free_parameter(pb.base, "rotational_scale"));
  for (const auto& p : fit_points(read_measured_csv(resolve_data_path("segment_changes.csv"))))
    if (p.angle_deg == 10 || p.angle_deg == 30) pb.points.push_back(p);
  pb.predict.engine = engine;
  pb.predict.protocol = fixed_settle_protocol("short", 0.5, 0.1, 0.1, 1.0, 0.5);
  pb.predict.jobs = argc > 2 ? std::atoi(argv[2]) : 1;
  CalibrationOptions o;
  o.max_evaluations = 6;
  o.progress = [](int k, const std::vector<double>& v, double f) {
    std::printf("evaluation %d: %a -> %a\n", k, v[0], f);
  };
  const CalibrationResult r = calibrate(pb, o);
  std::printf("points %zu, evaluations %d + %d, %s\n", pb.points.size(), r.evaluations,
              r.jacobian_evaluations, r.stop_reason.c_str());
  std::printf("value %a, std error %a, objective %a -> %a\n", r.values[0], r.std_errors[0],
              r.objective_before, r.objective_after);
  for (std::size_t i = 0; i < r.predicted_after.size(); ++i)
    std::printf("predicted %zu %a\n", i, r.predicted_after[i]);
  const mpi::SchedulerStats s = mpi::scheduler_stats();
  if (session.size() > 1 && session.rank() == 0)
    std::fprintf(stderr, "rank 0: %ld hand-outs, %.1f us each\n", s.handouts,
                 s.handouts ? 1e6 * s.handout_s / s.handouts : 0.0);
  return 0;
}
