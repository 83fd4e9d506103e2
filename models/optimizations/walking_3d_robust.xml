<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 16, stage 10: robust. Stage 9 (walking_3d_fine.xml, its output in
     results/walking_3d_fine) walks its 20 s at 0.5 ms and falls at 34.7 s there, but at
     10.5 s at 1 ms, 8.2 s at 0.25 ms and 14.2 s with 1% motor noise: it fits one
     trajectory. Each candidate here runs three times (docs/optimization.md, "Robust
     evaluation"): nominal (0.5 ms), at 0.25 ms, and with 1% motor noise (seed 1); its cost is
     the worst of the three. Same parameters, step sizes and cost as stage 9. Run once
     (2026-12-17) and stopped after 10 of its 20 generations: docs/walking.md, "Stages 4-12". -->
<vibwalk_optimization name="walking_3d_robust" version="1">
  <scenario file="../../results/walking_3d_fine/best.xml" duration="20"/>
  <set key="substep" value="0.0005"/>
  <set key="test.sagittal_plane" value="false"/>
  <set key="platform.size.z" value="4"/>
  <set key="snapshots.times" value=""/>
  <set key="record.rate" value="10"/>
  <set key="record.channels" value="com.*"/>
  <parameter key="controller.walking.HAB_3_PG" start="6.565912118461205" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAB_3_DG" start="1.276429108911425" sigma="0.09" min="0" max="3"/>
  <parameter key="controller.walking.HAB_6_PG" start="0.7085513710147955" sigma="0.21" min="0" max="10"/>
  <parameter key="controller.walking.HAD_3_PG" start="5.924963043855257" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.HAD_3_DG" start="0.9356753208072492" sigma="0.06" min="0" max="3"/>
  <parameter key="controller.walking.HAD_6_PG" start="2.884646504680316" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.c0_f" start="78.70537861225917" sigma="0.6" min="70" max="100"/>
  <parameter key="controller.walking.cv_f" start="8.278596151444903" sigma="0.9" min="0" max="30"/>
  <parameter key="controller.walking.cd_f" start="-11.335588594568577" sigma="2.4" min="-50" max="80"/>
  <parameter key="controller.walking.theta_tgt_f" start="-0.7381072312096363" sigma="0.45" min="-10" max="10"/>
  <parameter key="controller.walking.c0" start="70.12417889891472" sigma="0.6" min="50" max="80"/>
  <parameter key="controller.walking.cv" start="11.17382057041182" sigma="0.3" min="0" max="15"/>
  <parameter key="controller.walking.theta_tgt" start="-1.4777594436014951" sigma="0.6" min="-10" max="20"/>
  <parameter key="controller.walking.alpha_delta" start="12.717188777500876" sigma="0.6" min="0" max="25"/>
  <parameter key="controller.walking.knee_sw_tgt" start="125.50102683262108" sigma="1.2" min="110" max="160"/>
  <parameter key="controller.walking.knee_tgt" start="173.89160411763842" sigma="0.6" min="150" max="180"/>
  <parameter key="controller.walking.knee_off_st" start="170.3882720457948" sigma="0.6" min="155" max="180"/>
  <parameter key="controller.walking.ankle_tgt" start="76.31699740251396" sigma="0.9" min="60" max="100"/>
  <parameter key="controller.walking.VAS_1_FG" start="4.29571659001488" sigma="0.09" min="0.3" max="5"/>
  <parameter key="controller.walking.SOL_1_FG" start="0.6032599149944049" sigma="0.06" min="0.1" max="3"/>
  <parameter key="controller.walking.GAS_2_FG" start="0.3323407253708833" sigma="0.06" min="0.1" max="3"/>
  <parameter key="controller.walking.GLU_3_PG" start="1.7053375925310184" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.HFL_3_PG" start="6.656771994376008" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.HFL_6_PG" start="7.88465325977301" sigma="0.18" min="0" max="10"/>
  <parameter key="controller.walking.GLU_6_PG" start="2.5870942452605292" sigma="0.15" min="0" max="10"/>
  <parameter key="controller.walking.TA_5_PG" start="1.1550754170579778" sigma="0.09" min="0" max="5"/>
  <parameter key="initial.root.vx" start="0.7053802511538264" sigma="0.03" min="0.5" max="1.6"/>
  <parameter key="initial.root.vz" start="-0.3244250846363658" sigma="0.03" min="-0.4" max="0.4"/>
  <parameter key="initial.hip_l.abd" start="1.7370023822221805" sigma="0.6" min="-10" max="10"/>
  <parameter key="initial.hip_r.abd" start="-1.677221905743161" sigma="0.6" min="-10" max="10"/>
  <variants combine="max" nominal="true">
    <variant name="quarter"><set key="substep" value="0.00025"/></variant>
    <variant name="noise1">
      <set key="noise.excitation" value="0.01"/>
      <set key="noise.seed" value="1"/>
    </variant>
  </variants>
  <objective fall_cost="1e6">
    <term channel="com.x" stat="final" weight="-10"/>
    <term channel="com.z" stat="max_abs" weight="10"/>
  </objective>
  <cmaes population="16" generations="20" seed="1" restarts="0"/>
</vibwalk_optimization>
