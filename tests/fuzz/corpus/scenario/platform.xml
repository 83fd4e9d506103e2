<?xml version="1.0" encoding="UTF-8"?>
<vibwalk_scenario name="plâtform ✓" version="1">
  <model file="../m.xml"/>
  <simulation duration="2" substep="0.0005"/>
  <platform motion="sines" roll="0.5">
    <sine amplitude="0.004" frequency="2" phase="30"/>
    <sine amplitude="0.001" frequency="7.5"/>
  </platform>
  <guard max_speed="50" max_angular_speed="200"/>
  <snapshots times="0 0.5 1e3"/>
  <set key="platform.amplitude" value="0.01"/>
  <set key="muscle.*.f_max" value="5000"/>
</vibwalk_scenario>
