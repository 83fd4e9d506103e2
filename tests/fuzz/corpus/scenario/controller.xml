<vibwalk_scenario name="reflex" version="1">
  <model file="m.xml"/>
  <simulation duration="3"/>
  <controller kind="reflex" mobility="simulation">
    <reflex muscle="SOL_L" length_gain="2" force_gain="1" delay="0.02"/>
    <lean segment="sacrum" kp="1" kd="0.1"/>
  </controller>
</vibwalk_scenario>
