<?xml version="1.0"?>
<!-- The emergency stop button of thesis 3.3 on YuMi, the whole sequence in one cell. The
     yellow case lies in its tray either way round; the left arm checks which on a grooved
     plate on the table F/T sensor (thesis Fig. 3.18), turns it round if need be, puts it in
     its pocket on the same sensor and aligns it into the pocket's corner; the right arm inserts the red button (tilted peg-in-hole); both arms lift
     the case with the button and turn it thread up; the left arm picks a nut from its slider
     (pushed into place from both sides) and the two arms screw it on (forces estimated from
     the motor torques, thesis 8.3); the right arm turns it back and puts it into the
     intermediate storage. Then the left arm puts the gray bottom box into its pocket on the
     same sensor, snaps the switch into it and puts the two on the table, and the right arm
     puts the yellow case from the storage on top of the gray box there. The left arm changes
     its tool twice, as in the thesis: before the gray box it takes finger extensions from
     its stand, after the snapfit it puts them back. World = YuMi's base frame, table top z = 0.
     Units: metres, kilograms, degrees. -->
<station version="1">
  <material name="table" stiffness="0" damping="0" friction="0.5"/>
  <material name="abs" stiffness="0" damping="0" friction="0.3"/>
  <material name="steel" stiffness="0" damping="0" friction="0.2"/>
  <material name="fixture_mount" stiffness="1e4" damping="200" friction="0.3"/>

  <robot name="yumi" urdf="resource:robots/yumi/yumi.urdf" xyz="0 0 0" rpy_deg="0 0 0"/>

  <sensor name="table_ft" type="ft" mount="world" xyz="0.4 0 0" rpy_deg="0 0 0"
          force_noise="0.03" torque_noise="0.0008" height="0.03"/>
  <!-- no F/T sensor on the arms: for the screwing each arm's wrench is estimated from its
       motor torques, at its gripper's TCP (the nut's centre for the left one) -->
  <sensor name="left_est" type="estimated" mount="yumi/left" xyz="0 0 0.1347" rpy_deg="0 0 0"/>
  <sensor name="right_est" type="estimated" mount="yumi/right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>

  <!-- on the sensor: the case's pocket, 43 x 114 mm inside (1.5 / 2 mm of play: the fingers do
       not centre the case, so it is aligned into the -x/+y corner before the button goes in:
       its centre then at (-1.5, +2) mm); its floor has a 12 mm hole where the button's stem
       comes through the case, and a recess at x +10..+21.5, y +44..+57 mm for the case's peg
       (it goes in the right way round only) -->
  <fixture name="case_fixture" mount="table_ft" material="fixture_mount" xyz="0 0 0" rpy_deg="0 0 0">
    <box size="0.06 0.028 0.005" xyz="0 -0.051 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.06 0.069 0.005" xyz="0 0.0095 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.04 0.021 0.005" xyz="-0.01 0.0545 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.0085 0.021 0.005" xyz="0.02575 0.0545 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.0225 0.012 0.005" xyz="-0.01875 -0.031 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.0255 0.012 0.005" xyz="0.01725 -0.031 0.0025" rgba="0.6 0.62 0.66 1"/>
    <box size="0.005 0.124 0.008" xyz="-0.024 0 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.005 0.124 0.008" xyz="0.024 0 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.043 0.005 0.008" xyz="0 -0.0595 0.009" rgba="0.5 0.52 0.56 1"/>
    <box size="0.043 0.005 0.008" xyz="0 0.0595 0.009" rgba="0.5 0.52 0.56 1"/>
  </fixture>

  <!-- on the same sensor, on a bracket 75 mm to +x of the pocket (clear of the grippers that
       reach the case in the pocket from -y and +y): the plate of the orientation check
       (thesis 3.3, Fig. 3.18; as in check-orientation-yumi), 60 x 130 mm, top 10 mm above its
       frame; grooves 8 mm wide and 4 mm deep at x = +-15 mm under the case's peg's two possible
       places; the +x one is closed from y = +57 mm, 5 mm beyond the peg of a case set down the
       right way round -->
  <fixture name="check_plate" mount="table_ft" material="fixture_mount" xyz="0.075 0 0" rpy_deg="0 0 0">
    <box size="0.06 0.13 0.006" xyz="0 0 0.003" rgba="0.6 0.62 0.66 1"/>
    <box size="0.011 0.13 0.004" xyz="-0.0245 0 0.008" rgba="0.5 0.52 0.56 1"/>
    <box size="0.022 0.13 0.004" xyz="0 0 0.008" rgba="0.5 0.52 0.56 1"/>
    <box size="0.011 0.13 0.004" xyz="0.0245 0 0.008" rgba="0.5 0.52 0.56 1"/>
    <box size="0.008 0.008 0.004" xyz="0.015 0.061 0.008" rgba="0.35 0.37 0.42 1"/>
  </fixture>

  <!-- on the same sensor, 90 mm nearer the robot: the gray box's pocket (as in
       snapfit-graph-yumi, 2 mm narrower for a 2 mm narrower box): floor 6 mm, walls 8 mm above
       it, inside 45 x 73 mm -->
  <fixture name="box_pocket" mount="table_ft" material="fixture_mount" xyz="-0.09 0 0" rpy_deg="0 0 0">
    <box size="0.071 0.097 0.006" xyz="0 0 0.003" rgba="0.7 0.72 0.75 1"/>
    <box size="0.008 0.097 0.008" xyz="0.0265 0 0.01" rgba="0.55 0.58 0.62 1"/>
    <box size="0.008 0.097 0.008" xyz="-0.0265 0 0.01" rgba="0.55 0.58 0.62 1"/>
    <box size="0.045 0.008 0.008" xyz="0 0.0405 0.01" rgba="0.55 0.58 0.62 1"/>
    <box size="0.045 0.008 0.008" xyz="0 -0.0405 0.01" rgba="0.55 0.58 0.62 1"/>
  </fixture>
  <!-- trays: the gray box's (50 x 74 mm inside) and the switch's -->
  <fixture name="box_tray" mount="world" material="abs" xyz="0.45 0.25 0" rpy_deg="0 0 0">
    <box size="0.06 0.005 0.006" xyz="0 0.0395 0.003" rgba="0.2 0.35 0.6 1"/>
    <box size="0.06 0.005 0.006" xyz="0 -0.0395 0.003" rgba="0.2 0.35 0.6 1"/>
    <box size="0.005 0.074 0.006" xyz="0.0275 0 0.003" rgba="0.2 0.35 0.6 1"/>
    <box size="0.005 0.074 0.006" xyz="-0.0275 0 0.003" rgba="0.2 0.35 0.6 1"/>
  </fixture>
  <fixture name="switch_tray" mount="world" material="abs" xyz="0.45 0.14 0" rpy_deg="0 0 0">
    <box size="0.034 0.006 0.01" xyz="0 0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.034 0.006 0.01" xyz="0 -0.02 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
    <box size="0.006 0.046 0.01" xyz="-0.01 0 0.005" rgba="0.2 0.35 0.6 1"/>
  </fixture>
  <!-- the case's tray: two rails under its middle, clear of its peg either way round, and
       its ends held -->
  <fixture name="case_tray" mount="world" material="abs" xyz="0.34 0.25 0" rpy_deg="0 0 0">
    <box size="0.004 0.1 0.004" xyz="0.005 0 0.002" rgba="0.2 0.35 0.6 1"/>
    <box size="0.004 0.1 0.004" xyz="-0.005 0 0.002" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.004 0.008" xyz="0 0.058 0.004" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.004 0.008" xyz="0 -0.058 0.004" rgba="0.2 0.35 0.6 1"/>
  </fixture>
  <!-- the button stands on a 15 mm block, its stem in the block's hole; walls hold its peg -->
  <fixture name="button_tray" mount="world" material="abs" xyz="0.34 -0.25 0" rpy_deg="0 0 0">
    <box size="0.036 0.013 0.015" xyz="0 0.0115 0.0075" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.013 0.015" xyz="0 -0.0115 0.0075" rgba="0.2 0.35 0.6 1"/>
    <box size="0.013 0.01 0.015" xyz="0.0115 0 0.0075" rgba="0.2 0.35 0.6 1"/>
    <box size="0.013 0.01 0.015" xyz="-0.0115 0 0.0075" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.006 0.008" xyz="0 0.015 0.019" rgba="0.2 0.35 0.6 1"/>
    <box size="0.036 0.006 0.008" xyz="0 -0.015 0.019" rgba="0.2 0.35 0.6 1"/>
  </fixture>
  <!-- the nut slider (thesis Fig. 3.8): a 12.6 mm channel along x; the nuts slide down it and
       stop anywhere within 3 mm of the pick position (Figs. 3.9, 3.10) -->
  <fixture name="nut_slider" mount="world" material="abs" xyz="0.27 0.12 0" rpy_deg="0 0 0">
    <box size="0.09 0.03 0.005" xyz="0 0 0.0025" rgba="0.3 0.45 0.7 1"/>
    <box size="0.09 0.004 0.002" xyz="0 0.0083 0.006" rgba="0.25 0.38 0.6 1"/>
    <box size="0.09 0.004 0.002" xyz="0 -0.0083 0.006" rgba="0.25 0.38 0.6 1"/>
  </fixture>
  <!-- the intermediate storage: a 12 mm plate the case stands on, with a 16 mm slot open to
       -y for the nut under it; its +x part ends at y = +40 mm, short of the case's peg -->
  <fixture name="storage" mount="world" material="abs" xyz="0.3 -0.17 0" rpy_deg="0 0 0">
    <box size="0.022 0.13 0.012" xyz="-0.019 0 0.006" rgba="0.55 0.7 0.55 1"/>
    <box size="0.022 0.105 0.012" xyz="0.019 -0.0125 0.006" rgba="0.55 0.7 0.55 1"/>
    <box size="0.016 0.086 0.012" xyz="0 0.022 0.006" rgba="0.55 0.7 0.55 1"/>
  </fixture>

  <!-- the left arm's tool stand (thesis 3.3: the tool change "performed with a fixed tool
       stand"): the snapfit's finger extensions stand in two pockets on a 10 mm base, 2 mm
       of play round each (the arm puts them back within about a millimetre; the pockets have
       no lead-in chamfers), 50 mm apart as the open fingers are -->
  <fixture name="tool_stand" mount="world" material="abs" xyz="0.4 0.35 0" rpy_deg="0 0 0">
    <box size="0.094 0.044 0.01" xyz="0 0 0.005" rgba="0.35 0.37 0.4 1"/>
    <box size="0.004 0.034 0.006" xyz="0.021 0 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.004 0.034 0.006" xyz="0.037 0 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.02 0.004 0.006" xyz="0.029 0.015 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.02 0.004 0.006" xyz="0.029 -0.015 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.004 0.034 0.006" xyz="-0.021 0 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.004 0.034 0.006" xyz="-0.037 0 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.02 0.004 0.006" xyz="-0.029 0.015 0.013" rgba="0.45 0.47 0.5 1"/>
    <box size="0.02 0.004 0.006" xyz="-0.029 -0.015 0.013" rgba="0.45 0.47 0.5 1"/>
  </fixture>

  <!-- the yellow case, 40 x 110 x 20 mm, open shell, frame at its centre; a 20.2 mm square
       hole, 15 mm deep, 33 mm to -y of the centre, with a 10 mm opening in its floor for the
       button's stem; a peg, 4 x 4 x 3 mm, under the corner at (+15, +50) mm (thesis Fig.
       3.18). It lies in its tray either way round (flip="z": turned 180 degrees with
       probability 1/2, drawn after the other parts' poses), on the tray's rails. -->
  <part name="yellow_case" mass="0.1" material="abs" xyz="0.34 0.25 0.014" rpy_deg="0 0 0">
    <box size="0.04 0.017 0.005" xyz="0 -0.0465 -0.0075" rgba="0.95 0.8 0.1 1"/>
    <box size="0.04 0.083 0.005" xyz="0 0.0135 -0.0075" rgba="0.95 0.8 0.1 1"/>
    <box size="0.015 0.01 0.005" xyz="-0.0125 -0.033 -0.0075" rgba="0.95 0.8 0.1 1"/>
    <box size="0.015 0.01 0.005" xyz="0.0125 -0.033 -0.0075" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0099 0.11 0.015" xyz="-0.01505 0 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0099 0.11 0.015" xyz="0.01505 0 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0202 0.0119 0.015" xyz="0 -0.04905 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.0202 0.0779 0.015" xyz="0 0.01605 0.0025" rgba="0.95 0.8 0.1 1"/>
    <box size="0.004 0.004 0.003" xyz="0.015 0.05 -0.0115" rgba="0.9 0.55 0.05 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1" flip="z"/>
  </part>
  <!-- the red button, frame at the underside of its flange: a 19.6 mm square peg 14.5 mm long
       (0.3 mm of play in the hole; with the flange on the case it stops 0.5 mm above the
       hole's floor), a 24 mm flange 3 mm thick, a 26 mm head above it, and a threaded stem
       (r 4 mm) reaching 6.8 mm out of the case's floor: a 2 mm pilot and 4.8 mm of M8-like
       thread, 1.5 mm pitch, 3.2 turns to the seat (thesis: 2.5 to 3.5). The tray holds it to
       0.2 mm across the fingers' closing direction (x). -->
  <part name="red_button" mass="0.02" material="abs" xyz="0.34 -0.25 0.0296" rpy_deg="0 0 0">
    <box size="0.0196 0.0196 0.0145" xyz="0 0 -0.00725" rgba="0.85 0.1 0.1 1"/>
    <box size="0.024 0.024 0.003" xyz="0 0 0.0015" rgba="0.75 0.08 0.08 1"/>
    <box size="0.0196 0.0196 0.026" xyz="0 0 0.016" rgba="0.85 0.1 0.1 1"/>
    <cylinder radius="0.004" length="0.0123" xyz="0 0 -0.02065" rgba="0.7 0.7 0.72 1" collide="false"/>
    <uncertainty xyz="0.0002 0.001 0" rpy_deg="0 0 1"/>
  </part>
  <!-- the gray bottom box (snapfit-graph-yumi's, 42 mm wide: the fingers open to 50 mm and
       must reach round it in its pocket), frame at its bottom centre: a slot 10.8 mm
       wide, 31 mm long, 16 mm deep, a 4 mm guide rail ending 3 mm before it, two spring
       lips (latches travelling with the box) -->
  <part name="gray_box" mass="0.08" material="abs" xyz="0.45 0.25 0.0001" rpy_deg="0 0 0">
    <box size="0.042 0.07 0.014" xyz="0 0 0.007" rgba="0.78 0.78 0.8 1"/>
    <box size="0.042 0.0195 0.016" xyz="0 -0.02525 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0156 0.0505 0.016" xyz="-0.0132 0.00975 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0156 0.0505 0.016" xyz="0.0132 0.00975 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0108 0.0195 0.016" xyz="0 0.02525 0.022" rgba="0.78 0.78 0.8 1"/>
    <box size="0.0096 0.0165 0.004" xyz="-0.0102 -0.02675 0.032" rgba="0.6 0.62 0.66 1"/>
    <!-- four 4 mm pads on the top, level with the seated switch, 12 mm from the middle: the
         yellow case (40 mm wide) stands on them in the end, placed a few millimetres off -->
    <box size="0.006 0.006 0.004" xyz="0.012 0.032 0.032" rgba="0.6 0.62 0.66 1"/>
    <box size="0.006 0.006 0.004" xyz="-0.012 0.032 0.032" rgba="0.6 0.62 0.66 1"/>
    <box size="0.006 0.006 0.004" xyz="0.012 -0.032 0.032" rgba="0.6 0.62 0.66 1"/>
    <box size="0.006 0.006 0.004" xyz="-0.012 -0.032 0.032" rgba="0.6 0.62 0.66 1"/>
    <latch name="lip_px" xyz="0.0062 -0.008 0.0205" rpy_deg="0 0 0" axis="-1 0 0"
           stiffness="5000" damping="2" preload="2" travel="0.002" mass="0.001">
      <capsule radius="0.0015" length="0.008" rpy_deg="90 0 0" rgba="0.95 0.85 0.3 1"/>
    </latch>
    <latch name="lip_mx" xyz="-0.0062 -0.008 0.0205" rpy_deg="0 0 0" axis="1 0 0"
           stiffness="5000" damping="2" preload="2" travel="0.002" mass="0.001">
      <capsule radius="0.0015" length="0.008" rpy_deg="90 0 0" rgba="0.95 0.85 0.3 1"/>
    </latch>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>
  <part name="switch" mass="0.02" material="abs" xyz="0.45 0.14 0.0101" rpy_deg="0 0 0">
    <box size="0.01 0.03 0.0045" xyz="0 0 -0.00775" rgba="0.25 0.25 0.27 1"/>
    <box size="0.0086 0.03 0.004" xyz="0 0 -0.0035" rgba="0.2 0.2 0.22 1"/>
    <box size="0.01 0.03 0.0115" xyz="0 0 0.00425" rgba="0.25 0.25 0.27 1"/>
    <uncertainty xyz="0.001 0.001 0" rpy_deg="0 0 1"/>
  </part>
  <!-- a square steel nut, 12 x 12 x 8 mm, 50 g (as in screw-nut-yumi: the weight keeps the
       thread's flank springs inside the explicit limit of a free nut); the fingertip pads hold
       it against turning up to about 0.05 Nm, tightening takes more, and the grip slips -->
  <part name="nut" mass="0.05" material="steel" xyz="0.27 0.12 0.009" rpy_deg="0 0 0"
        grip_torque="0.05">
    <box size="0.012 0.012 0.008" rgba="0.75 0.75 0.78 1"/>
    <uncertainty xyz="0.003 0 0" rpy_deg="0 0 0"/>
  </part>
  <!-- the thread: frame at the stem's end, z up the stem into the button; the nut's frame at
       its bottom face, z the same way once the nut sits on the stem -->
  <thread name="button_thread" bolt="red_button" nut="nut" xyz="0 0 -0.0268" rpy_deg="0 0 0"
          nut_xyz="0 0 -0.004" nut_rpy_deg="180 0 0" pitch="0.0015" length="0.0048"
          pilot="0.002" capture_radius="0.0015" face_radius="0.009" stiffness="1e5"
          radial_play="0.0003" radial_stiffness="3e4" tilt_stiffness="0.2" running_torque="0.004" friction="0.2"
          mean_radius="0.0037"/>

  <!-- the second tool (after the other parts: each part draws its pose uncertainty from the
       run's stream in this order, so the others draw as they did without it): aluminium
       extensions of the left smart gripper's fingers, 15 mm long, their grip faces in the
       fingers' planes (the gripper body 15.5 mm further from what it holds). Frame at the top of the grip face, z down the finger; in the stand, resting
       on its base. The coupler locks each one 0.5 mm beyond its finger's end. -->
  <part name="left_ext_a" mass="0.0065" material="abs" xyz="0.425 0.35 0.025" rpy_deg="180 0 0">
    <box size="0.008 0.02 0.015" xyz="0.004 0 0.0075" rgba="0.72 0.74 0.78 1"/>
  </part>
  <part name="left_ext_b" mass="0.0065" material="abs" xyz="0.375 0.35 0.025" rpy_deg="180 0 0">
    <box size="0.008 0.02 0.015" xyz="-0.004 0 0.0075" rgba="0.72 0.74 0.78 1"/>
  </part>
  <coupler name="lock_a" link="yumi/yumi_finger_a_l" part="left_ext_a" xyz="0 0 0.0455"
           capture="0.003" capture_deg="4" lock_time="0.3"/>
  <coupler name="lock_b" link="yumi/yumi_finger_b_l" part="left_ext_b" xyz="0 0 0.0455"
           capture="0.003" capture_deg="4" lock_time="0.3"/>

  <!-- the case: grasp 38 mm to +y of its centre, finger tips 5 mm below its top -->
  <frame name="case_grasp" attached_to="yellow_case" xyz="0 0.038 0.0275" rpy_deg="180 0 0"/>
  <frame name="case_above" attached_to="case_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- the orientation check on its plate: the case's centre over the plate's middle, 6 mm
       above its seat (as in check-orientation-yumi); the check's f1 the plate's top -->
  <frame name="case_over_plate" attached_to="check_plate" xyz="0 0.038 0.0535" rpy_deg="180 0 0"/>
  <frame name="case_over_plate_high" attached_to="case_over_plate" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="plate_top" attached_to="check_plate" xyz="0 0 0.01" rpy_deg="0 0 0"/>
  <frame name="case_in_pocket" attached_to="case_fixture" xyz="0 0 0.016" rpy_deg="0 0 0"/>
  <frame name="case_place" attached_to="case_in_pocket" xyz="0 0.038 0.0275" rpy_deg="180 0 0"/>
  <frame name="case_place_above" attached_to="case_place" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- a case that lay turned is held 38 mm to -y of its middle: the gripper goes round to the
       other side of the pocket, turned 180 degrees, and the case goes in the right way round -->
  <frame name="case_place_turned" attached_to="case_in_pocket" xyz="0 -0.038 0.0275" rpy_deg="180 0 180"/>
  <frame name="case_place_turned_above" attached_to="case_place_turned" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- half way round: a quarter turn about -z, through which the wrist turns both ways, so
       that no move turns exactly 180 degrees (which way it went would be the solver's choice,
       and the way about +z runs into joint 7's limit) -->
  <frame name="case_place_half" attached_to="case_in_pocket" xyz="0.038 0 0.0275" rpy_deg="180 0 -90"/>
  <frame name="case_place_half_above" attached_to="case_place_half" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="case_regrasp" attached_to="case_fixture" xyz="0 0.038 0.0425" rpy_deg="180 0 0"/>
  <frame name="case_regrasp_above" attached_to="case_regrasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="pocket_wall" attached_to="case_fixture" xyz="-0.0215 0 0.005" rpy_deg="0 0 0"/>
  <frame name="retract_left" attached_to="world" xyz="0.3 0.2 0.15" rpy_deg="180 0 0"/>
  <frame name="case_centre" attached_to="yellow_case" xyz="0 0 0" rpy_deg="0 0 0"/>

  <!-- the button: grasped from above (TCP 5 mm over its top, the finger tips 10.5 mm down its head), inserted with the tilted
       approach into the hole where the aligned case has it (f1: the hole at the case's top) -->
  <frame name="button_grasp" attached_to="red_button" xyz="0 0 0.034" rpy_deg="180 0 0"/>
  <frame name="button_above" attached_to="button_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="button_bottom" attached_to="red_button" xyz="0 0 -0.0145" rpy_deg="0 0 0"/>
  <frame name="case_hole_bottom" attached_to="yellow_case" xyz="0 -0.033 -0.0045" rpy_deg="0 0 0"/>
  <frame name="hole_f1" attached_to="case_fixture" xyz="-0.0015 -0.031 0.025" rpy_deg="0 0 0"/>
  <frame name="bottom_approach" attached_to="hole_f1" xyz="0 -0.0017 0.005" rpy_deg="-10 0 0"/>
  <frame name="button_approach" attached_to="bottom_approach" xyz="0 0 0.0485" rpy_deg="180 0 0"/>
  <frame name="button_approach_above" attached_to="button_approach" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="button_released" attached_to="hole_f1" xyz="0 0 0.09" rpy_deg="180 0 0"/>

  <!-- the turn: the right gripper takes the head from -y (fingers closing along x, 3 mm
       above the flange); with the left one on the case both lift 150 mm and turn 180 degrees
       about the grippers' axis (lift_turn.xml), thread up; in the gripper's frame -y is world
       up before the turn -->
  <frame name="head_side" attached_to="hole_f1" xyz="0 0 0.019" rpy_deg="-90 0 0"/>
  <frame name="head_side_back" attached_to="head_side" xyz="0 0 -0.06" rpy_deg="0 0 0"/>
  <frame name="head_side_back_high" attached_to="head_side_back" xyz="0 -0.05 0" rpy_deg="0 0 0"/>
  <!-- the left gripper takes the case by its +y end from +y, fingers closing along x 1 mm
       above the pocket's walls: the same pose relative to the right gripper all through the
       lift and turn (lift_turn.xml) -->
  <frame name="case_side" attached_to="head_side" xyz="0 0.020 0.076" rpy_deg="180 0 0"/>
  <frame name="case_side_back" attached_to="case_side" xyz="0 0 -0.06" rpy_deg="0 0 0"/>
  <frame name="case_side_back_high" attached_to="case_side_back" xyz="0 0.05 0" rpy_deg="0 0 0"/>
  <frame name="head_lifted" attached_to="head_side" xyz="0 -0.15 0" rpy_deg="0 0 0"/>
  <frame name="head_turn_half" attached_to="head_lifted" xyz="0 0 0" rpy_deg="0 0 -90"/>
  <frame name="head_turned" attached_to="head_lifted" xyz="0 0 0" rpy_deg="0 0 180"/>
  <frame name="left_turned" attached_to="head_turned" xyz="0 0.020 0.076" rpy_deg="180 0 0"/>
  <frame name="left_turned_back" attached_to="left_turned" xyz="0 0 -0.06" rpy_deg="0 0 0"/>
  <!-- turned, the stem's end is 45.8 mm above the TCP by the model; the nut's start taught
       15 mm above that: in the cell the stem ends up 2-3 mm higher than the model says (the
       holding arm springs back when the left one lets go of the case, the nut sits lower in
       its fingers), and the put-on search wants the nut's bottom 8 mm over the stem -->
  <frame name="stem_end_turned" attached_to="head_turned" xyz="0 0.0458 0" rpy_deg="-90 0 180"/>
  <!-- the nut a quarter turn round from its pick (a square nut fits the thread either way):
       the wrist starts the screwing near -180 degrees and turns a whole revolution per grip
       (screw_nut.xml) -->
  <frame name="nut_over_stem" attached_to="stem_end_turned" xyz="0 0 -0.015" rpy_deg="0 0 -90"/>
  <frame name="nut_over_stem_high" attached_to="nut_over_stem" xyz="0 0 -0.05" rpy_deg="0 0 0"/>

  <!-- nut picking: the nut where the pushes leave it, the closed fingers' faces (8 mm from the
       TCP axis) 14 mm from its centre at the end of each push, 6 mm further at the start -->
  <frame name="nut_pick" attached_to="nut_slider" xyz="0 0 0.009" rpy_deg="180 0 0"/>
  <frame name="nut_pick_above" attached_to="nut_pick" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="push_plus_start" attached_to="nut_pick" xyz="0.021 0 0" rpy_deg="0 0 0"/>
  <frame name="push_plus_start_above" attached_to="push_plus_start" xyz="0 0 -0.03" rpy_deg="0 0 0"/>
  <frame name="push_plus_end" attached_to="nut_pick" xyz="0.0143 0 0" rpy_deg="0 0 0"/>
  <frame name="push_minus_start" attached_to="nut_pick" xyz="-0.021 0 0" rpy_deg="0 0 0"/>
  <frame name="push_minus_start_above" attached_to="push_minus_start" xyz="0 0 -0.03" rpy_deg="0 0 0"/>
  <frame name="push_minus_end" attached_to="nut_pick" xyz="-0.0143 0 0" rpy_deg="0 0 0"/>
  <frame name="w" attached_to="world" xyz="0 0 0" rpy_deg="0 0 0"/>
  <frame name="nut_bottom" attached_to="nut" xyz="0 0 -0.004" rpy_deg="0 0 0"/>
  <frame name="nut_seat" attached_to="red_button" xyz="0 0 -0.020" rpy_deg="0 0 0"/>
  <frame name="retract_left_high" attached_to="world" xyz="0.3 0.2 0.25" rpy_deg="180 0 0"/>

  <!-- the storage: the case's centre on the plate (its bottom on the top, 12 mm), the head up;
       the TCP 33 mm to -y of the centre and 29 mm above it, plus 0.5 mm -->
  <frame name="storage_spot" attached_to="storage" xyz="0 0 0.022" rpy_deg="0 0 0"/>
  <frame name="storage_place" attached_to="storage_spot" xyz="0 -0.033 0.0295" rpy_deg="-90 0 0"/>
  <frame name="storage_above" attached_to="storage_place" xyz="0 -0.05 0" rpy_deg="0 0 0"/>
  <frame name="storage_back" attached_to="storage_place" xyz="0 0 -0.06" rpy_deg="0 0 0"/>
  <frame name="retract_right" attached_to="world" xyz="0.3 -0.2 0.15" rpy_deg="180 0 0"/>

  <!-- the gray box into its pocket (the box_in_fixture skill: its +x/-y bottom corner into
       the pocket's +x/-y inner corner), then the switch into its slot (the snapfit skill), as
       snapfit-graph-yumi plans them -->
  <frame name="box_grasp" attached_to="gray_box" xyz="0 -0.02 0.0475" rpy_deg="180 0 0"/>
  <frame name="box_above" attached_to="box_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="box_corner" attached_to="gray_box" xyz="0.021 -0.035 0" rpy_deg="0 0 0"/>
  <frame name="pocket_corner" attached_to="box_pocket" xyz="0.0225 -0.0365 0.006" rpy_deg="0 0 0"/>
  <frame name="box_start" attached_to="pocket_corner" xyz="-0.0225 0.0165 0.0555" rpy_deg="180 0 0"/>
  <frame name="box_start_above" attached_to="box_start" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="box_retract" attached_to="box_start" xyz="0 0 -0.06" rpy_deg="0 0 0"/>
  <frame name="slot_f1" attached_to="pocket_corner" xyz="-0.021 0.0195 0.03" rpy_deg="0 0 0"/>
  <frame name="slot_seat" attached_to="gray_box" xyz="0 0.0005 0.024" rpy_deg="0 0 0"/>
  <!-- the switch seated in the middle of its slot: the slot is 31 x 10.8 mm, the switch 30 x
       10, so a seated switch lies anywhere within 0.5 mm (y) and 0.4 mm (x) of this, 0.64 mm
       at most (the snapfit pushes it to the far end, the let-go and leave can slide it back) -->
  <frame name="slot_centre" attached_to="gray_box" xyz="0 0 0.024" rpy_deg="0 0 0"/>
  <frame name="switch_grasp" attached_to="switch" xyz="0 0 0.0275" rpy_deg="180 0 0"/>
  <frame name="switch_above" attached_to="switch_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <frame name="switch_approach" attached_to="pocket_corner" xyz="-0.0195 0.00971682679701 0.0751045041624" rpy_deg="165 0 0"/>
  <frame name="switch_approach_above" attached_to="switch_approach" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="switch_centre" attached_to="switch" xyz="0 0 0" rpy_deg="0 0 0"/>
  <!-- the gray box with its switch out of the pocket onto the table (thesis Table 3.1's "Put
       gray box and switch on table", freeing the fixture for the next cycle): taken at the
       pocket's middle (the box has 3 mm of play there after the snapfit; the fingers, 4 mm
       clear of it each side, centre it across x), by the same grasp as from its tray -->
  <frame name="box_pocket_grasp" attached_to="box_pocket" xyz="0 -0.02 0.0536" rpy_deg="180 0 0"/>
  <frame name="box_pocket_above" attached_to="box_pocket_grasp" xyz="0 0 -0.05" rpy_deg="0 0 0"/>
  <!-- the product's place on the table, its bottom centre: beyond the case's pocket in x (the
       right gripper, holding the case from -y, reaches back over the pocket's side), 2 mm
       beyond the switch tray -->
  <frame name="product_spot" attached_to="world" xyz="0.49 0.14 0" rpy_deg="0 0 0"/>
  <frame name="box_table_place" attached_to="product_spot" xyz="0 -0.02 0.0481" rpy_deg="180 0 0"/>
  <frame name="box_table_above" attached_to="box_table_place" xyz="0 0 -0.025" rpy_deg="0 0 0"/>
  <!-- the left arm waits there, clear of the right one's final placement -->
  <frame name="left_clear" attached_to="world" xyz="0.42 0.22 0.2" rpy_deg="180 0 0"/>
  <!-- the final placement: the yellow case on top of the gray box with the switch, on the
       table, its bottom 0.5 mm over the box's corner pads (4 mm above its top; the case's
       centre 10 mm above its bottom), 10 mm to -y of the box's centre so the nut under the
       case is clear of the box's end -->
  <frame name="box_centre" attached_to="gray_box" xyz="0 0 0" rpy_deg="0 0 0"/>
  <frame name="case_on_box" attached_to="gray_box" xyz="0 -0.010 0.0445" rpy_deg="0 0 0"/>
  <frame name="final_case" attached_to="product_spot" xyz="0 -0.010 0.0445" rpy_deg="0 0 0"/>
  <frame name="final_place" attached_to="final_case" xyz="0 -0.033 0.0295" rpy_deg="-90 0 0"/>
  <frame name="final_above" attached_to="final_place" xyz="0 -0.05 0" rpy_deg="0 0 0"/>
  <frame name="final_back" attached_to="final_place" xyz="0 0 -0.06" rpy_deg="0 0 0"/>
  <frame name="final_back_high" attached_to="final_back" xyz="0 -0.08 0" rpy_deg="0 0 0"/>
  <tool name="gripper_left" robot="yumi" arm="left" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <!-- with the finger extensions: the same grip 15.5 mm further out -->
  <tool name="gripper_left_long" robot="yumi" arm="left" xyz="0 0 0.1287" rpy_deg="0 0 0"/>
  <!-- the extensions seated, their bottoms 0.3 mm over the stand's base -->
  <frame name="tool_stand_seat" attached_to="tool_stand" xyz="0 0 0.0328" rpy_deg="180 0 0"/>
  <frame name="tool_stand_above" attached_to="tool_stand_seat" xyz="0 0 -0.04" rpy_deg="0 0 0"/>
  <frame name="ext_a_in_stand" attached_to="tool_stand" xyz="0.025 0 0.025" rpy_deg="180 0 0"/>
  <frame name="ext_b_in_stand" attached_to="tool_stand" xyz="-0.025 0 0.025" rpy_deg="180 0 0"/>
  <frame name="ext_a_frame" attached_to="left_ext_a" xyz="0 0 0" rpy_deg="0 0 0"/>
  <frame name="ext_b_frame" attached_to="left_ext_b" xyz="0 0 0" rpy_deg="0 0 0"/>
  <!-- the nut held by the finger tips: its centre 21.5 mm beyond the TCP -->
  <tool name="nut_tool" robot="yumi" arm="left" xyz="0 0 0.1347" rpy_deg="0 0 0"/>
  <!-- the switch's leading end, bottom edge, held as picked -->
  <tool name="switch_tip" robot="yumi" arm="left" xyz="0 -0.015 0.1507" rpy_deg="180 0 0"/>
  <tool name="switch_tip_long" robot="yumi" arm="left" xyz="0 -0.015 0.1662" rpy_deg="180 0 0"/>
  <tool name="gripper_right" robot="yumi" arm="right" xyz="0 0 0.1132" rpy_deg="0 0 0"/>
  <tool name="button_bottom_tool" robot="yumi" arm="right" xyz="0 0 0.1617" rpy_deg="180 0 0"/>
</station>
