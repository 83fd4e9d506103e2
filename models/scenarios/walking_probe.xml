<?xml version="1.0" encoding="UTF-8"?>
<!-- Tried, a trade, not kept (issue 17, stage 32): walking_converged.xml tuned to bear a
     small load on the pelvis. The 30 values of the best of
     models/optimizations/walking_3d_converged_probe.xml (161 evaluations, 806 runs, about
     12 min on 2 threads, 2026-12-18), baked by scripts/walking/bake_best.py onto
     walking_converged.xml (its 0.25 ms substep kept). Measured, 60 s at 0.25 ms, against
     walking_converged.xml: still, 5 mm 1 Hz, noise seeds 1 and 3, and dampers of 3 N / 3 N m
     and 10 N / 0 N m (the bounded hold) walk the minute (walking_converged.xml: the dampers
     fell it at 12.67 and 11.49 s); 10 mm 1 Hz 41.78 s (13.06), 20 mm 0.5 Hz 14.15 s (7.82),
     2.5 mm 1.5 Hz 10.99 s (6.49), 5 mm 2 Hz 5.60 s (4.63). But noise seed 2 falls at 46.27 s,
     and at 0.5 ms the still walk falls at 24.37 s (walking_converged.xml walks both). At
     0.125 ms it walks the minute, 0.805 m/s (0.806 at 0.25 ms). docs/walking.md,
     "Stages 26-31". -->
