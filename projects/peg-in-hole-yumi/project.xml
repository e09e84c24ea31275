<?xml version="1.0"?>
<project version="1" name="peg-in-hole-yumi">
  <description>Thesis 3.3, "Insert red button into yellow case": YuMi's left arm picks the red
  button (a square peg) from its tray and inserts it into the yellow case's hole, 0.3 mm of
  play a side, by a tilted approach: contact, a slide into the hole, then turning back to
  upright toward a target orientation while force control keeps the contacts.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="yumi/left" target="button_above" tool="gripper_left" speed="0.5"/>
    <movel arm="yumi/left" target="button_grasp" tool="gripper_left" speed="0.1"/>
    <grip arm="yumi/left" part="red_button"/>
    <movel arm="yumi/left" target="button_above" tool="gripper_left" speed="0.15"/>
    <movel arm="yumi/left" target="button_approach_above" tool="gripper_left" speed="0.3"/>
    <movel arm="yumi/left" target="button_approach" tool="gripper_left" speed="0.1"/>
    <skill arm="yumi/left" file="skills/peg_in_hole.xml" sensor="table_ft">
      <bind frame="f1" to="hole_f1"/>
      <bind tool="bottom" to="button_bottom_tool"/>
    </skill>
    <release arm="yumi/left"/>
    <movel arm="yumi/left" target="retract" tool="gripper_left" speed="0.1"/>
  </program>
  <success>
    <pose part_frame="button_bottom" target_frame="hole_seat" tolerance="0.0005"/>
  </success>
</project>
