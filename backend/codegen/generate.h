#pragma once
// `forcecell generate`: a project's low-level program and its exports (thesis 6.3-6.4).
//
//   program.xml              the program as the executor runs it, frames resolved
//   skills/<name>.scxml      each sensor skill's state machine (W3C SCXML, QtScxml runs it)
//   skills/<name>.skill.xml  the thesis' SkillSpecification, for guarded-motion sequences
//   rapid/<task>/<project>.mod  ABB RAPID, one module per arm task
//   README.txt               what was generated, and what not and why

#include <string>
#include <vector>

#include "backend/skills/program.h"

namespace fc::codegen {

struct GeneratedFile {
  std::string path;     // relative to the output folder, '/'-separated
  std::string content;
};

std::vector<GeneratedFile> GenerateCode(const Project& project);

// Writes the files below out_dir (created as needed); an unwritable place is an InputError
// naming the path.
void WriteGeneratedFiles(const std::vector<GeneratedFile>& files, const std::string& out_dir);

}  // namespace fc::codegen
