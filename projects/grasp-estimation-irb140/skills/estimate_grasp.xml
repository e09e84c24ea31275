<?xml version="1.0"?>
<!-- Grasp-offset estimation as in thesis 4.4: a z-search to the plate, a y-search to the step
     keeping the z contact, then a rotation in psi about the f2 x-axis with both contacts force
     controlled while the Kalman filter (4.2)-(4.12) estimates y_u and z_u. Forces are those on
     the robot side in f1: pressing down gives F_z > 0, pressing against the +y step F_y < 0. -->
<skill version="1" name="estimate_grasp" force_limit="40">
  <description>Resolve the grasp offset of a held part by turning it about a force-controlled
  edge contact.</description>
  <frame id="f1" xyz="0.5 0.02 0.038" rpy_deg="0 0 0"/>
  <tool id="tip" xyz="0 -0.015 0.1437" rpy_deg="180 0 0"/>
  <impedance id="z-controller" M="10" D="200"/>
  <impedance id="y-controller" M="10" D="300"/>

  <state id="approach" frame="f1" tool="tip" timeout="2">
    <velocity dir="z" value="-20" unit="mm/s"/>
    <transition to="z-search"><travel dir="z" le="-3" unit="mm"/></transition>
  </state>
  <state id="z-search" frame="f1" tool="tip" timeout="6">
    <velocity dir="z" value="-4" unit="mm/s"/>
    <transition to="y-search"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <state id="y-search" frame="f1" tool="tip" timeout="6">
    <velocity dir="y" value="4" unit="mm/s"/>
    <force dir="z" value="5" unit="N" impedance="z-controller"/>
    <transition to="rotate"><force dir="y" le="-3" unit="N"/></transition>
  </state>
  <!-- thesis 4.4: 3 N in y and 5 N in z while turning -->
  <state id="rotate" frame="f1" tool="tip" timeout="5" estimate_grasp="true">
    <velocity dir="rx" value="10" unit="deg/s"/>
    <force dir="z" value="5" unit="N" impedance="z-controller"/>
    <force dir="y" value="-3" unit="N" impedance="y-controller"/>
    <transition to="relax"><travel dir="rx" ge="24" unit="deg"/></transition>
  </state>
  <!-- hand-over: let go of the pressing forces before the native controller takes over -->
  <state id="relax" frame="f1" tool="tip" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="z-controller"/>
    <force dir="y" value="0" unit="N" impedance="y-controller"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
