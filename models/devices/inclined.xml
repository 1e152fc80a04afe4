<?xml version="1.0"?>
<!-- Inclined traction (after the Minato Tractizer TC-C1) [seed §3.2.2, spec §6]: the chair with the subject is reclined backward by the traction angle about the vertex and the pull is vertical.
     Units are stated on every value; see docs/model-file-reference.md. -->
<device version="1" name="inclined">
  <description>Inclined traction (after the Minato Tractizer TC-C1) [seed §3.2.2, spec §6]: the chair with the subject is reclined backward by the traction angle about the vertex and the pull is vertical.</description>
  <!-- Vertex of the traction angle near the back of T1 [seed §3.2.2; position chosen]. -->
  <chair recline="by_angle" extra_recline="0 deg" vertex="-0.230 1.120 m"/>
  <!-- Pull in a fixed direction (pulley at infinity), as the seed sets "the pulling force at different
       coordinates and direction" [seed §3.2.2; chosen, changed from a pulley 0.5 m from the halter apex]:
       with the pulley that close the pull turned as the head moved. Sitting 40 deg (model2, ODE, 148 N)
       the trunk leaned 21 deg and the head moved 0.2 m forward, which turned the pull about 22 deg back
       toward vertical, i.e. backward relative to the leaning neck: the neck extended (C2 +3.6 deg) and
       anterior C2-C7 opened +5.6 mm where the data show -1.3 mm. With a fixed direction: C2 -2.1 deg,
       anterior +1.6 mm (docs/chosen-values.md). -->
  <pull direction="vertical" extra_rotation="0 deg" pulley_distance="0 m"/>
  <!-- The devices' ranges [seed §3.2.2]. -->
  <limits angle_min="10 deg" angle_max="40 deg" force_min="60 N" force_max="200 N"/>
  <!-- Contact planes in chair coordinates; normals point away from the chair, toward the body.
       Stiffness and damping [chosen]; friction: inclined: mu 0.5 [seed §3.2.2.2]. -->
  <plane name="backrest" point="-0.260 1.050 m" normal="1 0" stiffness="20000 N/m" damping="500 N.s/m" friction="0.5"/>
  <plane name="armrest" point="0.040 0.720 m" normal="0 1" stiffness="20000 N/m" damping="500 N.s/m" friction="0.5"/>
</device>
