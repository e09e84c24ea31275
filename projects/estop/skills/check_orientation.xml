<?xml version="1.0"?>
<!-- Check orientation (thesis 3.3): set the case down on the plate until the sensor feels it,
     then, pressing lightly, slide it in +y. The groove under the peg's +x place ends 5 mm
     ahead: a force against the slide means the peg is at the corner with the largest x and y;
     a free 8 mm means the smallest. f1: the plate's top; forces: robot side, in f1. -->
<skill version="1" name="check_orientation" force_limit="30">
  <description>Tell which way round a symmetric-looking case lies from a guarded slide.</description>
  <frame id="f1" xyz="0.4 0 0.04" rpy_deg="0 0 0"/>
  <tool id="tcp" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <impedance id="press" M="10" D="300"/>

  <state id="set-down" frame="f1" tool="tcp" timeout="3">
    <velocity dir="z" value="-10" unit="mm/s"/>
    <transition to="slide"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <state id="slide" frame="f1" tool="tcp" timeout="3">
    <force dir="z" value="2" unit="N" impedance="press"/>
    <velocity dir="y" value="8" unit="mm/s"/>
    <transition to="peg-at-max"><force dir="y" le="-3" unit="N"/></transition>
    <transition to="peg-at-min"><travel dir="y" ge="8" unit="mm"/></transition>
  </state>
  <!-- the verdict is the state the skill ends in; both let the press go -->
  <state id="peg-at-max" frame="f1" tool="tcp" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.1" unit="s"/></transition>
  </state>
  <state id="peg-at-min" frame="f1" tool="tcp" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.1" unit="s"/></transition>
  </state>
</skill>
