<?xml version="1.0"?>
<!-- Tilted peg-in-hole (thesis 3.3, the red button). f1: the hole's centre at the surface,
     f2: the centre of the button's bottom face. The button starts tilted 10 degrees about x
     with its +y bottom edge lowest, over the hole's +y half. Contact with the surface, a
     slide in +y until the button drops into the hole and meets its +y wall, then the three
     rotations turn together back to upright (a quaternion target) while light forces keep
     the contacts, and the button is pushed to the bottom. Until the push, x is held on the
     hole's centre line (f1 x = 0): the native move to the start ends up to 0.35 mm off in x
     (its joints' friction), more than the 0.3 mm of play. Forces: robot side, in f1. -->
<skill version="1" name="peg_in_hole" force_limit="30">
  <description>Insert a square peg with 0.3 mm of play by a tilted approach.</description>
  <frame id="f1" xyz="0.38 0.05 0.05" rpy_deg="0 0 0"/>
  <tool id="bottom" xyz="0 0 0.1607" rpy_deg="180 0 0"/>
  <impedance id="press" M="10" D="300"/>
  <impedance id="side" M="10" D="400"/>

  <state id="z-search" frame="f1" tool="bottom" timeout="3">
    <velocity dir="z" value="-8" unit="mm/s"/>
    <position dir="x" value="0" unit="mm"/>
    <transition to="y-search"><force dir="z" ge="2" unit="N"/></transition>
  </state>
  <state id="y-search" frame="f1" tool="bottom" timeout="3">
    <velocity dir="y" value="4" unit="mm/s"/>
    <position dir="x" value="0" unit="mm"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="upright"><force dir="y" le="-2" unit="N"/></transition>
  </state>
  <state id="upright" frame="f1" tool="bottom" timeout="3">
    <orientation quat_wxyz="1 0 0 0" w_max="0.3"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <position dir="x" value="0" unit="mm"/>
    <transition to="insert">
      <all>
        <position dir="rx" ge="-0.5" unit="deg"/><position dir="rx" le="0.5" unit="deg"/>
      </all>
    </transition>
  </state>
  <!-- the bottom reached (the stock holes are 15 mm deep), or the button stuck in the hole's
       mouth: the run fails here, naming it, not later where the button is missing -->
  <state id="insert" frame="f1" tool="bottom" timeout="4">
    <velocity dir="z" value="-10" unit="mm/s"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="0" unit="N" impedance="side"/>
    <transition to="relax"><all><force dir="z" ge="5" unit="N"/><position dir="z" le="-12" unit="mm"/></all></transition>
    <transition to="fail" reason="the button stuck in the hole's mouth"><force dir="z" ge="5" unit="N"/></transition>
  </state>
  <state id="relax" frame="f1" tool="bottom" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
