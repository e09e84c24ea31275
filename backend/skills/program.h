#pragma once
// A project: station + program (native instructions and sensor skills) + success criteria.
// project.xml format: projects/FORMAT.md.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "backend/skills/state_machine.h"
#include "station/station.h"

namespace fc {

inline constexpr int kProjectFormatVersion = 1;

// <if skill="ID" ended_in="STATE">: what it holds runs only when the skill with that id ended
// in that state (thesis 3.3: the case is turned before it goes into its pocket when the
// orientation check found it the other way round). Several: every one must hold.
struct RunCondition {
  std::string skill_id;
  std::string state;
  bool operator==(const RunCondition& o) const { return skill_id == o.skill_id && state == o.state; }
};

// A skill's <bind frame|tool="id" to="station name"> as written (the generated files name it).
struct SkillBinding {
  bool is_tool = false;   // <bind tool=...> (else frame=)
  std::string id;         // the skill's frame or tool id
  std::string to;         // the station frame or tool
};

struct Instruction {
  enum class Kind { kMoveJ, kMoveL, kGrip, kRelease, kCouple, kUncouple, kWait, kSkill, kParallel };
  Kind kind = Kind::kWait;
  std::string arm;                 // "<robot>/<arm>"
  std::string arm2;                // Skill: the second arm of a two-arm skill
  std::string target;              // station frame (MoveJ/MoveL)
  std::vector<double> q_target;    // MoveJ joint target [rad] when no frame is given
  std::string tool;                // station tool used as TCP for targets
  double speed = 0.1;              // MoveL [m/s]; MoveJ fraction of the joint speed limits
  double rot_speed = 1.0;          // MoveL [rad/s]
  // MoveL with a work object carried by another arm (ABB MultiMove's coordinated work
  // object): the target keeps its nominal pose relative to wobj_frame, where arm wobj_arm's
  // tool wobj_tool was taught, and is put where that tool is when the move starts (from the
  // arm's measured joints). Empty wobj_arm: a fixed target.
  std::string wobj_arm, wobj_tool, wobj_frame;
  std::string part;                // Grip
  Isometry3 grasp_offset = Isometry3::Identity();  // Grip: extra pose of the part in its own
                                   // frame when the weld closes (gripping uncertainty)
  std::vector<std::string> couplers;  // Couple, Uncouple: station couplers (a tool change)
  double duration = 0.0;           // Wait; Couple, Uncouple: the longest lock_time [s]
  std::string skill_file;          // Skill: the SkillSpecification it came from
  std::string id;                  // Skill: the id an <if skill="..."> names, or ""
  std::vector<SkillBinding> bindings;  // Skill: its <bind>s in file order
  std::string sensor;              // Skill: the F/T sensor whose wrench the chain uses
  std::shared_ptr<const StateMachine> skill;  // Skill: generated state machine (bound)
  std::string grasp_truth;         // Skill: a frame on the held part where the skill's f2
                                   // really is (reports compare grasp estimates with it)
  std::string label;               // shown in logs: "movel grasp_box", "skill box_in_fixture"
  std::string task;                // the <task> it is part of ("Pick yellow box"), or ""
  std::vector<RunCondition> conditions;  // of the <if>s round it; skipped unless all hold
  std::vector<std::vector<Instruction>> branches;  // Parallel: one sequence per arm (native
                                                   // instructions and one-arm skills)
  int line = 0;
};

struct PoseCriterion {
  std::string part_frame;          // frame attached to a part
  std::string target_frame;        // frame attached to a fixture (or world)
  double tolerance = 0.0005;       // [m]
  int line = 0;
};

struct Project {
  std::string name;
  std::string folder;
  std::string file;
  std::string description;
  StationModel station;
  std::vector<Instruction> program;
  std::vector<PoseCriterion> success;
  // <task name reference_s>: a reference time per task row, e.g. thesis Table 3.1's [s];
  // reports set the measured times beside them.
  std::map<std::string, double> task_reference_s;
};

// Loads PROJECT (a folder holding project.xml, or the file itself). Every problem is an
// InputError naming file:line:field; skill files are validated with all their diagnostics.
Project LoadProject(const std::string& path);

}  // namespace fc
