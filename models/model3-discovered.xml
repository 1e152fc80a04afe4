<?xml version="1.0"?>
<!-- Model 'model3-discovered': 'model2' with the effects named by the discrepancy workflow (traction discover, docs/discovery.md).
     Data models/data/segment_changes.csv (80 values), engine bullet, protocol ch45, noise per-value sigma from the subjects' spread: max(0.05 mm, SD_C2-C7 / sqrt(5) / sqrt(n)), 0.050 to 0.354 mm, 10 of 80 values at the floor, seed 1.
     recalibrated base parameter rotational_scale = 0.22064 in step 1, 0.44986 in this model
     named (round 1): occiput_position: dy = -25, 95% profile interval [-25, -22.097] (touches a bound), ON ITS LOWER BOUND dz = -25, 95% profile interval [-25, -11.772] (touches a bound), ON ITS LOWER BOUND; bootstrap 100%; held-out check: occiput_position: leave-one-angle-out χ² 2724.0 -> 688.4 (RMSE 0.579 -> 0.307 mm), cross-device χ² 2452.8 -> 968.3 (RMSE 0.574 -> 0.364 mm): kept
     named (round 2): co_contraction: gain = 0.58829, 95% profile interval [0.099722, 0.54259] about 0.14756, its value at naming; bootstrap 22%; held-out check: co_contraction: leave-one-angle-out χ² 688.7 -> 586.8 (RMSE 0.307 -> 0.293 mm), cross-device χ² 968.4 -> 548.5 (RMSE 0.364 -> 0.284 mm): kept
     named (round 3): lordosis: angle = 2.6253, 95% profile interval [0, 3.7961] (touches a bound) about 1.7248, its value at naming; bootstrap 98%; held-out check: lordosis: leave-one-angle-out χ² 609.4 -> 468.3 (RMSE 0.296 -> 0.215 mm), cross-device χ² 873.9 -> 511.7 (RMSE 0.360 -> 0.243 mm): kept
     RMSE per value before -> after: overall 0.679 -> 0.212 mm; anterior 0.895 -> 0.215; inclined 0.774 -> 0.219; posterior 0.351 -> 0.209; sitting 0.570 -> 0.205; chi2 3071.1 -> 362.39 on 80 values.
     stopped: the held-out rule rejects lordosis_shape
     Command: ./build/traction discover - -base model2 - -data models/data/segment_changes.csv - -library physiology - -free rotational_scale - -noise-from-data - -holdout angle device - -engine bullet - -pairs - -known-noise - -refit 20 - -max-effects 6 - -write-model models/model3-discovered.xml - -name model3-discovered - -out results/discover-model3 -->
