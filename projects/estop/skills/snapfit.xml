<?xml version="1.0"?>
<!-- The seven-state snapfit of thesis Fig. 3.4/3.5 in forcecell's <skill> format. f1 is the
     slot's near end at the top surface (x across, y along the slot, z up), f2 the switch's
     leading end, bottom edge. Forces are those on the robot side, in f1: pressing down gives
     F_z > 0. The project binds f1 and tip to the station's frames. -->
<skill version="1" name="snapfit" force_limit="40">
  <description>Snap the switch into the bottom box's slot: contact with the box in front of the
  slot, two searches for the slot keeping that contact, a rotation around the contact with a
  torque applied until the other end finds the lips, then push home through the snap.</description>
  <frame id="f1" xyz="0.38 0.05 0.06" rpy_deg="0 0 0"/>
  <tool id="tip" xyz="0 -0.015 0.1507" rpy_deg="180 0 0"/>
  <impedance id="press" M="10" D="200"/>
  <impedance id="side" M="20" D="600"/>
  <impedance id="snap" M="10" D="400"/>

  <!-- 1: free-space approach, 3 mm of the 5 mm above the surface -->
  <state id="approach" frame="f1" tool="tip" timeout="2">
    <velocity dir="z" value="-20" unit="mm/s"/>
    <transition to="contact"><travel dir="z" le="-3" unit="mm"/></transition>
  </state>
  <!-- 2: contact with the box in front of the slot (the area there is large) -->
  <state id="contact" frame="f1" tool="tip" timeout="4">
    <velocity dir="z" value="-10" unit="mm/s" learn="true"/>
    <transition to="x-search"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <!-- 3: slide in -x until the guide rail, which is flush with the slot's -x wall -->
  <state id="x-search" frame="f1" tool="tip" timeout="4">
    <velocity dir="x" value="-10" unit="mm/s" learn="true"/>
    <force dir="z" value="3" unit="N" impedance="press"/>
    <transition to="x-release"><force dir="x" ge="3" unit="N"/></transition>
  </state>
  <!-- 3b: let go of the rail (x force to zero) so that the pressed fixture springs back
       before x is held for the slide into the slot (0.8 mm wider than the switch) -->
  <state id="x-release" frame="f1" tool="tip" timeout="1">
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="y-search"><time ge="0.2" unit="s"/></transition>
  </state>
  <!-- 4: slide into the slot, x held where the rail put it, until the leading end meets the
       far end; the threshold is above the sliding friction of the pressing force -->
  <state id="y-search" frame="f1" tool="tip" timeout="5">
    <velocity dir="y" value="20" unit="mm/s" learn="true"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="rotate"><force dir="y" le="-6" unit="N"/></transition>
  </state>
  <!-- 5: turn around the contact (f2) until the trailing end lands on the lips; the y force
       holds the leading end against the far end, a torque about the contact. (No grasp
       estimate here: the leading end touches only the far end, so the contact is not held
       in z as the filter's model (4.1) needs; projects/grasp-estimation-irb140 does that.) -->
  <state id="rotate" frame="f1" tool="tip" timeout="4">
    <velocity dir="rx" value="20" unit="deg/s"/>
    <force dir="x" value="1" unit="N" impedance="side"/>
    <force dir="y" value="-2" unit="N" impedance="side"/>
    <transition to="seat">
      <any>
        <position dir="rx" ge="0.5" unit="deg"/>
        <all><travel dir="rx" ge="12" unit="deg"/><force dir="rx" le="-0.3" unit="Nm"/></all>
      </any>
    </transition>
  </state>
  <!-- 6: level the switch and lower it onto the lips; x free so the lips centre it -->
  <state id="seat" frame="f1" tool="tip" timeout="3">
    <velocity dir="z" value="-10" unit="mm/s"/>
    <position dir="rx" value="0" unit="deg"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <transition to="snap"><force dir="z" ge="4" unit="N"/></transition>
  </state>
  <!-- 7: push home: the lips give, snap into the groove, the switch reaches the floor -->
  <state id="snap" frame="f1" tool="tip" timeout="3">
    <force dir="z" value="14" unit="N" impedance="snap" v_max="0.02"/>
    <position dir="rx" value="0" unit="deg"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <transition to="relax"><position dir="z" le="-15.6" unit="mm"/></transition>
  </state>
  <!-- hand-over: let go of the pressing force before the native controller takes over -->
  <state id="relax" frame="f1" tool="tip" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="snap"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="0" unit="N" impedance="side"/>
    <transition to="let-go"><time ge="0.15" unit="s"/></transition>
  </state>
  <!-- in this cell the arm lets go and leaves straight up along the slot (f1 z): a move to the
       retract frame from where the snap left the fingers can catch the box's lips -->
  <state id="let-go" frame="f1" tool="tip" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="leave"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="leave" frame="f1" tool="tip" timeout="2">
    <velocity dir="z" value="30" unit="mm/s"/>
    <transition to="done"><travel dir="z" ge="25" unit="mm"/></transition>
  </state>
</skill>
