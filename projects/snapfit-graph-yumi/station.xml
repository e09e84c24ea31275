<?xml version="1.0"?>
<!-- The snapfit example of thesis 6.2 as an assembly graph: YuMi's left arm puts the gray
     bottom box from its tray into a pocket on the table F/T sensor (the library's box-in-
     fixture skill: three guarded motions into the pocket's +x/-y corner), then the switch
     from its tray into the box's slot (the library's snapfit skill). `forcecell plan` makes
     the program; project.xml runs what it makes. World = YuMi's base frame, table top z = 0.
     Units: metres, kilograms, degrees.
     The box is snapfit-yumi's bottom box narrowed to 44 mm (x) so the gripper (50 mm open)
     holds it: a pocket slot 10.8 mm wide, 31 mm long, 16 mm deep, a 4 mm guide rail ending
     3 mm before it, two spring lips (latches on the part: they travel with the box). The
     pocket leaves 3 mm of play per axis: its walls hold the box against the snapfit's pushes. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <material name="fixture_alu" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.38 0.05 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- the pocket: floor 6 mm, walls 8 mm above it, inside 47 x 73 mm -->
  <fixture name="box_pocket" mount="table_ft" material="fixture_alu" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.071 0.097 0.006" xyz="0 0 0.003" rgba="0.7 0.72 0.75 1"/>
    <box size="0.008 0.097 0.008" xyz="0.0275 0 0.01" rgba="0.55 0.58 0.62 1"/>
    <box size="0.008 0.097 0.008" xyz="-0.0275 0 0.01" rgba="0.55 0.58 0.62 1"/>
    <box size="0.047 0.008 0.008" xyz="0 0.0405 0.01" rgba="0.55 0.58 0.62 1"/>
    <box size="0.047 0.008 0.008" xyz="0 -0.0405 0.01" rgba="0.55 0.58 0.62 1"/>
  </fixture>
  <!-- trays: the box's (50 x 74 mm inside) and the switch's (as in snapfit-yumi) -->
  <fixture name="box_tray" mount="world" material="abs" xyz="0.33 0.31 0" rpy_deg="0 0 0">
    <box size="0.06 0.005 0.006" xyz="0 0.0395 0.003" rgba="0.2 0.35 0.6 1"/>
    <box size="0.06 0.005 0.006" xyz="0 -0.0395 0.003" rgba="0.2 0.35 0.6 1"/>
    <box size="0.005 0.074 0.006" xyz="0.0275 0 0.003" rgba="0.2 0.35 0.6 1"/>
    <box size="0.005 0.074 0.006" xyz="-0.0275 0 0.003" rgba="0.2 0.35 0.6 1"/>
  </fixture>
  <fixture name="switch_tray" mount="world" material="abs" xyz="0.34 0.2 0" rpy_deg="0 0 0">
    <box size="0.034 0.006 0.01" xyz="0 0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.034 0.006 0.01" xyz="0 -0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="-0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- the gray bottom box, frame at its bottom centre -->
  <part name="gray_box" mass="0.08" material="abs" xyz="0.33 0.31 0.0001" rpy_deg="0 0 0">
    <box size="0.044 0.07 0.014" xyz="0 0 0.007" rgba="0.78 0.78 0.8 1"/>
    <box size="0.044 0.0195 0.016" xyz="0 -0.02525 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0166 0.0505 0.016" xyz="-0.0137 0.00975 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0166 0.0505 0.016" xyz="0.0137 0.00975 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0108 0.0195 0.016" xyz="0 0.02525 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0096 0.0165 0.004" xyz="-0.0102 -0.02675 0.032" rgba="0.6 0.62 0.66 1"/>
    <latch name="lip_px" xyz="0.0062 -0.008 0.0205" rpy_deg="0 0 0" axis="-1 0 0"
           stiffness="5000" damping="2" preload="2" travel="0.002" mass="0.001">
      <capsule radius="0.0015" length="0.008" rpy_deg="90 0 0" rgba="0.95 0.85 0.3 1"/>
    </latch>
    <latch name="lip_mx" xyz="-0.0062 -0.008 0.0205" rpy_deg="0 0 0" axis="1 0 0"
           stiffness="5000" damping="2" preload="2" travel="0.002" mass="0.001">
      <capsule radius="0.0015" length="0.008" rpy_deg="90 0 0" rgba="0.95 0.85 0.3 1"/>
    </latch>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>
  <part name="switch" mass="0.02" material="abs" xyz="0.34 0.2 0.0101" rpy_deg="0 0 0">
    <box size="0.01 0.03 0.0045" xyz="0 0 -0.00775" rgba="0.25 0.25 0.27 1"/>
    <box size="0.0086 0.03 0.004" xyz="0 0 -0.0035" rgba="0.2 0.2 0.22 1"/>
    <box size="0.01 0.03 0.0115" xyz="0 0 0.00425" rgba="0.25 0.25 0.27 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- the box: held 5 mm below its top (TCP 17.5 mm above it) over the front slab; its
       +x/-y bottom corner goes into the pocket's +x/-y inner corner -->
  <frame name="box_grasp" attached_to="gray_box" xyz="0 -0.02 0.0475" rpy_deg="180 0 0"/>
  <frame name="box_corner" attached_to="gray_box" xyz="0.022 -0.035 0" rpy_deg="0 0 0"/>
  <frame name="pocket_corner" attached_to="box_pocket" xyz="0.0235 -0.0365 0.006" rpy_deg="0 0 0"/>
  <!-- on the box, as in snapfit-yumi: the slot's near end (f1), the seat, the tilted start -->
  <frame name="slot_f1" attached_to="gray_box" xyz="0 -0.0155 0.03" rpy_deg="0 0 0"/>
  <frame name="slot_seat" attached_to="gray_box" xyz="0 0.0005 0.024" rpy_deg="0 0 0"/>
  <frame name="tip_approach" attached_to="slot_f1" xyz="0.0015 -0.005 0.005" rpy_deg="-15 0 0"/>
  <frame name="switch_approach" attached_to="tip_approach" xyz="0 -0.015 0.0375" rpy_deg="180 0 0"/>
  <frame name="retract" attached_to="slot_seat" xyz="0 0 0.09" rpy_deg="180 0 0"/>
  <frame name="switch_centre" attached_to="switch" xyz="0 0 0" rpy_deg="0 0 0"/>
  <frame name="switch_tip_frame" attached_to="switch" xyz="0 0.015 -0.01" rpy_deg="0 0 0"/>
  <frame name="switch_grasp" attached_to="switch" xyz="0 0 0.0275" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>

  <assembly product="switch_in_box">
    <grasp part="gray_box" frame="box_grasp" tool="gripper_left" approach="0.05"/>
    <grasp part="switch" frame="switch_grasp" tool="gripper_left" approach="0.05"/>
    <!-- the box into the pocket: start centred in it (1.5 mm back from the corner in x and y),
         8 mm up. Checked at the end of the program, the box's corner is within the pocket's
         play of 3 mm per axis: the snapfit's searches push it to the opposite walls -->
    <operation id="box_in_pocket" moved="gray_box" base="box_pocket" result="fixed_box">
      <relation frame="box_corner" target="pocket_corner" tolerance="0.0045"/>
      <skill name="box_in_fixture" sensor="table_ft" start_offset="-0.0015 0.0015 0.008">
        <bind frame="f1" to="pocket_corner"/>
        <bind tool="tool1" to="gripper_left"/>
      </skill>
    </operation>
    <operation id="snapfit" moved="switch" base="fixed_box">
      <relation frame="switch_centre" target="slot_seat" tolerance="0.001"/>
      <skill name="snapfit" sensor="table_ft" start="switch_approach">
        <bind frame="f1" to="slot_f1"/>
        <bind tool="tip" part_frame="switch_tip_frame"/>
      </skill>
      <retract frame="retract"/>
    </operation>
  </assembly>
</station>
