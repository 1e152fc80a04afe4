<?xml version="1.0"?>
<!-- Model 'model2' with parameters fitted to the measured data: rotational_scale 0.1409 ligament_scale 10 (relative to the base model's file).
     Calibrated against models/data/segment_changes.csv (80 values: every device, side, segment and angle; C2-C7 totals excluded as sums) on engine 'ode', protocol ch45, 148 N, by `traction calibrate` (NLopt bobyqa, 37 evaluations, parameter tolerance reached).
     rotational_scale = 0.14094 +- 0.016 (standard error from the Jacobian at the optimum; start 1, bounds [0.1, 10])
     ligament_scale = 10 +- 25 (standard error from the Jacobian at the optimum; start 1, bounds [0.1, 10], AT A BOUND)
     RMSE per value before -> after: overall 0.679 -> 0.473 mm; inclined 0.772 -> 0.507 mm; sitting 0.570 -> 0.436 mm.
     In absolute terms: theta curves x 1.41 (seed: x 10), posterior ligaments x 7.5 of the T12 totals (seed:
     x 0.75). The base is model2 with the project's chosen halter (chin_fraction 0.2) and fixed pull direction
     (docs/chosen-values.md). The ligament scale sits on its upper bound and is poorly determined (+- 25):
     the objective is flat there (RMSE 0.481 mm at x 4.4, 0.473 mm at x 10); the fit uses stiff ligaments to
     hold down the axial opening that the seed's tension stiffness (63.5-69 N/mm) gives under 148 N, which
     the two scales cannot otherwise remove (docs/validation.md). model2 keeps the seed's scales.
     Re-checked after the settle phase became "until at rest" (protocol settle_s 2 s .. settle_max_s 10 s,
     rest 0.01 mm/s; it was a fixed 2 s): these values give RMSE 0.472 mm (inclined 0.506, sitting 0.436) on ODE (also after the ODE projection fix);
     a fresh 40-evaluation fit under the new protocol reached 0.1398 / 7.53 at 0.475 mm, so they are kept.
     Command: traction calibrate --model model2 --free rotational_scale,ligament_scale --data segment_changes.csv --engine ode --jobs 2 --max-evals 40 --out results/calibration --write-model models/model2-calibrated.xml --name model2-calibrated -->
<traction version="1" name="model2-calibrated">
  <description>Model 'model2' with parameters fitted to the measured data: rotational_scale 0.1409 ligament_scale 10 (relative to the base model's file).</description>
  <extends model="model2"/>
  <scale group="rotational" factor="0.140941"/>
  <scale group="ligament" factor="10"/>
</traction>
