<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 26: the planar walker (walking_planar.xml, the pelvis held in the sagittal
     plane) re-tuned on the converged contact (platform.contact_damping 2000 N s/m at 0.5 ms,
     stage 23's reason, docs/walking.md) with issue 16's speed and cadence targets, as the first
     step of a release through a bounded hold (test.sagittal_plane.max_force and .max_torque).
     Measured reason: walking_planar.xml itself falls at 4.2 s at 0.5 ms on 2000 N s/m (it was
     tuned at 1 ms on 5000). Stage 2's parameters and bounds (walking_planar.xml), its step
     sizes x 0.5, 20 s runs; variants: nominal and 0.25 ms. Measured 2026-12-18: 193
     evaluations (387 runs) in 18 min on 2 threads; best cost -190.75 (start 896386: a fall);
     baked into models/scenarios/walking_planar_converged.xml, whose header gives its gait. -->
<vibwalk_optimization name="walking_planar_converged" version="1">
  <scenario file="../scenarios/walking_planar.xml" duration="20"/>
  <set key="test.sagittal_plane" value="true"/>
  <set key="substep" value="0.0005"/>
  <set key="platform.contact_damping" value="2000"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="100"/>
  <set key="record.channels" value="com.*"/>
  <parameter key="controller.walking.VAS_1_FG" start="3.6632261215328388" sigma="0.2" min="0.3" max="5"/>
  <parameter key="controller.walking.VAS_2_PG" start="0.5629545062770921" sigma="0.2" min="0" max="4"/>
  <parameter key="controller.walking.knee_off_st" start="167.98954883683376" sigma="1.5" min="155" max="180"/>
  <parameter key="controller.walking.SOL_1_FG" start="1.4739154224199131" sigma="0.15" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="1.0418181685869345" sigma="0.15" min="0.1" max="3"/>
  <parameter key="controller.walking.TA_5_PG" start="1.2712452062052169" sigma="0.2" min="0" max="5"/>
  <parameter key="controller.walking.theta_tgt" start="0.9861331269598814" sigma="1.5" min="-10" max="20"/>
  <parameter key="controller.walking.GLU_3_PG" start="3.8671115607471465" sigma="0.25" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="2.72062602713002" sigma="0.3" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="5.428872382766414" sigma="0.4" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="4.046802438678721" sigma="0.4" min="0" max="10"/>
  <parameter key="controller.walking.BFSH_7_PG" start="0.15345080706239295" sigma="0.15" min="0" max="4"/>
  <parameter key="controller.walking.knee_sw_tgt" start="130.0306463618972" sigma="2.5" min="110" max="165"/>
  <parameter key="controller.walking.knee_tgt" start="168.3359520331555" sigma="1.5" min="150" max="180"/>
  <parameter key="controller.walking.alpha_delta" start="13.63887171675557" sigma="1" min="0" max="25"/>
  <parameter key="controller.walking.c0" start="58.23607530647376" sigma="1.5" min="50" max="85"/>
  <parameter key="controller.walking.cv" start="4.231707957176869" sigma="1" min="0" max="15"/>
  <parameter key="initial.root.vx" start="1.1895574564902949" sigma="0.1" min="0.5" max="1.6"/>
  <parameter key="initial_rate.hip_r.flex" start="17.794912191538653" sigma="30" min="-150" max="300"/>
  <parameter key="initial_rate.knee_r.flex" start="73.8035232314271" sigma="30" min="-300" max="300"/>
  <variants combine="mean" nominal="true">
    <variant name="quarter_substep">
      <set key="substep" value="0.00025"/>
    </variant>
  </variants>
  <!-- a fall always worse; then the distance (-10 per m), and the targets: (speed -
       1.25 m/s)^2 x 2000 and (cadence - 105 steps/min)^2 x 0.2 (issue 16's ranges' middles; the weights make
       1.1 m/s and 90 steps/min, the walkers' usual misses, cost the same: 45 each) -->
  <objective fall_cost="1e6">
    <term channel="com.x" stat="final" weight="-10"/>
    <term measure="walking.speed.mean" target="1.25" weight="2000"/>
    <term measure="walking.cadence.mean" target="105" weight="0.2"/>
  </objective>
  <cmaes population="16" generations="12" seed="26" restarts="0"/>
</vibwalk_optimization>
