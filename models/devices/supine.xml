<?xml version="1.0"?>
<!-- Supine traction: the position the seed names as future work [seed §6.2]; never measured there.
     The chair of the inclined device reclined 90 deg about the same vertex (the subject lies on its back,
     the backrest becomes the bed) and the pull runs at the traction angle above the horizontal, toward
     the head's end. A pillow plane 4 cm in front of the backrest carries the occiput [chosen, as
     examples/custom_position.cpp]; a model needs a contact on that plane for the head to rest on it
     (the shipped models have none, so their heads are carried by the neck alone).
     Units are stated on every value; see docs/model-file-reference.md. -->
<device version="1" name="supine">
  <description>Supine traction (lying on the back on a bed, pull at the traction angle above the horizontal) [seed §6.2 future work; geometry chosen]: the inclined chair reclined 90 deg, friction of a bed on the back.</description>
  <chair recline="none" extra_recline="90 deg" vertex="-0.230 1.120 m"/>
  <!-- The pull at the angle forward of the chair's axis: above the horizontal once lying down. -->
  <pull direction="rotated_forward" extra_rotation="0 deg" pulley_distance="0 m"/>
  <limits angle_min="10 deg" angle_max="40 deg" force_min="60 N" force_max="200 N"/>
  <!-- Contact planes in chair coordinates [chosen]; a bed holds the back by friction, mu 0.5 [chosen]. -->
  <plane name="backrest" point="-0.260 1.050 m" normal="1 0" stiffness="20000 N/m" damping="500 N.s/m" friction="0.5"/>
  <plane name="armrest" point="0.040 0.720 m" normal="0 1" stiffness="20000 N/m" damping="500 N.s/m" friction="0.5"/>
  <plane name="pillow" point="-0.222 1.280 m" normal="1 0" stiffness="20000 N/m" damping="500 N.s/m" friction="0.3"/>
</device>
