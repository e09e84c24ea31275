<?xml version="1.0"?>
<!-- Grasp-offset estimation (thesis 4.3-4.4, Fig. 4.4) on an IRB140 with a parallel gripper:
     the switch of projects/snapfit-irb140 is put with its leading end into the corner of a
     plate and a low step on a table F/T sensor and turned about that edge while force control
     keeps both contacts; a Kalman filter estimates where the flange is seen from the contact.
     World = the IRB140's base frame on the table, table top z = 0. Units: metres,
     kilograms, degrees (rpy_deg, R = Rz Ry Rx). -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <material name="fixture_alu" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="irb140" urdf="resource:robots/irb140/irb140.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.5 0 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>

  <!-- a 60 x 60 mm plate with a 1.5 mm step across its +y side: low, so that the switch's
       forward-leaning end face meets the step's edge within a millimetre of its bottom edge -->
  <fixture name="corner" mount="table_ft" material="fixture_alu" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.06 0.06 0.008" xyz="0 0 0.004" rgba="0.7 0.72 0.75 1"/>
    <box size="0.06 0.01 0.0015" xyz="0 0.025 0.00875" rgba="0.55 0.58 0.62 1"/>
  </fixture>

  <fixture name="tray" mount="world" material="abs" xyz="0.45 0.18 0" rpy_deg="0 0 0">
    <box size="0.034 0.006 0.01" xyz="0 0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.034 0.006 0.01" xyz="0 -0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="-0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
  </fixture>

  <part name="switch" mass="0.02" material="abs" xyz="0.45 0.18 0.0101" rpy_deg="0 0 0">
    <box size="0.01 0.03 0.0045" xyz="0 0 -0.00775" rgba="0.25 0.25 0.27 1"/>
    <box size="0.0086 0.03 0.004" xyz="0 0 -0.0035" rgba="0.2 0.2 0.22 1"/>
    <box size="0.01 0.03 0.0115" xyz="0 0 0.00425" rgba="0.25 0.25 0.27 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>

  <!-- f1: the corner between plate and step, x along it, z up -->
  <frame name="corner_f1" attached_to="corner" xyz="0 0.02 0.008" rpy_deg="0 0 0"/>
  <!-- the switch's leading end, bottom edge: where f2 really is (for the report) -->
  <frame name="switch_tip" attached_to="switch" xyz="0 0.015 -0.01" rpy_deg="0 0 0"/>
  <frame name="switch_grasp" attached_to="switch" xyz="0 0 0.0275" rpy_deg="180 0 0"/>
  <frame name="switch_above" attached_to="switch" xyz="0 0 0.0775" rpy_deg="180 0 0"/>
  <!-- start: the switch tilted 30 degrees, leading end down, 8 mm before the step and 5 mm
       above the plate -->
  <frame name="tip_approach" attached_to="corner_f1" xyz="0 -0.008 0.005" rpy_deg="-30 0 0"/>
  <frame name="switch_approach" attached_to="tip_approach" xyz="0 -0.015 0.0375" rpy_deg="180 0 0"/>
  <frame name="switch_approach_above" attached_to="switch_approach" xyz="0 0 -0.04" rpy_deg="0 0 0"/>

  <tool name="gripper" robot="irb140" arm="irb140" xyz="0 0 0.1062" rpy_deg="0 0 0"/>
  <!-- f2 as three wrong guesses (thesis Fig. 4.4: three initial guesses, errors up to 30 mm);
       the nominal tip is at xyz="0 -0.015 0.1437" rpy_deg="180 0 0". In f2 axes the guesses
       are off by (y, z) = (+30, 0), (0, +30) and (-20, -20) mm. -->
  <tool name="tip_guess_a" robot="irb140" arm="irb140" xyz="0 -0.045 0.1437" rpy_deg="180 0 0"/>
  <tool name="tip_guess_b" robot="irb140" arm="irb140" xyz="0 -0.015 0.1137" rpy_deg="180 0 0"/>
  <tool name="tip_guess_c" robot="irb140" arm="irb140" xyz="0 0.005 0.1637" rpy_deg="180 0 0"/>
</station>
