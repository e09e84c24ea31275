<?xml version="1.0"?>
<project version="1" name="estop-red-button">
  <description>The red-button part of the emergency stop assembly (thesis 3.3, Table 3.1): the
  arms pick the yellow case and the red button at the same time, the left arm puts the case in
  its pocket, the right arm inserts the button with the tilted peg-in-hole, then both arms lift
  the case with the button, turn it and put it in the intermediate storage.</description>
  <station file="station.xml"/>
  <program>
    <parallel>
      <sequence arm="yumi/left">
        <movej arm="yumi/left" target="case_above" tool="gripper_left" speed="0.5"/>
        <movel arm="yumi/left" target="case_grasp" tool="gripper_left" speed="0.1"/>
        <grip arm="yumi/left" part="yellow_case"/>
        <movel arm="yumi/left" target="case_above" tool="gripper_left" speed="0.15"/>
        <movel arm="yumi/left" target="case_place_above" tool="gripper_left" speed="0.3"/>
        <movel arm="yumi/left" target="case_place" tool="gripper_left" speed="0.05"/>
      </sequence>
      <sequence arm="yumi/right">
        <movej arm="yumi/right" target="button_above" tool="gripper_right" speed="0.5"/>
        <movel arm="yumi/right" target="button_grasp" tool="gripper_right" speed="0.1"/>
        <grip arm="yumi/right" part="red_button"/>
        <movel arm="yumi/right" target="button_above" tool="gripper_right" speed="0.15"/>
      </sequence>
    </parallel>
    <!-- align the case against the pocket's -x wall (thesis 3.3, "Align yellow case against
         fixture"), let go, then the right arm comes over it -->
    <skill arm="yumi/left" file="skills/align.xml" sensor="table_ft">
      <bind frame="wall" to="pocket_wall"/>
      <bind tool="tcp" to="gripper_left"/>
    </skill>
    <release arm="yumi/left"/>
    <movel arm="yumi/left" target="case_regrasp_above" tool="gripper_left" speed="0.1"/>
    <movel arm="yumi/left" target="retract_left" tool="gripper_left" speed="0.3"/>
    <movel arm="yumi/right" target="button_approach_above" tool="gripper_right" speed="0.3"/>
    <movel arm="yumi/right" target="button_approach" tool="gripper_right" speed="0.1"/>
    <skill arm="yumi/right" file="skills/peg_in_hole.xml" sensor="table_ft">
      <bind frame="f1" to="hole_f1"/>
      <bind tool="bottom" to="button_bottom_tool"/>
    </skill>
    <!-- the left arm takes the case again; the right one still holds the button in it -->
    <movel arm="yumi/left" target="case_regrasp_above" tool="gripper_left" speed="0.3"/>
    <movel arm="yumi/left" target="case_regrasp" tool="gripper_left" speed="0.1"/>
    <grip arm="yumi/left" part="yellow_case"/>
    <skill arm="yumi/left" arm2="yumi/right" file="skills/lift_turn_store.xml" sensor="table_ft">
      <bind frame="w" to="lift_f1"/>
      <bind tool="left" to="gripper_left"/>
      <bind tool="right" to="gripper_right"/>
    </skill>
    <parallel>
      <sequence arm="yumi/left">
        <release arm="yumi/left"/>
        <movel arm="yumi/left" target="retract_left" tool="gripper_left" speed="0.2"/>
      </sequence>
      <sequence arm="yumi/right">
        <release arm="yumi/right"/>
        <movel arm="yumi/right" target="retract_right" tool="gripper_right" speed="0.2"/>
      </sequence>
    </parallel>
  </program>
  <success>
    <pose part_frame="button_bottom" target_frame="case_hole_bottom" tolerance="0.0005"/>
    <pose part_frame="case_centre" target_frame="storage_spot" tolerance="0.01"/>
  </success>
</project>
