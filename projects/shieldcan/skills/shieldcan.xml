<?xml version="1.0"?>
<!-- The shield-can strategy of thesis 3.4 (steps 3-8), YuMi. f1: the socket's (+x, -y) outer
     corner at the PCB surface; f2: the can's (+x, -y) inner corner at its rim. The can starts
     tilted 2 degrees about x and y so that f2 is its lowest point, 3 mm (x) and 3.5 mm (y)
     outside the corner and 2 mm above the PCB. Light pressing forces (0.8 N) and a slow,
     well-damped z impedance keep the can from riding over the 0.8 mm socket wall. Forces are those on the robot side, in f1: pressing down
     gives F_z > 0. -->
<skill version="1" name="shieldcan" force_limit="30">
  <description>Find the socket's corner with the tilted can by guarded searches, turn the can
  down around that corner, press it onto the socket.</description>
  <frame id="f1" xyz="0.389 0.044 0.0396" rpy_deg="0 0 0"/>
  <tool id="corner" xyz="0.0091 0.0061 0.1362" rpy_deg="180 0 0"/>
  <impedance id="press" M="20" D="800"/>
  <impedance id="side" M="10" D="400"/>

  <!-- 3: contact with the PCB in front of the corner, negative f1 z -->
  <state id="z-search" frame="f1" tool="corner" timeout="3">
    <velocity dir="z" value="-5" unit="mm/s" learn="true"/>
    <transition to="y-search"><force dir="z" ge="1.5" unit="N"/></transition>
  </state>
  <!-- 4: positive f1 y until the can's -y wall meets the socket's -y side -->
  <state id="y-search" frame="f1" tool="corner" timeout="3">
    <velocity dir="y" value="3" unit="mm/s" learn="true"/>
    <force dir="z" value="0.8" unit="N" impedance="press"/>
    <transition to="x-search"><force dir="y" le="-0.9" unit="N"/></transition>
    <!-- recovery: 6 mm without meeting the socket means the can rode over its wall (the
         threshold is low, 0.9 N, because the can climbs the 0.8 mm wall at about 1 N) -->
    <transition to="fail" reason="no socket wall found in y after two retries">
      <all><travel dir="y" ge="6" unit="mm"/><counter name="retries" ge="2"/></all>
    </transition>
    <transition to="retry-lift"><travel dir="y" ge="6" unit="mm"/><increment counter="retries"/></transition>
  </state>
  <!-- recovery loop: lift off, go back to the start in y, search down again -->
  <state id="retry-lift" frame="f1" tool="corner" timeout="2">
    <velocity dir="z" value="5" unit="mm/s"/>
    <transition to="retry-back"><travel dir="z" ge="1.5" unit="mm"/></transition>
  </state>
  <state id="retry-back" frame="f1" tool="corner" timeout="4">
    <velocity dir="y" value="-5" unit="mm/s"/>
    <transition to="z-search"><travel dir="y" le="-6.5" unit="mm"/></transition>
  </state>
  <!-- 5: negative f1 x until the can's +x wall meets the socket's +x side -->
  <state id="x-search" frame="f1" tool="corner" timeout="3">
    <velocity dir="x" value="-3" unit="mm/s" learn="true"/>
    <force dir="z" value="0.8" unit="N" impedance="press"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <transition to="corner-search"><force dir="x" ge="1.5" unit="N"/></transition>
  </state>
  <!-- 6: the corner: positive f1 y again, force control in x -->
  <state id="corner-search" frame="f1" tool="corner" timeout="2">
    <velocity dir="y" value="2" unit="mm/s"/>
    <force dir="z" value="0.8" unit="N" impedance="press"/>
    <force dir="x" value="1" unit="N" impedance="side"/>
    <transition to="rotate"><force dir="y" le="-1.5" unit="N"/></transition>
  </state>
  <!-- 7: turn around the f2 x- and y-axes until the can is level -->
  <state id="rotate" frame="f1" tool="corner" timeout="3">
    <position dir="rx" value="0" unit="deg" v_max="0.1"/>
    <position dir="ry" value="0" unit="deg" v_max="0.1"/>
    <force dir="z" value="0.8" unit="N" impedance="press"/>
    <force dir="x" value="1" unit="N" impedance="side"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <transition to="press">
      <all>
        <position dir="rx" le="0.3" unit="deg"/><position dir="rx" ge="-0.3" unit="deg"/>
        <position dir="ry" le="0.3" unit="deg"/><position dir="ry" ge="-0.3" unit="deg"/>
      </all>
    </transition>
  </state>
  <!-- 8: press it on: the lips give, the rim reaches the PCB and the force builds up -->
  <state id="press" frame="f1" tool="corner" timeout="3">
    <velocity dir="z" value="-2" unit="mm/s"/>
    <position dir="rx" value="0" unit="deg"/>
    <position dir="ry" value="0" unit="deg"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="0" unit="N" impedance="side"/>
    <transition to="relax"><force dir="z" ge="8" unit="N"/></transition>
  </state>
  <state id="relax" frame="f1" tool="corner" timeout="1">
    <force dir="z" value="0.3" unit="N" impedance="press"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="0" unit="N" impedance="side"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