<vibwalk_scenario name="walking_probe" version="1">
  <model file="../deleva_male_walking.xml"/>
  <simulation duration="60" substep="0.00025" solver="newton_raphson" activation_integrator="exact"/>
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
  <!-- the walkway's contact damping [N s/m]: 2000, not the model's 5000, so that the contact
       is resolved at this substep (the header's measured reason) -->
  <set key="platform.contact_damping" value="2000"/>
  <set key="initial.root.vx" value="0.6275846481483945"/>
  <!-- The walking law (docs/walking.md gives each term and source): the built-in defaults,
       osim-rl params_2D.txt (sagittal) and params_3D_init.txt (frontal) mapped to physical
       units; targets [deg], gains on radians, delays [s]. -->
  <set key="controller.walking.theta_tgt" value="-0.7611126407597976"/>  <!-- [deg] -->
  <set key="controller.walking.c0" value="73.3183325010676"/>  <!-- [deg] -->
  <set key="controller.walking.cd" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv" value="12.603109666967846"/>  <!-- [deg s/m] -->
  <set key="controller.walking.alpha_delta" value="10.726589418415177"/>  <!-- [deg] -->
  <set key="controller.walking.knee_sw_tgt" value="127.92411952182803"/>  <!-- [deg] -->
  <set key="controller.walking.knee_tgt" value="173.89595763065017"/>  <!-- [deg] -->
  <set key="controller.walking.knee_off_st" value="170.51066521269115"/>  <!-- [deg] -->
  <set key="controller.walking.ankle_tgt" value="72.89994363883471"/>  <!-- [deg] -->
  <set key="controller.walking.theta_tgt_f" value="-0.1536386423440266"/>  <!-- [deg] -->
  <set key="controller.walking.c0_f" value="76.99929488329539"/>  <!-- [deg] -->
  <set key="controller.walking.cd_f" value="-12.748260812823045"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv_f" value="12.237401382506887"/>  <!-- [deg s/m] -->
  <set key="controller.walking.load_threshold" value="0.1"/>  <!-- [BW] -->
  <set key="controller.walking.min_stance_time" value="0.05"/>  <!-- [s] -->
  <set key="controller.walking.min_swing_time" value="0.05"/>  <!-- [s] -->
  <set key="controller.walking.start_stance" value="0"/>  <!-- [-] -->
  <set key="controller.walking.prestim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.min_stim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.delay_hip" value="0.005"/>  <!-- [s] -->
  <set key="controller.walking.delay_knee" value="0.01"/>  <!-- [s] -->
  <set key="controller.walking.delay_ankle" value="0.02"/>  <!-- [s] -->
  <set key="controller.walking.HFL_3_PG" value="6.994283734415604"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_3_DG" value="1.327439317723149"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_6_PG" value="8.22431179106234"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_6_DG" value="0.5432480454436275"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_10_PG" value="1.113186351486769"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_PG" value="1.822520272537921"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_DG" value="0.3952182459325453"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_6_PG" value="2.302941690499859"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_6_DG" value="0.15883509209076263"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_10_PG" value="0.7383350417938845"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAM_3_GLU" value="0.7136918515876746"/>  <!-- [-] -->
  <set key="controller.walking.HAM_9_PG" value="-0.1472767029602624"/>  <!-- [1/rad] -->
  <set key="controller.walking.RF_1_FG" value="0.2731977550224355"/>  <!-- [-] -->
  <set key="controller.walking.RF_8_DG_knee" value="0.03353783123616468"/>  <!-- [s/rad] -->
  <set key="controller.walking.VAS_1_FG" value="4.720070240460182"/>  <!-- [-] -->
  <set key="controller.walking.VAS_2_PG" value="0.5629545062770921"/>  <!-- [1/rad] -->
  <set key="controller.walking.VAS_10_PG" value="0.17960738288247297"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_2_PG" value="-0.2070786754035012"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_7_DG_alpha" value="1.095291668675393"/>  <!-- [s/rad] -->
  <set key="controller.walking.BFSH_7_PG" value="0.15345080706239295"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_8_DG" value="-0.167454565542922"/>  <!-- [s/rad] -->
  <set key="controller.walking.BFSH_8_PG" value="-0.167454565542922"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_9_G_HAM" value="3.330570601414414"/>  <!-- [-] -->
  <set key="controller.walking.BFSH_9_HAM0" value="0.11467425672682181"/>  <!-- [-] -->
  <set key="controller.walking.BFSH_10_PG" value="-0.7273589104506244"/>  <!-- [1/rad] -->
  <set key="controller.walking.GAS_2_FG" value="0.5711049237629007"/>  <!-- [-] -->
  <set key="controller.walking.SOL_1_FG" value="0.835375621594322"/>  <!-- [-] -->
  <set key="controller.walking.TA_5_PG" value="1.6006532183598372"/>  <!-- [1/rad] -->
  <set key="controller.walking.TA_5_G_SOL" value="0.6749491107135045"/>  <!-- [-] -->
  <set key="controller.walking.HAB_3_PG" value="4.427800408775619"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAB_3_DG" value="0.6872057958219786"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAB_6_PG" value="0.7703330036258713"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_PG" value="4.065014685948808"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_DG" value="0.8164036899663718"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAD_6_PG" value="1.8012828201738762"/>  <!-- [1/rad] -->
  <set key="controller.walking.pd_delay" value="0.005"/>  <!-- [s] -->
  <!-- the controller sets every excitation; this sets only the initial activations (0.1: the
       muscles start with some force, so the force feedback has something to feed on) -->
  <excitations default="0.1"/>
  <platform motion="still"/>
  <record rate="100" channels="*"/>
  <snapshots times=""/>
  <!-- tuned (bake_best.py): keys the template did not set -->
  <set key="initial_rate.hip_r.flex" value="17.794912191538653"/>
  <set key="initial_rate.knee_r.flex" value="73.8035232314271"/>
  <set key="initial.root.vz" value="-0.39000429816792165"/>
  <set key="initial.hip_l.abd" value="3.439565392616451"/>
  <set key="initial.hip_r.abd" value="-1.8970882366539779"/>
  <set key="platform.size.z" value="4"/>
  <!-- stages 14-15's body: the dorsiflexion stop at 30 deg (models/deleva_male_walking.xml:
       20 deg, AAOS), out of the way of a stance the muscles hold -->
  <set key="joint.ankle_l.flex.hi" value="30"/>
  <set key="joint.ankle_r.flex.hi" value="30"/>
</vibwalk_scenario>
