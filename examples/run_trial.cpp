// The shortest useful program: load a model, run one trial on an engine chosen
// by name, print the C2–C7 changes.
//   example_run_trial [engine] [device] [angle_deg]
#include <cstdio>
#include <string>

#include "traction/traction.hpp"

int main(int argc, char** argv) {
  using namespace traction;
  register_builtin_backends();
  if (available_backends().empty()) {
    std::fprintf(stderr, "this build has no physics engine\n");
    return 77;  // ctest: skipped
  }
  const std::string engine = argc > 1 ? argv[1] : available_backends().front();
  TrialSpec trial;
  trial.model = load_model("model2");
  trial.device = load_device(argc > 2 ? argv[2] : "inclined");
  trial.angle = deg2rad(argc > 3 ? std::stod(argv[3]) : 30.0);
  trial.force = 148.0;                        // N, 20% of the 73 kg subject
  trial.protocol = protocol_by_name("ch45");  // 10 s ramp, 5 s hold
  trial.engine = engine;
  const TrialResult r = run_trial(trial);
  std::printf("%s, %s %.0f deg, %.0f N on %s:\n", r.model.c_str(), r.device.c_str(), rad2deg(r.angle),
              r.force, r.engine.c_str());
  for (std::size_t i = 0; i < r.changes.names.size(); ++i)
    std::printf("  %s  anterior %+.3f mm  posterior %+.3f mm\n", r.changes.names[i].c_str(),
                r.changes.segments[i].anterior * 1e3, r.changes.segments[i].posterior * 1e3);
  std::printf("  C2-C7 anterior %+.3f mm  posterior %+.3f mm\n", r.changes.c2c7.anterior * 1e3,
              r.changes.c2c7.posterior * 1e3);
  return 0;
}
