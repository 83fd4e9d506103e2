<?xml version="1.0" encoding="UTF-8"?>
<!-- vibwalk female subject: de Leva (1996) female, 1.735 m, 61.99 kg (J. Biomech. 29:1223, Table 4).
     Written by scripts/design/make_female.py from models/deleva_male.xml (its docstring says what
     is de Leva's and what is kept from the male file). Segment masses: sacrum 5.77% + pelvis halves
     2 x 3.35% = lower trunk 12.47%; spine 28.10% + clavicles 2 x 1.00% = middle 14.65% + upper 15.45%;
     neck 0.96% + head 5.72% = head 6.68%; plantar 1.16% + toe 0.13% = foot 1.29%.
     de Leva's female fractions sum to 99.99%. Muscles: the male file's points moved with their segments,
     l_slack from the geometry, F_max for 73 kg (reference_mass), so scaled by (61.99/73)^(2/3). de Leva's lengths
     stand 1.6605 m tall (4.3% short of her stature: his landmarks do not add up to it);
     reference_height 1.66053 scales them by 1.0449 so that she stands 1.735 m tall. -->
<vibwalk_model name="deleva_female" version="1">
  <subject height="1.735" mass="61.99" reference_height="1.66053" reference_mass="73.0"/>
  <scale length="1.0" mass="1.0"/>
  <segments default_radius="0.07">
    <segment name="sacrum" length="0.1815" mass_fraction="0.057717" com="0.5" gyration="0.357 0.171 0.339" axis="+y"/>
    <segment name="spine" length="0.3478" mass_fraction="0.281" com="0.4151" com_from="distal" gyration="0.357 0.171 0.339" radius="0.1" axis="+y"/>
    <segment name="neck" length="0.0394635" mass_fraction="0.00962536" com="0.5" gyration="0.33 0.318 0.359" radius="0.045" axis="+y"/>
    <segment name="head" length="0.2002" mass_fraction="0.0571746" com="0.5894" com_from="distal" gyration="0.33 0.318 0.359" radius="0.09" axis="+y"/>
    <!-- pelvis half (left), sacrum to hip joint (uniform rod) -->
    <segment name="hip_l" length="0.09" mass_fraction="0.0334915" com="0.5" gyration="0.289 0.289 0.1" radius="0.05" axis="-z"/>
    <segment name="thigh_l" length="0.3685" mass_fraction="0.1478" com="0.3612" gyration="0.369 0.162 0.364" axis="-y"/>
    <segment name="shank_l" length="0.4323" mass_fraction="0.0481" com="0.4416" gyration="0.271 0.093 0.267" radius="0.05" axis="-y"/>
    <segment name="foot_l" length="0.161871" mass_fraction="0.0115818" com="0.4014" gyration="0.139 0.299 0.279" radius="0.025" axis="+x"/>
    <segment name="toe_l" length="0.0530725" mass_fraction="0.00131825" com="0.5" gyration="0.139 0.299 0.279" radius="0.02" axis="+x"/>
    <!-- contact spheres (massless, on locked joints; thesis Table 11) -->
    <segment name="heel_l" shape="sphere" mass_fraction="0" radius="0.02"/>
    <segment name="pad1_l" shape="sphere" mass_fraction="0" radius="0.02"/>
    <segment name="pad2_l" shape="sphere" mass_fraction="0" radius="0.02"/>
    <segment name="clavicle_l" length="0.224225" mass_fraction="0.01" com="0.5" gyration="0.289 0.289 0.1" radius="0.03" axis="-z"/>
    <segment name="upper_arm_l" length="0.27344" mass_fraction="0.0255" com="0.5754" gyration="0.278 0.148 0.26" radius="0.045" axis="-y"/>
    <segment name="forearm_l" length="0.265381" mass_fraction="0.0138" com="0.4559" gyration="0.261 0.094 0.257" radius="0.035" axis="-y"/>
    <segment name="hand_l" length="0.078" mass_fraction="0.0056" com="0.7474" gyration="0.531 0.335 0.454" radius="0.03" axis="-y"/>
    <!-- pelvis half (right), sacrum to hip joint (uniform rod) -->
    <segment name="hip_r" length="0.09" mass_fraction="0.0334915" com="0.5" gyration="0.289 0.289 0.1" radius="0.05" axis="+z"/>
    <segment name="thigh_r" length="0.3685" mass_fraction="0.1478" com="0.3612" gyration="0.369 0.162 0.364" axis="-y"/>
    <segment name="shank_r" length="0.4323" mass_fraction="0.0481" com="0.4416" gyration="0.271 0.093 0.267" radius="0.05" axis="-y"/>
    <segment name="foot_r" length="0.161871" mass_fraction="0.0115818" com="0.4014" gyration="0.139 0.299 0.279" radius="0.025" axis="+x"/>
    <segment name="toe_r" length="0.0530725" mass_fraction="0.00131825" com="0.5" gyration="0.139 0.299 0.279" radius="0.02" axis="+x"/>
    <!-- contact spheres (massless, on locked joints; thesis Table 11) -->
    <segment name="heel_r" shape="sphere" mass_fraction="0" radius="0.02"/>
    <segment name="pad1_r" shape="sphere" mass_fraction="0" radius="0.02"/>
    <segment name="pad2_r" shape="sphere" mass_fraction="0" radius="0.02"/>
    <segment name="clavicle_r" length="0.224225" mass_fraction="0.01" com="0.5" gyration="0.289 0.289 0.1" radius="0.03" axis="+z"/>
    <segment name="upper_arm_r" length="0.27344" mass_fraction="0.0255" com="0.5754" gyration="0.278 0.148 0.26" radius="0.045" axis="-y"/>
    <segment name="forearm_r" length="0.265381" mass_fraction="0.0138" com="0.4559" gyration="0.261 0.094 0.257" radius="0.035" axis="-y"/>
    <segment name="hand_r" length="0.078" mass_fraction="0.0056" com="0.7474" gyration="0.531 0.335 0.454" radius="0.03" axis="-y"/>
  </segments>
  <joints>
    <!-- flexion = bending forward, abd = bending to the right; AAOS thoracolumbar ranges -->
    <joint name="lumbar" type="double_hinge" parent="sacrum" child="spine" axes="-z +x">
      <limits flex="-25 80" abd="-35 35"/>
      <passive stiffness="0" damping="0.5" rest="0 0"/>
    </joint>
    <!-- cervical AAOS ranges (45 deg each way) split between neck and head joints -->
    <joint name="neck" type="double_hinge" parent="spine" child="neck" axes="-z +x">
      <limits flex="-30 30" abd="-30 30"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <joint name="head" type="double_hinge" parent="neck" child="head" axes="-z +x">
      <limits flex="-15 15" abd="-15 15"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- locked (the thesis' 1e6 N/m spring) -->
    <joint name="sacrum_l" type="double_hinge" locked="true" parent="sacrum" child="hip_l" position="0 -0.09075 0" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- Table 10: flexion -40..120; abduction 45, adduction 30 (AAOS; issue 18) -->
    <joint name="hip_l" type="double_hinge" parent="hip_l" child="thigh_l" axes="+z +x">
      <limits flex="-40 120" abd="-30 45"/>
      <passive stiffness="0" damping="0.5" rest="0 0"/>
    </joint>
    <!-- Table 10: -180..0 in the thesis' sign = flexion 0..180 -->
    <joint name="knee_l" type="hinge" parent="thigh_l" child="shank_l" axes="-z">
      <limits flex="0 180"/>
      <passive stiffness="0" damping="0.5" rest="0"/>
    </joint>
    <!-- flex = dorsiflexion, abd = eversion (AAOS); ankle 0.1 m (thesis Foot) above the sole -->
    <joint name="ankle_l" type="ball" parent="shank_l" child="foot_l" child_position="-0.0207528 0.0530725 0" axes="+z +x +y">
      <limits flex="-50 20" abd="-35 15" rot="-20 20"/>
      <passive stiffness="0" damping="0.2" rest="0 0 0"/>
    </joint>
    <!-- MTP: flex = toes up (extension 70, flexion 45; AAOS) -->
    <joint name="toe_l" type="hinge" parent="foot_l" child="toe_l" axes="+z">
      <limits flex="-45 70"/>
      <passive stiffness="0" damping="0.01" rest="0"/>
    </joint>
    <!-- contact spheres (Table 11), locked -->
    <joint name="heel_l" type="double_hinge" locked="true" parent="foot_l" child="heel_l" position="-0.064975 -0.0176908 0" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <joint name="pad1_l" type="double_hinge" locked="true" parent="foot_l" child="pad1_l" position="0.0564282 -0.0176908 -0.0353816" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <joint name="pad2_l" type="double_hinge" locked="true" parent="foot_l" child="pad2_l" position="0.0564282 -0.0176908 0.0353816" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- locked (the thesis' 1e6 N/m spring) -->
    <joint name="sternum_l" type="double_hinge" locked="true" parent="spine" child="clavicle_l" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- AAOS: flexion 180, extension 60, rotation 70/90; abduction 85 (AAOS 180): a ball joint's middle angle stays within +-85 deg (docs/physics.md) -->
    <joint name="shoulder_l" type="ball" parent="clavicle_l" child="upper_arm_l" axes="+z +x +y">
      <limits flex="-60 180" abd="-30 85" rot="-70 90"/>
      <passive stiffness="0" damping="0.2" rest="0 0 0"/>
    </joint>
    <!-- Table 10: 0..180 -->
    <joint name="elbow_l" type="hinge" parent="upper_arm_l" child="forearm_l" axes="+z">
      <limits flex="0 180"/>
      <passive stiffness="0" damping="0.2" rest="0"/>
    </joint>
    <!-- AAOS: flexion 80, extension 70, deviation 20/30; rot lumps pronation/supination -->
    <joint name="wrist_l" type="ball" parent="forearm_l" child="hand_l" axes="+z +x +y">
      <limits flex="-70 80" abd="-20 30" rot="-80 80"/>
      <passive stiffness="0" damping="0.05" rest="0 0 0"/>
    </joint>
    <!-- locked (the thesis' 1e6 N/m spring) -->
    <joint name="sacrum_r" type="double_hinge" locked="true" parent="sacrum" child="hip_r" position="0 -0.09075 0" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- Table 10: flexion -40..120; abduction 45, adduction 30 (AAOS; issue 18) -->
    <joint name="hip_r" type="double_hinge" parent="hip_r" child="thigh_r" axes="+z -x">
      <limits flex="-40 120" abd="-30 45"/>
      <passive stiffness="0" damping="0.5" rest="0 0"/>
    </joint>
    <!-- Table 10: -180..0 in the thesis' sign = flexion 0..180 -->
    <joint name="knee_r" type="hinge" parent="thigh_r" child="shank_r" axes="-z">
      <limits flex="0 180"/>
      <passive stiffness="0" damping="0.5" rest="0"/>
    </joint>
    <!-- flex = dorsiflexion, abd = eversion (AAOS); ankle 0.1 m (thesis Foot) above the sole -->
    <joint name="ankle_r" type="ball" parent="shank_r" child="foot_r" child_position="-0.0207528 0.0530725 0" axes="+z -x -y">
      <limits flex="-50 20" abd="-35 15" rot="-20 20"/>
      <passive stiffness="0" damping="0.2" rest="0 0 0"/>
    </joint>
    <!-- MTP: flex = toes up (extension 70, flexion 45; AAOS) -->
    <joint name="toe_r" type="hinge" parent="foot_r" child="toe_r" axes="+z">
      <limits flex="-45 70"/>
      <passive stiffness="0" damping="0.01" rest="0"/>
    </joint>
    <!-- contact spheres (Table 11), locked -->
    <joint name="heel_r" type="double_hinge" locked="true" parent="foot_r" child="heel_r" position="-0.064975 -0.0176908 0" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <joint name="pad1_r" type="double_hinge" locked="true" parent="foot_r" child="pad1_r" position="0.0564282 -0.0176908 0.0353816" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <joint name="pad2_r" type="double_hinge" locked="true" parent="foot_r" child="pad2_r" position="0.0564282 -0.0176908 -0.0353816" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- locked (the thesis' 1e6 N/m spring) -->
    <joint name="sternum_r" type="double_hinge" locked="true" parent="spine" child="clavicle_r" axes="+z +x">
      <limits flex="0 0" abd="0 0"/>
      <passive stiffness="0" damping="0.1" rest="0 0"/>
    </joint>
    <!-- AAOS: flexion 180, extension 60, rotation 70/90; abduction 85 (AAOS 180): a ball joint's middle angle stays within +-85 deg (docs/physics.md) -->
    <joint name="shoulder_r" type="ball" parent="clavicle_r" child="upper_arm_r" axes="+z -x -y">
      <limits flex="-60 180" abd="-30 85" rot="-70 90"/>
      <passive stiffness="0" damping="0.2" rest="0 0 0"/>
    </joint>
    <!-- Table 10: 0..180 -->
    <joint name="elbow_r" type="hinge" parent="upper_arm_r" child="forearm_r" axes="+z">
      <limits flex="0 180"/>
      <passive stiffness="0" damping="0.2" rest="0"/>
    </joint>
    <!-- AAOS: flexion 80, extension 70, deviation 20/30; rot lumps pronation/supination -->
    <joint name="wrist_r" type="ball" parent="forearm_r" child="hand_r" axes="+z -x -y">
      <limits flex="-70 80" abd="-20 30" rot="-80 80"/>
      <passive stiffness="0" damping="0.05" rest="0 0 0"/>
    </joint>
  </joints>
  <!-- Geyer & Herr 2010 constants; force-length exponent 3 (the thesis used 4) -->
  <muscle_constants w="0.56" c="-2.99573227355399" N="1.5" K="5" eps_ref="0.04" tau_act="0.01" fl_exponent="3" a_min="0.01" neural_delay="0" activation_integrator="exact" solver_tolerance="0.001" solver_max_iterations="50"/>
  <muscles>
    <muscle name="SOL_L" f_max="4000" l_opt="0.04" v_max="6" l_slack="geometry">
      <path kind="points" reference="ankle_l.flex=10">
        <origin segment="shank_l" at="-0.0298825 -0.00395066 0"/>
        <insertion segment="foot_l" at="-0.078248 0.00884541 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="ankle_l" coordinate="flex" r="0.05" phi_max="110" phi_ref="80" rho="0.5" sign="-1" offset="90" direction="-1"/>
      </path>
    </muscle>
    <muscle name="SOL_R" f_max="4000" l_opt="0.04" v_max="6" l_slack="geometry">
      <path kind="points" reference="ankle_r.flex=10">
        <origin segment="shank_r" at="-0.0298825 -0.00395066 0"/>
        <insertion segment="foot_r" at="-0.078248 0.00884541 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="ankle_r" coordinate="flex" r="0.05" phi_max="110" phi_ref="80" rho="0.5" sign="-1" offset="90" direction="-1"/>
      </path>
    </muscle>
    <muscle name="TA_L" f_max="800" l_opt="0.06" v_max="12" l_slack="geometry">
      <path kind="points" reference="ankle_l.flex=-20">
        <origin segment="shank_l" at="0.0298825 -0.012517 0"/>
        <via segment="shank_l" at="0.0291852 -0.201075 0"/>
        <insertion segment="foot_l" at="0.0507181 0.0176908 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="ankle_l" coordinate="flex" r="0.04" phi_max="80" phi_ref="110" rho="0.7" sign="1" offset="90" direction="-1"/>
      </path>
    </muscle>
    <muscle name="TA_R" f_max="800" l_opt="0.06" v_max="12" l_slack="geometry">
      <path kind="points" reference="ankle_r.flex=-20">
        <origin segment="shank_r" at="0.0298825 -0.012517 0"/>
        <via segment="shank_r" at="0.0291852 -0.201075 0"/>
        <insertion segment="foot_r" at="0.0507181 0.0176908 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="ankle_r" coordinate="flex" r="0.04" phi_max="80" phi_ref="110" rho="0.7" sign="1" offset="90" direction="-1"/>
      </path>
    </muscle>
    <muscle name="GAS_L" f_max="1500" l_opt="0.05" v_max="12" l_slack="geometry">
      <path kind="points" reference="knee_l.flex=15 ankle_l.flex=10">
        <origin segment="thigh_l" at="-0.0383163 -0.209817 0"/>
        <insertion segment="foot_l" at="-0.0734715 0.00884541 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="ankle_l" coordinate="flex" r="0.05" phi_max="110" phi_ref="80" rho="0.7" sign="-1" offset="90" direction="-1"/>
        <joint name="knee_l" coordinate="flex" r="0.05" phi_max="140" phi_ref="165" rho="0.7" sign="1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="GAS_R" f_max="1500" l_opt="0.05" v_max="12" l_slack="geometry">
      <path kind="points" reference="knee_r.flex=15 ankle_r.flex=10">
        <origin segment="thigh_r" at="-0.0383163 -0.209817 0"/>
        <insertion segment="foot_r" at="-0.0734715 0.00884541 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="ankle_r" coordinate="flex" r="0.05" phi_max="110" phi_ref="80" rho="0.7" sign="-1" offset="90" direction="-1"/>
        <joint name="knee_r" coordinate="flex" r="0.05" phi_max="140" phi_ref="165" rho="0.7" sign="1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="VAS_L" f_max="6000" l_opt="0.08" v_max="12" l_slack="geometry">
      <path kind="points" reference="knee_l.flex=55">
        <origin segment="thigh_l" at="0.0261843 -0.099668 0"/>
        <via segment="thigh_l" at="0.0829169 -0.23539 0"/>
        <insertion segment="shank_l" at="0.0498041 0.127632 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="knee_l" coordinate="flex" r="0.06" phi_max="165" phi_ref="125" rho="0.7" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="VAS_R" f_max="6000" l_opt="0.08" v_max="12" l_slack="geometry">
      <path kind="points" reference="knee_r.flex=55">
        <origin segment="thigh_r" at="0.0261843 -0.099668 0"/>
        <via segment="thigh_r" at="0.0829169 -0.23539 0"/>
        <insertion segment="shank_r" at="0.0498041 0.127632 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="knee_r" coordinate="flex" r="0.06" phi_max="165" phi_ref="125" rho="0.7" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="HAM_L" f_max="3000" l_opt="0.1" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_l.flex=25 knee_l.flex=0">
        <origin segment="hip_l" at="-0.0582 -0.06 -0.045"/>
        <insertion segment="shank_l" at="-0.0487085 0.174448 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="knee_l" coordinate="flex" r="0.05" phi_max="180" phi_ref="180" rho="0.7" sign="1" offset="180" direction="-1"/>
        <joint name="hip_l" coordinate="flex" r="0.08" phi_ref="155" rho="0.7" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="HAM_R" f_max="3000" l_opt="0.1" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_r.flex=25 knee_r.flex=0">
        <origin segment="hip_r" at="-0.0582 -0.06 0.045"/>
        <insertion segment="shank_r" at="-0.0487085 0.174448 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="knee_r" coordinate="flex" r="0.05" phi_max="180" phi_ref="180" rho="0.7" sign="1" offset="180" direction="-1"/>
        <joint name="hip_r" coordinate="flex" r="0.08" phi_ref="155" rho="0.7" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="RF_L" f_max="1000" l_opt="0.08" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_l.flex=10 knee_l.flex=55">
        <origin segment="hip_l" at="0.0754 0.03 -0.045"/>
        <via segment="thigh_l" at="0.0829169 -0.23539 0"/>
        <insertion segment="shank_l" at="0.0498041 0.127632 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="hip_l" coordinate="flex" r="0.08" phi_ref="170" rho="0.3" sign="1" offset="180" direction="-1"/>
        <joint name="knee_l" coordinate="flex" r="0.06" phi_max="165" phi_ref="125" rho="0.5" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="RF_R" f_max="1000" l_opt="0.08" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_r.flex=10 knee_r.flex=55">
        <origin segment="hip_r" at="0.0754 0.03 0.045"/>
        <via segment="thigh_r" at="0.0829169 -0.23539 0"/>
        <insertion segment="shank_r" at="0.0498041 0.127632 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="hip_r" coordinate="flex" r="0.08" phi_ref="170" rho="0.3" sign="1" offset="180" direction="-1"/>
        <joint name="knee_r" coordinate="flex" r="0.06" phi_max="165" phi_ref="125" rho="0.5" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="GLU_L" f_max="1500" l_opt="0.11" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_l.flex=30">
        <origin segment="hip_l" at="-0.1651 0.0177 -0.045"/>
        <insertion segment="thigh_l" at="-0.0349124 0.0258419 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="hip_l" coordinate="flex" r="0.1" phi_ref="150" rho="0.5" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="GLU_R" f_max="1500" l_opt="0.11" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_r.flex=30">
        <origin segment="hip_r" at="-0.1651 0.0177 0.045"/>
        <insertion segment="thigh_r" at="-0.0349124 0.0258419 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="hip_r" coordinate="flex" r="0.1" phi_ref="150" rho="0.5" sign="-1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="HFL_L" f_max="2000" l_opt="0.11" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_l.flex=0">
        <origin segment="hip_l" at="0.03 0.0485 -0.045"/>
        <via segment="hip_l" at="0.0921 -0.02 -0.045"/>
        <insertion segment="thigh_l" at="0.0174562 0.03457 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="hip_l" coordinate="flex" r="0.1" phi_ref="180" rho="0.5" sign="1" offset="180" direction="-1"/>
      </path>
    </muscle>
    <muscle name="HFL_R" f_max="2000" l_opt="0.11" v_max="12" l_slack="geometry">
      <path kind="points" reference="hip_r.flex=0">
        <origin segment="hip_r" at="0.03 0.0485 0.045"/>
        <via segment="hip_r" at="0.0921 -0.02 0.045"/>
        <insertion segment="thigh_r" at="0.0174562 0.03457 0"/>
      </path>
      <path kind="joint_angle">
        <joint name="hip_r" coordinate="flex" r="0.1" phi_ref="180" rho="0.5" sign="1" offset="180" direction="-1"/>
      </path>
    </muscle>
  </muscles>
  <platform size="1.2 0.05 1.0" friction="1.0" restitution="0" contact_stiffness="1e+06" contact_damping="5000"/>
  <simulation substep="0.001" solver="newton_raphson" leg_self_collision="false" gravity="9.81"/>
</vibwalk_model>
