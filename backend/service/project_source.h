#pragma once
// A project as `forcecell run`, `forcecell generate` and the service take it: a folder with a
// project.xml (or the file), or a folder whose station.xml has an <assembly> and no
// project.xml, which is planned (thesis 6.2, assembly_planner.h) with the skill library into
// a project folder first, each time, so an edited station is planned anew.

#include <string>
#include <vector>

#include "backend/library/skill_library.h"
#include "backend/skills/executor.h"
#include "backend/skills/program.h"

namespace fc {

// True for a folder with a station.xml and no project.xml (whether the station has an
// <assembly> is for PlanIfGraphOnly to say).
bool IsGraphOnlyFolder(const std::string& path);

struct ProjectSource {
  std::string path;                 // the project to load: `path` itself, or the planned folder
  bool planned = false;
  std::vector<std::string> sequence;  // planned: the operations (thesis Fig. 6.5)
  std::vector<std::string> notes;     // planned: the skills the planner chose
};

// `path` as given, or, for a graph-only folder, planned into `planned_dir` (written
// atomically file by file). InputError for a graph-only folder whose station has no
// <assembly>, and for the planner's refusals (file, line and field of the station).
ProjectSource PlanIfGraphOnly(const std::string& path, SkillLibrary& library,
                              const std::string& planned_dir);

// Records the library skills' provenance from a job's runs (skill_provenance.h); returns one
// line per skill recorded ("snapfit v1: 3 runs, 100 % ...") for logs.
std::vector<std::string> RecordProvenance(SkillLibrary& library, const Project& project,
                                          const std::vector<RunResult>& runs);

}  // namespace fc
