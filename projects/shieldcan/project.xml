<?xml version="1.0"?>
<project version="1" name="shieldcan">
  <description>Thesis 3.4: YuMi's left arm picks a shield can (a metal lid) from its tray and
  presses it onto the socket of a PCB whose place is known only to a few millimetres and
  degrees, with the nine-step strategy of the thesis: pick, go to the start, guarded searches
  in -z, +y, -x, the corner in +y with force control in x, a rotation about f2's x and y axes,
  press, release and move away.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="yumi/left" target="can_above" tool="gripper_left" speed="0.5"/>
    <movel arm="yumi/left" target="can_grasp" tool="gripper_left" speed="0.1"/>
    <grip arm="yumi/left" part="can"/>
    <movel arm="yumi/left" target="can_above" tool="gripper_left" speed="0.15"/>
    <movel arm="yumi/left" target="can_approach_above" tool="gripper_left" speed="0.3"/>
    <movel arm="yumi/left" target="can_approach" tool="gripper_left" speed="0.05"/>
    <skill arm="yumi/left" file="skills/shieldcan.xml" sensor="table_ft">
      <bind frame="f1" to="socket_f1"/>
      <bind tool="corner" to="can_corner_tool"/>
    </skill>
    <release arm="yumi/left"/>
    <movel arm="yumi/left" target="retract" tool="gripper_left" speed="0.1"/>
  </program>
  <success>
    <pose part_frame="can_centre" target_frame="socket_seat" tolerance="0.0003"/>
  </success>
</project>
