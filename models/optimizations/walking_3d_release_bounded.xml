<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 27 (the release through a bounded hold, step 1 of 5; docs/walking.md,
     "Stages 26-31"): stage 26's planar walker (walking_planar_converged.xml) into 3D. The hold
     resists the pelvis' lateral velocity and roll and yaw rates up to 50 N and 25 N m
     (test.sagittal_plane.max_force, .max_torque; docs/walking.md, "A bounded hold"); a
     variant at 20 N and 10 N m pulls towards the next step. Measured reason for the bounds:
     untuned, the walker walks 20 s at 100 N / 50 N m but falls at 6.28 s at 50 / 25, 1.75 s
     at 20 / 10 and 1.40 s unheld (0.5 ms). Stage 23's 30 parameters and bounds
     (walking_3d_converged.xml) from stage 26's values; the frontal law's and the frontal
     start's step sizes x 8 of stage 23's (they start at the published initial set), the
     rest x 1. 20 s at 0.5 ms on 2000 N s/m. Measured 2026-12-18: 193 evaluations (387 runs)
     in about 6 min on 2 threads; its best walks 20 s at 50 / 25 and 35 / 17.5 (1.15 and
     1.11 m/s) and falls at 17.48 s at 20 / 10 and 2.32 s at 10 / 5. -->
<vibwalk_optimization name="walking_3d_release_bounded" version="1">
  <scenario file="../scenarios/walking_planar_converged.xml" duration="20"/>
  <set key="test.sagittal_plane" value="true"/>
  <set key="test.sagittal_plane.max_force" value="50"/>
  <set key="test.sagittal_plane.max_torque" value="25"/>
  <set key="substep" value="0.0005"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.* joint.ankle_?.flex.torque.limit"/>
  <parameter key="controller.walking.HAB_3_PG" start="2" sigma="0.6" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="0.3" sigma="0.18" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="2" sigma="0.42" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="2" sigma="0.6" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.3" sigma="0.12" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="2" sigma="0.3" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="90" sigma="1.2" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="5" sigma="1.8" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="0" sigma="4.8" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="0" sigma="0.9" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="61.550855546623616" sigma="0.15" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="4.612405845891294" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-0.015001483400644" sigma="0.15" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="12.591684659571637" sigma="0.15" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="131.09396854567666" sigma="0.3" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="167.88766491214793" sigma="0.15" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="165.4755842804866" sigma="0.15" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="80.2039609102883" sigma="0.225" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.341056373727525" sigma="0.0225" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="1.7028523300262557" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="1.4047647041406806" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="3.7605635619430373" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="2.0275524747081826" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="4.132415935150022" sigma="0.045" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="3.7524123762860406" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.3635106658595042" sigma="0.0225" min="0" max="5"/>
  <parameter key="initial.root.vx" start="1.1769972632083172" sigma="0.0075" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="0" sigma="0.06" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="0" sigma="1.2" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="0" sigma="1.2" min="-10" max="10"/>
  <variants combine="mean" nominal="true">
    <variant name="bound20_10">
      <set key="test.sagittal_plane.max_force" value="20"/>
      <set key="test.sagittal_plane.max_torque" value="10"/>
    </variant>
  </variants>
  <!-- a fall always worse; the distance (-10 per m) and the lateral drift (10 per m); issue
       16's targets: (speed - 1.25 m/s)^2 x 2000, (cadence - 105 steps/min)^2 x 0.2, (step
       width - 0.10 m)^2 x 10000 -->
  <objective fall_cost="1e6">
    <term channel="com.x" stat="final" weight="-10"/>
    <term channel="com.z" stat="max_abs" weight="10"/>
    <term channel="joint.ankle_?.flex.torque.limit" stat="max_abs" weight="0.5"/>
    <term measure="walking.speed.mean" target="1.25" weight="2000"/>
    <term measure="walking.cadence.mean" target="105" weight="0.2"/>
    <term measure="walking.step_width.mean" target="0.10" weight="10000"/>
  </objective>
  <cmaes population="16" generations="12" seed="27" restarts="0"/>
</vibwalk_optimization>
