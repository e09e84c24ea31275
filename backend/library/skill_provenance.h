#pragma once
// Provenance from real runs (DESIGN.md "Skill library": runs, success rate, mean cycle time,
// last run): which library skills a project runs, and what each run of it did with them.
//
// A project's skill is the library's record when the skill file's text is that record's
// specification, character for character (a planned project's files are; a hand-written
// project's are when copied from the library). An edited copy is not the record and is not
// counted for it.

#include <string>
#include <vector>

#include "backend/library/skill_library.h"
#include "backend/skills/executor.h"
#include "backend/skills/program.h"

namespace fc {

struct LibrarySkillUse {
  std::string name;            // the library record
  int version = 0;
  std::string state_machine;   // the skill's name in the run's steps (StepRecord::skill)
};

// The library records the project's skill instructions (in <parallel> branches too) are, one
// per record, in program order. A skill file that is no record is left out.
std::vector<LibrarySkillUse> LibrarySkillsOf(const Project& project, SkillLibrary& library);

// What one run did with a skill it used: it ran when any of its states began; it succeeded
// when it ran, the run did not fail in one of its states and the run's success criteria (the
// parts where they belong) were not missed; its time is the time spent in its states (all
// its executions in the run).
struct SkillRun {
  std::string name;
  int version = 0;
  bool success = false;
  double time_s = 0.0;         // [s]
};
std::vector<SkillRun> SkillRunsOf(const std::vector<LibrarySkillUse>& uses, const RunResult& run);

// SkillLibrary::RecordRun for each skill that ran in each run. A cancelled run is skipped.
void RecordSkillRuns(SkillLibrary& library, const std::vector<LibrarySkillUse>& uses,
                     const std::vector<RunResult>& runs);

}  // namespace fc
