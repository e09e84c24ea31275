<?xml version="1.0"?>
<!-- Align the case against its fixture (thesis 3.3): lower it onto the pocket floor, slide it
     in -x until it meets the -x wall, then in +y until it meets the +y wall, keeping light
     forces against the floor and the first wall. f1: the pocket's -x wall at the floor; the
     tool is the gripper TCP. Forces: robot side, in f1. -->
<skill version="1" name="align" force_limit="30">
  <description>Put the held case down in its pocket and push it into the pocket's -x/+y corner.</description>
  <frame id="wall" xyz="0.38 0 0.035" rpy_deg="0 0 0"/>
  <tool id="tcp" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <impedance id="press" M="10" D="300"/>
  <state id="down" frame="wall" tool="tcp" timeout="2">
    <velocity dir="z" value="-5" unit="mm/s"/>
    <transition to="push"><force dir="z" ge="2" unit="N"/></transition>
  </state>
  <state id="push" frame="wall" tool="tcp" timeout="3">
    <velocity dir="x" value="-5" unit="mm/s"/>
    <force dir="z" value="1" unit="N" impedance="press"/>
    <transition to="push-y"><force dir="x" ge="2.5" unit="N"/></transition>
  </state>
  <!-- then in +y against the pocket's +y wall, keeping it against the -x one (the tilted
       peg-in-hole pushes the case in +y: the wall takes that) -->
  <state id="push-y" frame="wall" tool="tcp" timeout="3">
    <velocity dir="y" value="5" unit="mm/s"/>
    <force dir="x" value="1.5" unit="N" impedance="press"/>
    <force dir="z" value="1" unit="N" impedance="press"/>
    <transition to="relax"><force dir="y" le="-2.5" unit="N"/></transition>
  </state>
  <state id="relax" frame="wall" tool="tcp" timeout="1">
    <force dir="x" value="0.5" unit="N" impedance="press"/>
    <force dir="y" value="-0.5" unit="N" impedance="press"/>
    <force dir="z" value="0.3" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
