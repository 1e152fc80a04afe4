<?xml version="1.0"?>
<!-- Model 3 (issue 13): Model 2 with the physiology the radiographs need, on models/model3-elements.xml.
     NOT a fit by `traction discover` / `traction calibrate`: on the shared machine the build with the new elements
     finished too late in this round to run either (docs/validation.md §7 says what was measured and what not).
     The values are the issue's measured "closer look" and this round's partial refit, each named below:
     - halter chin share 0 (occiput-dominant; issue 13 finding 1; measured on model2-calibrated, ODE: RMSE
       inclined 0.506 -> 0.404, sitting 0.436 -> 0.326 mm with nothing else changed);
     - hip flexion range 5 deg (finding 4; with chin 0: sitting 0.326 -> 0.281 mm, trunk lean 6-8 deg);
     - rotational scale x 1.65 on model2-calibrated's 0.1409 (= 0.2325 x model2, theta curves x 2.3 of de Jager's):
       a BOBYQA refit of rotational_scale and ligament_scale on chin 0 + hip 5, stopped at evaluation 16 of 25
       (objective 5.90 mm^2 over 80 values = RMSE 0.272 mm; not converged) with ligament_scale at its lower
       bound 0.1 of model2-calibrated = x 1 of model2 (the seed's 0.75 of T12), which model3-elements keeps;
     - co-contraction follower line, gain 0.5 (tension = 0.5 x halter pull through every centre of rotation;
       Patwardhan et al. 2000) [chosen in the middle of the 0-1.5 bound, not fitted];
     - head postural tone 1 Nm/deg head-trunk, damping 0.2 Nm.s/deg [chosen, not fitted].
     Measured results: docs/validation.md §7. -->
<traction version="1" name="model3">
  <description>Model 3: Model 2 with an occiput-dominant halter, 5 deg hip range, a co-contraction follower line (gain 0.5) and head postural tone (1 Nm/deg); values not fitted (see the header).</description>
  <extends model="model3-elements"/>
  <scale group="rotational" factor="1.65"/>
</traction>
