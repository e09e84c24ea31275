#pragma once
// From the high-level task to a runnable program (thesis 6.2-6.4): the station's assembly
// graph (StationSpec::assembly) is ordered into a sequence of operations (a topological order
// of the partially ordered tree, document order among equals), and each operation becomes
//   pick the moved part from its tray       position-based: the part lies in a known place
//   move to where the skill starts          position-based
//   the sensor skill from the library       force-controlled: the mating
//   release, retract                        position-based
// (thesis 6.2: "position-based operations where parts are in well-defined trays and
// sensor-based skills for mating"). The skill is the operation's library skill, checked
// against what the station offers (robot, arms, gripper, force sensing, fixture), or, for an
// operation that names none, chosen from the library: the one-arm skills for the operation's
// mating= (SkillRecord::matings) that the station can run and whose frames bind, the best
// proven first (AssemblyPlan::notes says which and what else fits; none fits is an error
// saying why for each). <param name= value=> sets the skill's typed parameters into its
// specification (skill_parameters.h). Its frames and tools are bound from the
// station: the relation's target frame, and a tool at a frame on the held part computed from
// the grasp (thesis 6.4). Frames the plan needs (above the grasp, the skill's start, the
// retract) are generated into the station, so the result is an ordinary project folder that
// `forcecell run` executes and people can read.
//
// Frames on a part an earlier operation moved (the slot of a box put into a fixture) are
// re-expressed from where that operation put it, as the relation says. Not yet: two-arm
// skills as operations (an InputError that says so).

#include <string>
#include <utility>
#include <vector>

#include "backend/library/skill_library.h"
#include "station/station.h"

namespace fc {

struct AssemblyPlan {
  std::string name;                        // project name
  std::vector<std::string> order;          // operation ids, in execution order
  std::vector<std::pair<std::string, int>> skill_of;  // per operation in `order`: skill, version
  std::vector<std::string> steps;          // the sequence of operations (thesis Fig. 6.5)
  StationSpec station;                     // the station with the generated frames and tools
  std::string project_xml;                 // program + success criteria (the relations)
  std::vector<std::pair<std::string, std::string>> skill_files;  // skills/<file>, text
  std::vector<std::pair<std::string, int>> skills;              // library name, version used
  std::vector<std::string> notes;          // skills the planner chose, and the alternatives
};

// Plans the station's assembly graph; `name` names the project. InputError (file, line and
// field of the station) for an empty graph, a cycle, a missing or unrunnable skill, bindings
// that do not match the skill.
AssemblyPlan PlanAssembly(const StationModel& station, SkillLibrary& library,
                          const std::string& name);

// Writes project.xml, station.xml, skills/*.xml and sequence.txt into `dir` (created), each
// file written then renamed. Returns the project folder (= dir).
std::string WriteAssemblyPlan(const AssemblyPlan& plan, const std::string& dir);

}  // namespace fc
