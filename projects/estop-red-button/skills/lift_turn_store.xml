<?xml version="1.0"?>
<!-- Lift the yellow case with the red button in it with both arms (thesis 3.3, "Lift red button
     and yellow case and turn them around"; "Put in intermediate storage"): chain a carries the
     left gripper (on the case) relative to the world, chain b holds the right gripper (on the
     button) where it is relative to the left one. Lift, turn, carry to the storage plate 100 mm
     nearer the robot, set down until the plate's sensor feels it. -->
<skill version="1" name="lift_turn_store" force_limit="30">
  <description>Move the case with the button into the intermediate storage with both arms.</description>
  <frame id="w" xyz="0.4 0 0.035" rpy_deg="0 0 0"/>
  <tool id="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <chain id="a" frame="w" tool="left" tip="arm"/>
  <chain id="b" base="arm" tool="right" tip="arm2"/>
  <state id="lift" timeout="4">
    <velocity chain="a" dir="z" value="30" unit="mm/s"/>
    <transition to="turn"><travel chain="a" dir="z" ge="30" unit="mm"/></transition>
  </state>
  <state id="turn" timeout="4">
    <velocity chain="a" dir="rz" value="20" unit="deg/s"/>
    <transition to="carry"><travel chain="a" dir="rz" ge="20" unit="deg"/></transition>
  </state>
  <state id="carry" timeout="5">
    <velocity chain="a" dir="x" value="-50" unit="mm/s"/>
    <transition to="set-down"><travel chain="a" dir="x" le="-100" unit="mm"/></transition>
  </state>
  <state id="set-down" timeout="4">
    <velocity chain="a" dir="z" value="-15" unit="mm/s"/>
    <transition to="relax"><force chain="a" dir="z" ge="2" unit="N"/></transition>
  </state>
  <state id="relax" timeout="1">
    <velocity chain="a" dir="z" value="2" unit="mm/s"/>
    <transition to="done"><time ge="0.1" unit="s"/></transition>
  </state>
</skill>
