#pragma once
// program.xml: the low-level program as the executor runs it (thesis 6.3), every frame
// resolved. Format version 1 (the header comment of the file repeats it):
//
//   <program version="1" project=".." source="project.xml">
//     <robot name=.. xyz quat_wxyz/>               X_WB: robot base in the world
//     <tool name=.. arm=.. xyz quat_wxyz/>          X_ET: TCP on the flange
//     <sensor name=.. mount=.. xyz quat_wxyz/>      sensor frame in the world (nominal)
//     <coupler name=.. link part xyz quat_wxyz capture capture_deg lock_time engaged/>
//                                                   a tool changer: the tool's seat on the link
//     <movej|movel n line arm target tool speed [rot_speed_deg]   native controller
//                  [wobj_arm wobj_tool wobj_frame]>  movel on a work object another arm
//                  carries: the poses below are nominal, the run moves them with that arm
//       <pose of="tcp" in="world|base" xyz quat_wxyz/>   the target: the TCP goes there
//       <pose of="flange" in="base" xyz quat_wxyz/>      what the arm's IK solves for
//     <movej n line arm q_deg speed/>  <grip n line arm [part] [offset_xyz offset_quat_wxyz]/>
//     <release n line arm/>  <wait n line [arm] duration/>
//     <couple|uncouple n line arm coupler/>      a tool change: the named couplers lock, let go
//     <parallel n line> <sequence arm> native instructions and one-arm skills </sequence> ...
//                       </parallel>
//     <handover n from="native" to="external" arms sensors/>   before a sensor skill
//     <skill n line name [id] arm [arm2] sensor source scxml level force_limit debounce_samples
//            arm_delay initial>                   the skill's state machine, bound; id: what
//                                                 the if attributes name
//       <frame id bound_to> <pose in="base|world"/> </frame>   f1 (velocity_world: conveyor)
//       <tool id bound_to xyz quat_wxyz/>           f2 on the flange
//       <chain id base tip frame tool/>             two-arm skills (thesis 3.3)
//       <state id frame tool timeout held [tare] [estimate_grasp]>
//         <velocity|force|position [chain] dir value unit [M D v_max a_max learn]/>
//         <orientation quat_wxyz w_max/>  <gripper arm action [part]/>
//         <transition to when [increment] [reason]/>   tried in order; `when` is the condition
//       </state>
//     </skill>
//     <handover n from="external" to="native" arms/>            after it
//   </program>
//
// Every instruction inside the project's <if>s (a <parallel>, a skill's <handover>s too)
// carries if="<skill id>=<state> ...": it runs only when each of those skills ended in that
// state.
//
// Units: metres, seconds, newtons, radians inside <skill> (each value's unit attribute says
// which); movej speed is the fraction of the joint speed limits, movel speed m/s. Quaternions
// are w x y z with w >= 0. Poses are the nominal ones the executor uses (parts at their
// nominal places, robots at their initial configurations).

#include <string>
#include <vector>

#include "backend/codegen/skill_instances.h"
#include "backend/skills/program.h"

namespace fc::codegen {

std::string WriteProgramXml(const Project& project, const std::vector<SkillInstance>& skills);

}  // namespace fc::codegen
