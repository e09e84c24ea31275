#include "backend/library/skill_provenance.h"

#include <algorithm>
#include <filesystem>

#include "station/xml_util.h"

namespace fc {
namespace {

void CollectSkills(const std::vector<Instruction>& program, std::vector<const Instruction*>* out) {
  for (const Instruction& in : program) {
    if (in.kind == Instruction::Kind::kSkill) out->push_back(&in);
    for (const std::vector<Instruction>& branch : in.branches) CollectSkills(branch, out);
  }
}

}  // namespace

std::vector<LibrarySkillUse> LibrarySkillsOf(const Project& project, SkillLibrary& library) {
  std::vector<const Instruction*> skills;
  CollectSkills(project.program, &skills);
  std::vector<LibrarySkillUse> uses;
  for (const Instruction* in : skills) {
    const std::string text = xmlio::ReadFile(in->skill_file);
    for (const SkillRecord& r : library.WithSpecification(text)) {
      const bool seen = std::any_of(uses.begin(), uses.end(), [&](const LibrarySkillUse& u) {
        return u.name == r.name && u.version == r.version;
      });
      if (!seen) uses.push_back({r.name, r.version, in->skill->name});
    }
  }
  return uses;
}

std::vector<SkillRun> SkillRunsOf(const std::vector<LibrarySkillUse>& uses, const RunResult& run) {
  // the state the run failed in: its last step (a failing run ends where it failed)
  const StepRecord* failed_in = !run.success && !run.steps.empty() ? &run.steps.back() : nullptr;
  const bool missed = std::any_of(run.criteria.begin(), run.criteria.end(), [](const CriterionResult& c) { return !c.ok; });
  std::vector<SkillRun> out;
  for (const LibrarySkillUse& u : uses) {
    SkillRun s{u.name, u.version, false, 0.0};
    bool ran = false, failed = false;
    for (const StepRecord& st : run.steps) {
      if (st.kind != "skill" || st.skill != u.state_machine) continue;
      ran = true;
      s.time_s += std::max(0.0, st.t_end - st.t_start);
      failed |= &st == failed_in;
    }
    if (!ran) continue;
    s.success = !failed && !missed;
    out.push_back(s);
  }
  return out;
}

void RecordSkillRuns(SkillLibrary& library, const std::vector<LibrarySkillUse>& uses,
                     const std::vector<RunResult>& runs) {
  for (const RunResult& r : runs) {
    if (r.outcome == "cancelled") continue;
    for (const SkillRun& s : SkillRunsOf(uses, r)) library.RecordRun(s.name, s.version, s.success, s.time_s);
  }
}

}  // namespace fc
