<?xml version="1.0"?>
<!-- Check the orientation of the yellow case (thesis 3.3, "Check if yellow case should be
     turned 180 degrees", Fig. 3.18). The case looks the same either way round, but a small peg
     under one corner must meet the slot of the gray box. It lies in its tray either way round
     (flip="z": turned 180 degrees with probability 1/2). The left arm sets it on a plate on
     the table F/T sensor with two grooves under the peg's two possible places; the groove on
     the +x side ends 5 mm beyond the peg, the other runs through. A slide in +y tells them
     apart: a force, the peg is at the corner with the largest x and y; none within 8 mm, the
     smallest. World = YuMi's base frame, table top z = 0. Units: m, kg, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <material name="fixture_mount" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.4 0 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- the plate, 80 x 140 mm, top 10 mm above its frame; grooves 6 mm wide and 4 mm deep at
       x = +-15 mm; the +x one is closed from y = +52 mm on -->
  <fixture name="check_plate" mount="table_ft" material="fixture_mount" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.08 0.14 0.006" xyz="0 0 0.003" rgba="0.6 0.62 0.66 1"/>
    <box size="0.022 0.14 0.004" xyz="-0.029 0 0.008" rgba="0.5 0.52 0.56 1"/>
    <box size="0.024 0.14 0.004" xyz="0 0 0.008" rgba="0.5 0.52 0.56 1"/>
    <box size="0.022 0.14 0.004" xyz="0.029 0 0.008" rgba="0.5 0.52 0.56 1"/>
    <box size="0.006 0.018 0.004" xyz="0.015 0.061 0.008" rgba="0.35 0.37 0.42 1"/>
  </fixture>
  <!-- the tray: two rails under the case's middle, clear of the peg -->
  <fixture name="case_tray" mount="world" material="abs" xyz="0.34 0.25 0" rpy_deg="0 0 0">
    <box size="0.004 0.1 0.004" xyz="0.005 0 0.002" rgba="0.2 0.35 0.6 1"/>
    <box size="0.004 0.1 0.004" xyz="-0.005 0 0.002" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.004 0.008" xyz="0 0.058 0.004" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.004 0.008" xyz="0 -0.058 0.004" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- the yellow case (solid here), 40 x 110 x 20 mm, frame at its centre; the peg, 4 x 4 x 3
       mm, under the corner at (+15, +45) mm -->
  <part name="yellow_case" mass="0.1" material="abs" xyz="0.34 0.25 0.014" rpy_deg="0 0 0">
    <box size="0.04 0.11 0.02" rgba="0.95 0.8 0.1 1"/>
    <box size="0.004 0.004 0.003" xyz="0.015 0.045 -0.0115" rgba="0.9 0.55 0.05 1"/>
    <uncertainty xyz="0.0005 0.0005 0" rpy_deg="0 0 0.5" flip="z"/>
  </part>

  <!-- the grasp 38 mm to +y of the centre, finger tips 5 mm below the top: the same for either
       orientation (the case is symmetric but for the peg) -->
  <frame name="case_grasp" attached_to="yellow_case" xyz="0 0.038 0.0275" rpy_deg="180 0 0"/>
  <frame name="case_above" attached_to="case_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- over the plate: the case's centre 6 mm above its seat on the plate (centre 20 mm above
       the plate's frame), the peg clear of the grooves' ends -->
  <frame name="case_on_plate" attached_to="check_plate" xyz="0 0 0.02" rpy_deg="0 0 0"/>
  <frame name="case_over_plate" attached_to="check_plate" xyz="0 0.038 0.0535" rpy_deg="180 0 0"/>
  <frame name="case_over_plate_high" attached_to="case_over_plate" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- f1 of the check: the plate's top, plate axes -->
  <frame name="plate_top" attached_to="check_plate" xyz="0 0 0.01" rpy_deg="0 0 0"/>
  <!-- after the check the case is set back where it was put down, 1 mm over its seat, the
       right way round: as it is (peg-at-max), or turned 180 degrees about its middle
       (peg-at-min: the gripper, 38 mm from the middle, goes round to the other side) -->
  <frame name="case_back_on_plate" attached_to="check_plate" xyz="0 0.038 0.0485" rpy_deg="180 0 0"/>
  <frame name="case_turned_on_plate" attached_to="check_plate" xyz="0 -0.038 0.0485" rpy_deg="180 0 180"/>
  <frame name="case_turned_over_plate_high" attached_to="case_turned_on_plate" xyz="0 0 -0.055" rpy_deg="0 0 0"/>
  <frame name="case_centre" attached_to="yellow_case" xyz="0 0 0" rpy_deg="0 0 0"/>
  <!-- the peg, and where it is when the case lies the right way round on the plate -->
  <frame name="case_peg" attached_to="yellow_case" xyz="0.015 0.045 -0.0115" rpy_deg="0 0 0"/>
  <frame name="peg_on_plate" attached_to="check_plate" xyz="0.015 0.045 0.0085" rpy_deg="0 0 0"/>
  <frame name="retract_left" attached_to="world" xyz="0.3 0.2 0.15" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
</station>