<traction version="1" name="model3-discovered">
  <description>Model 'model2' with the effects the discrepancy workflow named: occiput_position, co_contraction, lordosis.</description>
  <extends model="model2"/>
  <curve name="model3-discovered.C67.theta">
    <point angle="-0.16406094968746698 rad" moment="-6 Nm"/>
    <point angle="-0.15707963267948966 rad" moment="-5.4338699999999998 Nm"/>
    <point angle="-0.14835298641951802 rad" moment="-4.7907109999999999 Nm"/>
    <point angle="-0.13962634015954636 rad" moment="-4.212459 Nm"/>
    <point angle="-0.1308996938995747 rad" moment="-3.6925650000000001 Nm"/>
    <point angle="-0.12217304763960307 rad" moment="-3.2251379999999998 Nm"/>
    <point angle="-0.11344640137963143 rad" moment="-2.8048829999999998 Nm"/>
    <point angle="-0.10471975511965978 rad" moment="-2.427041 Nm"/>
    <point angle="-0.09599310885968812 rad" moment="-2.0873300000000001 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-1.781903 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-1.5072989999999999 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-1.2604089999999999 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-1.0384340000000001 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-0.838862 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-0.65942999999999996 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-0.49810599999999999 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.35306300000000002 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.22265699999999999 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.10541300000000001 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.13206499999999999 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.28270099999999998 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.45452100000000001 Nm"/>
    <point angle="0.034906585039886591 rad" moment="0.65050399999999997 Nm"/>
    <point angle="0.043633231299858237 rad" moment="0.87404800000000005 Nm"/>
    <point angle="0.05235987755982989 rad" moment="1.1290279999999999 Nm"/>
    <point angle="0.061086523819801536 rad" moment="1.4198649999999999 Nm"/>
    <point angle="0.069813170079773182 rad" moment="1.751603 Nm"/>
    <point angle="0.078539816339744828 rad" moment="2.129991 Nm"/>
    <point angle="0.087266462599716474 rad" moment="2.5615920000000001 Nm"/>
    <point angle="0.09599310885968812 rad" moment="3.0538880000000002 Nm"/>
    <point angle="0.10471975511965978 rad" moment="3.615415 Nm"/>
    <point angle="0.11344640137963143 rad" moment="4.2559079999999998 Nm"/>
    <point angle="0.12217304763960307 rad" moment="4.986472 Nm"/>
    <point angle="0.1308996938995747 rad" moment="5.8197739999999998 Nm"/>
    <point angle="0.13264502315156904 rad" moment="6 Nm"/>
  </curve>
  <curve name="model3-discovered.C56.theta">
    <point angle="-0.19373154697137057 rad" moment="-6 Nm"/>
    <point angle="-0.19198621771937624 rad" moment="-5.8760909999999997 Nm"/>
    <point angle="-0.18325957145940461 rad" moment="-5.2889540000000004 Nm"/>
    <point angle="-0.17453292519943295 rad" moment="-4.7523989999999996 Nm"/>
    <point angle="-0.16580627893946132 rad" moment="-4.2620699999999996 Nm"/>
    <point angle="-0.15707963267948966 rad" moment="-3.8139820000000002 Nm"/>
    <point angle="-0.14835298641951802 rad" moment="-3.4044979999999998 Nm"/>
    <point angle="-0.13962634015954636 rad" moment="-3.0302920000000002 Nm"/>
    <point angle="-0.1308996938995747 rad" moment="-2.6883240000000002 Nm"/>
    <point angle="-0.12217304763960307 rad" moment="-2.3758159999999999 Nm"/>
    <point angle="-0.11344640137963143 rad" moment="-2.0902319999999999 Nm"/>
    <point angle="-0.10471975511965978 rad" moment="-1.829251 Nm"/>
    <point angle="-0.09599310885968812 rad" moment="-1.590754 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-1.3728039999999999 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-1.17363 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-0.99161500000000002 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-0.82528199999999996 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-0.67327800000000004 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-0.53436899999999998 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-0.40742699999999998 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.29142200000000001 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.18541099999999999 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.088532 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.111674 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.236627 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.37644 Nm"/>
    <point angle="0.034906585039886591 rad" moment="0.53287799999999996 Nm"/>
    <point angle="0.043633231299858237 rad" moment="0.70791899999999996 Nm"/>
    <point angle="0.05235987755982989 rad" moment="0.903775 Nm"/>
    <point angle="0.061086523819801536 rad" moment="1.122922 Nm"/>
    <point angle="0.069813170079773182 rad" moment="1.368128 Nm"/>
    <point angle="0.078539816339744828 rad" moment="1.642493 Nm"/>
    <point angle="0.087266462599716474 rad" moment="1.949484 Nm"/>
    <point angle="0.09599310885968812 rad" moment="2.2929810000000002 Nm"/>
    <point angle="0.10471975511965978 rad" moment="2.6773250000000002 Nm"/>
    <point angle="0.11344640137963143 rad" moment="3.1073729999999999 Nm"/>
    <point angle="0.12217304763960307 rad" moment="3.5885600000000002 Nm"/>
    <point angle="0.1308996938995747 rad" moment="4.1269679999999997 Nm"/>
    <point angle="0.13962634015954636 rad" moment="4.7294010000000002 Nm"/>
    <point angle="0.14835298641951802 rad" moment="5.4034719999999998 Nm"/>
    <point angle="0.15533430342749532 rad" moment="6 Nm"/>
  </curve>
  <curve name="model3-discovered.C45.theta">
    <point angle="-0.19373154697137057 rad" moment="-6 Nm"/>
    <point angle="-0.19198621771937624 rad" moment="-5.8760909999999997 Nm"/>
    <point angle="-0.18325957145940461 rad" moment="-5.2889540000000004 Nm"/>
    <point angle="-0.17453292519943295 rad" moment="-4.7523989999999996 Nm"/>
    <point angle="-0.16580627893946132 rad" moment="-4.2620699999999996 Nm"/>
    <point angle="-0.15707963267948966 rad" moment="-3.8139820000000002 Nm"/>
    <point angle="-0.14835298641951802 rad" moment="-3.4044979999999998 Nm"/>
    <point angle="-0.13962634015954636 rad" moment="-3.0302920000000002 Nm"/>
    <point angle="-0.1308996938995747 rad" moment="-2.6883240000000002 Nm"/>
    <point angle="-0.12217304763960307 rad" moment="-2.3758159999999999 Nm"/>
    <point angle="-0.11344640137963143 rad" moment="-2.0902319999999999 Nm"/>
    <point angle="-0.10471975511965978 rad" moment="-1.829251 Nm"/>
    <point angle="-0.09599310885968812 rad" moment="-1.590754 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-1.3728039999999999 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-1.17363 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-0.99161500000000002 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-0.82528199999999996 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-0.67327800000000004 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-0.53436899999999998 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-0.40742699999999998 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.29142200000000001 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.18541099999999999 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.088532 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.111674 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.236627 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.37644 Nm"/>
    <point angle="0.034906585039886591 rad" moment="0.53287799999999996 Nm"/>
    <point angle="0.043633231299858237 rad" moment="0.70791899999999996 Nm"/>
    <point angle="0.05235987755982989 rad" moment="0.903775 Nm"/>
    <point angle="0.061086523819801536 rad" moment="1.122922 Nm"/>
    <point angle="0.069813170079773182 rad" moment="1.368128 Nm"/>
    <point angle="0.078539816339744828 rad" moment="1.642493 Nm"/>
    <point angle="0.087266462599716474 rad" moment="1.949484 Nm"/>
    <point angle="0.09599310885968812 rad" moment="2.2929810000000002 Nm"/>
    <point angle="0.10471975511965978 rad" moment="2.6773250000000002 Nm"/>
    <point angle="0.11344640137963143 rad" moment="3.1073729999999999 Nm"/>
    <point angle="0.12217304763960307 rad" moment="3.5885600000000002 Nm"/>
    <point angle="0.1308996938995747 rad" moment="4.1269679999999997 Nm"/>
    <point angle="0.13962634015954636 rad" moment="4.7294010000000002 Nm"/>
    <point angle="0.14835298641951802 rad" moment="5.4034719999999998 Nm"/>
    <point angle="0.15533430342749532 rad" moment="6 Nm"/>
  </curve>
  <curve name="model3-discovered.C34.theta">
    <point angle="-0.14486232791552936 rad" moment="-6 Nm"/>
    <point angle="-0.13962634015954636 rad" moment="-5.5160799999999997 Nm"/>
    <point angle="-0.1308996938995747 rad" moment="-4.783372 Nm"/>
    <point angle="-0.12217304763960307 rad" moment="-4.1338309999999998 Nm"/>
    <point angle="-0.11344640137963143 rad" moment="-3.5580180000000001 Nm"/>
    <point angle="-0.10471975511965978 rad" moment="-3.0475629999999998 Nm"/>
    <point angle="-0.09599310885968812 rad" moment="-2.5950489999999999 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-2.1938979999999999 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-1.8382799999999999 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-1.523028 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-1.2435590000000001 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-0.995811 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-0.77618500000000001 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-0.581488 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.40888999999999998 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.25588300000000003 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.120243 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.15116599999999999 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.32666400000000001 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.53041199999999999 Nm"/>
    <point angle="0.034906585039886591 rad" moment="0.76695599999999997 Nm"/>
    <point angle="0.043633231299858237 rad" moment="1.041577 Nm"/>
    <point angle="0.05235987755982989 rad" moment="1.3604019999999999 Nm"/>
    <point angle="0.061086523819801536 rad" moment="1.7305489999999999 Nm"/>
    <point angle="0.069813170079773182 rad" moment="2.1602760000000001 Nm"/>
    <point angle="0.078539816339744828 rad" moment="2.659176 Nm"/>
    <point angle="0.087266462599716474 rad" moment="3.2383829999999998 Nm"/>
    <point angle="0.09599310885968812 rad" moment="3.9108230000000002 Nm"/>
    <point angle="0.10471975511965978 rad" moment="4.6915040000000001 Nm"/>
    <point angle="0.11344640137963143 rad" moment="5.5978490000000001 Nm"/>
    <point angle="0.11693705988362008 rad" moment="6 Nm"/>
  </curve>
  <curve name="model3-discovered.C23.theta">
    <point angle="-0.09599310885968812 rad" moment="-6 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-4.8463940000000001 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-3.8845710000000002 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-3.082649 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-2.4140440000000001 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-1.8565929999999999 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-1.3918159999999999 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-1.0043070000000001 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.68122000000000005 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.41184599999999999 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.187254 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.23369500000000001 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.52554599999999996 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.89002300000000001 Nm"/>
    <point angle="0.034906585039886591 rad" moment="1.345199 Nm"/>
    <point angle="0.043633231299858237 rad" moment="1.913646 Nm"/>
    <point angle="0.05235987755982989 rad" moment="2.6235499999999998 Nm"/>
    <point angle="0.061086523819801536 rad" moment="3.510113 Nm"/>
    <point angle="0.069813170079773182 rad" moment="4.6172959999999996 Nm"/>
    <point angle="0.078539816339744828 rad" moment="6 Nm"/>
  </curve>
  <curve name="model3-discovered.C12.theta">
    <point angle="-0.17453292519943295 rad" moment="-2 Nm"/>
    <point angle="-0.16580627893946132 rad" moment="-1.7798860000000001 Nm"/>
    <point angle="-0.15707963267948966 rad" moment="-1.5807180000000001 Nm"/>
    <point angle="-0.14835298641951802 rad" moment="-1.4005030000000001 Nm"/>
    <point angle="-0.13962634015954636 rad" moment="-1.237439 Nm"/>
    <point angle="-0.1308996938995747 rad" moment="-1.0898920000000001 Nm"/>
    <point angle="-0.12217304763960307 rad" moment="-0.95638500000000004 Nm"/>
    <point angle="-0.11344640137963143 rad" moment="-0.83558399999999999 Nm"/>
    <point angle="-0.10471975511965978 rad" moment="-0.72627799999999998 Nm"/>
    <point angle="-0.09599310885968812 rad" moment="-0.62737500000000002 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-0.537883 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-0.45690700000000001 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-0.38363799999999998 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-0.31734000000000001 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-0.25735200000000003 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-0.203073 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-0.15395800000000001 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.109518 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.069306999999999994 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.032922 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.032922 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.069306999999999994 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.109518 Nm"/>
    <point angle="0.034906585039886591 rad" moment="0.15395800000000001 Nm"/>
    <point angle="0.043633231299858237 rad" moment="0.203073 Nm"/>
    <point angle="0.05235987755982989 rad" moment="0.25735200000000003 Nm"/>
    <point angle="0.061086523819801536 rad" moment="0.31734000000000001 Nm"/>
    <point angle="0.069813170079773182 rad" moment="0.38363799999999998 Nm"/>
    <point angle="0.078539816339744828 rad" moment="0.45690700000000001 Nm"/>
    <point angle="0.087266462599716474 rad" moment="0.537883 Nm"/>
    <point angle="0.09599310885968812 rad" moment="0.62737500000000002 Nm"/>
    <point angle="0.10471975511965978 rad" moment="0.72627799999999998 Nm"/>
    <point angle="0.11344640137963143 rad" moment="0.83558399999999999 Nm"/>
    <point angle="0.12217304763960307 rad" moment="0.95638500000000004 Nm"/>
    <point angle="0.1308996938995747 rad" moment="1.0898920000000001 Nm"/>
    <point angle="0.13962634015954636 rad" moment="1.237439 Nm"/>
    <point angle="0.14835298641951802 rad" moment="1.4005030000000001 Nm"/>
    <point angle="0.15707963267948966 rad" moment="1.5807180000000001 Nm"/>
    <point angle="0.16580627893946132 rad" moment="1.7798860000000001 Nm"/>
    <point angle="0.17453292519943295 rad" moment="2 Nm"/>
  </curve>
  <curve name="model3-discovered.C01.theta">
    <point angle="-0.21816615649929119 rad" moment="-2 Nm"/>
    <point angle="-0.20943951023931956 rad" moment="-1.822165 Nm"/>
    <point angle="-0.2007128639793479 rad" moment="-1.6580029999999999 Nm"/>
    <point angle="-0.19198621771937624 rad" moment="-1.5064630000000001 Nm"/>
    <point angle="-0.18325957145940461 rad" moment="-1.366573 Nm"/>
    <point angle="-0.17453292519943295 rad" moment="-1.237439 Nm"/>
    <point angle="-0.16580627893946132 rad" moment="-1.118233 Nm"/>
    <point angle="-0.15707963267948966 rad" moment="-1.0081910000000001 Nm"/>
    <point angle="-0.14835298641951802 rad" moment="-0.90661099999999994 Nm"/>
    <point angle="-0.13962634015954636 rad" moment="-0.81284000000000001 Nm"/>
    <point angle="-0.1308996938995747 rad" moment="-0.72627799999999998 Nm"/>
    <point angle="-0.12217304763960307 rad" moment="-0.64637199999999995 Nm"/>
    <point angle="-0.11344640137963143 rad" moment="-0.57260900000000003 Nm"/>
    <point angle="-0.10471975511965978 rad" moment="-0.50451800000000002 Nm"/>
    <point angle="-0.09599310885968812 rad" moment="-0.44166100000000003 Nm"/>
    <point angle="-0.087266462599716474 rad" moment="-0.38363799999999998 Nm"/>
    <point angle="-0.078539816339744828 rad" moment="-0.33007500000000001 Nm"/>
    <point angle="-0.069813170079773182 rad" moment="-0.28062999999999999 Nm"/>
    <point angle="-0.061086523819801536 rad" moment="-0.234987 Nm"/>
    <point angle="-0.05235987755982989 rad" moment="-0.192853 Nm"/>
    <point angle="-0.043633231299858237 rad" moment="-0.15395800000000001 Nm"/>
    <point angle="-0.034906585039886591 rad" moment="-0.11805400000000001 Nm"/>
    <point angle="-0.026179938779914945 rad" moment="-0.084911 Nm"/>
    <point angle="-0.017453292519943295 rad" moment="-0.054315000000000002 Nm"/>
    <point angle="-0.0087266462599716477 rad" moment="-0.026072000000000001 Nm"/>
    <point angle="0 rad" moment="0 Nm"/>
    <point angle="0.0087266462599716477 rad" moment="0.026072000000000001 Nm"/>
    <point angle="0.017453292519943295 rad" moment="0.054315000000000002 Nm"/>
    <point angle="0.026179938779914945 rad" moment="0.084911 Nm"/>
    <point angle="0.034906585039886591 rad" moment="0.11805400000000001 Nm"/>
    <point angle="0.043633231299858237 rad" moment="0.15395800000000001 Nm"/>
    <point angle="0.05235987755982989 rad" moment="0.192853 Nm"/>
    <point angle="0.061086523819801536 rad" moment="0.234987 Nm"/>
    <point angle="0.069813170079773182 rad" moment="0.28062999999999999 Nm"/>
    <point angle="0.078539816339744828 rad" moment="0.33007500000000001 Nm"/>
    <point angle="0.087266462599716474 rad" moment="0.38363799999999998 Nm"/>
    <point angle="0.09599310885968812 rad" moment="0.44166100000000003 Nm"/>
    <point angle="0.10471975511965978 rad" moment="0.50451800000000002 Nm"/>
    <point angle="0.11344640137963143 rad" moment="0.57260900000000003 Nm"/>
    <point angle="0.12217304763960307 rad" moment="0.64637199999999995 Nm"/>
    <point angle="0.1308996938995747 rad" moment="0.72627799999999998 Nm"/>
    <point angle="0.13962634015954636 rad" moment="0.81284000000000001 Nm"/>
    <point angle="0.14835298641951802 rad" moment="0.90661099999999994 Nm"/>
    <point angle="0.15707963267948966 rad" moment="1.0081910000000001 Nm"/>
    <point angle="0.16580627893946132 rad" moment="1.118233 Nm"/>
    <point angle="0.17453292519943295 rad" moment="1.237439 Nm"/>
    <point angle="0.18325957145940461 rad" moment="1.366573 Nm"/>
    <point angle="0.19198621771937624 rad" moment="1.5064630000000001 Nm"/>
    <point angle="0.2007128639793479 rad" moment="1.6580029999999999 Nm"/>
    <point angle="0.20943951023931956 rad" moment="1.822165 Nm"/>
    <point angle="0.21816615649929119 rad" moment="2 Nm"/>
  </curve>
  <joint name="C67" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C67.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad" q0="0.045820440044412838 rad">
        <rom min="-0.11824050964305415 rad" k_lo="36480.284864115914 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.17846546319598189 rad" k_hi="46453.611855370022 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <joint name="C56" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C56.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad" q0="0.045820440044412838 rad">
        <rom min="-0.14791110692695775 rad" k_lo="31937.792501564989 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.20115474347190815 rad" k_hi="38439.07118404151 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <joint name="C45" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C45.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad" q0="0.045820440044412838 rad">
        <rom min="-0.14791110692695775 rad" k_lo="31937.792501564989 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.20115474347190815 rad" k_hi="38439.07118404151 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <joint name="C34" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C34.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad" q0="0.045820440044412838 rad">
        <rom min="-0.099041887871116521 rad" k_lo="41577.115860180471 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.1627574999280329 rad" k_hi="51827.612168191503 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <joint name="C23" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C23.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad" q0="0.045820440044412838 rad">
        <rom min="-0.050172668815275281 rad" k_lo="59468.850618696553 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.12436025638415767 rad" k_hi="71278.944133329933 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <joint name="C12" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C12.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad">
        <rom min="-0.17453292519943295 rad" k_lo="11346.964721996756 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.17453292519943295 rad" k_hi="11346.964721996756 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <joint name="C01" group="spine">
      <dof name="theta" mode="spring" law="curve" curve="model3-discovered.C01.theta" scale="4.4986210442426682" damping="1.4896902673401404 Nm.s/rad">
        <rom min="-0.21816615649929119 rad" k_lo="9167.4653649304146 Nm/rad" damping_lo="1.4896902673401404 Nm.s/rad" max="0.21816615649929119 rad" k_hi="9167.4653649304146 Nm/rad" damping_hi="1.4896902673401404 Nm.s/rad"/>
      </dof>
  </joint>
  <halter body="C0" mode="split" chin_fraction="0.20000000000000001" chin="-0.050000000000000003 1.2 m" occiput="-0.245 1.2550000000000001 m" apex="-0.14000000000000001 1.55 m"/>
  <muscle name="follower" preload="0 N" gain="0.58828903143641553">
    <via body="C0" at="-0.185 1.2600000000000002 m"/>
    <via body="C1" at="-0.185 1.2400000000000002 m"/>
    <via body="C2" at="-0.185 1.2202000000000002 m"/>
    <via body="C3" at="-0.185 1.2019000000000002 m"/>
    <via body="C4" at="-0.185 1.1842000000000001 m"/>
    <via body="C5" at="-0.185 1.1669 m"/>
    <via body="C6" at="-0.185 1.1494 m"/>
    <via body="C7" at="-0.185 1.1399999999999999 m"/>
  </muscle>
</traction>
