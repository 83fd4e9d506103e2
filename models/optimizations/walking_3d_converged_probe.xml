<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 17, stage 32: the converged walker tuned to bear a small load. Stage 23's set-up
     (walking_3d_converged.xml: 30 parameters, step sizes x 0.25, 20 s at 0.5 ms, contact
     damping 2000 N s/m) from walking_converged.xml's values, with five variants: nominal,
     0.25 ms, 1% noise (seed 4), and a damper on the pelvis (the bounded hold,
     test.sagittal_plane.max_force and .max_torque) of 3 N / 3 N m and of 10 N / 0 N m.
     Measured reason: walking_converged.xml falls under these at 12.67 and 11.49 s at 0.25 ms
     (docs/walking.md, "Stages 26-31"). Measured 2026-12-18: 161 evaluations (806 runs) in
     about 12 min on 2 threads; the first all-five walker in generation 3 (cost -155.77). Its
     best: models/scenarios/walking_probe.xml, whose header gives what it walks. -->
<vibwalk_optimization name="walking_3d_converged_probe" version="1">
  <scenario file="../scenarios/walking_converged.xml" duration="20"/>
  <set key="test.sagittal_plane" value="false"/>
  <!-- tuned at 0.5 ms (walking_converged.xml itself runs at 0.25 ms; set after stage 23) -->
  <set key="substep" value="0.0005"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.* joint.ankle_?.flex.torque.limit"/>
  <parameter key="controller.walking.HAB_3_PG" start="4.492963998685487" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="0.6751327058802804" sigma="0.0225" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="0.7973551837453764" sigma="0.0525" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="3.958376341515887" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.8197148668422802" sigma="0.015" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="1.7231258167266403" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="76.91268612533574" sigma="0.15" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="12.012473500071962" sigma="0.225" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="-13.138241281026898" sigma="0.6" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="-0.15505452106122114" sigma="0.1125" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="73.13580411402515" sigma="0.15" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="12.567470827232842" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-0.7174939486395697" sigma="0.15" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="10.72051471442294" sigma="0.15" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="127.98841470753315" sigma="0.3" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="173.93561074849205" sigma="0.15" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="170.46474058052" sigma="0.15" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="73.06455391856014" sigma="0.225" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.718631079402329" sigma="0.0225" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="0.8296145925774476" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="0.5587203700301885" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="1.8487945478264798" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="6.976481369685425" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="8.251270758091778" sigma="0.045" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="2.2370481546574226" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.6103887142065398" sigma="0.0225" min="0" max="5"/>
  <parameter key="initial.root.vx" start="0.6267702498347636" sigma="0.0075" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="-0.38697381808837367" sigma="0.0075" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="3.4094780619826808" sigma="0.15" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="-1.913178693476196" sigma="0.15" min="-10" max="10"/>
  <variants combine="mean" nominal="true">
    <variant name="quarter_substep">
      <set key="substep" value="0.00025"/>
    </variant>
    <variant name="noise4">
      <set key="noise.excitation" value="0.01"/>
      <set key="noise.seed" value="4"/>
    </variant>
    <variant name="damper3_3">
      <set key="test.sagittal_plane" value="true"/>
      <set key="test.sagittal_plane.max_force" value="3"/>
      <set key="test.sagittal_plane.max_torque" value="3"/>
    </variant>
    <variant name="damper10_0">
      <set key="test.sagittal_plane" value="true"/>
      <set key="test.sagittal_plane.max_force" value="10"/>
      <set key="test.sagittal_plane.max_torque" value="0"/>
    </variant>
  </variants>
  <objective fall_cost="1e6">
    <term channel="com.x" stat="final" weight="-10"/>
    <term channel="com.z" stat="max_abs" weight="10"/>
    <term channel="joint.ankle_?.flex.torque.limit" stat="max_abs" weight="0.5"/>
  </objective>
  <cmaes population="16" generations="10" seed="32" restarts="0"/>
</vibwalk_optimization>

