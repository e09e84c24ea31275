<?xml version="1.0"?>
<!-- Box into fixture (thesis 3.3 and 6.2): YuMi's left arm, a tray with the gray box, and a
     corner fixture standing on a table F/T sensor. World = YuMi's base frame, table top z = 0.
     Units: metres, kilograms, degrees (rpy_deg, R = Rz Ry Rx). -->
<station version="1">
  <!-- contact materials: stiffness 0 = rigid contact. The fixture stands on the F/T sensor
       on rubber feet: 10 N/mm, well damped (thesis 7.3 spans foam ~1 N/mm to a table
       ~100 N/mm). With a stiffer mount the thesis' impedance parameters limit-cycle through
       the three-sample interface delay, because the simulated arm has no gearbox elasticity. -->
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.35"/>
  <material name="fixture_alu" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <!-- ATI Mini40 under the fixture (thesis 2.3); noise of the order of its resolution -->
  <sensor name="table_ft" type="ft" mount="world" xyz="0.38 0.05 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- corner fixture: a plate with a wall on its -y side and one on its +x side -->
  <fixture name="corner_fixture" mount="table_ft" material="fixture_alu" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.1 0.1 0.008" xyz="0 0 0.004" rgba="0.7 0.72 0.75 1"/>
    <box size="0.1 0.01 0.012" xyz="0 -0.045 0.014" rgba="0.55 0.58 0.62 1"/>
    <box size="0.01 0.09 0.012" xyz="0.045 0.005 0.014" rgba="0.55 0.58 0.62 1"/>
  </fixture>

  <!-- tray on the table: four low walls around a 48 mm x 48 mm pocket -->
  <fixture name="tray" mount="world" material="abs" xyz="0.34 0.22 0" rpy_deg="0 0 0">
    <box size="0.068 0.01 0.01" xyz="0 0.029 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.068 0.01 0.01" xyz="0 -0.029 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.01 0.048 0.01" xyz="0.029 0 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.01 0.048 0.01" xyz="-0.029 0 0.005" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- the gray box, 40 mm cube of ABS; its pose in the tray varies by a few mm and degrees -->
  <part name="gray_box" mass="0.06" material="abs" xyz="0.34 0.22 0.02" rpy_deg="0 0 0">
    <box size="0.04 0.04 0.04" rgba="0.5 0.5 0.52 1"/>
    <uncertainty xyz="0.0025 0.0025 0" rpy_deg="0 0 3"/>
  </part>

  <!-- frames: the fixture's inner corner (thesis Fig. 6.3: f1), the box corner that must
       end up there, and the robot targets (TCP frames, tool z pointing down) -->
  <frame name="fixture_corner" attached_to="corner_fixture" xyz="0.04 -0.04 0.008" rpy_deg="0 0 0"/>
  <frame name="box_corner" attached_to="gray_box" xyz="0.02 -0.02 -0.02" rpy_deg="0 0 0"/>
  <frame name="box_grasp" attached_to="gray_box" xyz="0 0 0.0225" rpy_deg="180 0 0"/>
  <frame name="box_above" attached_to="gray_box" xyz="0 0 0.0825" rpy_deg="180 0 0"/>
  <frame name="fixture_approach" attached_to="fixture_corner" xyz="-0.026 0.026 0.0505" rpy_deg="180 0 0"/>
  <frame name="fixture_above" attached_to="fixture_corner" xyz="-0.026 0.026 0.1005" rpy_deg="180 0 0"/>
  <frame name="fixture_retract" attached_to="fixture_corner" xyz="-0.02 0.02 0.11" rpy_deg="180 0 0"/>

  <!-- the gripper TCP of YuMi's left arm (between the finger pads) -->
  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>

  <!-- The task at the high level (thesis 6.2): the box put into the fixture's corner. `forcecell
       plan` turns it into a program (project.xml here is the hand-written equivalent): pick
       the box from its tray by position, start the skill 6 mm beyond the corner in x and y
       and 8 mm above it, the library's box_in_fixture skill, release, retract. -->
  <assembly product="box_in_fixture">
    <grasp part="gray_box" frame="box_grasp" tool="gripper_left" approach="0.06"/>
    <operation id="box_into_fixture" moved="gray_box" base="corner_fixture">
      <relation frame="box_corner" target="fixture_corner" tolerance="0.0005"/>
      <skill name="box_in_fixture" sensor="table_ft" start_offset="-0.006 0.006 0.008">
        <bind frame="f1" to="fixture_corner"/>
        <bind tool="tool1" to="gripper_left"/>
      </skill>
      <retract frame="fixture_retract"/>
    </operation>
  </assembly>
</station>
