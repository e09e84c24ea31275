<?xml version="1.0" encoding="UTF-8"?>
<!-- The default skill library of forcecell, seeded into a new library on first use. -->
<skill_library version="1">
  <skill name="align_box" version="1">
    <description>Align the held yellow case against its fixture (thesis 3.3, "Aligning the box after screwing", simplified to the search and push phases): lower it onto the pocket floor, push it in -x against the wall with a light downward force. Used by projects/estop-red-button.</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="down_speed" type="double" unit="mm/s" default="-5" min="-20" max="-1" visibility="basic" description="search speed onto the pocket floor (state down)" at="state[down]/velocity[z]/@value"/>
    <parameter name="floor_threshold" type="double" unit="N" default="2" min="0.5" max="10" visibility="basic" description="contact force that ends the downward search" at="state[down]/transition/force[z]/@ge"/>
    <parameter name="push_speed" type="double" unit="mm/s" default="-5" min="-20" max="-1" visibility="basic" description="search speed toward the -x wall (state push)" at="state[push]/velocity[x]/@value"/>
    <parameter name="wall_threshold" type="double" unit="N" default="2.5" min="0.5" max="10" visibility="basic" description="contact force that ends the push" at="state[push]/transition/force[x]/@ge"/>
    <parameter name="press_force" type="double" unit="N" default="1" min="0" max="5" visibility="expert" description="downward force kept while pushing" at="state[push]/force[z]/@value"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Align the case against its fixture (thesis 3.3): lower it onto the pocket floor, then
     slide it in -x until it meets the wall, keeping a light downward force. f1: the pocket's
     -x wall at the floor; the tool is the gripper TCP. Forces: robot side, in f1. -->
