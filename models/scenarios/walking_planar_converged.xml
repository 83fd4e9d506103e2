<?xml version="1.0" encoding="UTF-8"?>
<!-- The planar walker on the converged contact (issue 16, stage 26): walking_planar.xml (the
     pelvis held in the sagittal plane, test.sagittal_plane, a test option) re-tuned on
     platform.contact_damping 2000 N s/m at 0.5 ms (stage 23's reason, docs/walking.md), with
     issue 16's speed and cadence targets in the cost. Measured reason for the re-tune:
     walking_planar.xml itself falls at 4.2 s at 0.5 ms on 2000 N s/m.
     Its tuned values (17 gains and targets, 3 start-state values) are the best of
     models/optimizations/walking_planar_converged.xml, run 2026-12-18 on this machine (193
     evaluations, 387 runs, 18 min on 2 threads), baked by scripts/walking/bake_best.py:
       PYTHONPATH=build/python /usr/bin/python3 -m vibwalk.optimize \
           models/optimizations/walking_planar_converged.xml --out results/s26
     Measured (60 s, planar): no fall at 0.5, 0.25 and 0.125 ms; 1.139, 1.141, 1.141 m/s,
     steps 0.668 m, cadence 97.8-97.9 steps/min, width 0.186 m (the hips' spacing: the pelvis
     is held). In 3D (test.sagittal_plane=false) it falls at 1.4 s: the start of the release
     through a bounded hold (docs/walking.md, "Stages 26-29"). Every other value is
     walking_planar.xml's. -->
<vibwalk_scenario name="walking_planar_converged" version="1">
  <model file="../deleva_male_walking.xml"/>
  <simulation duration="60" substep="0.001" solver="newton_raphson" activation_integrator="exact"/>
  <root mode="free"/>
  <!-- PD torques (delayed by controller.walking.pd_delay) only where no muscle acts: trunk,
       neck, head and arms; law, mobility and gains as the standing study's base case
       (standing_hab_had.xml). The walking body has no hip rotation, ankle inversion or
       rotation, or toe joint to hold: they are locked (scripts/design/make_walking.py), so
       the ankle and toe gains below reach no coordinate. -->
  <controller kind="walking" law="limited_damping" mobility="simulation" gain_scaling="subject"
              kp_scale="1" kd_scale="1">
    <gain kind="lumbar" kp="1500" kd="30"/>
    <gain kind="neck" kp="150" kd="3"/>
    <gain kind="head" kp="60" kd="1"/>
    <gain kind="hip" kp="1500" kd="30"/>
    <gain kind="ankle" kp="1500" kd="1"/>
    <gain kind="toe" kp="5" kd="0.02"/>
    <gain kind="shoulder" kp="60" kd="1"/>
    <gain kind="elbow" kp="20" kd="0.3"/>
    <gain kind="wrist" kp="3" kd="0.03"/>
  </controller>
  <initial_pose>
    <!-- mid-stance of the left leg (start_stance 0), the right leg behind at toe-off: after
         MyoSuite's reflex tutorial start (reflex_ctr_interface.py: the trailing leg 25 deg
         behind, its knee 15 deg flexed) with the stance knee flexed 15 deg (VAS is short near
         full extension: at 15 deg its fibres are 0.04 m of l_opt 0.08 m and give 31 N at
         activation 0.1; docs/walking.md) -->
    <angle coordinate="hip_l.flex" deg="17"/>
    <angle coordinate="knee_l.flex" deg="15"/>
    <angle coordinate="ankle_l.flex" deg="-2"/>
    <angle coordinate="hip_r.flex" deg="-25"/>
    <angle coordinate="knee_r.flex" deg="15"/>
  </initial_pose>
  <!-- the walkway: a 200 m box centred on the start (x = 0, body_builder.cpp), so 100 m lie
       ahead: 60 s at 1.5 m/s is 90 m -->
  <set key="platform.size.x" value="200"/>
  <!-- Bullet's own joint-limit rows: the walkers were tuned with them. With the factored
       rows (simulation.factored_limits, the default: the same numbers up to rounding,
       docs/performance.md "A ninth change") walking.xml falls at 54.3 s instead of walking
       its minute, and walking_calf.xml at 44.7 s instead of 44.6 s: a tuned walker's fall
       time depends on rounding (docs/walking.md). -->
  <set key="simulation.factored_limits" value="false"/>
  <!-- The packed solver iterations: the walkers were tuned with them. The row-space
       iterations (simulation.row_space, the default: the same numbers up to rounding,
       docs/performance.md "A tenth change") keep walking.xml, walking_converged.xml and
       walking_planar_converged.xml walking 60 s (0.828, 0.798 and 1.139 m/s against 0.824,
       0.798 and 1.139), but the walking study's fall times would move by rounding. -->
  <set key="simulation.row_space" value="false"/>
  <!-- Bullet's articulated-body pass for the forward dynamics: the walkers were tuned with it.
       The factored dynamics (simulation.factored_dynamics, the default: the same numbers up
       to rounding, docs/performance.md "An eleventh change") would move the walking study's
       fall times by rounding. -->
  <set key="simulation.factored_dynamics" value="false"/>
  <set key="initial.root.vx" value="1.1769972632083172"/>
  <!-- tuned start rates [deg/s] (walking_planar.xml optimization) -->
  <set key="initial_rate.hip_r.flex" value="-19.558403706136122"/>
  <set key="initial_rate.knee_r.flex" value="172.9472006794755"/>
  <!-- the frontal plane held: a test option (docs/walking.md) -->
  <set key="test.sagittal_plane" value="true"/>
  <!-- The walking law (docs/walking.md gives each term and source): the built-in defaults,
       osim-rl params_2D.txt (sagittal) and params_3D_init.txt (frontal) mapped to physical
       units; targets [deg], gains on radians, delays [s]. -->
  <set key="controller.walking.theta_tgt" value="-0.015001483400644"/>  <!-- [deg] -->
  <set key="controller.walking.c0" value="61.550855546623616"/>  <!-- [deg] -->
  <set key="controller.walking.cd" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv" value="4.612405845891294"/>  <!-- [deg s/m] -->
  <set key="controller.walking.alpha_delta" value="12.591684659571637"/>  <!-- [deg] -->
  <set key="controller.walking.knee_sw_tgt" value="131.09396854567666"/>  <!-- [deg] -->
  <set key="controller.walking.knee_tgt" value="167.88766491214793"/>  <!-- [deg] -->
  <set key="controller.walking.knee_off_st" value="165.4755842804866"/>  <!-- [deg] -->
  <set key="controller.walking.ankle_tgt" value="80.2039609102883"/>  <!-- [deg] -->
  <set key="controller.walking.theta_tgt_f" value="0"/>  <!-- [deg] -->
  <set key="controller.walking.c0_f" value="90"/>  <!-- [deg] -->
  <set key="controller.walking.cd_f" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv_f" value="5"/>  <!-- [deg s/m] -->
  <set key="controller.walking.load_threshold" value="0.1"/>  <!-- [BW] -->
  <set key="controller.walking.min_stance_time" value="0.05"/>  <!-- [s] the debounce the tuning ran with -->
  <set key="controller.walking.min_swing_time" value="0.05"/>  <!-- [s] the debounce the tuning ran with -->
  <set key="controller.walking.start_stance" value="0"/>  <!-- [-] -->
  <set key="controller.walking.prestim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.min_stim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.delay_hip" value="0.005"/>  <!-- [s] -->
  <set key="controller.walking.delay_knee" value="0.01"/>  <!-- [s] -->
  <set key="controller.walking.delay_ankle" value="0.02"/>  <!-- [s] -->
  <set key="controller.walking.HFL_3_PG" value="2.0275524747081826"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_3_DG" value="1.327439317723149"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_6_PG" value="4.132415935150022"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_6_DG" value="0.5432480454436275"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_10_PG" value="1.113186351486769"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_PG" value="3.7605635619430373"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_DG" value="0.3952182459325453"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_6_PG" value="3.7524123762860406"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_6_DG" value="0.15883509209076263"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_10_PG" value="0.7383350417938845"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAM_3_GLU" value="0.7136918515876746"/>  <!-- [-] -->
  <set key="controller.walking.HAM_9_PG" value="-0.1472767029602624"/>  <!-- [1/rad] -->
  <set key="controller.walking.RF_1_FG" value="0.2731977550224355"/>  <!-- [-] -->
  <set key="controller.walking.RF_8_DG_knee" value="0.03353783123616468"/>  <!-- [s/rad] -->
  <set key="controller.walking.VAS_1_FG" value="4.341056373727525"/>  <!-- [-] -->
  <set key="controller.walking.VAS_2_PG" value="0.6489676852108986"/>  <!-- [1/rad] -->
  <set key="controller.walking.VAS_10_PG" value="0.17960738288247297"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_2_PG" value="-0.2070786754035012"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_7_DG_alpha" value="1.095291668675393"/>  <!-- [s/rad] -->
  <set key="controller.walking.BFSH_7_PG" value="0.27114270432242243"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_8_DG" value="-0.167454565542922"/>  <!-- [s/rad] -->
  <set key="controller.walking.BFSH_8_PG" value="-0.167454565542922"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_9_G_HAM" value="3.330570601414414"/>  <!-- [-] -->
  <set key="controller.walking.BFSH_9_HAM0" value="0.11467425672682181"/>  <!-- [-] -->
  <set key="controller.walking.BFSH_10_PG" value="-0.7273589104506244"/>  <!-- [1/rad] -->
  <set key="controller.walking.GAS_2_FG" value="1.4047647041406806"/>  <!-- [-] -->
  <set key="controller.walking.SOL_1_FG" value="1.7028523300262557"/>  <!-- [-] -->
  <set key="controller.walking.TA_5_PG" value="1.3635106658595042"/>  <!-- [1/rad] -->
  <set key="controller.walking.TA_5_G_SOL" value="0.6749491107135045"/>  <!-- [-] -->
  <set key="controller.walking.HAB_3_PG" value="2"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAB_3_DG" value="0.3"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAB_6_PG" value="2"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_PG" value="2"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_DG" value="0.3"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAD_6_PG" value="2"/>  <!-- [1/rad] -->
  <set key="controller.walking.pd_delay" value="0.005"/>  <!-- [s] -->
  <!-- the controller sets every excitation; this sets only the initial activations (0.1: the
       muscles start with some force, so the force feedback has something to feed on) -->
  <excitations default="0.1"/>
  <platform motion="still"/>
  <record rate="100" channels="*"/>
  <snapshots times=""/>
  <!-- tuned (bake_best.py): keys the template did not set -->
  <set key="substep" value="0.0005"/>
  <set key="platform.contact_damping" value="2000"/>
</vibwalk_scenario>
