#pragma once
// Shared by the codegen tests: stock projects and generated files by path.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "backend/codegen/generate.h"
#include "backend/skills/program.h"

namespace fc::codegen::test {

inline std::string StockProject(const std::string& name) {
  return std::string(FC_SOURCE_DIR) + "/projects/" + name;
}

inline std::vector<std::string> StockProjects() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(FC_SOURCE_DIR) + "/projects"))
    if (std::filesystem::exists(e.path() / "project.xml")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

inline const GeneratedFile* FindFile(const std::vector<GeneratedFile>& files, const std::string& path) {
  for (const GeneratedFile& f : files)
    if (f.path == path) return &f;
  return nullptr;
}

}  // namespace fc::codegen::test
