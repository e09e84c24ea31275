#include "backend/codegen/skill_instances.h"

#include <functional>
#include <map>

namespace fc::codegen {

std::vector<SkillInstance> CollectSkills(const Project& project) {
  std::vector<SkillInstance> out;
  std::map<std::string, int> seen;
  // in program order; a parallel block's one-arm skills sequence by sequence
  std::function<void(const std::vector<Instruction>&)> walk = [&](const std::vector<Instruction>& seq) {
    for (const Instruction& in : seq) {
      if (in.kind == Instruction::Kind::kParallel) {
        for (const std::vector<Instruction>& branch : in.branches) walk(branch);
        continue;
      }
      if (in.kind != Instruction::Kind::kSkill || !in.skill) continue;
      SkillInstance s;
      s.instruction = &in;
      const int n = ++seen[in.skill->name];
      s.name = n == 1 ? in.skill->name : in.skill->name + "_" + std::to_string(n);
      out.push_back(std::move(s));
    }
  };
  walk(project.program);
  return out;
}

const SkillInstance* FindSkill(const std::vector<SkillInstance>& skills, const Instruction* in) {
  for (const SkillInstance& s : skills)
    if (s.instruction == in) return &s;
  return nullptr;
}

}  // namespace fc::codegen
