<?xml version="1.0" encoding="UTF-8"?>
<!-- Walking (issue 16), the published set: Song & Geyer 2015's reflex walker
     (controller kind="walking", docs/walking.md) on the 22-muscle body
     (models/deleva_male_walking.xml: 11 muscles a leg with BFSH; hinge ankles), on a 200 m
     walkway (100 m ahead of the start), with the law's parameters the published set mapped
     (osim-rl params_2D.txt for the sagittal terms, params_3D_init.txt for the frontal ones;
     every value below is the built-in default written out), not tuned. The tuning's first
     stages (walking_survival.xml, walking_planar.xml) start from it; walking.xml holds the
     tuned values. It falls at once (docs/walking.md, "What it reached before the tuning"). -->
<vibwalk_scenario name="walking_published" version="1">
  <model file="../deleva_male_walking.xml"/>
  <simulation duration="20" substep="0.001" solver="newton_raphson" activation_integrator="exact"/>
  <root mode="free"/>
  <!-- PD torques (delayed by controller.walking.pd_delay) only where no muscle acts: trunk,
       neck, head and arms; law, mobility and gains as the standing study's base case
       (standing_hab_had.xml). The walking body has no hip rotation, ankle inversion or
       rotation to hold (make_walking.py); the toes keep the weak PD. -->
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
  <set key="initial.root.vx" value="1.3"/>
  <!-- The walking law (docs/walking.md gives each term and source): the built-in defaults,
       osim-rl params_2D.txt (sagittal) and params_3D_init.txt (frontal) mapped to physical
       units; targets [deg], gains on radians, delays [s]. -->
  <set key="controller.walking.theta_tgt" value="11.19328508677989"/>  <!-- [deg] -->
  <set key="controller.walking.c0" value="67.7720746673111"/>  <!-- [deg] -->
  <set key="controller.walking.cd" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv" value="1.9456724481200725"/>  <!-- [deg s/m] -->
  <set key="controller.walking.alpha_delta" value="9.385187037500355"/>  <!-- [deg] -->
  <set key="controller.walking.knee_sw_tgt" value="142.57478532272012"/>  <!-- [deg] -->
  <set key="controller.walking.knee_tgt" value="173.31959306871545"/>  <!-- [deg] -->
  <set key="controller.walking.knee_off_st" value="172.25505250007595"/>  <!-- [deg] -->
  <set key="controller.walking.ankle_tgt" value="80.2039609102883"/>  <!-- [deg] -->
  <set key="controller.walking.theta_tgt_f" value="0"/>  <!-- [deg] -->
  <set key="controller.walking.c0_f" value="90"/>  <!-- [deg] -->
  <set key="controller.walking.cd_f" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv_f" value="5"/>  <!-- [deg s/m] -->
  <set key="controller.walking.load_threshold" value="0.1"/>  <!-- [BW] -->
  <set key="controller.walking.min_stance_time" value="0"/>  <!-- [s] -->
  <set key="controller.walking.min_swing_time" value="0"/>  <!-- [s] -->
  <set key="controller.walking.start_stance" value="0"/>  <!-- [-] -->
  <set key="controller.walking.prestim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.min_stim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.delay_hip" value="0.005"/>  <!-- [s] -->
  <set key="controller.walking.delay_knee" value="0.01"/>  <!-- [s] -->
  <set key="controller.walking.delay_ankle" value="0.02"/>  <!-- [s] -->
  <set key="controller.walking.HFL_3_PG" value="3.141816574938622"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_3_DG" value="1.327439317723149"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_6_PG" value="1.119314390058666"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_6_DG" value="0.5432480454436275"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_10_PG" value="1.113186351486769"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_PG" value="1.2706587079488294"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_DG" value="0.3952182459325453"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_6_PG" value="3.210699105609887"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_6_DG" value="0.15883509209076263"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_10_PG" value="0.7383350417938845"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAM_3_GLU" value="0.7136918515876746"/>  <!-- [-] -->
  <set key="controller.walking.HAM_9_PG" value="-0.1472767029602624"/>  <!-- [1/rad] -->
  <set key="controller.walking.RF_1_FG" value="0.2731977550224355"/>  <!-- [-] -->
  <set key="controller.walking.RF_8_DG_knee" value="0.03353783123616468"/>  <!-- [s/rad] -->
  <set key="controller.walking.VAS_1_FG" value="0.8933521147547134"/>  <!-- [-] -->
  <set key="controller.walking.VAS_2_PG" value="0.8771722401414866"/>  <!-- [1/rad] -->
  <set key="controller.walking.VAS_10_PG" value="0.17960738288247297"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_2_PG" value="-0.2070786754035012"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_7_DG_alpha" value="1.095291668675393"/>  <!-- [s/rad] -->
  <set key="controller.walking.BFSH_7_PG" value="0.609135682645807"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_8_DG" value="-0.167454565542922"/>  <!-- [s/rad] -->
  <set key="controller.walking.BFSH_8_PG" value="-0.167454565542922"/>  <!-- [1/rad] -->
  <set key="controller.walking.BFSH_9_G_HAM" value="3.330570601414414"/>  <!-- [-] -->
  <set key="controller.walking.BFSH_9_HAM0" value="0.11467425672682181"/>  <!-- [-] -->
  <set key="controller.walking.BFSH_10_PG" value="-0.7273589104506244"/>  <!-- [1/rad] -->
  <set key="controller.walking.GAS_2_FG" value="1.1838584863173793"/>  <!-- [-] -->
  <set key="controller.walking.SOL_1_FG" value="0.6662369996532448"/>  <!-- [-] -->
  <set key="controller.walking.TA_5_PG" value="1.321306465250388"/>  <!-- [1/rad] -->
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
</vibwalk_scenario>
