#pragma once
// ABB RAPID modules for the position-controlled part of a program (thesis 6.4: native
// instructions run on the robot controller, sensor skills on the external controller).
//
// One module per arm task (YuMi: T_ROB_L, T_ROB_R; one arm: T_ROB1; else T_ROB<k>):
//   PERS tooldata per station tool of the arm: tframe = X_ET [mm, q1..q4 = w x y z]; tload =
//     the URDF links beyond the flange (mass, centre of mass at the initial configuration,
//     inertia 0), or 0.1 kg at the TCP when there are none.
//   PERS wobjdata per fixture holding a target (uframe = the fixture's nominal pose in the
//     robot base); other targets are in wobj0 = the robot base.
//   CONST robtarget per target frame: its pose in the work object [mm, quaternion w x y z],
//     robconf [0,0,0,4] (7-axis arms) or [0,0,0,0] with ConfJ\Off and ConfL\Off (the
//     controller takes the configuration closest to the current one), extax: a 7-axis arm's
//     eax_a = the arm angle (its third joint) of the initial configuration, others 9E+09.
//   PROC main(): MoveJ (vmax, VelSet to the joint speed fraction), MoveL (vN when the
//     rotation speed is the predefined 500 deg/s, else speeddata v<mm/s>_r<deg/s>), zone
//     fine, g_GripIn / g_GripOut (YuMi SmartGripper; other grippers: SetDO do_grip_<arm>),
//     WaitTime, and each sensor skill as a marked call of a Skill_<name> stub that hands over.
//   Several tasks: WaitSyncTask sync points (RAPID multitasking) wherever the program goes
//     from one arm to another, before and after parallel blocks and two-arm skills.

#include <string>
#include <vector>

#include "backend/codegen/skill_instances.h"
#include "backend/skills/program.h"

namespace fc::codegen {

struct RapidModule {
  std::string task;    // "T_ROB_L"
  std::string arm;     // "yumi/left"
  std::string file;    // "rapid/T_ROB_L/<project>.mod"
  std::string text;
};

// The RAPID task name of an arm of the station.
std::string RapidTaskName(const StationModel& station, const std::string& arm);

// Modules for the arms the program uses, in station order.
std::vector<RapidModule> WriteRapidModules(const Project& project,
                                           const std::vector<SkillInstance>& skills);

// robtarget text of a station frame in work object wobj ("wobj0": the robot base of `arm`).
std::string RapidRobtarget(const StationModel& station, const std::string& arm,
                           const std::string& frame);

}  // namespace fc::codegen
