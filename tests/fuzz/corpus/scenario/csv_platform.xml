<vibwalk_scenario name="csv" version="1">
  <model file="/dev/zero"/>
  <simulation duration="1"/>
  <platform motion="csv" file="/dev/zero"/>
  <initial_pose>
    <coordinate name="knee_l.flex" value="-10"/>
  </initial_pose>
</vibwalk_scenario>
