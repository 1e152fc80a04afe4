// A new traction position defined in user code, without editing the library:
// the supine position the seed names as future work (§6.2). The chair is
// reclined 90° (the subject lies on its back, the backrest now a bed), and the
// pull runs at the traction angle above the horizontal, toward the head's end.
#include <cstdio>

#include "traction/traction.hpp"

int main() {
  using namespace traction;
  register_builtin_backends();

  DeviceSpec supine = load_device("inclined");  // start from a shipped device
  supine.name = "supine";
  supine.description = "lying on the back, pull at the angle above the horizontal";
  supine.recline_by_angle = false;              // the recline no longer follows the angle
  supine.extra_recline = deg2rad(90);           // lie down: rotate the chair 90° back about the vertex
  supine.pull = PullMode::rotated_forward;      // pull at the angle forward of the chair's axis,
                                                // i.e. above the horizontal once lying down
  for (auto& plane : supine.planes) plane.friction = 0.5;  // a bed holds the back by friction

  TrialSpec trial;
  trial.model = load_model("model2");
  trial.device = supine;
  trial.force = 148.0;
  trial.protocol = protocol_by_name("ch45");
  trial.engine = available_backends().front();
  std::printf("supine position, model2, 148 N on %s\n", trial.engine.c_str());
  for (double deg : {10.0, 30.0}) {
    trial.angle = deg2rad(deg);
    const TrialResult r = run_trial(trial);
    std::printf("  %2.0f deg above horizontal: C2-C7 anterior %+.3f mm, posterior %+.3f mm, head moved %.2f mm\n",
                deg, r.changes.c2c7.anterior * 1e3, r.changes.c2c7.posterior * 1e3,
                r.movement.head_displacement * 1e3);
  }
  return 0;
}