<skill version="1" name="align" force_limit="30">
  <description>Put the held case down in its pocket and push it against the -x wall.</description>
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
    <transition to="relax"><force dir="x" ge="2.5" unit="N"/></transition>
  </state>
  <state id="relax" frame="wall" tool="tcp" timeout="1">
    <force dir="x" value="0.5" unit="N" impedance="press"/>
    <force dir="z" value="0.3" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="box_in_fixture" version="1" matings="fixture_corner">
    <description>Put a box in a fixture by three guarded search motions (thesis 3.3, "Putting a box in a fixture", the thesis 6.4 listing): z until contact with the fixture, then y and x pressing it down and into the corner. Used by projects/box-in-fixture.</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="z_search_speed" type="double" unit="mm/s" default="-30" min="-100" max="-1" visibility="basic" description="z-search speed (Action z-search)" at="Action[z-search]/Direction/searchVelocity"/>
    <parameter name="y_search_speed" type="double" unit="mm/s" default="-40" min="-100" max="-1" visibility="basic" description="y-search speed (Action y-search)" at="Action[y-search]/Direction/searchVelocity"/>
    <parameter name="x_search_speed" type="double" unit="mm/s" default="40" min="1" max="100" visibility="basic" description="x-search speed (Action x-search)" at="Action[x-search]/Direction/searchVelocity"/>
    <parameter name="contact_threshold" type="double" unit="N" default="3" min="0.5" max="20" visibility="basic" description="contact force ending the z- and y-searches" at="Action[z-search]/Direction/threshold Action[y-search]/Direction/threshold"/>
    <parameter name="press_force" type="double" unit="N" default="3" min="0" max="10" visibility="expert" description="force down into the fixture (f1 z) kept during the y-search (Action y-search)" at="Action[y-search]/Constraint/value"/>
    <parameter name="fixture_corner" type="vector3" unit="mm" default="420 10 38" visibility="expert" description="f1, the fixture inner corner in the robot base (set by the project's frame binding)"/>
    <specification format="skill_specification"><![CDATA[<?xml version="1.0"?>
<!-- The thesis 6.4 listing (box into fixture) with this station's numbers: f1 at the
     fixture's inner corner, tool1 the gripper TCP. project.xml binds both to the station
     frames, so moving the fixture in the station moves the skill with it. -->
<SkillSpecification>
    <Frame id="f1">
        <origin>[ 420 , 10 , 38 ]</origin>
        <quaternion>[ 1 , 0 , 0 , 0 ]</quaternion>
    </Frame>

    <ToolTransform id="tool1">
        <trans>[0,0,113.2]</trans>
        <quaternion>[1,0,0,0]</quaternion>
    </ToolTransform>

    <ImpedanceControlParams id="z-controller">
        <M>0.01</M>
        <D>0.2</D>
    </ImpedanceControlParams>

    <ImpedanceControlParams id="y-controller">
        <M>0.02</M>
        <D>0.6</D>
    </ImpedanceControlParams>

<Action id="z-search" tool="tool1">
    <Direction>
        <searchVelocity unit="mm/s">-30</searchVelocity>
        <motionframe>f1</motionframe>
        <motiondir>z</motiondir>
        <threshold unit="N">3</threshold>
    </Direction>
</Action>
<Action id="y-search" tool="tool1">
    <Direction>
        <searchVelocity unit="mm/s">-40</searchVelocity>
        <motionframe>f1</motionframe>
        <motiondir>y</motiondir>
        <threshold unit="N">3</threshold>
    </Direction>
    <Constraint>
        <type>forcecontrolled</type>
        <controllerId>z-controller</controllerId>
        <motionframe>f1</motionframe>
        <motiondir>z</motiondir>
        <value unit="N">3</value>
    </Constraint>
</Action>
<Action id="x-search" tool="tool1">
    <Direction>
        <searchVelocity unit="mm/s">40</searchVelocity>
        <motionframe>f1</motionframe>
        <motiondir>x</motiondir>
        <threshold unit="N">-6</threshold>
    </Direction>
    <Constraint>
        <type>forcecontrolled</type>
        <controllerId>z-controller</controllerId>
        <motionframe>f1</motionframe>
        <motiondir>z</motiondir>
        <value unit="N">2</value>
    </Constraint>
    <Constraint>
        <type>forcecontrolled</type>
        <controllerId>y-controller</controllerId>
        <motionframe>f1</motionframe>
        <motiondir>y</motiondir>
        <value unit="N">3</value>
    </Constraint>
</Action>
</SkillSpecification>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="check_orientation" version="1">
    <description>Check whether the yellow case must be turned 180 degrees (thesis 3.3, "Check orientation of yellow case", Fig. 3.18): set the case down on the fixture's grooved plate until the sensor feels it, then slide it in +y pressing lightly; a force against the slide means the peg is at the corner with the largest x and y (the skill ends in state peg-at-max), a free 8 mm means the smallest (peg-at-min). Runs in projects/check-orientation-yumi.</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="set_down_speed" type="double" unit="mm/s" default="-10" min="-30" max="-2" visibility="basic" description="speed of the search down onto the plate (f1 z, negative: down)" at="state[set-down]/velocity[z]/@value"/>
    <parameter name="slide_speed" type="double" unit="mm/s" default="8" min="2" max="20" visibility="basic" description="speed of the +y slide" at="state[slide]/velocity[y]/@value"/>
    <parameter name="probe_distance" type="double" unit="mm" default="8" min="2" max="20" visibility="basic" description="travel without a force that means the peg is at the smallest corner" at="state[slide]/transition[2]/travel[y]/@ge"/>
    <parameter name="contact_threshold" type="double" unit="N" default="-3" min="-10" max="-1" visibility="expert" description="force against the slide (f1 y, robot side: negative) that means the peg met the groove's end" at="state[slide]/transition[1]/force[y]/@le"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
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
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="estimate_grasp" version="1">
    <description>Resolve the grasp offset of a held part by turning it about a force-controlled edge contact while a Kalman filter estimates the offset (thesis 4.3-4.4, (4.2)-(4.12)). Used by projects/grasp-estimation-irb140.</description>
    <requires robots="irb140" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="z_force" type="double" unit="N" default="5" min="1" max="15" visibility="basic" description="force on the plate while turning (thesis 4.4: 5 N)" at="state[rotate]/force[z]/@value"/>
    <parameter name="y_force" type="double" unit="N" default="-3" min="-15" max="-1" visibility="basic" description="force against the step while turning (thesis 4.4: 3 N; f1 y, robot side: negative)" at="state[rotate]/force[y]/@value"/>
    <parameter name="turn_speed" type="double" unit="deg/s" default="10" min="1" max="30" visibility="expert" description="rotation speed about the f2 x-axis" at="state[rotate]/velocity[rx]/@value"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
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
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="guarded_motion" version="1">
    <description>A guarded motion (thesis 3.2): move along -z at constant speed until the contact force reaches a threshold. Every search in the other skills is one; no stock project runs it on its own.</description>
    <requires arms="1" force_sensing="any" fixture="false"/>
    <parameter name="search_speed" type="double" unit="mm/s" default="-10" min="-50" max="-1" visibility="basic" description="speed along f1 z" at="state[search]/velocity[z]/@value"/>
    <parameter name="contact_threshold" type="double" unit="N" default="3" min="0.5" max="20" visibility="basic" description="contact force that ends the search" at="state[search]/transition/force[z]/@ge"/>
    <parameter name="timeout" type="double" unit="s" default="5" min="0.5" max="30" visibility="expert" description="time without contact after which the skill fails" at="state[search]/@timeout"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- The guarded motion of thesis 3.2: move along -z of f1 at a constant speed until the
     contact force reaches the threshold, then let go of the force before handing over.
     Every search of the stock skills is one of these. Forces are those on the robot side,
     in f1: a contact below the tool gives F_z > 0. -->
<skill version="1" name="guarded_motion" force_limit="30">
  <description>Search along -z until contact (a guarded motion).</description>
  <frame id="f1" xyz="0.4 0 0.05" rpy_deg="0 0 0"/>
  <tool id="tcp" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <impedance id="press" M="10" D="300"/>
  <state id="search" frame="f1" tool="tcp" timeout="5">
    <velocity dir="z" value="-10" unit="mm/s"/>
    <transition to="relax"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <state id="relax" frame="f1" tool="tcp" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="lift_turn_store" version="1">
    <description>Lift the yellow case with the red button with both arms, one arm held relative to the other, turn it and set it down in the intermediate storage until the plate sensor feels it (thesis 3.3, "Turning of red button and yellow case"). Used by projects/estop-red-button.</description>
    <requires robots="yumi" arms="2" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="lift_height" type="double" unit="mm" default="30" min="5" max="100" visibility="basic" description="lift before turning" at="state[lift]/transition/travel[z]/@ge"/>
    <parameter name="turn_angle" type="double" unit="deg" default="20" min="0" max="90" visibility="basic" description="turn about the vertical" at="state[turn]/transition/travel[rz]/@ge"/>
    <parameter name="carry_distance" type="double" unit="mm" default="-100" min="-300" max="0" visibility="basic" description="carry toward the robot to the storage (travel in w x, negative: toward the robot)" at="state[carry]/transition/travel[x]/@le"/>
    <parameter name="set_down_threshold" type="double" unit="N" default="2" min="0.5" max="10" visibility="basic" description="plate force that ends the set-down" at="state[set-down]/transition/force[z]/@ge"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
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
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="peg_in_hole" version="1" matings="peg_in_hole">
    <description>Peg-in-hole with a tilted approach (thesis 3.3, Fig. 3.15, the red button into the yellow case): contact with the surface, slide until the tilted peg drops into the hole, turn upright toward a target quaternion with light forces keeping the contacts, push to the bottom. Used by projects/peg-in-hole-yumi and projects/estop-red-button.</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="z_search_speed" type="double" unit="mm/s" default="-8" min="-30" max="-1" visibility="basic" description="search speed onto the surface" at="state[z-search]/velocity[z]/@value"/>
    <parameter name="y_search_speed" type="double" unit="mm/s" default="4" min="1" max="20" visibility="basic" description="slide speed toward the hole" at="state[y-search]/velocity[y]/@value"/>
    <parameter name="insert_threshold" type="double" unit="N" default="5" min="1" max="20" visibility="basic" description="force at the hole bottom that ends the insertion" at="state[insert]/transition/force[z]/@ge"/>
    <parameter name="upright_speed" type="double" unit="rad/s" default="0.3" min="0.05" max="1" visibility="expert" description="largest turning speed toward upright" at="state[upright]/orientation/@w_max"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Tilted peg-in-hole (thesis 3.3, the red button). f1: the hole's centre at the surface,
     f2: the centre of the button's bottom face. The button starts tilted 10 degrees about x
     with its +y bottom edge lowest, over the hole's +y half. Contact with the surface, a
     slide in +y until the button drops into the hole and meets its +y wall, then the three
     rotations turn together back to upright (a quaternion target) while light forces keep
     the contacts, and the button is pushed to the bottom. Forces: robot side, in f1. -->
<skill version="1" name="peg_in_hole" force_limit="30">
  <description>Insert a square peg with 0.3 mm of play by a tilted approach.</description>
  <frame id="f1" xyz="0.38 0.05 0.05" rpy_deg="0 0 0"/>
  <tool id="bottom" xyz="0 0 0.1607" rpy_deg="180 0 0"/>
  <impedance id="press" M="10" D="300"/>
  <impedance id="side" M="10" D="400"/>

  <state id="z-search" frame="f1" tool="bottom" timeout="3">
    <velocity dir="z" value="-8" unit="mm/s"/>
    <transition to="y-search"><force dir="z" ge="2" unit="N"/></transition>
  </state>
  <state id="y-search" frame="f1" tool="bottom" timeout="3">
    <velocity dir="y" value="4" unit="mm/s"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="upright"><force dir="y" le="-2" unit="N"/></transition>
  </state>
  <state id="upright" frame="f1" tool="bottom" timeout="3">
    <orientation quat_wxyz="1 0 0 0" w_max="0.3"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <transition to="insert">
      <all>
        <position dir="rx" ge="-0.5" unit="deg"/><position dir="rx" le="0.5" unit="deg"/>
      </all>
    </transition>
  </state>
  <state id="insert" frame="f1" tool="bottom" timeout="4">
    <velocity dir="z" value="-10" unit="mm/s"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
    <force dir="y" value="0" unit="N" impedance="side"/>
    <transition to="relax"><force dir="z" ge="5" unit="N"/></transition>
  </state>
  <state id="relax" frame="f1" tool="bottom" timeout="1">
    <force dir="z" value="0.5" unit="N" impedance="press"/>
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="peg_in_hole" version="2" matings="peg_in_hole">
    <description>Peg-in-hole with a tilted approach (thesis 3.3, Fig. 3.15, the red button into the yellow case): contact with the surface, slide until the tilted peg drops into the hole, turn upright toward a target quaternion with light forces keeping the contacts, push to the bottom; version 2: a contact force short of the bottom (12 mm below the mouth) fails the skill there, "the button stuck in the hole's mouth" (version 1 ended the skill as if inserted). Used by projects/peg-in-hole-yumi, projects/estop-red-button and projects/estop.</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="z_search_speed" type="double" unit="mm/s" default="-8" min="-30" max="-1" visibility="basic" description="search speed onto the surface" at="state[z-search]/velocity[z]/@value"/>
    <parameter name="y_search_speed" type="double" unit="mm/s" default="4" min="1" max="20" visibility="basic" description="slide speed toward the hole" at="state[y-search]/velocity[y]/@value"/>
    <parameter name="insert_threshold" type="double" unit="N" default="5" min="1" max="20" visibility="basic" description="force at the hole bottom that ends the insertion" at="state[insert]/transition[1]/all/force[z]/@ge state[insert]/transition[2]/force[z]/@ge"/>
    <parameter name="upright_speed" type="double" unit="rad/s" default="0.3" min="0.05" max="1" visibility="expert" description="largest turning speed toward upright" at="state[upright]/orientation/@w_max"/>
    <parameter name="inserted_depth" type="double" unit="mm" default="-12" min="-50" max="-1" visibility="expert" description="depth below the hole's mouth (f1 z) at which the contact force means the bottom; shallower it means the button stuck in the mouth" at="state[insert]/transition[1]/all/position[z]/@le"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Tilted peg-in-hole (thesis 3.3, the red button). f1: the hole's centre at the surface,
     f2: the centre of the button's bottom face. The button starts tilted 10 degrees about x
     with its +y bottom edge lowest, over the hole's +y half. Contact with the surface, a
     slide in +y until the button drops into the hole and meets its +y wall, then the three
     rotations turn together back to upright (a quaternion target) while light forces keep
     the contacts, and the button is pushed to the bottom. Forces: robot side, in f1. -->
<skill version="1" name="peg_in_hole" force_limit="30">
  <description>Insert a square peg with 0.3 mm of play by a tilted approach.</description>
  <frame id="f1" xyz="0.38 0.05 0.05" rpy_deg="0 0 0"/>
  <tool id="bottom" xyz="0 0 0.1607" rpy_deg="180 0 0"/>
  <impedance id="press" M="10" D="300"/>
  <impedance id="side" M="10" D="400"/>

  <state id="z-search" frame="f1" tool="bottom" timeout="3">
    <velocity dir="z" value="-8" unit="mm/s"/>
    <transition to="y-search"><force dir="z" ge="2" unit="N"/></transition>
  </state>
  <state id="y-search" frame="f1" tool="bottom" timeout="3">
    <velocity dir="y" value="4" unit="mm/s"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="upright"><force dir="y" le="-2" unit="N"/></transition>
  </state>
  <state id="upright" frame="f1" tool="bottom" timeout="3">
    <orientation quat_wxyz="1 0 0 0" w_max="0.3"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <force dir="y" value="-1" unit="N" impedance="side"/>
    <force dir="x" value="0" unit="N" impedance="side"/>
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
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-20T07:00:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="peg_in_hole" version="3" matings="peg_in_hole">
    <description>Peg-in-hole with a tilted approach (thesis 3.3, Fig. 3.15, the red button into the yellow case): contact with the surface, slide until the tilted peg drops into the hole, turn upright toward a target quaternion with light forces keeping the contacts, push to the bottom; version 2: a contact force short of the bottom (12 mm below the mouth) fails the skill there, "the button stuck in the hole's mouth" (version 1 ended the skill as if inserted); version 3: x is held on the hole's centre line (position 0 in f1) through the search and the turn upright, where version 2 held it where the native move had left it, up to 0.35 mm off, more than the play (4 in 30 estop runs jammed or slid past the hole). Used by projects/peg-in-hole-yumi, projects/estop-red-button and projects/estop.</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="z_search_speed" type="double" unit="mm/s" default="-8" min="-30" max="-1" visibility="basic" description="search speed onto the surface" at="state[z-search]/velocity[z]/@value"/>
    <parameter name="y_search_speed" type="double" unit="mm/s" default="4" min="1" max="20" visibility="basic" description="slide speed toward the hole" at="state[y-search]/velocity[y]/@value"/>
    <parameter name="insert_threshold" type="double" unit="N" default="5" min="1" max="20" visibility="basic" description="force at the hole bottom that ends the insertion" at="state[insert]/transition[1]/all/force[z]/@ge state[insert]/transition[2]/force[z]/@ge"/>
    <parameter name="upright_speed" type="double" unit="rad/s" default="0.3" min="0.05" max="1" visibility="expert" description="largest turning speed toward upright" at="state[upright]/orientation/@w_max"/>
    <parameter name="inserted_depth" type="double" unit="mm" default="-12" min="-50" max="-1" visibility="expert" description="depth below the hole's mouth (f1 z) at which the contact force means the bottom; shallower it means the button stuck in the mouth" at="state[insert]/transition[1]/all/position[z]/@le"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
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
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-20T08:00:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="screw_nut" version="1" matings="screw">
    <description>Screw a nut onto a thread with two arms (thesis 3.3, Fig. 3.14), forces estimated from the motor torques: put it on by a search along the thread, retried from shifted positions when it lands on the bolt's end; centre it; screw half a turn per grip (YuMi's joint 7 turns +-168.5 degrees), release, turn back, grip again; a side force from the third revolution on, or four revolutions, end it, an earlier side force is a bad grip (release, move apart, grip again). Runs in projects/screw-nut-yumi.</description>
    <requires robots="yumi" arms="2" grippers="parallel" force_sensing="estimated ft_wrist" fixture="false"/>
    <parameter name="put_on_speed" type="double" unit="mm/s" default="4" min="1" max="10" visibility="basic" description="search speed down the thread axis" at="state[put-on]/velocity[z]/@value"/>
    <parameter name="contact_threshold" type="double" unit="N" default="-8" min="-20" max="-5" visibility="basic" description="estimated force that ends the put-on search (f1 z, robot side: negative; the estimate's error is some newtons)" at="state[put-on]/transition[1]/all/force[z]/@le state[put-on]/transition[2]/all/force[z]/@le state[put-on]/transition[3]/force[z]/@le"/>
    <parameter name="on_thread_depth" type="double" unit="mm" default="9.3" min="8" max="12" visibility="expert" description="travel at contact that means the nut went over the pilot" at="state[put-on]/transition[1]/all/position[z]/@ge"/>
    <parameter name="turn_speed" type="double" unit="deg/s" default="120" min="30" max="180" visibility="basic" description="screwing speed" at="state[screw]/velocity[rz]/@value"/>
    <parameter name="side_force_limit" type="double" unit="N" default="30" min="10" max="50" visibility="basic" description="side force in +x and +y (state screw) meaning a lost or bad grip; side_force_limit_neg sets -x and -y" at="state[screw]/transition[1]/all/any/force[1]/@ge state[screw]/transition[1]/all/any/force[3]/@ge state[screw]/transition[2]/any/force[1]/@ge state[screw]/transition[2]/any/force[3]/@ge"/>
    <parameter name="side_force_limit_neg" type="double" unit="N" default="-30" min="-50" max="-10" visibility="basic" description="side force in -x and -y (state screw) meaning a lost or bad grip" at="state[screw]/transition[1]/all/any/force[2]/@le state[screw]/transition[1]/all/any/force[4]/@le state[screw]/transition[2]/any/force[2]/@le state[screw]/transition[2]/any/force[4]/@le"/>
    <parameter name="max_halfturns" type="int" default="8" min="2" max="12" visibility="basic" description="half turns after which the nut is taken as tight (four revolutions)" at="state[regrip]/transition[1]/counter[halfturns]/@ge"/>
    <parameter name="max_misses" type="int" default="4" min="1" max="10" visibility="expert" description="misses of the thread before the skill fails" at="state[put-on]/transition[2]/all/counter[misses]/@ge"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Nut screwing (thesis 3.3, Fig. 3.14) with two kinematic chains: chain a is the nut (f2,
     on the left gripper) relative to where it starts over the thread (f1, on the right
     flange): z runs down the thread, rz turns the nut (positive tightens a right-hand
     thread); chain b holds the right arm, which holds the button, still in the world.
     Forces come from the arms' motor torques (no F/T sensor): robot side, in f1.
     YuMi's joint 7 turns +-168.5 degrees, so one grip screws half a turn; the counter
     #halfturns counts them (the thesis' #screws counted whole turns). -->
<skill version="1" name="screw_nut" force_limit="60">
  <description>Put a nut on a thread and screw it tight with two arms, with recovery.</description>
  <frame id="w" xyz="0 0 0" rpy_deg="0 0 0"/>
  <tool id="nut" xyz="0 0 0.1347" rpy_deg="0 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- x, y follow the thread: against its stiff flanks (3e4 N/m) a force controller at 0 N
       settles within (estimate error) / stiffness, a fraction of a millimetre -->
  <impedance id="radial" M="2" D="1000"/>
  <impedance id="axial" M="2" D="2000"/>
  <chain id="a" base="arm2" tool="nut" tip="arm"/>
  <chain id="b" frame="w" tool="right" tip="arm2"/>

  <!-- 1. put the nut on the thread: a search down f1 z from 8 mm above the stem's end; on the
       thread the nut goes 2 mm further (the pilot) than on the end face (a miss) -->
  <state id="put-on" timeout="6">
    <velocity chain="a" dir="z" value="4" unit="mm/s"/>
    <transition to="centre">
      <all><force chain="a" dir="z" le="-8" unit="N"/><position chain="a" dir="z" ge="9.3" unit="mm"/></all>
    </transition>
    <transition to="fail" reason="tried five positions, the nut does not go on the thread">
      <all><force chain="a" dir="z" le="-8" unit="N"/><counter name="misses" ge="4"/></all>
    </transition>
    <transition to="back-off"><force chain="a" dir="z" le="-8" unit="N"/><increment counter="misses"/></transition>
  </state>
  <!-- on the thread: x and y comply (0 N against the stiff flanks, 3e4 N/m: the estimate's
       error moves the nut a fraction of a millimetre), so the turns below are about the
       thread's axis -->
  <state id="centre" timeout="1">
    <force chain="a" dir="x" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="y" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="screw"><time ge="0.4" unit="s"/></transition>
  </state>
  <!-- recovery: back off 2 mm and shift, a square spiral of 1.2 mm steps (the thread catches
       within 1.5 mm of its axis) -->
  <state id="back-off" timeout="2">
    <velocity chain="a" dir="z" value="-8" unit="mm/s"/>
    <transition to="shift-x+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="1"/></all></transition>
    <transition to="shift-y+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="2"/></all></transition>
    <transition to="shift-x-"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="3"/></all></transition>
    <transition to="shift-y-"><travel chain="a" dir="z" le="-2" unit="mm"/></transition>
  </state>
  <state id="shift-x+" timeout="2">
    <velocity chain="a" dir="x" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-y+" timeout="2">
    <velocity chain="a" dir="y" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-x-" timeout="2">
    <velocity chain="a" dir="x" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" le="-2.4" unit="mm"/></transition>
  </state>
  <state id="shift-y-" timeout="2">
    <velocity chain="a" dir="y" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" le="-2.4" unit="mm"/></transition>
  </state>

  <!-- 2. screw half a turn (to 180 degrees); z is force controlled, pressing 3 N, so the arm
       follows the nut down the thread (and a nut on the pilot catches the thread); x and y stay where centring left them (force control on the
       estimate there would wander with the estimate's error while the wrist turns). A large side force is the
       lost grip of a tight nut pushing on the other arm (from the third revolution on), or
       a bad grip (before) -->
  <state id="screw" timeout="4" tare="true">
    <velocity chain="a" dir="rz" value="120" unit="deg/s" a_max="8"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="tightened">
      <all>
        <any>
          <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
          <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
        </any>
        <counter name="halfturns" ge="4"/>
      </all>
    </transition>
    <transition to="recover">
      <any>
        <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
        <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
      </any>
    </transition>
    <transition to="screw-stop"><position chain="a" dir="rz" ge="172" unit="deg"/></transition>
  </state>
  <!-- stop at 180 degrees (the output accelerations are limited) before letting go -->
  <state id="screw-stop" timeout="3">
    <position chain="a" dir="rz" value="180" unit="deg" v_max="0.3" a_max="8"/>
    <force chain="a" dir="z" value="0" unit="N" impedance="axial"/>
    <transition to="release">
      <all><position chain="a" dir="rz" ge="179" unit="deg"/><position chain="a" dir="rz" le="181" unit="deg"/><time ge="0.3" unit="s"/></all>
      <increment counter="halfturns"/>
    </transition>
  </state>
  <!-- 3. release, turn back (the turns are absolute: 0 and 180 degrees from where the skill
       started, so nothing creeps over the cycles), grip again; the screw state followed the
       nut down, so the fingers meet it where they left it -->
  <state id="release" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="turn-back"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="turn-back" timeout="4">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="3" a_max="8"/>
    <transition to="turn-settle"><position chain="a" dir="rz" le="3" unit="deg"/></transition>
  </state>
  <!-- the wrist lags its reference: let it come to rest at 0 before the fingers close, or they
       close on the nut at an angle -->
  <state id="turn-settle" timeout="2">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="0.3" a_max="8"/>
    <transition to="regrip">
      <all><position chain="a" dir="rz" ge="-0.5" unit="deg"/><position chain="a" dir="rz" le="0.5" unit="deg"/><time ge="0.4" unit="s"/></all>
    </transition>
  </state>
  <state id="regrip" timeout="2">
    <gripper arm="arm" action="close" part="nut"/>
    <!-- four revolutions without a side force: tight (the button slid in its gripper) -->
    <transition to="tightened"><counter name="halfturns" ge="8"/></transition>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- a bad grip: release, move the arms slightly apart, grip again -->
  <state id="recover" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="apart"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="apart" timeout="2">
    <velocity chain="a" dir="z" value="-2" unit="mm/s"/>
    <transition to="regrip-after"><travel chain="a" dir="z" le="-0.5" unit="mm"/></transition>
  </state>
  <state id="regrip-after" timeout="2">
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- 4. tight: let go and move away -->
  <state id="tightened" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="away"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="away" timeout="3">
    <velocity chain="a" dir="z" value="-20" unit="mm/s"/>
    <transition to="done"><travel chain="a" dir="z" le="-20" unit="mm"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="screw_nut" version="2" matings="screw">
    <description>Screw a nut onto a thread with two arms (thesis 3.3, Fig. 3.14), forces estimated from the motor torques: put it on by a search along the thread, retried from shifted positions when it lands on the bolt's end; centre it; screw 300 degrees per grip (five sixths of a turn: the wrist turns +-229 degrees and starts near -90) at 300 deg/s, release, turn back at 4.5 rad/s, grip again as soon as the wrist is within 1.5 degrees of its start (version 2: 24 s for 3.5 turns in projects/screw-nut-yumi; version 1, half a turn per grip at 120 deg/s: 47 s); a side force after three grips (2.5 revolutions), or five grips, end it, an earlier side force is a bad grip (release, move apart, grip again). Runs in projects/screw-nut-yumi.</description>
    <requires robots="yumi" arms="2" grippers="parallel" force_sensing="estimated ft_wrist" fixture="false"/>
    <parameter name="put_on_speed" type="double" unit="mm/s" default="4" min="1" max="10" visibility="basic" description="search speed down the thread axis" at="state[put-on]/velocity[z]/@value"/>
    <parameter name="contact_threshold" type="double" unit="N" default="-8" min="-20" max="-5" visibility="basic" description="estimated force that ends the put-on search (f1 z, robot side: negative; the estimate's error is some newtons)" at="state[put-on]/transition[1]/all/force[z]/@le state[put-on]/transition[2]/all/force[z]/@le state[put-on]/transition[3]/force[z]/@le"/>
    <parameter name="on_thread_depth" type="double" unit="mm" default="9.3" min="8" max="12" visibility="expert" description="travel at contact that means the nut went over the pilot" at="state[put-on]/transition[1]/all/position[z]/@ge"/>
    <parameter name="turn_speed" type="double" unit="deg/s" default="300" min="30" max="400" visibility="basic" description="screwing speed" at="state[screw]/velocity[rz]/@value"/>
    <parameter name="side_force_limit" type="double" unit="N" default="30" min="10" max="50" visibility="basic" description="side force in +x and +y (state screw) meaning a lost or bad grip; side_force_limit_neg sets -x and -y" at="state[screw]/transition[1]/all/any/force[1]/@ge state[screw]/transition[1]/all/any/force[3]/@ge state[screw]/transition[2]/any/force[1]/@ge state[screw]/transition[2]/any/force[3]/@ge"/>
    <parameter name="side_force_limit_neg" type="double" unit="N" default="-30" min="-50" max="-10" visibility="basic" description="side force in -x and -y (state screw) meaning a lost or bad grip" at="state[screw]/transition[1]/all/any/force[2]/@le state[screw]/transition[1]/all/any/force[4]/@le state[screw]/transition[2]/any/force[2]/@le state[screw]/transition[2]/any/force[4]/@le"/>
    <parameter name="max_grips" type="int" default="5" min="2" max="8" visibility="basic" description="grips (300 degrees each) after which the nut is taken as tight (4.2 revolutions)" at="state[regrip]/transition[1]/counter[grips]/@ge"/>
    <parameter name="max_misses" type="int" default="4" min="1" max="10" visibility="expert" description="misses of the thread before the skill fails" at="state[put-on]/transition[2]/all/counter[misses]/@ge"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Nut screwing (thesis 3.3, Fig. 3.14) with two kinematic chains: chain a is the nut (f2,
     on the left gripper) relative to where it starts over the thread (f1, on the right
     flange): z runs down the thread, rz turns the nut (positive tightens a right-hand
     thread); chain b holds the right arm, which holds the button, still in the world.
     Forces come from the arms' motor torques (no F/T sensor): robot side, in f1.
     The wrist (ABB axis 6, the chain's last joint) turns +-229 degrees and starts the skill
     near -90: one grip screws 300 degrees (five sixths of a turn, a multiple of the hex's 60,
     so the fingers meet flats again) and ends near +210; the counter #grips counts them
     (the thesis' #screws counted whole turns). -->
<skill version="1" name="screw_nut" force_limit="60">
  <description>Put a nut on a thread and screw it tight with two arms, with recovery.</description>
  <frame id="w" xyz="0 0 0" rpy_deg="0 0 0"/>
  <tool id="nut" xyz="0 0 0.1347" rpy_deg="0 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- x, y follow the thread: against its stiff flanks (3e4 N/m) a force controller at 0 N
       settles within (estimate error) / stiffness, a fraction of a millimetre -->
  <impedance id="radial" M="2" D="1000"/>
  <impedance id="axial" M="2" D="2000"/>
  <chain id="a" base="arm2" tool="nut" tip="arm"/>
  <chain id="b" frame="w" tool="right" tip="arm2"/>

  <!-- 1. put the nut on the thread: a search down f1 z from 8 mm above the stem's end; on the
       thread the nut goes 2 mm further (the pilot) than on the end face (a miss) -->
  <state id="put-on" timeout="6">
    <velocity chain="a" dir="z" value="4" unit="mm/s"/>
    <transition to="centre">
      <all><force chain="a" dir="z" le="-8" unit="N"/><position chain="a" dir="z" ge="9.3" unit="mm"/></all>
    </transition>
    <transition to="fail" reason="tried five positions, the nut does not go on the thread">
      <all><force chain="a" dir="z" le="-8" unit="N"/><counter name="misses" ge="4"/></all>
    </transition>
    <transition to="back-off"><force chain="a" dir="z" le="-8" unit="N"/><increment counter="misses"/></transition>
  </state>
  <!-- on the thread: x and y comply (0 N against the stiff flanks, 3e4 N/m: the estimate's
       error moves the nut a fraction of a millimetre), so the turns below are about the
       thread's axis -->
  <state id="centre" timeout="1">
    <force chain="a" dir="x" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="y" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="screw"><time ge="0.4" unit="s"/></transition>
  </state>
  <!-- recovery: back off 2 mm and shift, a square spiral of 1.2 mm steps (the thread catches
       within 1.5 mm of its axis) -->
  <state id="back-off" timeout="2">
    <velocity chain="a" dir="z" value="-8" unit="mm/s"/>
    <transition to="shift-x+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="1"/></all></transition>
    <transition to="shift-y+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="2"/></all></transition>
    <transition to="shift-x-"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="3"/></all></transition>
    <transition to="shift-y-"><travel chain="a" dir="z" le="-2" unit="mm"/></transition>
  </state>
  <state id="shift-x+" timeout="2">
    <velocity chain="a" dir="x" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-y+" timeout="2">
    <velocity chain="a" dir="y" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-x-" timeout="2">
    <velocity chain="a" dir="x" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" le="-2.4" unit="mm"/></transition>
  </state>
  <state id="shift-y-" timeout="2">
    <velocity chain="a" dir="y" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" le="-2.4" unit="mm"/></transition>
  </state>

  <!-- 2. screw 300 degrees at 300 deg/s (the wrist: 400 at most), slowing from 270 on; z is force controlled, pressing 3 N, so the arm
       follows the nut down the thread (and a nut on the pilot catches the thread); x and y stay where centring left them (force control on the
       estimate there would wander with the estimate's error while the wrist turns). A large side force is the
       lost grip of a tight nut pushing on the other arm (after three grips, 2.5 revolutions), or
       a bad grip (before) -->
  <state id="screw" timeout="4" tare="true">
    <velocity chain="a" dir="rz" value="300" unit="deg/s" a_max="25"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="tightened">
      <all>
        <any>
          <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
          <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
        </any>
        <counter name="grips" ge="3"/>
      </all>
    </transition>
    <transition to="recover">
      <any>
        <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
        <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
      </any>
    </transition>
    <transition to="screw-stop"><position chain="a" dir="rz" ge="270" unit="deg"/></transition>
  </state>
  <!-- stop at 300 degrees (the output accelerations are limited) before letting go -->
  <state id="screw-stop" timeout="3">
    <position chain="a" dir="rz" value="300" unit="deg" v_max="5" a_max="25"/>
    <force chain="a" dir="z" value="0" unit="N" impedance="axial"/>
    <transition to="release">
      <all><position chain="a" dir="rz" ge="299" unit="deg"/><position chain="a" dir="rz" le="301" unit="deg"/><time ge="0.15" unit="s"/></all>
      <increment counter="grips"/>
    </transition>
  </state>
  <!-- 3. release, turn back (the turns are absolute: 0 and 300 degrees from where the skill
       started, so nothing creeps over the cycles), grip again; the screw state followed the
       nut down, so the fingers meet it where they left it -->
  <state id="release" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="opening"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- the grasp is let go of at once, the fingers take a moment to clear the nut: turned back
       earlier they would drag it round with them, unscrewing part of the half turn -->
  <state id="opening" timeout="1">
    <position chain="a" dir="rz" value="300" unit="deg" v_max="0.3" a_max="8"/>
    <transition to="turn-back"><time ge="0.4" unit="s"/></transition>
  </state>
  <state id="turn-back" timeout="4">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="4.5" a_max="15"/>
    <transition to="turn-settle"><position chain="a" dir="rz" le="3" unit="deg"/></transition>
  </state>
  <!-- the wrist lags its reference: let it come to rest near 0 before the fingers close, or
       they close on the nut at an angle (1.5 degrees is a fraction of the hex's 60). A
       turn-back that catches on the nut can overshoot by tens of degrees: come back at
       2 rad/s, not creeping -->
  <state id="turn-settle" timeout="3">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="2" a_max="15"/>
    <transition to="regrip">
      <all><position chain="a" dir="rz" ge="-1.5" unit="deg"/><position chain="a" dir="rz" le="1.5" unit="deg"/><time ge="0.1" unit="s"/></all>
    </transition>
  </state>
  <state id="regrip" timeout="2">
    <gripper arm="arm" action="close" part="nut"/>
    <!-- five grips (4.2 revolutions) without a side force: tight (the button slid in its gripper) -->
    <transition to="tightened"><counter name="grips" ge="5"/></transition>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- a bad grip: release, move the arms slightly apart, grip again -->
  <state id="recover" timeout="2">
    <gripper arm="arm" action="open"/>
    <!-- the arm keeps pressing while the fingers open: let go of, it would spring back -->
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="apart"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- apart and back: 0.5 mm off the nut along the thread and back to it, so the fingers
       close where they were (a step back alone would leave them higher on the nut after every
       recovery, and after two they would close over it); free for a moment the nut settles
       on the thread's axis -->
  <state id="apart" timeout="2">
    <velocity chain="a" dir="z" value="-2" unit="mm/s"/>
    <transition to="closer"><travel chain="a" dir="z" le="-0.5" unit="mm"/></transition>
  </state>
  <state id="closer" timeout="2">
    <velocity chain="a" dir="z" value="2" unit="mm/s"/>
    <transition to="regrip-after"><travel chain="a" dir="z" ge="0.5" unit="mm"/></transition>
  </state>
  <state id="regrip-after" timeout="2">
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- 4. tight: let go and move away -->
  <state id="tightened" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="away"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="away" timeout="3">
    <velocity chain="a" dir="z" value="-20" unit="mm/s"/>
    <transition to="done"><travel chain="a" dir="z" le="-20" unit="mm"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-19T20:00:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="screw_nut" version="3" matings="screw">
    <description>Screw a nut onto a thread with two arms (thesis 3.3, Fig. 3.14), forces estimated from the motor torques: put it on by a search along the thread, retried from shifted positions when it lands on the bolt's end; centre it; screw a whole turn per grip, as the thesis counted its #screws (the wrist turns +-229 degrees and starts near -180: the square nut is held over the stem a quarter turn round from its pick) at 300 deg/s, release, turn back at 4.5 rad/s, grip again as soon as the wrist is within 1.5 degrees of its start (version 3: 21 s in projects/screw-nut-yumi, 30/30; version 2, 300 degrees per grip: 24-25 s; version 1, half a turn per grip at 120 deg/s: 47 s); a side force after three grips (3 revolutions), or four grips, end it (the fingers let go for good, move 20 mm up the thread and the wrist turns back to where it started), an earlier side force is a bad grip (release, stop the wrist where it is, move apart, grip again). Runs in projects/screw-nut-yumi.</description>
    <requires robots="yumi" arms="2" grippers="parallel" force_sensing="estimated ft_wrist" fixture="false"/>
    <parameter name="put_on_speed" type="double" unit="mm/s" default="4" min="1" max="10" visibility="basic" description="search speed down the thread axis" at="state[put-on]/velocity[z]/@value"/>
    <parameter name="contact_threshold" type="double" unit="N" default="-8" min="-20" max="-5" visibility="basic" description="estimated force that ends the put-on search (f1 z, robot side: negative; the estimate's error is some newtons)" at="state[put-on]/transition[1]/all/force[z]/@le state[put-on]/transition[2]/all/force[z]/@le state[put-on]/transition[3]/force[z]/@le"/>
    <parameter name="on_thread_depth" type="double" unit="mm" default="9.3" min="8" max="12" visibility="expert" description="travel at contact that means the nut went over the pilot" at="state[put-on]/transition[1]/all/position[z]/@ge"/>
    <parameter name="turn_speed" type="double" unit="deg/s" default="300" min="30" max="400" visibility="basic" description="screwing speed" at="state[screw]/velocity[rz]/@value"/>
    <parameter name="side_force_limit" type="double" unit="N" default="30" min="10" max="50" visibility="basic" description="side force in +x and +y (state screw) meaning a lost or bad grip; side_force_limit_neg sets -x and -y" at="state[screw]/transition[1]/all/any/force[1]/@ge state[screw]/transition[1]/all/any/force[3]/@ge state[screw]/transition[2]/any/force[1]/@ge state[screw]/transition[2]/any/force[3]/@ge"/>
    <parameter name="side_force_limit_neg" type="double" unit="N" default="-30" min="-50" max="-10" visibility="basic" description="side force in -x and -y (state screw) meaning a lost or bad grip" at="state[screw]/transition[1]/all/any/force[2]/@le state[screw]/transition[1]/all/any/force[4]/@le state[screw]/transition[2]/any/force[2]/@le state[screw]/transition[2]/any/force[4]/@le"/>
    <parameter name="max_grips" type="int" default="4" min="2" max="8" visibility="basic" description="grips (a whole turn each) after which the nut is taken as tight (4 revolutions)" at="state[release]/transition[1]/all/counter[grips]/@ge"/>
    <parameter name="max_misses" type="int" default="4" min="1" max="10" visibility="expert" description="misses of the thread before the skill fails" at="state[put-on]/transition[2]/all/counter[misses]/@ge"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Nut screwing (thesis 3.3, Fig. 3.14) with two kinematic chains: chain a is the nut (f2,
     on the left gripper) relative to where it starts over the thread (f1, on the right
     flange): z runs down the thread, rz turns the nut (positive tightens a right-hand
     thread); chain b holds the right arm, which holds the button, still in the world.
     Forces come from the arms' motor torques (no F/T sensor): robot side, in f1.
     The wrist (ABB axis 6, the chain's last joint) turns +-229 degrees and starts the skill
     near -180 (the nut is held a quarter turn round over the stem): one grip screws a whole turn, 360
     degrees (the square nut meets the fingers flat again), and ends near +180; the counter
     #grips counts them, as the thesis' #screws counted the turns. -->
<skill version="1" name="screw_nut" force_limit="60">
  <description>Put a nut on a thread and screw it tight with two arms, with recovery.</description>
  <frame id="w" xyz="0 0 0" rpy_deg="0 0 0"/>
  <tool id="nut" xyz="0 0 0.1347" rpy_deg="0 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- x, y follow the thread: against its stiff flanks (3e4 N/m) a force controller at 0 N
       settles within (estimate error) / stiffness, a fraction of a millimetre -->
  <impedance id="radial" M="2" D="1000"/>
  <impedance id="axial" M="2" D="2000"/>
  <chain id="a" base="arm2" tool="nut" tip="arm"/>
  <chain id="b" frame="w" tool="right" tip="arm2"/>

  <!-- 1. put the nut on the thread: a search down f1 z from 8 mm above the stem's end; on the
       thread the nut goes 2 mm further (the pilot) than on the end face (a miss) -->
  <state id="put-on" timeout="6">
    <velocity chain="a" dir="z" value="4" unit="mm/s"/>
    <transition to="centre">
      <all><force chain="a" dir="z" le="-8" unit="N"/><position chain="a" dir="z" ge="9.3" unit="mm"/></all>
    </transition>
    <transition to="fail" reason="tried five positions, the nut does not go on the thread">
      <all><force chain="a" dir="z" le="-8" unit="N"/><counter name="misses" ge="4"/></all>
    </transition>
    <transition to="back-off"><force chain="a" dir="z" le="-8" unit="N"/><increment counter="misses"/></transition>
  </state>
  <!-- on the thread: x and y comply (0 N against the stiff flanks, 3e4 N/m: the estimate's
       error moves the nut a fraction of a millimetre), so the turns below are about the
       thread's axis -->
  <state id="centre" timeout="1">
    <force chain="a" dir="x" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="y" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="screw"><time ge="0.4" unit="s"/></transition>
  </state>
  <!-- recovery: back off 2 mm and shift, a square spiral of 1.2 mm steps (the thread catches
       within 1.5 mm of its axis) -->
  <state id="back-off" timeout="2">
    <velocity chain="a" dir="z" value="-8" unit="mm/s"/>
    <transition to="shift-x+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="1"/></all></transition>
    <transition to="shift-y+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="2"/></all></transition>
    <transition to="shift-x-"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="3"/></all></transition>
    <transition to="shift-y-"><travel chain="a" dir="z" le="-2" unit="mm"/></transition>
  </state>
  <state id="shift-x+" timeout="2">
    <velocity chain="a" dir="x" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-y+" timeout="2">
    <velocity chain="a" dir="y" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-x-" timeout="2">
    <velocity chain="a" dir="x" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" le="-2.4" unit="mm"/></transition>
  </state>
  <state id="shift-y-" timeout="2">
    <velocity chain="a" dir="y" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" le="-2.4" unit="mm"/></transition>
  </state>

  <!-- 2. screw 360 degrees at 300 deg/s (the wrist: 400 at most), slowing from 330 on (faster,
       the stop and the settle after the turn-back overshoot and take back what it gains); z is force controlled, pressing 3 N, so the arm
       follows the nut down the thread (and a nut on the pilot catches the thread); x and y stay where centring left them (force control on the
       estimate there would wander with the estimate's error while the wrist turns). A large side force is the
       lost grip of a tight nut pushing on the other arm (after three grips, 3 revolutions), or
       a bad grip (before) -->
  <state id="screw" timeout="4" tare="true">
    <velocity chain="a" dir="rz" value="300" unit="deg/s" a_max="25"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="tightened">
      <all>
        <any>
          <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
          <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
        </any>
        <counter name="grips" ge="3"/>
      </all>
    </transition>
    <transition to="recover">
      <any>
        <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
        <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
      </any>
    </transition>
    <transition to="screw-stop"><position chain="a" dir="rz" ge="330" unit="deg"/></transition>
  </state>
  <!-- stop at 360 degrees (the output accelerations are limited) before letting go -->
  <state id="screw-stop" timeout="3">
    <position chain="a" dir="rz" value="360" unit="deg" v_max="5" a_max="25"/>
    <force chain="a" dir="z" value="0" unit="N" impedance="axial"/>
    <transition to="release">
      <all><position chain="a" dir="rz" ge="359" unit="deg"/><position chain="a" dir="rz" le="361" unit="deg"/><time ge="0.15" unit="s"/></all>
      <increment counter="grips"/>
    </transition>
  </state>
  <!-- 3. release, turn back (the turns are absolute: 0 and 360 degrees from where the skill
       started, so nothing creeps over the cycles), grip again; the screw state followed the
       nut down, so the fingers meet it where they left it -->
  <state id="release" timeout="2">
    <gripper arm="arm" action="open"/>
    <!-- four grips (4 revolutions, the thread's 3.2 to the seat) without a side force: tight
         (the grip slipped on the seated nut); no turn back for a fifth -->
    <transition to="away"><all><gripped arm="arm" holding="false"/><counter name="grips" ge="4"/></all></transition>
    <transition to="opening"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- the grasp is let go of at once, the fingers take a moment to clear the nut: turned back
       earlier they would drag it round with them, unscrewing part of the turn -->
  <state id="opening" timeout="1">
    <position chain="a" dir="rz" value="360" unit="deg" v_max="0.3" a_max="8"/>
    <transition to="turn-back"><time ge="0.4" unit="s"/></transition>
  </state>
  <state id="turn-back" timeout="4">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="4.5" a_max="15"/>
    <transition to="turn-settle"><position chain="a" dir="rz" le="3" unit="deg"/></transition>
  </state>
  <!-- the wrist lags its reference: let it come to rest near 0 before the fingers close, or
       they close on the nut at an angle (1.5 degrees is a fraction of the square's 90). A
       turn-back that catches on the nut can overshoot by tens of degrees: come back at
       2 rad/s, not creeping -->
  <state id="turn-settle" timeout="3">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="2" a_max="15"/>
    <transition to="regrip">
      <all><position chain="a" dir="rz" ge="-1.5" unit="deg"/><position chain="a" dir="rz" le="1.5" unit="deg"/><time ge="0.1" unit="s"/></all>
    </transition>
  </state>
  <state id="regrip" timeout="2">
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- a bad grip: release, move the arms slightly apart, grip again; the wrist stops where it
       is, braking as hard as the screw's turn started (at the default 2 rad/s^2 it coasts on
       for a revolution, into its joint limit) -->
  <state id="recover" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s" a_max="25"/>
    <gripper arm="arm" action="open"/>
    <!-- the arm keeps pressing while the fingers open: let go of, it would spring back -->
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="apart"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- apart and back: 0.5 mm off the nut along the thread and back to it, so the fingers
       close where they were (a step back alone would leave them higher on the nut after every
       recovery, and after two they would close over it); free for a moment the nut settles
       on the thread's axis -->
  <state id="apart" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s"/>
    <velocity chain="a" dir="z" value="-2" unit="mm/s"/>
    <transition to="closer"><travel chain="a" dir="z" le="-0.5" unit="mm"/></transition>
  </state>
  <state id="closer" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s"/>
    <velocity chain="a" dir="z" value="2" unit="mm/s"/>
    <transition to="regrip-after"><travel chain="a" dir="z" ge="0.5" unit="mm"/></transition>
  </state>
  <state id="regrip-after" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s"/>
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- 4. tight: let go and move away up the thread; 20 mm off, clear of the nut, the wrist
       turns back to where the skill started (the program's next moves start from the wrist
       they were taught with, not one near its joint limit). Turned back after 5 mm, the
       fingers dragged a nut round and off the thread (estop seed 4). -->
  <state id="tightened" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="away"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="away" timeout="3">
    <velocity chain="a" dir="z" value="-20" unit="mm/s"/>
    <transition to="unwind"><travel chain="a" dir="z" le="-20" unit="mm"/></transition>
  </state>
  <state id="unwind" timeout="4">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="4.5" a_max="15"/>
    <transition to="done">
      <all><position chain="a" dir="rz" le="3" unit="deg"/><position chain="a" dir="rz" ge="-3" unit="deg"/></all>
    </transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-20T01:00:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="screw_nut" version="4" matings="screw">
    <description>Screw a nut onto a thread with two arms (thesis 3.3, Fig. 3.14), forces estimated from the motor torques: put it on by a search along the thread, retried from shifted positions when it lands on the bolt's end; centre it; screw a whole turn per grip, as the thesis counted its #screws (the wrist turns +-229 degrees and starts near -180: the square nut is held over the stem a quarter turn round from its pick) at 300 deg/s, release, turn back at 6 rad/s 0.2 s after letting go, grip again as soon as the wrist is within 1.5 degrees of its start (version 4: the put-on search at 6 mm/s, the let-go pause 0.2 s, turning back and unwinding at 6 rad/s and 25 rad/s^2: 17.5 s in projects/screw-nut-yumi, its cycle 27.6 s, 30/30; version 3: 4 mm/s, 0.4 s, 4.5 rad/s, 21 s in projects/screw-nut-yumi, 30/30; version 2, 300 degrees per grip: 24-25 s; version 1, half a turn per grip at 120 deg/s: 47 s); a side force after three grips (3 revolutions), or four grips, end it (the fingers let go for good, move 20 mm up the thread and the wrist turns back to where it started), an earlier side force is a bad grip (release, stop the wrist where it is, move apart, grip again). Runs in projects/screw-nut-yumi and projects/estop.</description>
    <requires robots="yumi" arms="2" grippers="parallel" force_sensing="estimated ft_wrist" fixture="false"/>
    <parameter name="put_on_speed" type="double" unit="mm/s" default="6" min="1" max="10" visibility="basic" description="search speed down the thread axis" at="state[put-on]/velocity[z]/@value"/>
    <parameter name="contact_threshold" type="double" unit="N" default="-8" min="-20" max="-5" visibility="basic" description="estimated force that ends the put-on search (f1 z, robot side: negative; the estimate's error is some newtons)" at="state[put-on]/transition[1]/all/force[z]/@le state[put-on]/transition[2]/all/force[z]/@le state[put-on]/transition[3]/force[z]/@le"/>
    <parameter name="on_thread_depth" type="double" unit="mm" default="9.3" min="8" max="12" visibility="expert" description="travel at contact that means the nut went over the pilot" at="state[put-on]/transition[1]/all/position[z]/@ge"/>
    <parameter name="turn_speed" type="double" unit="deg/s" default="300" min="30" max="400" visibility="basic" description="screwing speed" at="state[screw]/velocity[rz]/@value"/>
    <parameter name="side_force_limit" type="double" unit="N" default="30" min="10" max="50" visibility="basic" description="side force in +x and +y (state screw) meaning a lost or bad grip; side_force_limit_neg sets -x and -y" at="state[screw]/transition[1]/all/any/force[1]/@ge state[screw]/transition[1]/all/any/force[3]/@ge state[screw]/transition[2]/any/force[1]/@ge state[screw]/transition[2]/any/force[3]/@ge"/>
    <parameter name="side_force_limit_neg" type="double" unit="N" default="-30" min="-50" max="-10" visibility="basic" description="side force in -x and -y (state screw) meaning a lost or bad grip" at="state[screw]/transition[1]/all/any/force[2]/@le state[screw]/transition[1]/all/any/force[4]/@le state[screw]/transition[2]/any/force[2]/@le state[screw]/transition[2]/any/force[4]/@le"/>
    <parameter name="max_grips" type="int" default="4" min="2" max="8" visibility="basic" description="grips (a whole turn each) after which the nut is taken as tight (4 revolutions)" at="state[release]/transition[1]/all/counter[grips]/@ge"/>
    <parameter name="max_misses" type="int" default="4" min="1" max="10" visibility="expert" description="misses of the thread before the skill fails" at="state[put-on]/transition[2]/all/counter[misses]/@ge"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- Nut screwing (thesis 3.3, Fig. 3.14) with two kinematic chains: chain a is the nut (f2,
     on the left gripper) relative to where it starts over the thread (f1, on the right
     flange): z runs down the thread, rz turns the nut (positive tightens a right-hand
     thread); chain b holds the right arm, which holds the button, still in the world.
     Forces come from the arms' motor torques (no F/T sensor): robot side, in f1.
     The wrist (ABB axis 6, the chain's last joint) turns +-229 degrees and starts the skill
     near -180 (the nut is held a quarter turn round over the stem): one grip screws a whole turn, 360
     degrees (the square nut meets the fingers flat again), and ends near +180; the counter
     #grips counts them, as the thesis' #screws counted the turns. -->
<skill version="1" name="screw_nut" force_limit="60">
  <description>Put a nut on a thread and screw it tight with two arms, with recovery.</description>
  <frame id="w" xyz="0 0 0" rpy_deg="0 0 0"/>
  <tool id="nut" xyz="0 0 0.1347" rpy_deg="0 0 0"/>
  <tool id="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- x, y follow the thread: against its stiff flanks (3e4 N/m) a force controller at 0 N
       settles within (estimate error) / stiffness, a fraction of a millimetre -->
  <impedance id="radial" M="2" D="1000"/>
  <impedance id="axial" M="2" D="2000"/>
  <chain id="a" base="arm2" tool="nut" tip="arm"/>
  <chain id="b" frame="w" tool="right" tip="arm2"/>

  <!-- 1. put the nut on the thread: a search down f1 z from 8 mm above the stem's end; on the
       thread the nut goes 2 mm further (the pilot) than on the end face (a miss) -->
  <state id="put-on" timeout="6">
    <velocity chain="a" dir="z" value="6" unit="mm/s"/>
    <transition to="centre">
      <all><force chain="a" dir="z" le="-8" unit="N"/><position chain="a" dir="z" ge="9.3" unit="mm"/></all>
    </transition>
    <transition to="fail" reason="tried five positions, the nut does not go on the thread">
      <all><force chain="a" dir="z" le="-8" unit="N"/><counter name="misses" ge="4"/></all>
    </transition>
    <transition to="back-off"><force chain="a" dir="z" le="-8" unit="N"/><increment counter="misses"/></transition>
  </state>
  <!-- on the thread: x and y comply (0 N against the stiff flanks, 3e4 N/m: the estimate's
       error moves the nut a fraction of a millimetre), so the turns below are about the
       thread's axis -->
  <state id="centre" timeout="1">
    <force chain="a" dir="x" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="y" value="0" unit="N" impedance="radial"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="screw"><time ge="0.4" unit="s"/></transition>
  </state>
  <!-- recovery: back off 2 mm and shift, a square spiral of 1.2 mm steps (the thread catches
       within 1.5 mm of its axis) -->
  <state id="back-off" timeout="2">
    <velocity chain="a" dir="z" value="-8" unit="mm/s"/>
    <transition to="shift-x+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="1"/></all></transition>
    <transition to="shift-y+"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="2"/></all></transition>
    <transition to="shift-x-"><all><travel chain="a" dir="z" le="-2" unit="mm"/><counter name="misses" le="3"/></all></transition>
    <transition to="shift-y-"><travel chain="a" dir="z" le="-2" unit="mm"/></transition>
  </state>
  <state id="shift-x+" timeout="2">
    <velocity chain="a" dir="x" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-y+" timeout="2">
    <velocity chain="a" dir="y" value="3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" ge="1.2" unit="mm"/></transition>
  </state>
  <state id="shift-x-" timeout="2">
    <velocity chain="a" dir="x" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="x" le="-2.4" unit="mm"/></transition>
  </state>
  <state id="shift-y-" timeout="2">
    <velocity chain="a" dir="y" value="-3" unit="mm/s"/>
    <transition to="put-on"><travel chain="a" dir="y" le="-2.4" unit="mm"/></transition>
  </state>

  <!-- 2. screw 360 degrees at 300 deg/s (the wrist: 400 at most), slowing from 330 on (faster,
       the stop and the settle after the turn-back overshoot and take back what it gains); z is force controlled, pressing 3 N, so the arm
       follows the nut down the thread (and a nut on the pilot catches the thread); x and y stay where centring left them (force control on the
       estimate there would wander with the estimate's error while the wrist turns). A large side force is the
       lost grip of a tight nut pushing on the other arm (after three grips, 3 revolutions), or
       a bad grip (before) -->
  <state id="screw" timeout="4" tare="true">
    <velocity chain="a" dir="rz" value="300" unit="deg/s" a_max="25"/>
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="tightened">
      <all>
        <any>
          <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
          <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
        </any>
        <counter name="grips" ge="3"/>
      </all>
    </transition>
    <transition to="recover">
      <any>
        <force chain="a" dir="x" ge="30" unit="N"/><force chain="a" dir="x" le="-30" unit="N"/>
        <force chain="a" dir="y" ge="30" unit="N"/><force chain="a" dir="y" le="-30" unit="N"/>
      </any>
    </transition>
    <transition to="screw-stop"><position chain="a" dir="rz" ge="330" unit="deg"/></transition>
  </state>
  <!-- stop at 360 degrees (the output accelerations are limited) before letting go -->
  <state id="screw-stop" timeout="3">
    <position chain="a" dir="rz" value="360" unit="deg" v_max="5" a_max="25"/>
    <force chain="a" dir="z" value="0" unit="N" impedance="axial"/>
    <transition to="release">
      <all><position chain="a" dir="rz" ge="359" unit="deg"/><position chain="a" dir="rz" le="361" unit="deg"/><time ge="0.15" unit="s"/></all>
      <increment counter="grips"/>
    </transition>
  </state>
  <!-- 3. release, turn back (the turns are absolute: 0 and 360 degrees from where the skill
       started, so nothing creeps over the cycles), grip again; the screw state followed the
       nut down, so the fingers meet it where they left it -->
  <state id="release" timeout="2">
    <gripper arm="arm" action="open"/>
    <!-- four grips (4 revolutions, the thread's 3.2 to the seat) without a side force: tight
         (the grip slipped on the seated nut); no turn back for a fifth -->
    <transition to="away"><all><gripped arm="arm" holding="false"/><counter name="grips" ge="4"/></all></transition>
    <transition to="opening"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- the grasp is let go of at once, the fingers take a moment to clear the nut: turned back
       earlier they would drag it round with them, unscrewing part of the turn (0.2 s: the
       fingers open at 25 mm/s; version 3 waited 0.4 s) -->
  <state id="opening" timeout="1">
    <position chain="a" dir="rz" value="360" unit="deg" v_max="0.3" a_max="8"/>
    <transition to="turn-back"><time ge="0.2" unit="s"/></transition>
  </state>
  <!-- back at 6 rad/s and 25 rad/s^2 (the wrist: 7 rad/s at most; version 3: 4.5 and 15; the
       unwind at the end the same) -->
  <state id="turn-back" timeout="4">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="6" a_max="25"/>
    <transition to="turn-settle"><position chain="a" dir="rz" le="3" unit="deg"/></transition>
  </state>
  <!-- the wrist lags its reference: let it come to rest near 0 before the fingers close, or
       they close on the nut at an angle (1.5 degrees is a fraction of the square's 90). A
       turn-back that catches on the nut can overshoot by tens of degrees: come back at
       2 rad/s, not creeping -->
  <state id="turn-settle" timeout="3">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="2" a_max="15"/>
    <transition to="regrip">
      <all><position chain="a" dir="rz" ge="-1.5" unit="deg"/><position chain="a" dir="rz" le="1.5" unit="deg"/><time ge="0.1" unit="s"/></all>
    </transition>
  </state>
  <state id="regrip" timeout="2">
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- a bad grip: release, move the arms slightly apart, grip again; the wrist stops where it
       is, braking as hard as the screw's turn started (at the default 2 rad/s^2 it coasts on
       for a revolution, into its joint limit) -->
  <state id="recover" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s" a_max="25"/>
    <gripper arm="arm" action="open"/>
    <!-- the arm keeps pressing while the fingers open: let go of, it would spring back -->
    <force chain="a" dir="z" value="-3" unit="N" impedance="axial"/>
    <transition to="apart"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- apart and back: 0.5 mm off the nut along the thread and back to it, so the fingers
       close where they were (a step back alone would leave them higher on the nut after every
       recovery, and after two they would close over it); free for a moment the nut settles
       on the thread's axis -->
  <state id="apart" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s"/>
    <velocity chain="a" dir="z" value="-2" unit="mm/s"/>
    <transition to="closer"><travel chain="a" dir="z" le="-0.5" unit="mm"/></transition>
  </state>
  <state id="closer" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s"/>
    <velocity chain="a" dir="z" value="2" unit="mm/s"/>
    <transition to="regrip-after"><travel chain="a" dir="z" ge="0.5" unit="mm"/></transition>
  </state>
  <state id="regrip-after" timeout="2">
    <velocity chain="a" dir="rz" value="0" unit="deg/s"/>
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="screw"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="the nut is not between the fingers"><gripped arm="arm" holding="false"/></transition>
  </state>
  <!-- 4. tight: let go and move away up the thread; 20 mm off, clear of the nut, the wrist
       turns back to where the skill started (the program's next moves start from the wrist
       they were taught with, not one near its joint limit). Turned back after 5 mm, the
       fingers dragged a nut round and off the thread (estop seed 4). -->
  <state id="tightened" timeout="2">
    <gripper arm="arm" action="open"/>
    <transition to="away"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="away" timeout="3">
    <velocity chain="a" dir="z" value="-20" unit="mm/s"/>
    <transition to="unwind"><travel chain="a" dir="z" le="-20" unit="mm"/></transition>
  </state>
  <state id="unwind" timeout="4">
    <position chain="a" dir="rz" value="0" unit="deg" v_max="6" a_max="25"/>
    <transition to="done">
      <all><position chain="a" dir="rz" le="3" unit="deg"/><position chain="a" dir="rz" ge="-3" unit="deg"/></all>
    </transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-20T06:00:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="shieldcan" version="1" matings="shield_can">
    <description>Press a shield can onto its PCB socket (thesis 3.4): guarded searches with the tilted can find the socket corner (with a lift-and-retry recovery when the can rides over the wall), turn the can down around the corner, press it on. The thesis used a vacuum gripper; projects/shieldcan runs it with the YuMi fingers.</description>
    <requires robots="yumi" arms="1" grippers="parallel vacuum" force_sensing="ft_table" fixture="true"/>
    <parameter name="press_force" type="double" unit="N" default="0.8" min="0.2" max="3" visibility="basic" description="light pressing force (f1 z) during the y-, x- and corner-searches and the rotation" at="state[y-search]/force[z]/@value state[x-search]/force[z]/@value state[corner-search]/force[z]/@value state[rotate]/force[z]/@value"/>
    <parameter name="wall_threshold" type="double" unit="N" default="-0.9" min="-5" max="-0.3" visibility="basic" description="force meeting the socket's -y wall in the y-search (f1 y, robot side: negative; below the 1 N at which the can climbs it)" at="state[y-search]/transition[1]/force[y]/@le"/>
    <parameter name="retries" type="int" default="2" min="0" max="5" visibility="expert" description="lift-and-retry loops before the skill fails" at="state[y-search]/transition[2]/all/counter[retries]/@ge"/>
    <parameter name="press_on_threshold" type="double" unit="N" default="8" min="2" max="20" visibility="basic" description="force that ends the final press" at="state[press]/transition/force[z]/@ge"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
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
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="snapfit" version="1" matings="snap_fit">
    <description>The seven-state snapfit of thesis Fig. 3.4/3.5: contact in front of the slot, searches for the slot keeping the contact, rotation about the contact until the other end finds the lips, push home through the snap. Used by projects/snapfit-yumi (table F/T sensor).</description>
    <requires robots="yumi" arms="1" grippers="parallel" force_sensing="ft_table" fixture="true"/>
    <parameter name="contact_speed" type="double" unit="mm/s" default="-10" min="-30" max="-1" visibility="basic" description="search speed onto the box" at="state[contact]/velocity[z]/@value"/>
    <parameter name="slot_speed" type="double" unit="mm/s" default="20" min="1" max="50" visibility="basic" description="slide speed into the slot" at="state[y-search]/velocity[y]/@value"/>
    <parameter name="snap_force" type="double" unit="N" default="14" min="5" max="30" visibility="basic" description="pushing force through the snap" at="state[snap]/force[z]/@value"/>
    <parameter name="rotate_speed" type="double" unit="deg/s" default="20" min="5" max="60" visibility="expert" description="rotation about the contact" at="state[rotate]/velocity[rx]/@value"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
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
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="snapfit_irb140" version="1" matings="snap_fit">
    <description>The snapfit of thesis Fig. 3.4/3.5 tuned for the IRB140 with a wrist F/T sensor (thesis 3.5): slower searches so that contacts build up the same forces on the heavier, stiffer arm. Used by projects/snapfit-irb140.</description>
    <requires robots="irb140" arms="1" grippers="parallel" force_sensing="ft_wrist" fixture="true"/>
    <parameter name="contact_speed" type="double" unit="mm/s" default="-4" min="-30" max="-1" visibility="basic" description="search speed onto the box" at="state[contact]/velocity[z]/@value"/>
    <parameter name="snap_force" type="double" unit="N" default="14" min="5" max="30" visibility="basic" description="pushing force through the snap" at="state[snap]/force[z]/@value"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- The seven-state snapfit of thesis Fig. 3.4/3.5 in forcecell's <skill> format, for the
     IRB140: the searches are slower than on YuMi (projects/snapfit-yumi) so that contacts
     build up the same forces on the heavier, stiffer arm (thesis 3.5). f1 is the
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
    <velocity dir="z" value="-4" unit="mm/s" learn="true"/>
    <transition to="x-search"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <!-- 3: slide in -x until the guide rail, which is flush with the slot's -x wall -->
  <state id="x-search" frame="f1" tool="tip" timeout="4">
    <velocity dir="x" value="-4" unit="mm/s" learn="true"/>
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
  <state id="y-search" frame="f1" tool="tip" timeout="8">
    <velocity dir="y" value="8" unit="mm/s" learn="true"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="rotate"><force dir="y" le="-6" unit="N"/></transition>
  </state>
  <!-- 5: turn around the contact (f2) until the trailing end lands on the lips; the y force
       holds the leading end against the far end, a torque about the contact. (No grasp
       estimate here: the leading end touches only the far end, so the contact is not held
       in z as the filter's model (4.1) needs; projects/grasp-estimation-irb140 does that.) -->
  <state id="rotate" frame="f1" tool="tip" timeout="4">
    <velocity dir="rx" value="10" unit="deg/s"/>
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
    <velocity dir="z" value="-5" unit="mm/s"/>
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
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-12T09:30:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
  <skill name="snapfit_irb140" version="2" matings="snap_fit">
    <description>The snapfit of thesis Fig. 3.4/3.5 tuned for the IRB140 with a wrist F/T sensor (thesis 3.5): slower searches so that contacts build up the same forces on the heavier, stiffer arm. Used by projects/snapfit-irb140. Version 2: the rotation onto the lips is a learned guarded turn too (thesis 4.3), the seat 10 mm/s (skill 7.8 s, 4.6 s learned).</description>
    <requires robots="irb140" arms="1" grippers="parallel" force_sensing="ft_wrist" fixture="true"/>
    <parameter name="contact_speed" type="double" unit="mm/s" default="-4" min="-30" max="-1" visibility="basic" description="search speed onto the box" at="state[contact]/velocity[z]/@value"/>
    <parameter name="snap_force" type="double" unit="N" default="14" min="5" max="30" visibility="basic" description="pushing force through the snap" at="state[snap]/force[z]/@value"/>
    <specification format="forcecell_skill"><![CDATA[<?xml version="1.0"?>
<!-- The seven-state snapfit of thesis Fig. 3.4/3.5 in forcecell's <skill> format, for the
     IRB140: the searches are slower than on YuMi (projects/snapfit-yumi) so that contacts
     build up the same forces on the heavier, stiffer arm (thesis 3.5). f1 is the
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
    <velocity dir="z" value="-4" unit="mm/s" learn="true"/>
    <transition to="x-search"><force dir="z" ge="3" unit="N"/></transition>
  </state>
  <!-- 3: slide in -x until the guide rail, which is flush with the slot's -x wall -->
  <state id="x-search" frame="f1" tool="tip" timeout="4">
    <velocity dir="x" value="-4" unit="mm/s" learn="true"/>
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
  <state id="y-search" frame="f1" tool="tip" timeout="8">
    <velocity dir="y" value="8" unit="mm/s" learn="true"/>
    <force dir="z" value="2" unit="N" impedance="press"/>
    <transition to="rotate"><force dir="y" le="-6" unit="N"/></transition>
  </state>
  <!-- 5: turn around the contact (f2) until the trailing end lands on the lips; the y force
       holds the leading end against the far end, a torque about the contact. (No grasp
       estimate here: the leading end touches only the far end, so the contact is not held
       in z as the filter's model (4.1) needs; projects/grasp-estimation-irb140 does that.)
       A guarded turn: learned like the searches (4x where the lips are not expected). -->
  <state id="rotate" frame="f1" tool="tip" timeout="4">
    <velocity dir="rx" value="10" unit="deg/s" learn="true"/>
    <force dir="x" value="1" unit="N" impedance="side"/>
    <force dir="y" value="-2" unit="N" impedance="side"/>
    <transition to="seat">
      <any>
        <position dir="rx" ge="0.5" unit="deg"/>
        <all><travel dir="rx" ge="12" unit="deg"/><force dir="rx" le="-0.3" unit="Nm"/></all>
      </any>
    </transition>
  </state>
  <!-- 6: level the switch and lower it onto the lips; x free so the lips centre it. As fast
       as on YuMi: the lips' springs take the contact (peak 10-13 N, as at 5 mm/s) -->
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
    <transition to="done"><time ge="0.15" unit="s"/></transition>
  </state>
</skill>
]]></specification>
    <provenance author="forcecell stock library (Stolt 2015, thesis ch. 3-4)" created="2026-12-19T22:00:00Z" runs="0" successes="0" mean_cycle_time_s="0" last_run=""/>
  </skill>
</skill_library>
