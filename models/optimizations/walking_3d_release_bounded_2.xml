<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 28 (the release through a bounded hold, step 2 of 5; docs/walking.md,
     "Stages 26-31"): the hold bounded at 20 N and 10 N m, pulled on by a variant at 10 N and
     5 N m; from stage 27's best (walking_3d_release_bounded.xml). Its starts are the previous stage's best values; every other value is
     walking_planar_converged.xml's (the stages tune the same 30 keys, so the evaluations are
     those of the stage's own baked file, checked byte for byte on stage 31's best). Measured
     2026-12-18: 193 evaluations (387 runs) in about 5 min; its best walks 20 s at 20 / 10 and
     falls at 10.46, 4.46 and 3.54 s at 15 / 7.5, 12 / 6 and 10 / 5 (0.5 ms). -->
<vibwalk_optimization name="walking_3d_release_bounded_2" version="1">
  <scenario file="../scenarios/walking_planar_converged.xml" duration="20"/>
  <set key="test.sagittal_plane" value="true"/>
  <set key="test.sagittal_plane.max_force" value="20"/>
  <set key="test.sagittal_plane.max_torque" value="10"/>
  <set key="substep" value="0.0005"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.* joint.ankle_?.flex.torque.limit"/>
  <parameter key="controller.walking.HAB_3_PG" start="2.991562110834149" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="0.9629765599630029" sigma="0.09" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="2.1705400366086387" sigma="0.21" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="2.468845417191269" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.11384142908832287" sigma="0.06" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="0.6114650886032134" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="89.95872237213929" sigma="0.6" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="5.3831634495977605" sigma="0.9" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="-3.5042198324180642" sigma="2.4" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="3.049699848273943" sigma="0.45" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="62.097576634111135" sigma="0.15" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="4.669568987679627" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-0.4138234267257863" sigma="0.15" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="12.814354905246253" sigma="0.15" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="131.89308094985097" sigma="0.3" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="167.51085406852903" sigma="0.15" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="165.44921538670792" sigma="0.15" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="80.35502315055724" sigma="0.225" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.381125120943615" sigma="0.0225" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="1.7238577152684145" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="1.3777087723444805" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="3.6994133659464694" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="2.0453890935649297" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="4.1344091776878145" sigma="0.045" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="3.7324178697160235" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.358002903570921" sigma="0.0225" min="0" max="5"/>
  <parameter key="initial.root.vx" start="1.1738936537305482" sigma="0.0075" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="-0.13526441859767718" sigma="0.03" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="0.5913942099884099" sigma="0.6" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="-1.8038654507999294" sigma="0.6" min="-10" max="10"/>
  <variants combine="mean" nominal="true">
    <variant name="bound10_5">
      <set key="test.sagittal_plane.max_force" value="10"/>
      <set key="test.sagittal_plane.max_torque" value="5"/>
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
  <cmaes population="16" generations="12" seed="28" restarts="0"/>
</vibwalk_optimization>
