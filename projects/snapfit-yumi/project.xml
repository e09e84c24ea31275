<?xml version="1.0"?>
<project version="1" name="snapfit-yumi">
  <description>YuMi's left arm picks the switch from its tray with native moves and snaps it into
  the slot of the bottom box clamped on the table F/T sensor with the seven-state snapfit skill
  of thesis 3.2 (Fig. 3.4/3.5). The box's place varies by +-1.5 mm and +-0.3 degree.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="yumi/left" target="switch_above" tool="gripper_left" speed="0.5"/>
    <movel arm="yumi/left" target="switch_grasp" tool="gripper_left" speed="0.1"/>
    <grip arm="yumi/left" part="switch"/>
    <movel arm="yumi/left" target="switch_above" tool="gripper_left" speed="0.15"/>
    <movel arm="yumi/left" target="switch_approach_above" tool="gripper_left" speed="0.3"/>
    <movel arm="yumi/left" target="switch_approach" tool="gripper_left" speed="0.1"/>
    <skill arm="yumi/left" file="skills/snapfit.xml" sensor="table_ft">
      <bind frame="f1" to="slot_f1"/>
      <bind tool="tip" to="switch_tip"/>
    </skill>
    <release arm="yumi/left"/>
    <movel arm="yumi/left" target="retract" tool="gripper_left" speed="0.1"/>
  </program>
  <success>
    <pose part_frame="switch_centre" target_frame="slot_seat" tolerance="0.001"/>
  </success>
</project>
