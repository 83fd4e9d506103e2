<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 30 (the release through a bounded hold, step 4 of 5; docs/walking.md,
     "Stages 26-31"): stage 29 again (16 N and 8 N m, pulled on at 12.8 N and 6.4 N m) from
     stage 29's best, seed 31 (release_bounded.py's next stage). Its starts are the previous stage's best values; every other value is
     walking_planar_converged.xml's (the stages tune the same 30 keys, so the evaluations are
     those of the stage's own baked file, checked byte for byte on stage 31's best). Measured
     2026-12-18: its best walks 20 s at 12.8 / 6.4 but falls at 12.12 s at 16 / 8, and within
     2.7-4.5 s at 10, 8, 6, 4, 2 and 1 N (half that in N m). -->
<vibwalk_optimization name="walking_3d_release_bounded_4" version="1">
  <scenario file="../scenarios/walking_planar_converged.xml" duration="20"/>
  <set key="test.sagittal_plane" value="true"/>
  <set key="test.sagittal_plane.max_force" value="16"/>
  <set key="test.sagittal_plane.max_torque" value="8"/>
  <set key="substep" value="0.0005"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.* joint.ankle_?.flex.torque.limit"/>
  <parameter key="controller.walking.HAB_3_PG" start="4.518183766507991" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="1.0670291970891617" sigma="0.09" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="2.0791690625035057" sigma="0.21" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="2.1727861578063563" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.20296139855399925" sigma="0.06" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="0.2445797933118408" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="88.70058351856152" sigma="0.6" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="7.6646982789053455" sigma="0.9" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="1.5315569885805358" sigma="2.4" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="3.7527323737000606" sigma="0.45" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="62.566551705322404" sigma="0.15" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="4.881212329967182" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-0.24540395044327876" sigma="0.15" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="12.744789851419702" sigma="0.15" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="133.62375015785452" sigma="0.3" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="167.321786597206" sigma="0.15" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="164.6297683813203" sigma="0.15" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="80.74756850813391" sigma="0.225" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.303863449191654" sigma="0.0225" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="1.7339488827471057" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="1.4018202817557868" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="3.5771258722501527" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="2.039210708517563" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="4.057061784432902" sigma="0.045" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="3.8039658852966376" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.380505423365568" sigma="0.0225" min="0" max="5"/>
  <parameter key="initial.root.vx" start="1.1740080447278967" sigma="0.0075" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="-0.13033670322332225" sigma="0.03" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="0.12249005196442936" sigma="0.6" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="-2.4623615965891736" sigma="0.6" min="-10" max="10"/>
  <variants combine="mean" nominal="true">
    <variant name="pull">
      <set key="test.sagittal_plane" value="true"/>
      <set key="test.sagittal_plane.max_force" value="12.8"/>
      <set key="test.sagittal_plane.max_torque" value="6.4"/>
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
  <cmaes population="16" generations="16" seed="31" restarts="0"/>
</vibwalk_optimization>
