<?xml version="1.0"?>
<!-- ABB IRB 140 (6 kg payload, 810 mm reach), one 6-DOF arm, for forcecell. -->
<!-- Written for forcecell; the numbers and their sources are listed in resources/robots/README.md. -->
<!-- Kinematics, joint limits and max speeds: ABB IRB 140 product specification. -->
<!-- Masses: 98 kg in total (product specification) distributed over the links (estimate). -->
<!-- Inertias: uniform solid filling each link's collision primitives, scaled to the link mass. -->
<!-- Servo gains (simulator law, 2 kHz: e_v = kp (q_ref - q) + qd_ref - qd, -->
<!-- tau = kv e_v + ki integral(e_v) + tau_ffw, saturated at torque_limit): -->
<!--   the velocity loop J_eff qdd = kv e_v is first order with bandwidth kv / J_eff; we choose -->
<!--   80 rad/s (inside 60..100), with J_eff = link inertia seen by the joint at the home pose -->
<!--   + armature motor_inertia * gear_ratio^2 (the J_eff comment at every drive). kv h / J_eff -->
<!--   = 0.04 at h = 0.5 ms, far from the discrete stability limit. The position loop kp = 80/4 -->
<!--   = 20 1/s is four times slower so that the cascade stays decoupled, and ki = kv * 80 / 5 -->
<!--   puts the PI zero ki/kv = 16 rad/s at a fifth of the bandwidth (little overshoot). -->
<!-- <visual> meshes are generated from the <collision> primitives: -->
<!--   fc_meshgen resources/robots/irb140/irb140.urdf resources/robots/irb140/meshes -->
<robot name="irb140" xmlns:forcecell="https://forcecell.dev/urdf">
  <material name="abb_orange"><color rgba="0.89 0.41 0.13 1"/></material>
  <material name="abb_grey"><color rgba="0.30 0.30 0.32 1"/></material>

  <!-- base: robot base frame B at the foot, z up, x forward -->
  <link name="irb140_base_link">
    <inertial>
      <origin xyz="-0.02 0 0.05" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="0.349" ixy="0" ixz="0" iyy="0.349" iyz="0" izz="0.648"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_base_link.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.36 0.36 0.1"/></geometry>
    </collision>
  </link>

  <!-- ABB axis 1 -->
  <joint name="irb140_joint_1" type="revolute">
    <parent link="irb140_base_link"/>
    <child link="irb140_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592654" upper="3.141592654" effort="200" velocity="3.490658504"/>
  </joint>
  <!-- J_eff = 3.183 (links at home) + 3.6 (armature) kg m^2: kv/J_eff = 80.1 rad/s -->
  <forcecell:drive joint="irb140_joint_1" gear_ratio="120" tau_c_min="-6" tau_c_max="6" viscous="1.5"
      motor_inertia="0.00025" kp="20" kv="543" ki="8690" torque_limit="200" encoder_bits="17"
      torque_noise="0.28"/>

  <link name="irb140_link_1">
    <inertial>
      <origin xyz="0.0114894 0 0.229873" rpy="0 0 0"/>
      <mass value="24"/>
      <inertia ixx="0.236687" ixy="0" ixz="-0.0276098" iyy="0.239953" iyz="0" izz="0.203952"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_link_1.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.13" length="0.2"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.05 0 0.33" rpy="0 0 0"/>
      <geometry><box size="0.18 0.22 0.08"/></geometry>
    </collision>
  </link>

  <!-- ABB axis 2 -->
  <joint name="irb140_joint_2" type="revolute">
    <parent link="irb140_link_1"/>
    <child link="irb140_link_2"/>
    <origin xyz="0.07 0 0.352" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.570796327" upper="1.919862177" effort="420" velocity="3.490658504"/>
  </joint>
  <!-- J_eff = 4.786 (links at home) + 3.6 (armature) kg m^2: kv/J_eff = 80.0 rad/s -->
  <forcecell:drive joint="irb140_joint_2" gear_ratio="120" tau_c_min="-6" tau_c_max="6" viscous="1.5"
      motor_inertia="0.00025" kp="20" kv="671" ki="10700" torque_limit="420" encoder_bits="17"
      torque_noise="0.28"/>

  <link name="irb140_link_2">
    <inertial>
      <origin xyz="0 0 0.141539" rpy="0 0 0"/>
      <mass value="18"/>
      <inertia ixx="0.556503" ixy="0" ixz="0" iyy="0.522064" iyz="0" izz="0.0922502"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_link_2.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.09" length="0.24"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <geometry><box size="0.1 0.08 0.3"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.36" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2"/></geometry>
    </collision>
  </link>

  <!-- ABB axis 3 -->
  <joint name="irb140_joint_3" type="revolute">
    <parent link="irb140_link_2"/>
    <child link="irb140_link_3"/>
    <origin xyz="0 0 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.01425728" upper="0.872664626" effort="160" velocity="4.537856055"/>
  </joint>
  <!-- J_eff = 1.487 (links at home) + 1.728 (armature) kg m^2: kv/J_eff = 79.9 rad/s -->
  <forcecell:drive joint="irb140_joint_3" gear_ratio="120" tau_c_min="-6" tau_c_max="6" viscous="1.5"
      motor_inertia="0.00012" kp="20" kv="257" ki="4110" torque_limit="160" encoder_bits="17"
      torque_noise="0.28"/>

  <link name="irb140_link_3">
    <inertial>
      <origin xyz="0.0299901 0 0" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.0542813" ixy="0" ixz="0" iyy="0.140561" iyz="0" izz="0.143752"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_link_3.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.22 0.16 0.15"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.17 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>

  <!-- ABB axis 4 -->
  <joint name="irb140_joint_4" type="revolute">
    <parent link="irb140_link_3"/>
    <child link="irb140_link_4"/>
    <origin xyz="0.22 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.490658504" upper="3.490658504" effort="30" velocity="6.283185307"/>
  </joint>
  <!-- J_eff = 0.01862 (links at home) + 0.256 (armature) kg m^2: kv/J_eff = 80.1 rad/s -->
  <forcecell:drive joint="irb140_joint_4" gear_ratio="80" tau_c_min="-2.5" tau_c_max="2.5" viscous="0.5"
      motor_inertia="4e-05" kp="20" kv="22" ki="352" torque_limit="30" encoder_bits="17"
      torque_noise="0.1"/>

  <link name="irb140_link_4">
    <inertial>
      <origin xyz="0.0889868 0 0" rpy="0 0 0"/>
      <mass value="6.5"/>
      <inertia ixx="0.010685" ixy="0" ixz="0" iyy="0.0200162" iyz="0" izz="0.0212527"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_link_4.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0.06 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.055" length="0.12"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.14 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.12 0.09"/></geometry>
    </collision>
  </link>

  <!-- ABB axis 5 -->
  <joint name="irb140_joint_5" type="revolute">
    <parent link="irb140_link_4"/>
    <child link="irb140_link_5"/>
    <origin xyz="0.16 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.00712864" upper="2.00712864" effort="30" velocity="6.283185307"/>
  </joint>
  <!-- J_eff = 0.008098 (links at home) + 0.256 (armature) kg m^2: kv/J_eff = 79.9 rad/s -->
  <forcecell:drive joint="irb140_joint_5" gear_ratio="80" tau_c_min="-2.5" tau_c_max="2.5" viscous="0.5"
      motor_inertia="4e-05" kp="20" kv="21.1" ki="338" torque_limit="30" encoder_bits="17"
      torque_noise="0.1"/>

  <link name="irb140_link_5">
    <inertial>
      <origin xyz="0.0099115 0 0" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.00415373" ixy="0" ixz="0" iyy="0.00401349" iyz="0" izz="0.00483409"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_link_5.stl"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.570796327 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.035 0 0" rpy="0 1.570796327 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>

  <!-- ABB axis 6; its frame is the tool flange (z out of the flange, x down at q = 0) -->
  <joint name="irb140_joint_6" type="revolute">
    <parent link="irb140_link_5"/>
    <child link="irb140_link_6"/>
    <origin xyz="0.065 0 0" rpy="0 1.570796327 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.981317008" upper="6.981317008" effort="15" velocity="7.853981634"/>
  </joint>
  <!-- J_eff = 0.0004961 (links at home) + 0.0625 (armature) kg m^2: kv/J_eff = 80.0 rad/s -->
  <forcecell:drive joint="irb140_joint_6" gear_ratio="50" tau_c_min="-2.5" tau_c_max="2.5" viscous="0.5"
      motor_inertia="2.5e-05" kp="20" kv="5.04" ki="80.6" torque_limit="15" encoder_bits="17"
      torque_noise="0.1"/>

  <link name="irb140_link_6">
    <inertial>
      <origin xyz="0 0 -0.006" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.000260063" ixy="0" ixz="0" iyy="0.000260063" iyz="0" izz="0.000496125"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_link_6.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0315" length="0.012"/></geometry>
    </collision>
  </link>

  <!-- parallel gripper on the flange (forcecell's own design: the geometry of the YuMi smart
       gripper's fingers on a heavier base, 40 N grip force), as in the thesis' IRB140 snapfit -->
  <joint name="irb140_joint_gripper" type="fixed">
    <parent link="irb140_link_6"/>
    <child link="irb140_gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="irb140_gripper_base">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000416667" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000416667"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_gripper_base.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.08 0.06 0.08"/></geometry>
    </collision>
  </link>

  <!-- finger a opens along +x of the flange, 0..25 mm -->
  <joint name="irb140_finger_a" type="prismatic">
    <parent link="irb140_gripper_base"/>
    <child link="irb140_finger_a"/>
    <origin xyz="0 0 0.0837" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.025" effort="40" velocity="0.025"/>
  </joint>
  <!-- J_eff = 0.01 (links at home) + 0.987 (armature) kg m^2 [kg]: kv/J_eff = 80.0 rad/s -->
  <forcecell:drive joint="irb140_finger_a" gear_ratio="3141.59" tau_c_min="-1" tau_c_max="1" viscous="5"
      motor_inertia="1e-07" kp="20" kv="79.8" ki="1280" torque_limit="40" encoder_bits="17"
      torque_noise="0.1"/>

  <link name="irb140_finger_a">
    <inertial>
      <origin xyz="0.004 0 0.0225" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.02083e-06" ixy="0" ixz="0" iyy="1.74083e-06" iyz="0" izz="3.86667e-07"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_finger_a.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0.004 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.008 0.02 0.045"/></geometry>
    </collision>
  </link>

  <!-- finger b opens along -x of the flange, 0..25 mm -->
  <joint name="irb140_finger_b" type="prismatic">
    <parent link="irb140_gripper_base"/>
    <child link="irb140_finger_b"/>
    <origin xyz="0 0 0.0837" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.025" effort="40" velocity="0.025"/>
  </joint>
  <!-- J_eff = 0.01 (links at home) + 0.987 (armature) kg m^2 [kg]: kv/J_eff = 80.0 rad/s -->
  <forcecell:drive joint="irb140_finger_b" gear_ratio="3141.59" tau_c_min="-1" tau_c_max="1" viscous="5"
      motor_inertia="1e-07" kp="20" kv="79.8" ki="1280" torque_limit="40" encoder_bits="17"
      torque_noise="0.1"/>

  <link name="irb140_finger_b">
    <inertial>
      <origin xyz="-0.004 0 0.0225" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.02083e-06" ixy="0" ixz="0" iyy="1.74083e-06" iyz="0" izz="3.86667e-07"/>
    </inertial>
    <visual>
      <geometry><mesh filename="meshes/irb140_finger_b.stl"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.004 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.008 0.02 0.045"/></geometry>
    </collision>
  </link>

  <!-- home: a ready pose, tool flange pointing down in front of the robot -->
  <forcecell:arm name="irb140" base_link="irb140_base_link" flange_link="irb140_link_6"
      home="0.0000 0.2000 0.3000 0.0000 1.0708 0.0000"/>

  <!-- TCP between the finger pads (middle of the 45 mm fingers) -->
  <forcecell:gripper arm="irb140" finger_joints="irb140_finger_a irb140_finger_b" max_force="40"
      tcp_xyz="0 0 0.1062" tcp_rpy="0 0 0"/>
</robot>
