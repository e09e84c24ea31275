<?xml version="1.0"?>
<project version="1" name="snapfit-irb140">
  <description>An IRB140 picks the switch from its tray with native moves and snaps it into the
  slot of the bottom box clamped in its fixture, sensing with a wrist F/T sensor, with the snapfit skill of
  thesis 3.2 (Fig. 3.4/3.5). The IRB140 is heavier and stiffer than YuMi: the same skill needs
  slower searches for the same contact forces (thesis 3.5). The box's place varies by +-1.5 mm
  and +-0.3 degree.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="irb140/irb140" target="switch_above" tool="gripper" speed="0.5"/>
    <movel arm="irb140/irb140" target="switch_grasp" tool="gripper" speed="0.1"/>
    <grip arm="irb140/irb140" part="switch"/>
    <movel arm="irb140/irb140" target="switch_above" tool="gripper" speed="0.15"/>
    <movel arm="irb140/irb140" target="switch_approach_above" tool="gripper" speed="0.3"/>
    <movel arm="irb140/irb140" target="switch_approach" tool="gripper" speed="0.1"/>
    <skill arm="irb140/irb140" file="skills/snapfit.xml" sensor="wrist_ft">
      <bind frame="f1" to="slot_f1"/>
      <bind tool="tip" to="switch_tip"/>
    </skill>
    <release arm="irb140/irb140"/>
    <movel arm="irb140/irb140" target="retract" tool="gripper" speed="0.1"/>
  </program>
  <success>
    <pose part_frame="switch_centre" target_frame="slot_seat" tolerance="0.001"/>
  </success>
</project>
