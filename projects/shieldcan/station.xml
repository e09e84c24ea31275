<?xml version="1.0"?>
<!-- Shield can (thesis 3.4) on YuMi's left arm: a metal lid pressed onto the socket of a PCB.
     The PCB lies in a fixture on a table F/T sensor; its place in the plane is known to +-2 mm
     and +-0.3 degree (the uncertainty frame f1' of thesis Fig. 3.22; the thesis had "a few
     degrees", but its can flexed: this rigid one jams beyond about 0.3 degree). The socket
     is a 0.8 mm fence, 18 x 12 mm outside, with 1.5 mm walls; the can (20.2 x 14.2 x 1.5 mm,
     1 mm walls: thinner boxes tunnel through each other under force in MuJoCo) has 0.1 mm of
     play around it, and four spring lips on the fence's outer faces make it a press fit ("the
     shield can will have to be deformed to fit"). The thesis used a suction tool; here YuMi's
     fingers hold the can by its short walls, finger tips 0.5 mm above its rim.
     World = YuMi's base frame, table top z = 0. Units: metres, kilograms, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="steel" stiffness="0" damping="0" friction="0.25"/>
  <material name="pcb_fixture" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.38 0.05 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- fixture frame: the PCB's centre at the bottom of its 8 mm holder -->
  <fixture name="pcb" mount="table_ft" material="pcb_fixture" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.07 0.05 0.008" xyz="0 0 0.004" rgba="0.35 0.35 0.38 1"/>
    <box size="0.06 0.04 0.0016" xyz="0 0 0.0088" rgba="0.1 0.45 0.2 1"/>
    <box size="0.018 0.0015 0.0008" xyz="0 -0.00525 0.01" rgba="0.75 0.75 0.7 1"/>
    <box size="0.018 0.0015 0.0008" xyz="0 0.00525 0.01" rgba="0.75 0.75 0.7 1"/>
    <box size="0.0015 0.009 0.0008" xyz="-0.00825 0 0.01" rgba="0.75 0.75 0.7 1"/>
    <box size="0.0015 0.009 0.0008" xyz="0.00825 0 0.01" rgba="0.75 0.75 0.7 1"/>
    <latch name="lip_my" xyz="0 -0.00585 0.0101" rpy_deg="0 0 0" axis="0 -1 0"
           stiffness="2000" damping="0.5" preload="0.2" travel="0.0005" mass="0.0005">
      <capsule radius="0.0004" length="0.014" rpy_deg="0 90 0" rgba="0.85 0.8 0.6 1"/>
    </latch>
    <latch name="lip_py" xyz="0 0.00585 0.0101" rpy_deg="0 0 0" axis="0 1 0"
           stiffness="2000" damping="0.5" preload="0.2" travel="0.0005" mass="0.0005">
      <capsule radius="0.0004" length="0.014" rpy_deg="0 90 0" rgba="0.85 0.8 0.6 1"/>
    </latch>
    <latch name="lip_mx" xyz="-0.00885 0 0.0101" rpy_deg="0 0 0" axis="-1 0 0"
           stiffness="2000" damping="0.5" preload="0.2" travel="0.0005" mass="0.0005">
      <capsule radius="0.0004" length="0.008" rpy_deg="90 0 0" rgba="0.85 0.8 0.6 1"/>
    </latch>
    <latch name="lip_px" xyz="0.00885 0 0.0101" rpy_deg="0 0 0" axis="1 0 0"
           stiffness="2000" damping="0.5" preload="0.2" travel="0.0005" mass="0.0005">
      <capsule radius="0.0004" length="0.008" rpy_deg="90 0 0" rgba="0.85 0.8 0.6 1"/>
    </latch>
    <!-- the PCB's place in the plane (thesis 3.4) -->
    <uncertainty xyz="0.002 0.002 0" rpy_deg="0 0 0.3"/>
  </fixture>

  <!-- can tray: two low rails along x, 23 mm apart, leaving room for the fingers -->
  <fixture name="tray" mount="world" material="steel" xyz="0.34 0.22 0" rpy_deg="0 0 0">
    <box size="0.03 0.003 0.001" xyz="0 0.013 0.0005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.03 0.003 0.001" xyz="0 -0.013 0.0005" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <!-- the shield can; its place in the tray varies by up to 1 mm and 1 degree -->
  <part name="can" mass="0.002" material="steel" xyz="0.34 0.22 0.00001" rpy_deg="0 0 0">
    <box size="0.0202 0.0142 0.0003" xyz="0 0 0.00135" rgba="0.8 0.8 0.82 1"/>
    <box size="0.0202 0.001 0.0012" xyz="0 -0.0066 0.0006" rgba="0.7 0.7 0.72 1"/>
    <box size="0.0202 0.001 0.0012" xyz="0 0.0066 0.0006" rgba="0.7 0.7 0.72 1"/>
    <box size="0.001 0.0122 0.0012" xyz="-0.0096 0 0.0006" rgba="0.7 0.7 0.72 1"/>
    <box size="0.001 0.0122 0.0012" xyz="0.0096 0 0.0006" rgba="0.7 0.7 0.72 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- f1: the socket's (+x, -y) outer corner at the PCB surface (thesis Fig. 3.22) -->
  <frame name="socket_f1" attached_to="pcb" xyz="0.009 -0.006 0.0096" rpy_deg="0 0 0"/>
  <!-- the can seated: centred on the socket, rim on the PCB -->
  <frame name="socket_seat" attached_to="pcb" xyz="0 0 0.0096" rpy_deg="0 0 0"/>
  <frame name="can_centre" attached_to="can" xyz="0 0 0" rpy_deg="0 0 0"/>
  <frame name="can_corner" attached_to="can" xyz="0.0091 -0.0061 0" rpy_deg="0 0 0"/>
  <frame name="can_grasp" attached_to="can" xyz="0 0 0.023" rpy_deg="180 0 0"/>
  <frame name="can_above" attached_to="can" xyz="0 0 0.063" rpy_deg="180 0 0"/>
  <!-- start: the can tilted 2 degrees about x and y so its (+x, -y) corner is lowest, that
       corner 3 mm to +x, 3.5 mm to -y of the socket corner and 2 mm above the PCB -->
  <frame name="corner_approach" attached_to="socket_f1" xyz="0.003 -0.0035 0.002" rpy_deg="2 2 0"/>
  <frame name="can_approach" attached_to="corner_approach" xyz="-0.0091 0.0061 0.023" rpy_deg="180 0 0"/>
  <frame name="can_approach_above" attached_to="can_approach" xyz="0 0 -0.03" rpy_deg="0 0 0"/>
  <frame name="retract" attached_to="socket_seat" xyz="0 0 0.06" rpy_deg="180 0 0"/>

  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- f2: the can's (+x, -y) inner corner at the rim, axes of the can -->
  <tool name="can_corner_tool" robot="yumi" arm="left" xyz="0.0091 0.0061 0.1362" rpy_deg="180 0 0"/>
</station>
