<?xml version="1.0"?>
<!-- A two-arm skill (thesis 3.3): chain a carries the left gripper relative to the world,
     chain b holds the right gripper where it is relative to the left one, so the arms move
     the box together without squeezing or stretching it. Lift, turn about the vertical
     through the left grasp, set it down until the plate's sensor feels it. -->
<skill version="1" name="lift_and_turn" force_limit="30">
  <description>Lift a box held with both arms, turn it about the vertical and put it down.</description>
  <frame id="w" xyz="0.4 0 0.038" rpy_deg="0 0 0"/>
  <tool id="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <chain id="a" frame="w" tool="left" tip="arm"/>
  <chain id="b" base="arm" tool="right" tip="arm2"/>
  <state id="lift" timeout="4">
    <velocity chain="a" dir="z" value="20" unit="mm/s"/>
    <transition to="turn"><travel chain="a" dir="z" ge="40" unit="mm"/></transition>
  </state>
  <state id="turn" timeout="4">
    <velocity chain="a" dir="rz" value="15" unit="deg/s"/>
    <transition to="set-down"><travel chain="a" dir="rz" ge="20" unit="deg"/></transition>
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
