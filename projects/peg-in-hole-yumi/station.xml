<?xml version="1.0"?>
<!-- Peg-in-hole with a tilted approach (thesis 3.3, "Insert red button into yellow case"), on
     YuMi's left arm: the red button is a 19.6 mm square peg, the yellow case has a 20.2 mm
     square hole, 15 mm deep (0.3 mm of play a side), and stands on a table F/T sensor. World =
     YuMi's base frame, table top z = 0. Units: metres, kilograms, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <material name="case_mount" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.38 0.05 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- the yellow case, 60 x 60 x 20 mm, its hole in the middle; fixture frame at its base -->
  <fixture name="yellow_case" mount="table_ft" material="case_mount" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.06 0.06 0.005" xyz="0 0 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.06 0.0199 0.015" xyz="0 -0.02005 0.0125" rgba="0.95 0.8 0.1 1"/>
    <box size="0.06 0.0199 0.015" xyz="0 0.02005 0.0125" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0199 0.0202 0.015" xyz="-0.02005 0 0.0125" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0199 0.0202 0.015" xyz="0.02005 0 0.0125" rgba="0.95 0.8 0.1 1"/>
    <!-- the case sits in a fixture against a stop in x; its place along y varies by 1 mm -->
    <uncertainty xyz="0.0002 0.001 0" rpy_deg="0 0 0.3"/>
  </fixture>

  <fixture name="tray" mount="world" material="abs" xyz="0.34 0.22 0" rpy_deg="0 0 0">
    <box size="0.036 0.006 0.008" xyz="0 0.015 0.004" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.006 0.008" xyz="0 -0.015 0.004" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- the red button: a 19.6 x 19.6 x 30 mm peg, frame at its centre -->
  <part name="red_button" mass="0.02" material="abs" xyz="0.34 0.22 0.0151" rpy_deg="0 0 0">
    <box size="0.0196 0.0196 0.03" rgba="0.85 0.1 0.1 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- f1: the hole's centre at the case's top surface -->
  <frame name="hole_f1" attached_to="yellow_case" xyz="0 0 0.02" rpy_deg="0 0 0"/>
  <frame name="hole_seat" attached_to="yellow_case" xyz="0 0 0.005" rpy_deg="0 0 0"/>
  <frame name="button_bottom" attached_to="red_button" xyz="0 0 -0.015" rpy_deg="0 0 0"/>
  <frame name="button_grasp" attached_to="red_button" xyz="0 0 0.0325" rpy_deg="180 0 0"/>
  <frame name="button_above" attached_to="red_button" xyz="0 0 0.0825" rpy_deg="180 0 0"/>
  <!-- start: the button tilted 10 degrees, its +y bottom edge down, the bottom's centre 1.7 mm
       to -y of the hole's centre and 5 mm above the surface -->
  <frame name="bottom_approach" attached_to="hole_f1" xyz="0 -0.0017 0.005" rpy_deg="-10 0 0"/>
  <frame name="button_approach" attached_to="bottom_approach" xyz="0 0 0.0475" rpy_deg="180 0 0"/>
  <frame name="button_approach_above" attached_to="button_approach" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="retract" attached_to="hole_f1" xyz="0 0 0.09" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- f2: the centre of the button's bottom face, axes of the button -->
  <tool name="button_bottom_tool" robot="yumi" arm="left" xyz="0 0 0.1607" rpy_deg="180 0 0"/>
</station>
