<?xml version="1.0"?>
<project version="1" name="dual-arm-lift-yumi">
  <description>YuMi grips a long box with both arms (native moves, both arms at once),
  then one two-arm skill lifts it 40 mm, turns it 20 degrees about the vertical through the
  left grasp and sets it down on the plate of a table F/T sensor, the right arm held relative
  to the left by a second kinematic chain (thesis 3.3, the dual-arm lift and turn).</description>
  <station file="station.xml"/>
  <program>
    <!-- both arms go for the box at the same time -->
    <parallel>
      <sequence arm="yumi/left">
        <movej arm="yumi/left" target="above_left" tool="gripper_left" speed="0.5"/>
        <movel arm="yumi/left" target="grasp_left" tool="gripper_left" speed="0.1"/>
        <grip arm="yumi/left" part="long_box"/>
      </sequence>
      <sequence arm="yumi/right">
        <movej arm="yumi/right" target="above_right" tool="gripper_right" speed="0.5"/>
        <movel arm="yumi/right" target="grasp_right" tool="gripper_right" speed="0.1"/>
        <grip arm="yumi/right" part="long_box"/>
      </sequence>
    </parallel>
    <skill arm="yumi/left" arm2="yumi/right" file="skills/lift_and_turn.xml" sensor="table_ft">
      <bind frame="w" to="lift_f1"/>
      <bind tool="left" to="gripper_left"/>
      <bind tool="right" to="gripper_right"/>
    </skill>
    <parallel>
      <sequence arm="yumi/left">
        <release arm="yumi/left"/>
        <movel arm="yumi/left" target="above_left" tool="gripper_left" speed="0.1"/>
      </sequence>
      <sequence arm="yumi/right">
        <release arm="yumi/right"/>
        <wait duration="0.2"/>
      </sequence>
    </parallel>
  </program>
  <success>
    <pose part_frame="box_centre" target_frame="box_goal" tolerance="0.005"/>
  </success>
</project>
