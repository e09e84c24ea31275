<?xml version="1.0" encoding="UTF-8"?>
<!-- forcecell low-level program, format version 1 (backend/codegen/program_xml.h): what the
     executor runs. Native instructions run on the robot controller; each <skill> runs on
     the external iTaSC controller at 250 Hz between a <handover> in and a <handover> out.
     Poses: xyz [m] and quat_wxyz (w >= 0) of `of` in `in` (world, or the robot base);
     movej speed: fraction of the joint speed limits; movel speed m/s; skill values in
     the unit each names. Nominal poses: parts at their nominal places. An instruction
     with if="<skill id>=<state>" runs only when that skill ended in that state. -->
<program version="1" project="snapfit-yumi" source="project.xml" station="station.xml">
    <robot name="yumi" xyz="0 0 0" quat_wxyz="1 0 0 0"/>
    <tool name="gripper_left" arm="yumi/left" xyz="0 0 0.1132" quat_wxyz="1 0 0 0"/>
    <tool name="switch_tip" arm="yumi/left" xyz="0 -0.015 0.1507" quat_wxyz="0 1 0 0"/>
    <sensor name="table_ft" mount="world" in="world" xyz="0.38 0.05 0" quat_wxyz="1 0 0 0"/>
    <movej n="1" line="8" arm="yumi/left" target="switch_above" tool="gripper_left" speed="0.5">
        <pose of="tcp" in="world" xyz="0.34 0.22 0.0876" quat_wxyz="0 1 0 0"/>
        <pose of="tcp" in="base" xyz="0.34 0.22 0.0876" quat_wxyz="0 1 0 0"/>
        <pose of="flange" in="base" xyz="0.34 0.22 0.2008" quat_wxyz="0 1 0 0"/>
    </movej>
    <movel n="2" line="9" arm="yumi/left" target="switch_grasp" tool="gripper_left" speed="0.1" rot_speed_deg="60">
        <pose of="tcp" in="world" xyz="0.34 0.22 0.0376" quat_wxyz="0 1 0 0"/>
        <pose of="tcp" in="base" xyz="0.34 0.22 0.0376" quat_wxyz="0 1 0 0"/>
        <pose of="flange" in="base" xyz="0.34 0.22 0.1508" quat_wxyz="0 1 0 0"/>
    </movel>
    <grip n="3" line="10" arm="yumi/left" part="switch"/>
    <movel n="4" line="11" arm="yumi/left" target="switch_above" tool="gripper_left" speed="0.15" rot_speed_deg="60">
        <pose of="tcp" in="world" xyz="0.34 0.22 0.0876" quat_wxyz="0 1 0 0"/>
        <pose of="tcp" in="base" xyz="0.34 0.22 0.0876" quat_wxyz="0 1 0 0"/>
        <pose of="flange" in="base" xyz="0.34 0.22 0.2008" quat_wxyz="0 1 0 0"/>
    </movel>
    <movel n="5" line="12" arm="yumi/left" target="switch_approach_above" tool="gripper_left" speed="0.3" rot_speed_deg="60">
        <pose of="tcp" in="world" xyz="0.3815 0.03507 0.143742" quat_wxyz="0.130526 0.991445 0 0"/>
        <pose of="tcp" in="base" xyz="0.3815 0.03507 0.143742" quat_wxyz="0.130526 0.991445 0 0"/>
        <pose of="flange" in="base" xyz="0.3815 0.064368 0.253084" quat_wxyz="0.130526 0.991445 0 0"/>
    </movel>
    <movel n="6" line="13" arm="yumi/left" target="switch_approach" tool="gripper_left" speed="0.1" rot_speed_deg="60">
        <pose of="tcp" in="world" xyz="0.3815 0.024717 0.105105" quat_wxyz="0.130526 0.991445 0 0"/>
        <pose of="tcp" in="base" xyz="0.3815 0.024717 0.105105" quat_wxyz="0.130526 0.991445 0 0"/>
        <pose of="flange" in="base" xyz="0.3815 0.054015 0.214447" quat_wxyz="0.130526 0.991445 0 0"/>
    </movel>
    <handover n="7" from="native" to="external" arms="yumi/left" sensors="table_ft">
        <!-- the sensors are biased; the controller starts from the native joint references -->
    </handover>
    <skill n="8" line="14" arm="yumi/left" name="snapfit" sensor="table_ft" source="skills/snapfit.xml" scxml="skills/snapfit.scxml" level="velocity" force_limit="40" debounce_samples="2" arm_delay="0.04" initial="approach">
        <frame id="f1" bound_to="slot_f1">
            <pose of="f1" in="base" xyz="0.38 0.0345 0.06" quat_wxyz="1 0 0 0"/>
            <pose of="f1" in="world" xyz="0.38 0.0345 0.06" quat_wxyz="1 0 0 0"/>
        </frame>
        <tool id="tip" bound_to="switch_tip" xyz="0 -0.015 0.1507" quat_wxyz="0 1 0 0"/>
        <state id="approach" frame="f1" tool="tip" timeout="2" held="x y rx ry rz">
            <velocity dir="z" value="-0.02" unit="m/s"/>
            <transition to="contact" when="travel z &lt;= -3.00 mm"/>
        </state>
        <state id="contact" frame="f1" tool="tip" timeout="4" held="x y rx ry rz">
            <velocity dir="z" value="-0.01" unit="m/s" learn="true"/>
            <transition to="x-search" when="F_z &gt;= 3.00 N"/>
        </state>
        <state id="x-search" frame="f1" tool="tip" timeout="4" held="y rx ry rz">
            <velocity dir="x" value="-0.01" unit="m/s" learn="true"/>
            <force dir="z" value="3" unit="N" M="10" D="200"/>
            <transition to="x-release" when="F_x &gt;= 3.00 N"/>
        </state>
        <state id="x-release" frame="f1" tool="tip" timeout="1" held="y rx ry rz">
            <force dir="x" value="0" unit="N" M="20" D="600"/>
            <force dir="z" value="2" unit="N" M="10" D="200"/>
            <transition to="y-search" when="t_state &gt;= 0.20 s"/>
        </state>
        <state id="y-search" frame="f1" tool="tip" timeout="5" held="x rx ry rz">
            <velocity dir="y" value="0.02" unit="m/s" learn="true"/>
            <force dir="z" value="2" unit="N" M="10" D="200"/>
            <transition to="rotate" when="F_y &lt;= -6.00 N"/>
        </state>
        <state id="rotate" frame="f1" tool="tip" timeout="4" held="z ry rz">
            <force dir="x" value="1" unit="N" M="20" D="600"/>
            <force dir="y" value="-2" unit="N" M="20" D="600"/>
            <velocity dir="rx" value="0.34906585" unit="rad/s"/>
            <transition to="seat" when="any(rx &gt;= 0.50 deg, all(travel rx &gt;= 12.00 deg, M_rx &lt;= -0.30 Nm))"/>
        </state>
        <state id="seat" frame="f1" tool="tip" timeout="3" held="ry rz">
            <force dir="x" value="0" unit="N" M="20" D="600"/>
            <force dir="y" value="-1" unit="N" M="20" D="600"/>
            <velocity dir="z" value="-0.01" unit="m/s"/>
            <position dir="rx" value="0" unit="rad"/>
            <transition to="snap" when="F_z &gt;= 4.00 N"/>
        </state>
        <state id="snap" frame="f1" tool="tip" timeout="3" held="ry rz">
            <force dir="x" value="0" unit="N" M="20" D="600"/>
            <force dir="y" value="-1" unit="N" M="20" D="600"/>
            <force dir="z" value="14" unit="N" M="10" D="400" v_max="0.02"/>
            <position dir="rx" value="0" unit="rad"/>
            <transition to="relax" when="z &lt;= -15.60 mm"/>
        </state>
        <state id="relax" frame="f1" tool="tip" timeout="1" held="rx ry rz">
            <force dir="x" value="0" unit="N" M="20" D="600"/>
            <force dir="y" value="0" unit="N" M="20" D="600"/>
            <force dir="z" value="0.5" unit="N" M="10" D="400"/>
            <transition to="done" when="t_state &gt;= 0.15 s"/>
        </state>
    </skill>
    <handover n="9" from="external" to="native" arms="yumi/left">
        <!-- the native controller holds the last joint reference -->
    </handover>
    <release n="10" line="18" arm="yumi/left"/>
    <movel n="11" line="19" arm="yumi/left" target="retract" tool="gripper_left" speed="0.1" rot_speed_deg="60">
        <pose of="tcp" in="world" xyz="0.38 0.0505 0.144" quat_wxyz="0 1 0 0"/>
        <pose of="tcp" in="base" xyz="0.38 0.0505 0.144" quat_wxyz="0 1 0 0"/>
        <pose of="flange" in="base" xyz="0.38 0.0505 0.2572" quat_wxyz="0 1 0 0"/>
    </movel>
</program>
