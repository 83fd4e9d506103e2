<?xml version="1.0" encoding="UTF-8"?>
<!-- vibwalk's default scenario: the default subject standing on the platform, which vibrates
     mediolaterally (Z): 5 mm at 2 Hz. The root (sacrum) is free; the joint PD posture
     controller with its ankle balance (PdPostureController with the gains below, targets =
     the initial pose; docs/posture-control.md) keeps the subject standing, and every muscle
     gets a constant tone of 0.05. Any value here can be changed with vibwalk-run's --set
     (docs/scenario-format.md), e.g. --set platform.amplitude=0.01 --set controller=none.
     Format: docs/scenario-format.md. -->
<vibwalk_scenario name="default" version="1">
  <model file="../deleva_male.xml"/>
  <simulation duration="10" substep="0.001" solver="newton_raphson" activation_integrator="exact"/>
  <root mode="free"/>
  <!-- The joint PD posture controller (docs/posture-control.md, docs/scenario-format.md
       "<controller>"): every gain it uses, kp [N m/rad], kd [N m s/rad]; these are the
       built-in defaults (pd_default_params()) but for the law and the ankles' kd, written
       out so that a study can see and change them (or --set controller.kind.hip.kp=2000,
       controller.kp_scale=0.5, ...). Issue 18: the law is limited_damping (the explicit law
       wherever h kd m < 0.5, m the simulation's mobility, and the damping bounded by
       0.5 / (h m) above it: stable for every segment at 1 ms, where the explicit law stopped a
       1.6 m, 55 kg subject at 0.014 s), and gain_scaling="subject" scales every gain from the
       1.741 m, 73 kg subject they were tuned on to the model's subject (kp with M g H, kd with
       M H^1.5, docs/posture-control.md "Gains and the subject"); for the default subject
       the gains are as written. Ankle kd 1 as before (docs/vibration-study.md "Trust"). -->
  <controller kind="pd_posture" law="limited_damping" mobility="simulation" gain_scaling="subject"
              kp_scale="1" kd_scale="1">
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
    <!-- the frontal plane: soft, heavily damped hips, stiff feet -->
    <gain coordinate="hip_l.abd" kp="300" kd="200"/>
    <gain coordinate="hip_r.abd" kp="300" kd="200"/>
    <gain coordinate="ankle_l.abd" kp="3000" kd="1"/>
    <gain coordinate="ankle_r.abd" kp="3000" kd="1"/>
    <gain coordinate="ankle_l.rot" kp="3000" kd="1"/>
    <gain coordinate="ankle_r.rot" kp="3000" kd="1"/>
    <!-- the ankle strategy on the COM's offset from the feet [N m/m] and velocity [N m s/m] -->
    <balance kp_x="2000" kd_x="300" kp_z="0" kd_z="200"/>
  </controller>
  <initial_pose>
    <!-- shoulder abduction keeps the hands off the thighs (also the controller's target) -->
    <angle coordinate="shoulder_l.abd" deg="8"/>
    <angle coordinate="shoulder_r.abd" deg="8"/>
  </initial_pose>
  <excitations default="0.05"/>
  <!-- ramp: the sine fades in over its first second (two cycles at 2 Hz), so the platform
       starts at rest with no step in velocity or acceleration (at phase 0 without a ramp the
       feet got a 63 mm/s velocity step at t = 0; docs/scenario-format.md "<platform>"). 1 s:
       long against one period (0.5 s), short against the 10 s run. -->
  <platform motion="sine" amplitude="0.005" frequency="2" phase="0" ramp="1"/>
  <record rate="100" channels="*"/>
  <snapshots times="0 5"/>
</vibwalk_scenario>
