<?xml version="1.0" encoding="UTF-8"?>
<!-- The robust walker (issue 16, stage 19, docs/walking.md "Stages 16-21"): walking_calf.xml's
     body, law and walkway (the ankles' dorsiflexion stop at 30 deg), with the values stage 19
     (models/optimizations/walking_3d_calf_mean.xml) found from walking_calf.xml's, written in
     place by scripts/walking/bake_best.py. Stage 19 scored each candidate by the mean of four
     30 s runs: nominal, at 0.5 ms, on a walkway moving 5 mm at 1 Hz and with 1% motor noise
     (seed 4). Measured 2026-12-18: it walks 60 s on the still walkway, at 0.5 ms, on the
     5 mm 1 Hz walkway, with 1% noise (seeds 1-6) and with the mass changed by 1e-8 to 5e-8;
     it falls at 10.3 s at 0.25 ms and within 9 s on walkways moving 5 mm at 2 Hz, 10 mm at
     1 Hz and 20 mm at 0.5 Hz. Slow and wide like the others (0.8 m/s, steps 0.2 m apart). -->
<vibwalk_scenario name="walking_robust" version="1">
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
  <set key="initial.root.vx" value="0.621982841993274"/>
  <!-- The walking law (docs/walking.md gives each term and source): the built-in defaults,
       osim-rl params_2D.txt (sagittal) and params_3D_init.txt (frontal) mapped to physical
       units; targets [deg], gains on radians, delays [s]. -->
  <set key="controller.walking.theta_tgt" value="-0.5054382244320819"/>  <!-- [deg] -->
  <set key="controller.walking.c0" value="72.85556252727862"/>  <!-- [deg] -->
  <set key="controller.walking.cd" value="0"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv" value="12.433752125561254"/>  <!-- [deg s/m] -->
  <set key="controller.walking.alpha_delta" value="10.75765924290877"/>  <!-- [deg] -->
  <set key="controller.walking.knee_sw_tgt" value="128.62452205273027"/>  <!-- [deg] -->
  <set key="controller.walking.knee_tgt" value="173.70883261679927"/>  <!-- [deg] -->
  <set key="controller.walking.knee_off_st" value="170.4916973911703"/>  <!-- [deg] -->
  <set key="controller.walking.ankle_tgt" value="72.6885378810889"/>  <!-- [deg] -->
  <set key="controller.walking.theta_tgt_f" value="-0.2521239472924508"/>  <!-- [deg] -->
  <set key="controller.walking.c0_f" value="76.94310851304503"/>  <!-- [deg] -->
  <set key="controller.walking.cd_f" value="-12.340274335872873"/>  <!-- [deg/m] -->
  <set key="controller.walking.cv_f" value="11.574984196017844"/>  <!-- [deg s/m] -->
  <set key="controller.walking.load_threshold" value="0.1"/>  <!-- [BW] -->
  <set key="controller.walking.min_stance_time" value="0.05"/>  <!-- [s] -->
  <set key="controller.walking.min_swing_time" value="0.05"/>  <!-- [s] -->
  <set key="controller.walking.start_stance" value="0"/>  <!-- [-] -->
  <set key="controller.walking.prestim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.min_stim" value="0.01"/>  <!-- [-] -->
  <set key="controller.walking.delay_hip" value="0.005"/>  <!-- [s] -->
  <set key="controller.walking.delay_knee" value="0.01"/>  <!-- [s] -->
  <set key="controller.walking.delay_ankle" value="0.02"/>  <!-- [s] -->
  <set key="controller.walking.HFL_3_PG" value="6.899063757301085"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_3_DG" value="1.327439317723149"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_6_PG" value="8.302124843608771"/>  <!-- [1/rad] -->
  <set key="controller.walking.HFL_6_DG" value="0.5432480454436275"/>  <!-- [s/rad] -->
  <set key="controller.walking.HFL_10_PG" value="1.113186351486769"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_PG" value="1.9696701841657736"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_3_DG" value="0.3952182459325453"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_6_PG" value="2.260670600076182"/>  <!-- [1/rad] -->
  <set key="controller.walking.GLU_6_DG" value="0.15883509209076263"/>  <!-- [s/rad] -->
  <set key="controller.walking.GLU_10_PG" value="0.7383350417938845"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAM_3_GLU" value="0.7136918515876746"/>  <!-- [-] -->
  <set key="controller.walking.HAM_9_PG" value="-0.1472767029602624"/>  <!-- [1/rad] -->
  <set key="controller.walking.RF_1_FG" value="0.2731977550224355"/>  <!-- [-] -->
  <set key="controller.walking.RF_8_DG_knee" value="0.03353783123616468"/>  <!-- [s/rad] -->
  <set key="controller.walking.VAS_1_FG" value="4.770144156969409"/>  <!-- [-] -->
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
  <set key="controller.walking.GAS_2_FG" value="0.5284407501356797"/>  <!-- [-] -->
  <set key="controller.walking.SOL_1_FG" value="0.8271197173332719"/>  <!-- [-] -->
  <set key="controller.walking.TA_5_PG" value="1.6269080098226587"/>  <!-- [1/rad] -->
  <set key="controller.walking.TA_5_G_SOL" value="0.6749491107135045"/>  <!-- [-] -->
  <set key="controller.walking.HAB_3_PG" value="4.555771699938144"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAB_3_DG" value="0.6832523100543328"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAB_6_PG" value="0.786794241315518"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_PG" value="4.01745412647385"/>  <!-- [1/rad] -->
  <set key="controller.walking.HAD_3_DG" value="0.7757289091708958"/>  <!-- [s/rad] -->
  <set key="controller.walking.HAD_6_PG" value="1.7107273536435263"/>  <!-- [1/rad] -->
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
  <set key="initial.root.vz" value="-0.3882998441592643"/>
  <set key="initial.hip_l.abd" value="3.2498873725676916"/>
  <set key="initial.hip_r.abd" value="-1.7812868333515683"/>
  <set key="platform.size.z" value="4"/>
  <!-- stages 14-15's body: the dorsiflexion stop at 30 deg (models/deleva_male_walking.xml:
       20 deg, AAOS), out of the way of a stance the muscles hold -->
  <set key="joint.ankle_l.flex.hi" value="30"/>
  <set key="joint.ankle_r.flex.hi" value="30"/>
</vibwalk_scenario>
