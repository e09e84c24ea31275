<?xml version="1.0"?>
<project version="1" name="conveyor-press-yumi">
  <description>Known coordinates chi_k (thesis 3.2): YuMi's left arm presses with 5 N on a box
  that a conveyor carries along -y at 10 mm/s, for 1.5 s, holding its place on the box because
  the motion frame rides on the belt and its known velocity is fed forward.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="yumi/left" target="press_above" tool="finger_tips" speed="0.5"/>
    <skill arm="yumi/left" file="skills/press.xml" sensor="wrist_ft">
      <bind frame="f1" to="box_top_on_belt"/>
      <bind tool="tips" to="finger_tips"/>
    </skill>
    <movel arm="yumi/left" target="away" tool="gripper_left" speed="0.2"/>
  </program>
</project>
