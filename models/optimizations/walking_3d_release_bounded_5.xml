<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 31 (the release through a bounded hold, step 5 of 5; docs/walking.md,
     "Stages 26-31"): the hold bounded at 10.24 N and 5.12 N m, pulled on at 8.192 N and
     4.096 N m; from stage 30's best, seed 40 (release_bounded.py). Its starts are the previous stage's best values; every other value is
     walking_planar_converged.xml's (the stages tune the same 30 keys, so the evaluations are
     those of the stage's own baked file, checked byte for byte on stage 31's best). Measured
     2026-12-18: its best (models/scenarios/walking_assisted.xml) walks 20 s at 10.24 / 5.12
     and falls at 3.42 s at 8.192 / 4.096. Two more stages at 8.192 / 4.096 (seeds 50, 51)
     found nothing better (their best falls at 8.51 s): the release stops here. -->
<vibwalk_optimization name="walking_3d_release_bounded_5" version="1">
  <scenario file="../scenarios/walking_planar_converged.xml" duration="20"/>
  <set key="test.sagittal_plane" value="true"/>
  <set key="test.sagittal_plane.max_force" value="10.24"/>
  <set key="test.sagittal_plane.max_torque" value="5.12"/>
  <set key="substep" value="0.0005"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.* joint.ankle_?.flex.torque.limit"/>
  <parameter key="controller.walking.HAB_3_PG" start="4.806660495864305" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="1.1217798491953193" sigma="0.09" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="1.9706198077185704" sigma="0.21" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="1.8853817346563204" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.16941168024884576" sigma="0.06" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="0.34180975407176567" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="88.19529790393446" sigma="0.6" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="6.5095069924678395" sigma="0.9" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="4.353468132078374" sigma="2.4" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="3.601258430673646" sigma="0.45" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="62.71328093185214" sigma="0.15" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="4.706570573691799" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-0.19531115402322322" sigma="0.15" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="12.682530096488621" sigma="0.15" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="133.55052893069276" sigma="0.3" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="167.3788617516208" sigma="0.15" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="164.64831782390382" sigma="0.15" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="80.78248125123925" sigma="0.225" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.290394077387652" sigma="0.0225" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="1.7567533682162557" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="1.3836640957617439" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="3.611502870288092" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="2.051355659194724" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="4.048173819503264" sigma="0.045" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="3.7972388200298366" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.3743240748259982" sigma="0.0225" min="0" max="5"/>
  <parameter key="initial.root.vx" start="1.1833997288312976" sigma="0.0075" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="-0.10883751250297914" sigma="0.03" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="0.02408651907315794" sigma="0.6" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="-2.5213425011244928" sigma="0.6" min="-10" max="10"/>
  <variants combine="mean" nominal="true">
    <variant name="pull">
      <set key="test.sagittal_plane" value="true"/>
      <set key="test.sagittal_plane.max_force" value="8.192"/>
      <set key="test.sagittal_plane.max_torque" value="4.096"/>
    </variant>
  </variants>
  <objective fall_cost="1e6">
    <term channel="com.x" stat="final" weight="-10"/>
    <term channel="com.z" stat="max_abs" weight="10"/>
    <term channel="joint.ankle_?.flex.torque.limit" stat="max_abs" weight="0.5"/>
    <term measure="walking.speed.mean" target="1.25" weight="2000"/>
    <term measure="walking.cadence.mean" target="105" weight="0.2"/>
    <term measure="walking.step_width.mean" target="0.10" weight="10000"/>
  </objective>
  <cmaes population="16" generations="16" seed="40" restarts="0"/>
</vibwalk_optimization>
