<?xml version="1.0"?>
<!-- A box on a conveyor (thesis 3.2: "in the case that the bottom box would be traveling on a
     conveyor belt, the fix transformation can be replaced by a time-varying transformation
     parameterized by chi_k, the known coordinates"): YuMi presses on a box that the belt carries
     along -y at 10 mm/s, sensing with a wrist F/T sensor. World = YuMi's base frame, table top
     z = 0. Units: metres, kilograms, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="belt_rubber" stiffness="0" damping="0" friction="0.8"/>
  <material name="cardboard" stiffness="0" damping="0" friction="0.5"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>
  <sensor name="wrist_ft" type="ft" mount="yumi/left" xyz="0 0 0" rpy_deg="0 0 0"
          force_noise="0.05" torque_noise="0.002" height="0.02"/>

  <!-- the belt: 80 mm wide, 400 mm long, its top 10 mm above the table -->
  <fixture name="belt" mount="world" material="belt_rubber" xyz="0.4 0.05 0" rpy_deg="0 0 0"
           conveyor_velocity="0 -0.01 0">
    <box size="0.08 0.4 0.01" xyz="0 0 0.005" rgba="0.15 0.15 0.17 1"/>
  </fixture>

  <!-- a 70 x 60 x 30 mm box riding on the belt -->
  <part name="box" mass="0.2" material="cardboard" xyz="0.4 0.1 0.025" rpy_deg="0 0 0">
    <box size="0.07 0.06 0.03" rgba="0.75 0.6 0.4 1"/>
  </part>

  <!-- f1 rides on the belt: where the box's top centre is at t = 0 -->
  <frame name="box_top_on_belt" attached_to="belt" xyz="0 0.05 0.04" rpy_deg="0 0 0"/>
  <!-- where the finger tips go first: 8 mm above the box top, tool z down -->
  <frame name="press_above" attached_to="box_top_on_belt" xyz="0 -0.015 0.008" rpy_deg="180 0 0"/>
  <frame name="away" attached_to="world" xyz="0.35 0.15 0.15" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- the tips of the open fingers -->
  <tool name="finger_tips" robot="yumi" arm="left" xyz="0 0 0.1357" rpy_deg="0 0 0"/>
</station>
