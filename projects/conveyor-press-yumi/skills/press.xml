<?xml version="1.0"?>
<!-- Press on a moving box: a guarded z-search, a force-controlled press for 1.5 s with x and y
     held in f1, which moves with the belt (the project binds f1 to a frame on the conveyor, so
     the executor feeds its known velocity forward, chi_k), then lift off. Forces: robot side,
     in f1 (pressing down gives F_z > 0). -->
<skill version="1" name="press" force_limit="30">
  <description>Press a part that a conveyor carries, tracking it.</description>
  <frame id="f1" xyz="0.4 0.1 0.04" rpy_deg="0 0 0"/>
  <tool id="tips" xyz="0 0 0.1357" rpy_deg="180 0 0"/>
  <impedance id="press" M="10" D="300"/>
  <!-- slow: the box and the belt are rigid, so the contact's impact grows fast with speed -->
  <state id="z-search" frame="f1" tool="tips" timeout="8">
    <velocity dir="z" value="-4" unit="mm/s"/>
    <transition to="press"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <state id="press" frame="f1" tool="tips" timeout="3">
    <force dir="z" value="5" unit="N" impedance="press"/>
    <transition to="lift"><time ge="1.5" unit="s"/></transition>
  </state>
  <state id="lift" frame="f1" tool="tips" timeout="3">
    <velocity dir="z" value="20" unit="mm/s"/>
    <transition to="done"><travel dir="z" ge="20" unit="mm"/></transition>
  </state>
</skill>
