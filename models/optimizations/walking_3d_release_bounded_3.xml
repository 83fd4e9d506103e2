<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 29 (the release through a bounded hold, step 3 of 5; docs/walking.md,
     "Stages 26-31"): the hold bounded at 16 N and 8 N m, pulled on by a variant at 12.8 N and
     6.4 N m; from stage 28's best. Written by scripts/walking/release_bounded.py (--force 16
     --torque 8 --factor 0.8 --generations 16 --seed 30). Its starts are the previous stage's best values; every other value is
     walking_planar_converged.xml's (the stages tune the same 30 keys, so the evaluations are
     those of the stage's own baked file, checked byte for byte on stage 31's best). Measured 2026-12-18:
     its best walks 20 s at neither bound. -->
<vibwalk_optimization name="walking_3d_release_bounded_3" version="1">
  <scenario file="../scenarios/walking_planar_converged.xml" duration="20"/>
  <set key="test.sagittal_plane" value="true"/>
  <set key="test.sagittal_plane.max_force" value="16"/>
  <set key="test.sagittal_plane.max_torque" value="8"/>
  <set key="substep" value="0.0005"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.* joint.ankle_?.flex.torque.limit"/>
  <parameter key="controller.walking.HAB_3_PG" start="4.107723560085099" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="1.0179562845860188" sigma="0.09" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="2.2798626056537694" sigma="0.21" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="2.668336325748977" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.06314904183209687" sigma="0.06" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="0.36573206403130976" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="89.53013525304804" sigma="0.6" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="7.064113791129356" sigma="0.9" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="-4.271854690140261" sigma="2.4" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="3.6779548353410485" sigma="0.45" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="62.032292666194266" sigma="0.15" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="4.891649673916727" sigma="0.075" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-0.2287142056098159" sigma="0.15" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="12.870714026221163" sigma="0.15" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="132.79370439315147" sigma="0.3" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="167.60143155984585" sigma="0.15" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="165.04770136003037" sigma="0.15" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="80.43153223587542" sigma="0.225" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.339572795258793" sigma="0.0225" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="1.7044462481918772" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="1.3896856480694195" sigma="0.015" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="3.631428377091999" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="2.110649631798117" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="4.108067739156697" sigma="0.045" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="3.777004509527199" sigma="0.0375" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.3666941001130866" sigma="0.0225" min="0" max="5"/>
  <parameter key="initial.root.vx" start="1.1803953797339597" sigma="0.0075" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="-0.1728186146237671" sigma="0.03" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="0.41071301969342827" sigma="0.6" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="-0.7226576615336329" sigma="0.6" min="-10" max="10"/>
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
  <cmaes population="16" generations="16" seed="30" restarts="0"/>
</vibwalk_optimization>
