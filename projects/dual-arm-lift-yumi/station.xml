<?xml version="1.0"?>
<!-- Dual-arm lift and turn (thesis 3.3, "Lift and turn yellow box and red button" with both
     arms): YuMi grips a long box at both ends and moves it with one two-chain skill. World =
     YuMi's base frame, table top z = 0. Units: metres, kilograms, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.35"/>
  <material name="plate_rubber" stiffness="1e4" damping="200" friction="0.4"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <!-- the box stands on a plate on a table F/T sensor: the sensor sees it leave and return -->
  <sensor name="table_ft" type="ft" mount="world" xyz="0.4 0 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>
  <fixture name="plate" mount="table_ft" material="plate_rubber" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.08 0.2 0.008" xyz="0 0 0.004" rgba="0.7 0.72 0.75 1"/>
  </fixture>

  <!-- a 30 x 150 x 30 mm box, 150 g, lying across in front of YuMi -->
  <part name="long_box" mass="0.15" material="abs" xyz="0.4 0 0.053" rpy_deg="0 0 0">
    <box size="0.03 0.15 0.03" rgba="0.95 0.8 0.1 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- grasps 55 mm from the centre, finger tips 15 mm below the top -->
  <frame name="grasp_left" attached_to="long_box" xyz="0 0.055 0.0075" rpy_deg="180 0 0"/>
  <frame name="grasp_right" attached_to="long_box" xyz="0 -0.055 0.0075" rpy_deg="180 0 0"/>
  <frame name="above_left" attached_to="grasp_left" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="above_right" attached_to="grasp_right" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="box_centre" attached_to="long_box" xyz="0 0 0" rpy_deg="0 0 0"/>
  <!-- f1 of the lift: at the box's centre on the plate, world axes -->
  <frame name="lift_f1" attached_to="plate" xyz="0 0 0.008" rpy_deg="0 0 0"/>
  <!-- where the box must end: turned 20 degrees about the vertical through the left grasp
       (55 mm from the centre), on the plate. The skill turns about the gripper's z, which
       points down: +20 degrees there is -20 degrees about the world's z. -->
  <frame name="box_goal" attached_to="plate" xyz="-0.01881 0.00332 0.023" rpy_deg="0 0 -20"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool name="gripper_right" robot="yumi" arm="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
</station>
