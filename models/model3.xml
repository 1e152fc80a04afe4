<?xml version="1.0"?>
<!-- Model 'model3-elements' with parameters fitted to the measured data: rotational_scale 2.507 ligament_scale 0.2129 tone.head_tone.k 147.1 muscle.follower.gain 0.4559 halter.chin_fraction 0 (relative to the base model's file).
     Calibrated against models/data/segment_changes.csv (80 values: every device, side, segment and angle; C2-C7 totals excluded as sums) on engine 'bullet', protocol ch45, 148 N, by `traction calibrate` (NLopt bobyqa, 79 evaluations, objective tolerance reached).
     rotational_scale = 2.5073 +- 0.64 (standard error from the Jacobian at the optimum; start 1, bounds [0.1, 10])
     ligament_scale = 0.21287 +- 0.091 (standard error from the Jacobian at the optimum; start 1, bounds [0.1, 10])
     tone.head_tone.k = 147.07 +- 4.9e+03 (standard error from the Jacobian at the optimum; start 57.296, bounds [0, 286.5])
     muscle.follower.gain = 0.4559 +- 0.096 (standard error from the Jacobian at the optimum; start 0.5, bounds [0, 1.5])
     halter.chin_fraction = 0 +- 0.041 (standard error from the Jacobian at the optimum; start 0, bounds [0, 1], AT A BOUND)
     Why the two flagged values are kept: the chin share's bound 0 is its definition (a share cannot be negative;
     the fit puts the whole pull on the occiput), and the tone's k is not determined by the data (any value that
     stops the settling sag gives the same changes; the one-sided tone does not act during the pull at 10-20 deg).
     The trunk tone (5 Nm/deg, model3-elements.xml) is chosen, not fitted.
     Results, held-out checks and the checks of docs/model-spec.md section 9: docs/validation.md section 7.
     Fitted with every trial started at rest (Protocol::start_at_rest auto, the default since 2026-12-21). The
     values of before (fitted with the inclined trials settling from the reference pose: rotational_scale 2.511,
     ligament_scale 0.2132, head tone 101.6 Nm/rad, gain 0.4565) give RMSE 0.2497 / 0.1676 mm inclined / sitting
     with it; these give 0.2496 / 0.1676 mm (docs/validation.md section 7).
     RMSE per value before -> after: overall 0.264 -> 0.213 mm; inclined 0.307 -> 0.250 mm; sitting 0.212 -> 0.168 mm.
     Command: traction calibrate --model model3-elements --free rotational_scale,ligament_scale,tone.head_tone.k,muscle.follower.gain,halter.chin_fraction --engine bullet --max-evals 200 --out results/model3-calibration --write-model models/model3.xml --name model3 -->
<traction version="1" name="model3">
  <description>Model 'model3-elements' with parameters fitted to the measured data: rotational_scale 2.507 ligament_scale 0.2129 tone.head_tone.k 147.1 muscle.follower.gain 0.4559 halter.chin_fraction 0 (relative to the base model's file).</description>
  <extends model="model3-elements"/>
  <scale group="rotational" factor="2.50731"/>
  <scale group="ligament" factor="0.212869"/>
  <set name="tone.head_tone.k" value="147.072 Nm/rad"/>
  <set name="muscle.follower.gain" value="0.4559"/>
  <set name="halter.chin_fraction" value="0"/>
</traction>
