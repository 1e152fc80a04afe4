<?xml version="1.0"?>
<!-- The physiology elements of Model 3 (issue 13) on top of model2, at their start values; models/model3.xml
     is this file with the values fitted to the measured data by `traction calibrate` (its header says how).
     What each element is (docs/theory.md, docs/model-file-reference.md, docs/validation.md "Model 3"):
     - halter chin_fraction 0 [chosen start, fitted in model3]: an occiput-dominant split halter; the resultant
       lies behind the spine line and gives the flexing couple the radiographs show at 10-20 deg (issue 13,
       finding 1). The share is a fraction, [0, 1].
     - tone "trunk_tone" 5 Nm/deg [chosen, inside the effect trunk_tone's 0-10]: the trunk muscles' postural tone
       holding the seated trunk against forward lean, across the hip (trunk to lower body), one-sided
       (resists="flexion": the backrest takes a backward lean), damping 0.2 s x k, beside the seed's passive
       10 Nm/rad hip and its 20 deg range. Trunk stiffness at 20-40% of maximal effort is about 20-50 Nm/deg
       (Gardner-Morse & Stokes 2001, J Biomech 34:457); the seed says the sitting subject spends effort to keep
       balance (seed §5.4.1). The sitting trunk then leans 0.6-9 deg, growing with the angle, instead of falling
       onto the 20 deg stop (22-24 deg; issue 13 finding 4). Until 2026-12-21 a hand-set 5 deg hip range stood in
       for it (docs/chosen-values.md).
     - muscle "follower": neck-muscle co-contraction that follows the pull, a follower line through every
       intervertebral centre of rotation (C0 at C0-C1 ... C7 at C7-T1), tension = gain x halter pull
       (Patwardhan et al. 2000, Spine 25:1548: 0-250 N follower loads on cervical specimens). The seed assumed
       relaxed muscles (seed §4.2.1, §5.2); the data's ~0 axial opening says otherwise (docs/validation.md §1).
     - tone "head_tone": postural tone holding the head against extension beyond its upright pose relative to the
       trunk, so the reclined head does not sag ~28 deg into extension while settling (issue 13 finding 2);
       one-sided (resists="extension"): the neck flexors' tone or a head support holds a reclined head, and
       neither resists the pull's flexion; damping 0.2 s x k. -->
<traction version="1" name="model3-elements">
  <description>Model 2 with the physiology of issue 13 (occiput-dominant halter, co-contraction follower line, one-sided head and trunk postural tones) at start values; see models/model3.xml for the fitted values.</description>
  <extends model="model2"/>
  <halter body="C0" mode="split" chin_fraction="0" chin="-0.050 1.200 m" occiput="-0.220 1.280 m" apex="-0.140 1.550 m"/>
  <muscle name="follower" preload="0 N" gain="0.5">
    <via body="C0" at="-0.185 1.2600 m"/>
    <via body="C1" at="-0.185 1.2400 m"/>
    <via body="C2" at="-0.185 1.2202 m"/>
    <via body="C3" at="-0.185 1.2019 m"/>
    <via body="C4" at="-0.185 1.1842 m"/>
    <via body="C5" at="-0.185 1.1669 m"/>
    <via body="C6" at="-0.185 1.1494 m"/>
    <via body="C7" at="-0.185 1.1400 m"/>
  </muscle>
  <tone name="head_tone" body="C0" reference="trunk" stiffness="1 Nm/deg" damping="0.2 Nm.s/deg" resists="extension"/>
  <tone name="trunk_tone" body="trunk" reference="lower_body" stiffness="5 Nm/deg" damping="1 Nm.s/deg" resists="flexion"/>
  <scale group="rotational" factor="0.140941"/>
</traction>
