<?xml version="1.0" encoding="UTF-8"?>
<!-- Walking (issue 16): Song & Geyer 2015's reflex walker (controller kind="walking",
     docs/walking.md) on the 22-muscle body (models/deleva_male_walking.xml: 11 muscles a
     leg with BFSH; hinge ankles), on a 200 m long, 4 m wide walkway (100 m ahead of the
     start). The law's parameters start from the published set mapped (osim-rl
     params_2D.txt for the sagittal terms, params_3D_init.txt for the frontal ones: the
     comments below give each source); the values the tuning changed were written in place
     by scripts/walking/bake_best.py from the last stage's best (docs/walking.md, "Tuning"
     names the stages, the files that ran them and what each reached). -->
<vibwalk_scenario name="walking" version="1">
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
  <set key="initial.root.vx" value="0.7491821818752853"/>
  <!-- The walking law (docs/walking.md gives each term and source): the built-in defaults,
       osim-rl params_2D.txt (sagittal) and params_3D_init.txt (frontal) mapped to physical
       units; targets [deg], gains on radians, delays [s]. -->
  <set key="controller.walking.theta_tgt" value="-1.6978762378637304"/>  <!-- [deg] -->
  <set key="controller.walking.c0" value="70.4438762428038"/>  <!-- [deg] -->
  <set key="controller.walking.cd" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv" value="11.46578821969966"/>  <!-- [deg s/m] -->
  <set key="controller.walking.alpha_delta" value="12.40872563001818"/>  <!-- [deg] -->
  <set key="controller.walking.knee_sw_tgt" value="129.54721764049586"/>  <!-- [deg] -->
  <set key="controller.walking.knee_tgt" value="172.80543043756808"/>  <!-- [deg] -->
  <set key="controller.walking.knee_off_st" value="169.68619594675147"/>  <!-- [deg] -->
  <set key="controller.walking.ankle_tgt" value="76.70681055888221"/>  <!-- [deg] -->
  <set key="controller.walking.theta_tgt_f" value="0.09810601439310562"/>  <!-- [deg] -->
  <set key="controller.walking.c0_f" value="75.23438195610156"/>  <!-- [deg] -->
  <set key="controller.walking.cd_f" value="-17.653130592421935"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv_f" value="8.282119422205175"/>  <!-- [deg s/m] -->
  <set key="controller.walking.load_threshold" value="0.1"/>  <!-- [BW] -->
  <set key="controller.walking.min_stance_time" value="0.05"/>  <!-- [s] -->
  <set key="controller.walking.min_swing_time" value="0.05"/>  <!-- [s] -->
  <set key="controller.walking.start_stance" value="0"/>  <!-- [-] -->
  <set key="controller.walking.prestim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.min_stim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.delay_hip" value="0.005"/>  <!-- [s] -->
  <set key="controller.walking.delay_knee" value="0.01"/>  <!-- [s] -->
  <set key="controller.walking.delay_ankle" value="0.02"/>  <!-- [s] -->
  <set key="controller.walking.HFL_3_PG" value="6.894348820499943"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_3_DG" value="1.327439317723149"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_6_PG" value="8.37290440420034"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_6_DG" value="0.5432480454436275"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_10_PG" value="1.113186351486769"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_PG" value="1.5870010327566921"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_DG" value="0.3952182459325453"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_6_PG" value="2.7413954634317457"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_6_DG" value="0.15883509209076263"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_10_PG" value="0.7383350417938845"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAM_3_GLU" value="0.7136918515876746"/>  <!-- [-] -->
  <set key="controller.walking.HAM_9_PG" value="-0.1472767029602624"/>  <!-- [1/rad] -->
  <set key="controller.walking.RF_1_FG" value="0.2731977550224355"/>  <!-- [-] -->
  <set key="controller.walking.RF_8_DG_knee" value="0.03353783123616468"/>  <!-- [s/rad] -->
  <set key="controller.walking.VAS_1_FG" value="4.4607914602598315"/>  <!-- [-] -->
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
  <set key="controller.walking.GAS_2_FG" value="0.4686471294492921"/>  <!-- [-] -->
  <set key="controller.walking.SOL_1_FG" value="0.6146504854195378"/>  <!-- [-] -->
  <set key="controller.walking.TA_5_PG" value="1.2763780564337943"/>  <!-- [1/rad] -->
  <set key="controller.walking.TA_5_G_SOL" value="0.6749491107135045"/>  <!-- [-] -->
  <set key="controller.walking.HAB_3_PG" value="6.303917680979251"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAB_3_DG" value="0.9667441119796846"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAB_6_PG" value="0.5124667387850104"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_PG" value="5.302467203187242"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_DG" value="0.7054349708534795"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAD_6_PG" value="2.8245318957880157"/>  <!-- [1/rad] -->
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
  <set key="initial.root.vz" value="-0.335093043960879"/>
  <set key="initial.hip_l.abd" value="3.7366637947098615"/>
  <set key="initial.hip_r.abd" value="-1.1845216027377479"/>
  <set key="platform.size.z" value="4"/>
</vibwalk_scenario>
