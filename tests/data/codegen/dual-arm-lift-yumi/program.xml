<?xml version="1.0" encoding="UTF-8"?>
<!-- forcecell low-level program, format version 1 (backend/codegen/program_xml.h): what the
     executor runs. Native instructions run on the robot controller; each <skill> runs on
     the external iTaSC controller at 250 Hz between a <handover> in and a <handover> out.
     Poses: xyz [m] and quat_wxyz (w >= 0) of `of` in `in` (world, or the robot base);
     movej speed: fraction of the joint speed limits; movel speed m/s; skill values in
     the unit each names. Nominal poses: parts at their nominal places. An instruction
     with if="<skill id>=<state>" runs only when that skill ended in that state. -->
<program version="1" project="dual-arm-lift-yumi" source="project.xml" station="station.xml">
    <robot name="yumi" xyz="0 0 0" quat_wxyz="1 0 0 0"/>
    <tool name="gripper_left" arm="yumi/left" xyz="0 0 0.1132" quat_wxyz="1 0 0 0"/>
    <tool name="gripper_right" arm="yumi/right" xyz="0 0 0.1132" quat_wxyz="1 0 0 0"/>
    <sensor name="table_ft" mount="world" in="world" xyz="0.4 0 0" quat_wxyz="1 0 0 0"/>
    <parallel n="1" line="10">
        <sequence arm="yumi/left">
            <movej n="2" line="12" arm="yumi/left" target="above_left" tool="gripper_left" speed="0.5">
                <pose of="tcp" in="world" xyz="0.4 0.055 0.1105" quat_wxyz="0 1 0 0"/>
                <pose of="tcp" in="base" xyz="0.4 0.055 0.1105" quat_wxyz="0 1 0 0"/>
                <pose of="flange" in="base" xyz="0.4 0.055 0.2237" quat_wxyz="0 1 0 0"/>
            </movej>
            <movel n="3" line="13" arm="yumi/left" target="grasp_left" tool="gripper_left" speed="0.1" rot_speed_deg="60">
                <pose of="tcp" in="world" xyz="0.4 0.055 0.0605" quat_wxyz="0 1 0 0"/>
                <pose of="tcp" in="base" xyz="0.4 0.055 0.0605" quat_wxyz="0 1 0 0"/>
                <pose of="flange" in="base" xyz="0.4 0.055 0.1737" quat_wxyz="0 1 0 0"/>
            </movel>
            <grip n="4" line="14" arm="yumi/left" part="long_box"/>
        </sequence>
        <sequence arm="yumi/right">
            <movej n="5" line="17" arm="yumi/right" target="above_right" tool="gripper_right" speed="0.5">
                <pose of="tcp" in="world" xyz="0.4 -0.055 0.1105" quat_wxyz="0 1 0 0"/>
                <pose of="tcp" in="base" xyz="0.4 -0.055 0.1105" quat_wxyz="0 1 0 0"/>
                <pose of="flange" in="base" xyz="0.4 -0.055 0.2237" quat_wxyz="0 1 0 0"/>
            </movej>
            <movel n="6" line="18" arm="yumi/right" target="grasp_right" tool="gripper_right" speed="0.1" rot_speed_deg="60">
                <pose of="tcp" in="world" xyz="0.4 -0.055 0.0605" quat_wxyz="0 1 0 0"/>
                <pose of="tcp" in="base" xyz="0.4 -0.055 0.0605" quat_wxyz="0 1 0 0"/>
                <pose of="flange" in="base" xyz="0.4 -0.055 0.1737" quat_wxyz="0 1 0 0"/>
            </movel>
            <grip n="7" line="19" arm="yumi/right" part="long_box"/>
        </sequence>
    </parallel>
    <handover n="8" from="native" to="external" arms="yumi/left yumi/right" sensors="table_ft">
        <!-- the sensors are biased; the controller starts from the native joint references -->
    </handover>
    <skill n="9" line="22" arm="yumi/left" name="lift_and_turn" arm2="yumi/right" sensor="table_ft" source="skills/lift_and_turn.xml" scxml="skills/lift_and_turn.scxml" level="velocity" force_limit="30" debounce_samples="2" arm_delay="0.04" initial="lift">
        <chain id="a" base="world" tip="yumi/left" frame="w" tool="left"/>
        <chain id="b" base="yumi/left" tip="yumi/right" tool="right">
            <!-- f1: where the tip's tool is on the base arm's flange when the skill starts -->
        </chain>
        <frame id="w" bound_to="lift_f1">
            <pose of="f1" in="base" xyz="0.4 0 0.038" quat_wxyz="1 0 0 0"/>
            <pose of="f1" in="world" xyz="0.4 0 0.038" quat_wxyz="1 0 0 0"/>
        </frame>
        <tool id="left" bound_to="gripper_left" xyz="0 0 0.1132" quat_wxyz="1 0 0 0"/>
        <tool id="right" bound_to="gripper_right" xyz="0 0 0.1132" quat_wxyz="1 0 0 0"/>
        <state id="lift" timeout="4" held="a: x y rx ry rz; b: x y z rx ry rz">
            <velocity chain="a" dir="z" value="0.02" unit="m/s"/>
            <transition to="turn" when="travel z[a] &gt;= 40.00 mm"/>
        </state>
        <state id="turn" timeout="4" held="a: x y z rx ry; b: x y z rx ry rz">
            <velocity chain="a" dir="rz" value="0.261799388" unit="rad/s"/>
            <transition to="set-down" when="travel rz[a] &gt;= 20.00 deg"/>
        </state>
        <state id="set-down" timeout="4" held="a: x y rx ry rz; b: x y z rx ry rz">
            <velocity chain="a" dir="z" value="-0.015" unit="m/s"/>
            <transition to="relax" when="F_z[a] &gt;= 2.00 N"/>
        </state>
        <state id="relax" timeout="1" held="a: x y rx ry rz; b: x y z rx ry rz">
            <velocity chain="a" dir="z" value="0.002" unit="m/s"/>
            <transition to="done" when="t_state &gt;= 0.10 s"/>
        </state>
    </skill>
    <handover n="10" from="external" to="native" arms="yumi/left yumi/right">
        <!-- the native controller holds the last joint reference -->
    </handover>
    <parallel n="11" line="27">
        <sequence arm="yumi/left">
            <release n="12" line="29" arm="yumi/left"/>
            <movel n="13" line="30" arm="yumi/left" target="above_left" tool="gripper_left" speed="0.1" rot_speed_deg="60">
                <pose of="tcp" in="world" xyz="0.4 0.055 0.1105" quat_wxyz="0 1 0 0"/>
                <pose of="tcp" in="base" xyz="0.4 0.055 0.1105" quat_wxyz="0 1 0 0"/>
                <pose of="flange" in="base" xyz="0.4 0.055 0.2237" quat_wxyz="0 1 0 0"/>
            </movel>
        </sequence>
        <sequence arm="yumi/right">
            <release n="14" line="33" arm="yumi/right"/>
            <wait n="15" line="34" arm="yumi/right" duration="0.2"/>
        </sequence>
    </parallel>
</program>
