#pragma once
// The sensor skills of a project's program, each with the name its generated files carry and
// the project's bindings of its frames and tools (thesis 6.4: the engineering tool fills the
// skill's frames from the station).

#include <string>
#include <vector>

#include "backend/skills/program.h"

namespace fc::codegen {

using Binding = SkillBinding;

struct SkillInstance {
  const Instruction* instruction = nullptr;  // kind kSkill, in the project's program
  std::string name;       // unique in the project: the machine's name, "_2", "_3" on repeats
  const std::vector<Binding>& bindings() const { return instruction->bindings; }
};

// Every kSkill instruction in program order, those in parallel blocks' sequences (and in
// <if>s) included, with the bindings its <skill> element gave.
std::vector<SkillInstance> CollectSkills(const Project& project);

// The instance of instruction `in` (nullptr when it is not one of them).
const SkillInstance* FindSkill(const std::vector<SkillInstance>& skills, const Instruction* in);

}  // namespace fc::codegen
