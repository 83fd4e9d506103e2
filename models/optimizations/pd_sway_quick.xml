<?xml version="1.0" encoding="UTF-8"?>
<!-- A quick optimization (the test's, tests/python/test_optimize.py): two gains of the
     default scenario's joint PD posture controller, tuned so that the centre of mass
     sways less relative to the vibrating platform (5 mm at 2 Hz) over a short run.
     Format and the command that runs it: docs/optimization.md. -->
<vibwalk_optimization name="pd_sway_quick" version="1">
  <!-- 1 s: the measures skip the first 0.5 s (the start transient), so 0.5 s is scored. -->
  <scenario file="../scenarios/default.xml" duration="1"/>
  <set key="snapshots.times" value=""/>
  <!-- The COM damper relative to the platform [N m s/m] (default.xml: 200). -->
  <parameter key="controller.balance.kd_z" start="200" sigma="150" min="0" max="2000"/>
  <!-- Hip abduction stiffness [N m/rad] (default.xml: 300), left and right tied. -->
  <parameter keys="controller.coordinate.hip_l.abd.kp controller.coordinate.hip_r.abd.kp"
             start="300" sigma="200" min="50" max="3000"/>
  <objective fall_cost="1e6">
    <!-- COM sway relative to the platform, std [m], in mm: weight 1000 [1/m]. -->
    <term measure="com_z_relative.std" weight="1000"/>
  </objective>
  <cmaes population="4" generations="3" seed="7" restarts="0"/>
</vibwalk_optimization>
