<?xml version="1.0"?>
<!-- The red-button part of the emergency stop (thesis 3.3): YuMi picks the yellow case with its
     left arm while the right arm picks the red button, puts the case in a pocket on a table F/T
     sensor, inserts the button with the right arm (tilted peg-in-hole), then both arms lift the
     case with the button in it, turn it and put it down in the intermediate storage next to the
     pocket. World = YuMi's base frame, table top z = 0. Units: metres, kilograms, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <material name="fixture_mount" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.4 0 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- on the sensor: a pocket for the case, 43 x 114 mm (1.5 / 2 mm of play: the fingers do
       not centre the case, so it is aligned against the -x wall by a guarded motion before
       the button goes in) and, 100 mm
       nearer the robot, a plate for the intermediate storage -->
  <fixture name="case_fixture" mount="table_ft" material="fixture_mount" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.06 0.13 0.005" xyz="0 0 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.005 0.124 0.008" xyz="-0.024 0 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.005 0.124 0.008" xyz="0.024 0 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.043 0.005 0.008" xyz="0 -0.0595 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.043 0.005 0.008" xyz="0 0.0595 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.08 0.16 0.005" xyz="-0.1 0 0.0025" rgba="0.55 0.7 0.55 1"/>
    <box size="0.04 0.02 0.005" xyz="-0.05 0 0.0025" rgba="0.6 0.62 0.66 1"/>
  </fixture>

  <fixture name="case_tray" mount="world" material="abs" xyz="0.34 0.25 0" rpy_deg="0 0 0">
    <box size="0.03 0.005 0.005" xyz="0 0.058 0.0025" rgba="0.2 0.35 0.6 1"/>
    <box size="0.03 0.005 0.005" xyz="0 -0.058 0.0025" rgba="0.2 0.35 0.6 1"/>
  </fixture>
  <fixture name="button_tray" mount="world" material="abs" xyz="0.34 -0.25 0" rpy_deg="0 0 0">
    <box size="0.036 0.006 0.008" xyz="0 0.015 0.004" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.006 0.008" xyz="0 -0.015 0.004" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- the yellow case, 40 x 110 x 20 mm, frame at its centre; a 20.2 mm square hole, 15 mm
       deep, 33 mm to -y of the centre (the grippers hold it 71 mm apart: their wrists are
       60 mm across) -->
  <part name="yellow_case" mass="0.1" material="abs" xyz="0.34 0.25 0.0101" rpy_deg="0 0 0">
    <box size="0.04 0.11 0.005" xyz="0 0 -0.0075" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0099 0.11 0.015" xyz="-0.01505 0 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0099 0.11 0.015" xyz="0.01505 0 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0202 0.0119 0.015" xyz="0 -0.04905 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0202 0.0779 0.015" xyz="0 0.01605 0.0025" rgba="0.95 0.8 0.1 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>
  <!-- the button's tray holds it to 0.2 mm across the fingers' closing direction (x): the
       fingers stop where they touch and do not centre it, and the insertion has 0.3 mm -->
  <part name="red_button" mass="0.02" material="abs" xyz="0.34 -0.25 0.0151" rpy_deg="0 0 0">
    <box size="0.0196 0.0196 0.03" rgba="0.85 0.1 0.1 1"/>
    <uncertainty xyz="0.0002 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- the case: grasp 38 mm to +y of its centre, finger tips 5 mm below its top -->
  <frame name="case_grasp" attached_to="yellow_case" xyz="0 0.038 0.0275" rpy_deg="180 0 0"/>
  <frame name="case_above" attached_to="case_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- the case placed in its pocket (centre 15 mm above the fixture frame) plus 1 mm -->
  <frame name="case_in_pocket" attached_to="case_fixture" xyz="0 0 0.016" rpy_deg="0 0 0"/>
  <frame name="case_place" attached_to="case_in_pocket" xyz="0 0.038 0.0275" rpy_deg="180 0 0"/>
  <frame name="case_place_above" attached_to="case_place" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="case_regrasp" attached_to="case_fixture" xyz="0 0.038 0.0425" rpy_deg="180 0 0"/>
  <frame name="case_regrasp_above" attached_to="case_regrasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- the hole where the aligned case has it (against the pocket's -x wall): f1 of the
       peg-in-hole; the align skill's f1 is the wall -->
  <frame name="hole_f1" attached_to="case_fixture" xyz="-0.0015 -0.033 0.025" rpy_deg="0 0 0"/>
  <frame name="pocket_wall" attached_to="case_fixture" xyz="-0.0215 0 0.005" rpy_deg="0 0 0"/>
  <frame name="button_bottom" attached_to="red_button" xyz="0 0 -0.015" rpy_deg="0 0 0"/>
  <frame name="button_grasp" attached_to="red_button" xyz="0 0 0.0325" rpy_deg="180 0 0"/>
  <frame name="button_above" attached_to="red_button" xyz="0 0 0.0825" rpy_deg="180 0 0"/>
  <frame name="bottom_approach" attached_to="hole_f1" xyz="0 -0.0017 0.005" rpy_deg="-10 0 0"/>
  <frame name="button_approach" attached_to="bottom_approach" xyz="0 0 0.0475" rpy_deg="180 0 0"/>
  <frame name="button_approach_above" attached_to="button_approach" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <!-- the lift: f1 at the pocket, world axes; the case ends on the storage plate -->
  <frame name="lift_f1" attached_to="case_fixture" xyz="0 0 0.005" rpy_deg="0 0 0"/>
  <frame name="case_centre" attached_to="yellow_case" xyz="0 0 0" rpy_deg="0 0 0"/>
  <!-- the bottom of the case's hole: where the button's bottom ends -->
  <frame name="case_hole_bottom" attached_to="yellow_case" xyz="0 -0.033 -0.005" rpy_deg="0 0 0"/>
  <!-- where the case ends in the storage: aligned 1.5 mm to -x in the pocket, turned -20
       degrees about the left grasp (38 mm from its centre), carried 100 mm to -x, on the
       plate: centre (-1.5 - 100 - 38 sin 20, 38 (1 - cos 20)) mm from the pocket's. The
       project accepts 10 mm: the grasps are off by up to a millimetre each, and the turn and the
       100 mm carry multiply that; a storage shelf needs no more -->
  <frame name="storage_spot" attached_to="case_fixture" xyz="-0.1145 0.0023 0.015" rpy_deg="0 0 -20"/>
  <frame name="button_centre" attached_to="red_button" xyz="0 0 0" rpy_deg="0 0 0"/>
  <frame name="retract_left" attached_to="world" xyz="0.3 0.2 0.15" rpy_deg="180 0 0"/>
  <frame name="retract_right" attached_to="world" xyz="0.3 -0.2 0.15" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool name="gripper_right" robot="yumi" arm="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool name="button_bottom_tool" robot="yumi" arm="right" xyz="0 0 0.1607" rpy_deg="180 0 0"/>
</station>
