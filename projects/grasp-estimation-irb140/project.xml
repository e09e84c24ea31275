<?xml version="1.0"?>
<project version="1" name="grasp-estimation-irb140">
  <description>Thesis 4.4 (Fig. 4.4): the IRB140 holds the switch and resolves where its tip is
  in the gripper with the Kalman filter of (4.2)-(4.12), three times, starting from three wrong
  guesses of the tool transform (errors up to 30 mm). Each run: contact with the plate, a
  search for the wall keeping that contact, then a rotation about the tip with both contacts
  force controlled while the filter runs; its estimate replaces the guess once the covariance
  has settled.</description>
  <station file="station.xml"/>
  <program>
    <movej arm="irb140/irb140" target="switch_above" tool="gripper" speed="0.5"/>
    <movel arm="irb140/irb140" target="switch_grasp" tool="gripper" speed="0.1"/>
    <grip arm="irb140/irb140" part="switch"/>
    <movel arm="irb140/irb140" target="switch_above" tool="gripper" speed="0.15"/>
    <movel arm="irb140/irb140" target="switch_approach_above" tool="gripper" speed="0.3"/>
    <movel arm="irb140/irb140" target="switch_approach" tool="gripper" speed="0.1"/>
    <skill arm="irb140/irb140" file="skills/estimate_grasp.xml" sensor="table_ft" grasp_truth="switch_tip">
      <bind frame="f1" to="corner_f1"/>
      <bind tool="tip" to="tip_guess_a"/>
    </skill>
    <movel arm="irb140/irb140" target="switch_approach_above" tool="gripper" speed="0.1"/>
    <movel arm="irb140/irb140" target="switch_approach" tool="gripper" speed="0.1"/>
    <skill arm="irb140/irb140" file="skills/estimate_grasp.xml" sensor="table_ft" grasp_truth="switch_tip">
      <bind frame="f1" to="corner_f1"/>
      <bind tool="tip" to="tip_guess_b"/>
    </skill>
    <movel arm="irb140/irb140" target="switch_approach_above" tool="gripper" speed="0.1"/>
    <movel arm="irb140/irb140" target="switch_approach" tool="gripper" speed="0.1"/>
    <skill arm="irb140/irb140" file="skills/estimate_grasp.xml" sensor="table_ft" grasp_truth="switch_tip">
      <bind frame="f1" to="corner_f1"/>
      <bind tool="tip" to="tip_guess_c"/>
    </skill>
    <movel arm="irb140/irb140" target="switch_approach_above" tool="gripper" speed="0.1"/>
  </program>
</project>
