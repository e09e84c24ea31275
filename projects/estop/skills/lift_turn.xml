<?xml version="1.0"?>
<!-- Lift and turn the yellow case with the red button (thesis 3.3, Figs. 3.11-3.12) with both
     arms: the right gripper holds the button by its head from -y, the left one the case by its
     +y end from +y; both point along the world y axis. Chain a moves the right gripper
     relative to w (the gripper's frame where it took the head: z along its axis, -y up);
     chain b holds the left gripper where it is relative to the right one, a synchronised
     motion. Lift 150 mm, turning 180 degrees from 60 mm up about the grippers' axis (joint 7 of both
     arms): the button points up with the case on its flange. Forces: the table sensor feels
     nothing once lifted; the motion is position controlled to the references of App. A. -->
<skill version="1" name="lift_turn" force_limit="30">
  <description>Lift the case with the button in it with both arms and turn it thread up.</description>
  <frame id="w" xyz="0.4 -0.033 0.07" rpy_deg="-90 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool id="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <chain id="a" frame="w" tool="right" tip="arm"/>
  <chain id="b" base="arm" tool="left" tip="arm2"/>
  <!-- the turn starts once the case is 60 mm up, clear of the pocket's walls (its half
       width swings 20 mm down), and the lift goes on during it -->
  <state id="lift" timeout="4">
    <position chain="a" dir="y" value="-150" unit="mm" v_max="0.12" a_max="1"/>
    <transition to="turn"><position chain="a" dir="y" le="-60" unit="mm"/></transition>
  </state>
  <state id="turn" timeout="5">
    <position chain="a" dir="y" value="-150" unit="mm" v_max="0.12" a_max="1"/>
    <position chain="a" dir="rz" value="-180" unit="deg" v_max="2" a_max="8"/>
    <transition to="settle">
      <all>
        <position chain="a" dir="rz" le="-179.5" unit="deg"/>
        <position chain="a" dir="y" le="-149.5" unit="mm"/>
      </all>
    </transition>
  </state>
  <state id="settle" timeout="1">
    <position chain="a" dir="rz" value="-180" unit="deg" v_max="2" a_max="8"/>
    <transition to="done"><time ge="0.2" unit="s"/></transition>
  </state>
</skill>
