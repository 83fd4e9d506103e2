<?xml version="1.0" encoding="UTF-8"?>
<!-- Muscle posture control (issue 8): the default subject standing 30 s on a still platform
     with the 16 sagittal leg muscles driven by reflexes (ReflexController,
     docs/posture-control.md §2): force feedback (SOL, GAS, VAS), length feedback (TA),
     spindle length and velocity feedback about the standing length (GLU, HFL), the
     trunk-lean PD on the hip muscles and a delayed COM balance loop on SOL and TA. No PD
     torque on hip, knee or ankle flexion; joint PD torques remain on the trunk, neck, arms
     and the frontal plane (the <gain> list). Every value below is the built-in default
     (reflex_default_params()), written out. Vibrate it like the study's base case:
     --set platform.amplitude=0.01 --set platform.frequency=1 --set platform.phase=90 -->
<vibwalk_scenario name="standing_reflex" version="1">
  <model file="../../models/deleva_male.xml"/>
  <simulation duration="30" substep="0.001" solver="newton_raphson" activation_integrator="exact"/>
  <root mode="free"/>
  <!-- sol_ta_gain: SOL's force inhibits TA (Geyer & Herr) [-]. The PD part's law, ankle kd
       and gain scaling are the study base case's (limited_damping, 1 N m s/rad, scaled with the
       subject; standing.xml says why). -->
  <controller kind="reflex" law="limited_damping" mobility="simulation" gain_scaling="subject"
              kp_scale="1" kd_scale="1" sol_ta_gain="0.3">
    <!-- per muscle type, both sides: S = prestim + force_gain F~(t - delay)
         + length_gain [l~(t - delay) - length_offset]+ + velocity_gain [v~(t - delay)]+,
         F~ = F_SE / F_max, l~ = l_CE / l_opt, v~ = v_CE / l_opt [1/s] (lengthening > 0);
         length_offset "start": the muscle's l~ in the first state; delay [s] -->
    <reflex muscle="SOL" prestim="0.01" force_gain="0.6" length_gain="0" length_offset="1" velocity_gain="0" delay="0.02"/>
    <reflex muscle="TA" prestim="0.01" force_gain="0" length_gain="1.1" length_offset="0.71" velocity_gain="0" delay="0.02"/>
    <reflex muscle="GAS" prestim="0.01" force_gain="0.3" length_gain="0" length_offset="1" velocity_gain="0" delay="0.02"/>
    <reflex muscle="VAS" prestim="0.01" force_gain="1.15" length_gain="0" length_offset="1" velocity_gain="0" delay="0.01"/>
    <reflex muscle="HAM" prestim="0.01" force_gain="0" length_gain="0" length_offset="1" velocity_gain="0" delay="0.005"/>
    <reflex muscle="RF" prestim="0.01" force_gain="0" length_gain="0" length_offset="1" velocity_gain="0" delay="0.005"/>
    <reflex muscle="GLU" prestim="0.02" force_gain="0" length_gain="3" length_offset="start" velocity_gain="0.5" delay="0.005"/>
    <reflex muscle="HFL" prestim="0.02" force_gain="0" length_gain="3" length_offset="start" velocity_gain="0.5" delay="0.005"/>
    <!-- the sacrum's forward lean: GLU, HAM + [kp (lean - ref) + kd rate]+, HFL the negative
         part; kp [1/rad], kd [s/rad], ref_deg "start" = the first state's lean, delay [s] -->
    <lean segment="sacrum" kp="1.91" kd="0.2" ref_deg="start" delay="0.005"/>
    <!-- the pelvis roll on HAB/HAD (only in the HAB/HAD model) -->
    <roll kp="0" kd="0" ref_deg="0"/>
    <!-- w = kp d + kd v (COM forward of its start over the feet [m], its velocity [m/s]):
         SOL + [w]+ - inhibition [-w]+, TA + [-w]+, after delay [s]; kp [1/m], kd [s/m] -->
    <com_balance kp="10" kd="3" delay="0.02" inhibition="1"/>
    <!-- joint PD where no muscle acts, kp [N m/rad], kd [N m s/rad] (the hip, knee and
         ankle kinds' gains only reach the coordinates no muscle carries: abd, rot) -->
    <gain kind="lumbar" kp="1500" kd="30"/>
    <gain kind="neck" kp="150" kd="3"/>
    <gain kind="head" kp="60" kd="1"/>
    <gain kind="hip" kp="1500" kd="30"/>
    <gain kind="knee" kp="1500" kd="30"/>
    <gain kind="ankle" kp="1500" kd="1"/>
    <gain kind="toe" kp="5" kd="0.02"/>
    <gain kind="shoulder" kp="60" kd="1"/>
    <gain kind="elbow" kp="20" kd="0.3"/>
    <gain kind="wrist" kp="3" kd="0.03"/>
    <gain coordinate="hip_l.abd" kp="300" kd="200"/>
    <gain coordinate="hip_r.abd" kp="300" kd="200"/>
    <gain coordinate="ankle_l.abd" kp="3000" kd="1"/>
    <gain coordinate="ankle_r.abd" kp="3000" kd="1"/>
    <gain coordinate="ankle_l.rot" kp="3000" kd="1"/>
    <gain coordinate="ankle_r.rot" kp="3000" kd="1"/>
    <!-- the frontal ankle balance (the sagittal one is off: SOL and TA carry it) -->
    <balance kp_x="2000" kd_x="300" kp_z="0" kd_z="200"/>
  </controller>
  <initial_pose>
    <!-- the reflexes' standing pose: legs 4 deg forward of vertical, pelvis upright, knees
         on their extension limit (the COM in front of the ankles and the knees) -->
    <angle coordinate="ankle_l.flex" deg="4"/>
    <angle coordinate="ankle_r.flex" deg="4"/>
    <angle coordinate="hip_l.flex" deg="-4"/>
    <angle coordinate="hip_r.flex" deg="-4"/>
  </initial_pose>
  <excitations default="0.05"/>
  <platform motion="still"/>
  <record rate="100" channels="*"/>
  <snapshots times="0 30"/>
  <!-- Written by vibwalk.optimize from /work/wt-int/models/optimizations/reflex_small_subject.xml: the best of 121 evaluations (15 generations), cost 1.9316775676989404. The sets below: the optimization's fixed sets, the evaluation's duration, the best parameters. -->
  <set key="subject.height" value="1.45"/>
  <set key="subject.mass" value="37.8"/>
  <set key="snapshots.times" value=""/>
  <set key="duration" value="10.0"/>
  <set key="controller.reflex.SOL.force_gain" value="0.5749561148444217"/>
  <set key="controller.reflex.GAS.force_gain" value="0.5653737693568179"/>
  <set key="controller.reflex.VAS.force_gain" value="0.45645570282568704"/>
  <set key="controller.reflex.TA.length_gain" value="0.6879262882592034"/>
  <set key="controller.reflex.com_balance.kp" value="15.916216750378503"/>
  <set key="controller.reflex.com_balance.kd" value="4.15493999013203"/>
</vibwalk_scenario>
