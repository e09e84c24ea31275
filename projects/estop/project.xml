<?xml version="1.0"?>
<project version="1" name="estop">
  <description>The emergency stop button of thesis 3.3 on YuMi, the sequence of Table 3.1 in
  one run: both arms pick at the same time (case, button); the case, which lies in its tray
  either way round, has its orientation checked on a grooved plate and is turned round on the
  way if it lay turned; it goes into its pocket and is aligned into its corner, the right arm inserts the button with the tilted peg-in-hole,
  both arms lift the case on the button and turn it thread up, the left arm picks a nut
  (pushed into place from both sides) and both screw it on with the recovery of Fig. 3.14 and
  the side-force end condition, the right arm turns it back into the intermediate storage;
  the left arm changes its tool (finger extensions from a stand), puts the gray box into its
  pocket, snaps the switch in and puts the two on the table, and the right arm puts the yellow
  case from the storage on top of the gray box while the left one puts its tool back.</description>
  <station file="station.xml"/>
  <program>
    <!-- tasks: the rows of the report's task table, as thesis Table 3.1; reference_s is the
         thesis' time for the row (its put-on and screwing rows together; its 4 s of picking
         the nut include the pushes, here a row of their own while the button goes in) -->
    <parallel>
      <sequence arm="yumi/left">
        <task name="Pick yellow case" reference_s="3">
          <movej arm="yumi/left" target="case_above" tool="gripper_left" speed="0.5"/>
          <movel arm="yumi/left" target="case_grasp" tool="gripper_left" speed="0.1"/>
          <grip arm="yumi/left" part="yellow_case"/>
          <movel arm="yumi/left" target="case_above" tool="gripper_left" speed="0.15"/>
        </task>
        <!-- thesis 3.3, Fig. 3.18: the case looks alike either way round but for a peg under one
             corner, and lies in its tray either way; a guarded slide on the check plate tells
             which (the skill ends in peg-at-max: the right way round, or peg-at-min: turned) -->
        <task name="Check orientation" reference_s="2">
          <movel arm="yumi/left" target="case_over_plate_high" tool="gripper_left" speed="0.3"/>
          <movel arm="yumi/left" target="case_over_plate" tool="gripper_left" speed="0.2"/>
          <skill id="orientation" arm="yumi/left" file="skills/check_orientation.xml" sensor="table_ft">
            <bind frame="f1" to="plate_top"/>
            <bind tool="tcp" to="gripper_left"/>
          </skill>
          <!-- straight up, the peg out of its groove -->
          <movel arm="yumi/left" target="case_over_plate_high" tool="gripper_left" speed="0.3"/>
        </task>
        <task name="Put yellow case in fixture, align" reference_s="2">
          <if skill="orientation" ended_in="peg-at-max">
            <movel arm="yumi/left" target="case_place_above" tool="gripper_left" speed="0.3"/>
            <movel arm="yumi/left" target="case_place" tool="gripper_left" speed="0.05"/>
          </if>
          <!-- turned: the wrist turns it round on the way to the pocket, in two quarter turns -->
          <if skill="orientation" ended_in="peg-at-min">
            <movel arm="yumi/left" target="case_place_half_above" tool="gripper_left" speed="0.3" rot_speed_deg="180"/>
            <movel arm="yumi/left" target="case_place_turned_above" tool="gripper_left" speed="0.3" rot_speed_deg="180"/>
            <movel arm="yumi/left" target="case_place_turned" tool="gripper_left" speed="0.05"/>
          </if>
        </task>
      </sequence>
      <sequence arm="yumi/right">
        <task name="Pick red button" reference_s="3">
          <movej arm="yumi/right" target="button_above" tool="gripper_right" speed="0.5"/>
          <movel arm="yumi/right" target="button_grasp" tool="gripper_right" speed="0.1"/>
          <grip arm="yumi/right" part="red_button"/>
          <movel arm="yumi/right" target="button_above" tool="gripper_right" speed="0.15"/>
        </task>
      </sequence>
    </parallel>
    <task name="Put yellow case in fixture, align">
      <skill arm="yumi/left" file="skills/align.xml" sensor="table_ft">
        <bind frame="wall" to="pocket_wall"/>
        <bind tool="tcp" to="gripper_left"/>
      </skill>
      <release arm="yumi/left"/>
      <!-- straight up from where it let go: over the case's +y half, or (turned) its -y half -->
      <if skill="orientation" ended_in="peg-at-max">
        <movel arm="yumi/left" target="case_regrasp_above" tool="gripper_left" speed="0.1"/>
      </if>
      <!-- and from the turned case's side back round over it, where the pushes start from -->
      <if skill="orientation" ended_in="peg-at-min">
        <movel arm="yumi/left" target="case_place_turned_above" tool="gripper_left" speed="0.1"/>
        <movel arm="yumi/left" target="case_place_half_above" tool="gripper_left" speed="0.3" rot_speed_deg="180"/>
        <movel arm="yumi/left" target="case_regrasp_above" tool="gripper_left" speed="0.3" rot_speed_deg="180"/>
      </if>
    </task>
    <!-- while the right arm inserts the button, the left one pushes the nut into its pick
         place from both sides (thesis Figs. 3.8-3.10); it picks it after the turn -->
    <parallel>
      <sequence arm="yumi/right">
        <task name="Insert red button in yellow case" reference_s="5">
          <movel arm="yumi/right" target="button_approach_above" tool="gripper_right" speed="0.3"/>
          <movel arm="yumi/right" target="button_approach" tool="gripper_right" speed="0.1"/>
          <skill arm="yumi/right" file="skills/peg_in_hole.xml" sensor="table_ft">
            <bind frame="f1" to="hole_f1"/>
            <bind tool="bottom" to="button_bottom_tool"/>
          </skill>
        </task>
      </sequence>
      <sequence arm="yumi/left">
        <task name="Pick nut: push it into place">
          <grip arm="yumi/left"/>
          <movej arm="yumi/left" target="push_plus_start_above" tool="nut_tool" speed="0.5"/>
          <movel arm="yumi/left" target="push_plus_start" tool="nut_tool" speed="0.1"/>
          <movel arm="yumi/left" target="push_plus_end" tool="nut_tool" speed="0.02"/>
          <movel arm="yumi/left" target="push_plus_start" tool="nut_tool" speed="0.05"/>
          <movel arm="yumi/left" target="push_plus_start_above" tool="nut_tool" speed="0.1"/>
          <movel arm="yumi/left" target="push_minus_start_above" tool="nut_tool" speed="0.2"/>
          <movel arm="yumi/left" target="push_minus_start" tool="nut_tool" speed="0.1"/>
          <movel arm="yumi/left" target="push_minus_end" tool="nut_tool" speed="0.02"/>
          <movel arm="yumi/left" target="push_minus_start" tool="nut_tool" speed="0.05"/>
          <movel arm="yumi/left" target="push_minus_start_above" tool="nut_tool" speed="0.1"/>
          <release arm="yumi/left"/>
          <!-- back to the joints it had at retract_left (its elbow as before the pushes), from
               where the lift and turn's approach is taught -->
          <movej arm="yumi/left" q_deg="-36.7 -50.2 78.1 54.8 131.6 44.6 -76.2" speed="0.5"/>
        </task>
      </sequence>
    </parallel>
    <!-- the right gripper takes the button by its head from the side, the left one the case
         by its far end; both lift and turn it thread up, the case lying on the flange -->
    <task name="Lift and turn yellow case and red button" reference_s="4">
      <parallel>
        <sequence arm="yumi/right">
          <release arm="yumi/right"/>
          <movel arm="yumi/right" target="button_released" tool="gripper_right" speed="0.1"/>
          <movej arm="yumi/right" target="head_side_back_high" tool="gripper_right" speed="0.4"/>
          <movel arm="yumi/right" target="head_side_back" tool="gripper_right" speed="0.1"/>
          <movel arm="yumi/right" target="head_side" tool="gripper_right" speed="0.1"/>
          <grip arm="yumi/right" part="red_button"/>
        </sequence>
        <sequence arm="yumi/left">
          <movej arm="yumi/left" target="case_side_back_high" tool="gripper_left" speed="0.4"/>
          <movel arm="yumi/left" target="case_side_back" tool="gripper_left" speed="0.1"/>
          <movel arm="yumi/left" target="case_side" tool="gripper_left" speed="0.1"/>
          <grip arm="yumi/left" part="yellow_case"/>
        </sequence>
      </parallel>
      <skill arm="yumi/right" arm2="yumi/left" file="skills/lift_turn.xml" sensor="table_ft">
        <bind frame="w" to="head_side"/>
        <bind tool="right" to="gripper_right"/>
        <bind tool="left" to="gripper_left"/>
      </skill>
      <release arm="yumi/left"/>
      <movel arm="yumi/left" target="left_turned_back" tool="gripper_left" speed="0.1"/>
    </task>
    <!-- the right arm holds it thread up; the left one picks the nut it pushed into place -->
    <task name="Pick nut" reference_s="4">
      <!-- the wrist turned half a revolution with the case: back to the joints it had at
           retract_left before the next Cartesian moves -->
      <movej arm="yumi/left" q_deg="-36.7 -50.2 78.1 54.8 131.6 44.6 -76.2" speed="0.5"/>
      <movej arm="yumi/left" target="nut_pick_above" tool="nut_tool" speed="0.5"/>
      <movel arm="yumi/left" target="nut_pick" tool="nut_tool" speed="0.05"/>
      <grip arm="yumi/left" part="nut"/>
      <movel arm="yumi/left" target="nut_pick_above" tool="nut_tool" speed="0.1"/>
    </task>
    <!-- one skill puts the nut on the thread and screws it (thesis Table 3.1's two rows) -->
    <task name="Put nut on thread, screw nut" reference_s="12">
      <!-- over the stem where the right arm holds it now (its joints say where: the arm
           springs back by up to a millimetre when the left one lets go of the case), not
           where it was taught: the nut meets the thread within its capture radius -->
      <movel arm="yumi/left" target="nut_over_stem_high" tool="nut_tool" speed="0.3"
             wobj_arm="yumi/right" wobj_tool="gripper_right" wobj_frame="head_turned"/>
      <movel arm="yumi/left" target="nut_over_stem" tool="nut_tool" speed="0.1"
             wobj_arm="yumi/right" wobj_tool="gripper_right" wobj_frame="head_turned"/>
      <skill arm="yumi/left" arm2="yumi/right" file="skills/screw_nut.xml" sensor="left_est right_est">
        <bind frame="w" to="w"/>
        <bind tool="nut" to="nut_tool"/>
        <bind tool="right" to="gripper_right"/>
      </skill>
    </task>
    <!-- the arms part: the right one puts the red-button subassembly into the storage and
         later takes it out again, while the left one builds the bottom box with the switch in
         the fixture (thesis 3.3: the storage step and the gray box's steps overlap) -->
    <parallel>
      <sequence arm="yumi/left">
        <movel arm="yumi/left" target="retract_left_high" tool="nut_tool" speed="0.4" rot_speed_deg="180"/>
        <!-- thesis 3.3: the left arm changes to the snapfit's tool at the fixed stand -->
        <task name="Change tool" reference_s="6">
          <release arm="yumi/left"/>
          <movej arm="yumi/left" target="tool_stand_above" tool="gripper_left_long" speed="0.5"/>
          <movel arm="yumi/left" target="tool_stand_seat" tool="gripper_left_long" speed="0.05"/>
          <couple arm="yumi/left" coupler="lock_a lock_b"/>
          <movel arm="yumi/left" target="tool_stand_above" tool="gripper_left_long" speed="0.1"/>
        </task>
        <!-- the bottom box with the switch (thesis 3.3's snapfit subassembly) on the same sensor -->
        <task name="Pick gray box" reference_s="2">
          <movej arm="yumi/left" target="box_above" tool="gripper_left_long" speed="0.5"/>
          <movel arm="yumi/left" target="box_grasp" tool="gripper_left_long" speed="0.1"/>
          <grip arm="yumi/left" part="gray_box"/>
          <movel arm="yumi/left" target="box_above" tool="gripper_left_long" speed="0.15"/>
        </task>
        <task name="Put gray box in fixture" reference_s="2">
          <movel arm="yumi/left" target="box_start_above" tool="gripper_left_long" speed="0.3"/>
          <movel arm="yumi/left" target="box_start" tool="gripper_left_long" speed="0.1"/>
          <skill arm="yumi/left" file="skills/box_in_fixture.xml" sensor="table_ft">
            <bind frame="f1" to="pocket_corner"/>
            <bind tool="tool1" to="gripper_left_long"/>
          </skill>
          <release arm="yumi/left"/>
          <movel arm="yumi/left" target="box_retract" tool="gripper_left_long" speed="0.1"/>
        </task>
        <task name="Pick switch" reference_s="2">
          <movej arm="yumi/left" target="switch_above" tool="gripper_left_long" speed="0.5"/>
          <movel arm="yumi/left" target="switch_grasp" tool="gripper_left_long" speed="0.1"/>
          <grip arm="yumi/left" part="switch"/>
          <movel arm="yumi/left" target="switch_above" tool="gripper_left_long" speed="0.15"/>
        </task>
        <task name="Do snapfit" reference_s="4">
          <movel arm="yumi/left" target="switch_approach_above" tool="gripper_left_long" speed="0.3"/>
          <movel arm="yumi/left" target="switch_approach" tool="gripper_left_long" speed="0.1"/>
          <skill arm="yumi/left" file="skills/snapfit.xml" sensor="table_ft">
            <bind frame="f1" to="slot_f1"/>
            <bind tool="tip" to="switch_tip_long"/>
          </skill>
          <release arm="yumi/left"/>
        </task>
        <!-- from 25 mm over the switch (the snapfit's leave) straight on to over the box -->
        <task name="Put gray box and switch on table" reference_s="1">
          <movel arm="yumi/left" target="box_pocket_above" tool="gripper_left_long" speed="0.3"/>
          <movel arm="yumi/left" target="box_pocket_grasp" tool="gripper_left_long" speed="0.2"/>
          <grip arm="yumi/left" part="gray_box"/>
          <movel arm="yumi/left" target="box_pocket_above" tool="gripper_left_long" speed="0.3"/>
          <movel arm="yumi/left" target="box_table_above" tool="gripper_left_long" speed="0.4"/>
          <movel arm="yumi/left" target="box_table_place" tool="gripper_left_long" speed="0.2"/>
          <release arm="yumi/left"/>
          <movel arm="yumi/left" target="box_table_above" tool="gripper_left_long" speed="0.3"/>
          <movel arm="yumi/left" target="left_clear" tool="gripper_left_long" speed="0.4"/>
        </task>
      </sequence>
      <sequence arm="yumi/right">
        <task name="Put in intermediate storage" reference_s="4">
          <wait duration="0.3"/>
          <movel arm="yumi/right" target="head_turn_half" tool="gripper_right" speed="0.1" rot_speed_deg="90"/>
          <movel arm="yumi/right" target="head_lifted" tool="gripper_right" speed="0.1" rot_speed_deg="90"/>
          <movel arm="yumi/right" target="storage_above" tool="gripper_right" speed="0.3"/>
          <movel arm="yumi/right" target="storage_place" tool="gripper_right" speed="0.05"/>
          <release arm="yumi/right"/>
          <movel arm="yumi/right" target="storage_back" tool="gripper_right" speed="0.1"/>
          <movel arm="yumi/right" target="retract_right" tool="gripper_right" speed="0.3"/>
        </task>
        <task name="Pick from intermediate storage" reference_s="2">
          <movel arm="yumi/right" target="storage_back" tool="gripper_right" speed="0.2"/>
          <movel arm="yumi/right" target="storage_place" tool="gripper_right" speed="0.05"/>
          <grip arm="yumi/right" part="red_button"/>
          <movel arm="yumi/right" target="storage_above" tool="gripper_right" speed="0.1"/>
        </task>
      </sequence>
    </parallel>
    <!-- the right arm puts the case on top while the left one changes back to the bare
         fingers for the next cycle's red button -->
    <parallel>
      <sequence arm="yumi/left">
        <task name="Change tool (back)" reference_s="5">
          <movej arm="yumi/left" target="tool_stand_above" tool="gripper_left_long" speed="0.5"/>
          <movel arm="yumi/left" target="tool_stand_seat" tool="gripper_left_long" speed="0.05"/>
          <uncouple arm="yumi/left" coupler="lock_a lock_b"/>
          <movel arm="yumi/left" target="tool_stand_above" tool="gripper_left_long" speed="0.1"/>
        </task>
      </sequence>
      <sequence arm="yumi/right">
        <task name="Put yellow case on top of gray box" reference_s="3">
          <movel arm="yumi/right" target="final_above" tool="gripper_right" speed="0.3"/>
          <movel arm="yumi/right" target="final_place" tool="gripper_right" speed="0.1"/>
          <release arm="yumi/right"/>
          <wait duration="0.2"/>
          <movel arm="yumi/right" target="final_back" tool="gripper_right" speed="0.1"/>
          <movel arm="yumi/right" target="final_back_high" tool="gripper_right" speed="0.2"/>
        </task>
      </sequence>
    </parallel>
  </program>
  <success>
    <pose part_frame="button_bottom" target_frame="case_hole_bottom" tolerance="0.0007"/>
    <pose part_frame="nut_bottom" target_frame="nut_seat" tolerance="0.0005"/>
    <pose part_frame="switch_centre" target_frame="slot_centre" tolerance="0.0008"/>
    <!-- the case where it stands on all four of the box's pads: put down by position on a box
         that had 3 mm of play in its pocket when the left arm took it out, and turned by up
         to 1.7 degrees on the button's square peg (0.3 mm of play) by the screwing -->
    <pose part_frame="case_centre" target_frame="case_on_box" tolerance="0.006"/>
    <!-- the finger extensions back upright in their stand's pockets (2 mm of play: where in
         them depends on the open fingers, which stop up to 1.7 mm short of fully open, the
         finger drives' Coulomb band against their position loop) -->
    <pose part_frame="ext_a_frame" target_frame="ext_a_in_stand" tolerance="0.0025"/>
    <pose part_frame="ext_b_frame" target_frame="ext_b_in_stand" tolerance="0.0025"/>
  </success>
</project>
