// A new traction position defined in user code, without editing the library:
// the supine position the seed names as future work (§6.2). The chair is
// reclined 90° (the subject lies on its back, the backrest now a bed), and the
// pull runs at the traction angle above the horizontal, toward the head's end.
// It changes a shipped device and adds a contact to a shipped model, all in
// user code.
#include <cstdio>

#include "traction/traction.hpp"

int main() {
  using namespace traction;
  register_builtin_backends();
  if (available_backends().empty()) {
    std::fprintf(stderr, "this build has no physics engine\n");
    return 77;  // ctest: skipped
  }

  DeviceSpec supine = load_device("inclined");  // start from a shipped device
  supine.name = "supine";
  supine.description = "lying on the back, pull at the angle above the horizontal";
  supine.recline_by_angle = false;          // the recline no longer follows the angle
  supine.extra_recline = deg2rad(90);       // lie down: rotate the chair 90° back about the vertex
  supine.pull = PullMode::rotated_forward;  // pull at the angle forward of the chair's axis,
                                            // i.e. above the horizontal once lying down
  for (auto& plane : supine.planes) plane.friction = 0.5;  // a bed holds the back by friction
  // Lying down, the head rests on a pillow: a plane 4 cm in front of the
  // backrest in chair coordinates, under the occiput (example's own values).
  PlaneSpec pillow;
  pillow.name = "pillow";
  pillow.point = {-0.222, 1.280};
  pillow.normal = {1, 0};
  pillow.friction = 0.3;
  supine.planes.push_back(pillow);

  // The model gets a contact point on the occiput against that pillow.
  Diagnostics diags;
  ModelSpec spec = read_model_file(resolve_model_path("model2"), diags);
  diags.throw_if_errors("cannot read model2");
  ContactPointSpec occiput;
  occiput.name = "occiput_on_pillow";
  occiput.body = "C0";
  occiput.point_ref = {-0.222, 1.280};
  occiput.plane = "pillow";
  spec.contacts.push_back(occiput);
  spec.name = "model2-supine";

  TrialSpec trial;
  trial.model = Model::compile(spec);
  trial.device = supine;
  trial.force = 148.0;
  trial.protocol = protocol_by_name("ch45");
  trial.engine = available_backends().front();
  std::printf("supine position, model2, 148 N on %s\n", trial.engine.c_str());
  for (double deg : {10.0, 30.0}) {
    trial.angle = deg2rad(deg);
    const TrialResult r = run_trial(trial);
    std::printf(
        "  %2.0f deg above horizontal: C2-C7 anterior %+.3f mm, posterior %+.3f mm, head moved %.2f mm\n",
        deg, r.changes.c2c7.anterior * 1e3, r.changes.c2c7.posterior * 1e3,
        r.movement.head_displacement * 1e3);
  }
  return 0;
}
