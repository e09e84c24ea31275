<?xml version="1.0"?>
<project version="1" name="check-orientation-yumi">
  <description>Check whether the yellow case must be turned 180 degrees (thesis 3.3, Fig.
  3.18): the left arm takes the case from its tray (it lies there either way round), sets it on
  a grooved plate on the table F/T sensor and slides it in +y. A force means the peg is at the
  corner with the largest x and y (the skill ends in state peg-at-max); none within 8 mm means
  the smallest (peg-at-min): the case is turned 180 degrees, and the program's branch on that
  state turns it round before setting it down. Either way it ends the right way round.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="yumi/left" target="case_above" tool="gripper_left" speed="0.5"/>
    <movel arm="yumi/left" target="case_grasp" tool="gripper_left" speed="0.1"/>
    <grip arm="yumi/left" part="yellow_case"/>
    <movel arm="yumi/left" target="case_above" tool="gripper_left" speed="0.15"/>
    <movel arm="yumi/left" target="case_over_plate_high" tool="gripper_left" speed="0.3"/>
    <movel arm="yumi/left" target="case_over_plate" tool="gripper_left" speed="0.05"/>
    <skill id="orientation" arm="yumi/left" file="skills/check_orientation.xml" sensor="table_ft">
      <bind frame="f1" to="plate_top"/>
      <bind tool="tcp" to="gripper_left"/>
    </skill>
    <!-- the right way round: back to where it was set down -->
    <if skill="orientation" ended_in="peg-at-max">
      <movel arm="yumi/left" target="case_over_plate_high" tool="gripper_left" speed="0.1"/>
      <movel arm="yumi/left" target="case_back_on_plate" tool="gripper_left" speed="0.05"/>
    </if>
    <!-- turned: lift it, turn it 180 degrees about its middle and set it down -->
    <if skill="orientation" ended_in="peg-at-min">
      <movel arm="yumi/left" target="case_over_plate_high" tool="gripper_left" speed="0.1"/>
      <movel arm="yumi/left" target="case_turned_over_plate_high" tool="gripper_left" speed="0.2" rot_speed_deg="180"/>
      <movel arm="yumi/left" target="case_turned_on_plate" tool="gripper_left" speed="0.05"/>
    </if>
    <release arm="yumi/left"/>
    <movel arm="yumi/left" target="retract_left" tool="gripper_left" speed="0.2"/>
  </program>
  <success>
    <!-- the case the right way round on the plate, whichever way it lay in its tray -->
    <pose part_frame="case_peg" target_frame="peg_on_plate" tolerance="0.003"/>
  </success>
</project>
