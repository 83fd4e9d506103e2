<?xml version="1.0" encoding="UTF-8"?>
<!-- Re-tune the reflex standing controller (standing_reflex.xml) for a small, light
     subject: 1.45 m, 37.8 kg (BMI 18). The scenario scales its reflex gains to the subject
     (gain_scaling="subject", docs/posture-control.md "The reflex gains and the subject"); the
     values below are the gains before that scaling, as in the scenario file. Six gains of the
     sagittal loops are tuned over 10 s runs, from the scenario's own values; the tuned gains
     are then checked on 30 s runs, three times the evaluation (docs/optimization.md). -->
<vibwalk_optimization name="reflex_small_subject" version="1">
  <scenario file="../scenarios/standing_reflex.xml" duration="10"/>
  <set key="subject.height" value="1.45"/>
  <set key="subject.mass" value="37.8"/>
  <set key="snapshots.times" value=""/>
  <!-- Starts: the default gains (reflex_default_params(), standing_reflex.xml); sigma about a
       third of the start; bounds from 0 (no negative feedback gain) to 3-5 times the start. -->
  <parameter key="controller.reflex.SOL.force_gain" start="0.6" sigma="0.2" min="0" max="2"/>
  <parameter key="controller.reflex.GAS.force_gain" start="0.3" sigma="0.1" min="0" max="1.5"/>
  <parameter key="controller.reflex.VAS.force_gain" start="1.15" sigma="0.3" min="0" max="3"/>
  <parameter key="controller.reflex.TA.length_gain" start="1.1" sigma="0.4" min="0" max="5"/>
  <parameter key="controller.reflex.com_balance.kp" start="10" sigma="4" min="0" max="50"/>
  <parameter key="controller.reflex.com_balance.kd" start="3" sigma="1.5" min="0" max="20"/>
  <objective fall_cost="1e6">
    <!-- Sagittal sway: the COM's largest forward or backward speed [m/s] (a still platform
         has no mediolateral drive), weight 100 [s/m]; a fall scores 1e6 x (2 - t/10 s). -->
    <term channel="com.vx" stat="max_abs" weight="100"/>
    <!-- Effort: the soleus' activation, RMS over the run [-], weight 10 each. -->
    <term measure="activation_rms.SOL_L" weight="10"/>
    <term measure="activation_rms.SOL_R" weight="10"/>
  </objective>
  <cmaes population="8" generations="15" seed="1" restarts="1"/>
</vibwalk_optimization>
