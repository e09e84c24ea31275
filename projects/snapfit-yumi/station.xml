<?xml version="1.0"?>
<!-- Snapfit (thesis 3.2, Fig. 3.1-3.5) on YuMi's left arm: the gray bottom box is clamped in a
     fixture on a table F/T sensor, the switch stands in a tray. World = YuMi's base frame,
     table top z = 0. Units: metres, kilograms, degrees (rpy_deg, R = Rz Ry Rx).

     The bottom box (60 x 70 x 30 mm) has a pocket slot 10.8 mm wide, 31 mm long and 16 mm
     deep; a 4 mm guide rail on the top, flush with the slot's -x wall, ends 3 mm before the slot:
     a search in -x on the top surface in front of the slot lines the switch up with the slot. Two plastic
     lips on the slot's long walls (spring-loaded latches, r = 1.5 mm, 5 N/mm, 2 N preload) snap into the
     switch's side groove when it is pushed home: the snap is a real force transient.

     The switch (10 x 30 x 20 mm) is three blocks: a 4.5 mm lower band, a 4 mm groove band
     0.7 mm narrower on each side, and the upper band the gripper holds. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <!-- the box is clamped in its fixture on rubber feet (as box-in-fixture's fixture) -->
  <material name="box_clamped" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.38 0.05 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- fixture frame: the box's bottom centre; the slot runs along y -->
  <fixture name="bottom_box" mount="table_ft" material="box_clamped" xyz="0 0 0" rpy_deg="0 0 0">
    <!-- base, the front slab (one box under the whole landing area: no seams to slide
         over), the slot's side walls and its far end -->
    <box size="0.06 0.07 0.014" xyz="0 0 0.007" rgba="0.78 0.78 0.8 1"/>
    <box size="0.06 0.0195 0.016" xyz="0 -0.02525 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0246 0.0505 0.016" xyz="-0.0177 0.00975 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0246 0.0505 0.016" xyz="0.0177 0.00975 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0108 0.0195 0.016" xyz="0 0.02525 0.022" rgba="0.78 0.78 0.8 1"/>
    <!-- the guide rail stops 3 mm before the slot: a switch sliding off the rail's face onto
         the slot's coplanar wall would ride over a seam between two boxes -->
    <box size="0.0096 0.0165 0.004" xyz="-0.0102 -0.02675 0.032" rgba="0.6 0.62 0.66 1"/>
    <!-- lips near the slot's near end, 9.5 mm below the top, reaching 0.7 mm into the slot -->
    <latch name="lip_px" xyz="0.0062 -0.008 0.0205" rpy_deg="0 0 0" axis="-1 0 0"
           stiffness="5000" damping="2" preload="2" travel="0.002" mass="0.001">
      <capsule radius="0.0015" length="0.008" rpy_deg="90 0 0" rgba="0.95 0.85 0.3 1"/>
    </latch>
    <latch name="lip_mx" xyz="-0.0062 -0.008 0.0205" rpy_deg="0 0 0" axis="1 0 0"
           stiffness="5000" damping="2" preload="2" travel="0.002" mass="0.001">
      <capsule radius="0.0015" length="0.008" rpy_deg="90 0 0" rgba="0.95 0.85 0.3 1"/>
    </latch>
    <!-- clamped against a stop: its place varies by +-1.5 mm and +-0.3 degree -->
    <uncertainty xyz="0.0015 0.0015 0" rpy_deg="0 0 0.3"/>
  </fixture>

  <!-- switch tray: walls around a 14 x 34 mm pocket -->
  <fixture name="tray" mount="world" material="abs" xyz="0.34 0.22 0" rpy_deg="0 0 0">
    <box size="0.034 0.006 0.01" xyz="0 0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.034 0.006 0.01" xyz="0 -0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="-0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- switch frame: its centre; it stands in the tray with its length along y -->
  <part name="switch" mass="0.02" material="abs" xyz="0.34 0.22 0.0101" rpy_deg="0 0 0">
    <box size="0.01 0.03 0.0045" xyz="0 0 -0.00775" rgba="0.25 0.25 0.27 1"/>
    <box size="0.0086 0.03 0.004" xyz="0 0 -0.0035" rgba="0.2 0.2 0.22 1"/>
    <box size="0.01 0.03 0.0115" xyz="0 0 0.00425" rgba="0.25 0.25 0.27 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- f1: the slot's near end at the top surface, centred in x (thesis Fig. 3.2) -->
  <frame name="slot_f1" attached_to="bottom_box" xyz="0 -0.0155 0.03" rpy_deg="0 0 0"/>
  <!-- the switch seated: centred between the lips, against the far end, on the slot floor -->
  <frame name="slot_seat" attached_to="bottom_box" xyz="0 0.0005 0.024" rpy_deg="0 0 0"/>
  <frame name="switch_centre" attached_to="switch" xyz="0 0 0" rpy_deg="0 0 0"/>
  <!-- the switch's leading (+y) bottom edge: where the skill's tool is -->
  <frame name="switch_tip_frame" attached_to="switch" xyz="0 0.015 -0.01" rpy_deg="0 0 0"/>
  <!-- grasp: fingertips 5 mm below the top of the switch, TCP 17.5 mm above it -->
  <frame name="switch_grasp" attached_to="switch" xyz="0 0 0.0275" rpy_deg="180 0 0"/>
  <frame name="switch_above" attached_to="switch" xyz="0 0 0.0775" rpy_deg="180 0 0"/>
  <!-- start of the skill: the switch tilted 15 degrees with its leading (+y) end down, that
       end 5 mm above the top surface in front of the slot, 1.5 mm to +x of the slot -->
  <frame name="tip_approach" attached_to="slot_f1" xyz="0.0015 -0.005 0.005" rpy_deg="-15 0 0"/>
  <frame name="switch_approach" attached_to="tip_approach" xyz="0 -0.015 0.0375" rpy_deg="180 0 0"/>
  <frame name="switch_approach_above" attached_to="switch_approach" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="retract" attached_to="slot_seat" xyz="0 0 0.09" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- f2: the switch's leading end, bottom edge, centred in x, axes of the switch -->
  <tool name="switch_tip" robot="yumi" arm="left" xyz="0 -0.015 0.1507" rpy_deg="180 0 0"/>

  <!-- The task at the high level (thesis 6.2): the switch into the box's slot. `forcecell plan`
       turns it into a program (project.xml here is the hand-written equivalent): pick the
       switch by position, go to the tilted start, the library's snapfit skill with its tool at
       the switch's leading edge (computed from the grasp), release, retract. -->
  <assembly product="switch_in_box">
    <grasp part="switch" frame="switch_grasp" tool="gripper_left" approach="0.05"/>
    <operation id="snapfit" moved="switch" base="bottom_box">
      <relation frame="switch_centre" target="slot_seat" tolerance="0.001"/>
      <skill name="snapfit" sensor="table_ft" start="switch_approach">
        <bind frame="f1" to="slot_f1"/>
        <bind tool="tip" part_frame="switch_tip_frame"/>
      </skill>
      <retract frame="retract"/>
    </operation>
  </assembly>
</station>
