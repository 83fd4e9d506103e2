<vibwalk_scenario name="excitations" version="1">
  <model file="m.xml"/>
  <simulation duration="0.5" substep="0.001" solver="velocity_integration"/>
  <root mode="held" segment="sacrum"/>
  <excitations default="0.05">
    <excitation muscle="VAS_R" kind="sine" offset="0.5" amplitude="0.5" frequency="1" phase="-90"/>
    <excitation muscle="GLU_L" kind="step" before="0" after="1" at="0.1"/>
    <excitation muscle="HFL_L" kind="ramp" from="0" to="1" start="0.1" end="0.2"/>
    <excitation muscle="SOL_R" kind="pulse" low="0" high="1" period="0.2" width="0.05" start="0"/>
    <excitation muscle="TA_R" kind="constant" value="0.3"/>
    <excitation muscle="HAM_*" kind="csv" file="e.csv" column="HAM"/>
  </excitations>
  <record rate="1000" channels="VAS_R.* joint.*.angle" exclude="joint.toe*"/>
</vibwalk_scenario>
