#include "backend/codegen/generate.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "backend/codegen/format.h"
#include "backend/codegen/program_xml.h"
#include "backend/codegen/rapid.h"
#include "backend/codegen/scxml.h"
#include "backend/codegen/skill_instances.h"
#include "backend/codegen/skill_spec_export.h"
#include "station/errors.h"

namespace fc::codegen {
namespace {

// WriteSkillSpec prints the shortest text that reads back as the same double, which turns
// metres times 1000 into 113.19999999999999; ten significant digits are 1e-7 mm here.
std::string TidyNumbers(const std::string& text) {
  static const std::regex long_number(R"(-?\d+\.\d{11,})");
  std::string out;
  auto last = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), long_number), end; it != end; ++it) {
    out.append(last, text.cbegin() + it->position());
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", std::stod(it->str()));
    out += std::string(buf) == "-0" ? "0" : buf;
    last = text.cbegin() + it->position() + it->length();
  }
  out.append(last, text.cend());
  return out;
}

}  // namespace

std::vector<GeneratedFile> GenerateCode(const Project& project) {
  const std::vector<SkillInstance> skills = CollectSkills(project);
  std::vector<GeneratedFile> files;
  std::ostringstream readme;
  readme << "forcecell generate: project " << project.name << " ("
         << RelativePath(project.file, project.folder) << ")\n\n"
         << "program.xml\n  the low-level program as the executor runs it: native instructions with\n"
         << "  resolved poses, each sensor skill's bound state machine between hand-overs\n";
  files.push_back({"program.xml", WriteProgramXml(project, skills)});
  std::ostringstream skipped;
  for (const SkillInstance& s : skills) {
    const StateMachine& sm = *s.instruction->skill;
    files.push_back({"skills/" + s.name + ".scxml", WriteScxml(sm, s.name)});
    readme << "skills/" << s.name << ".scxml\n  skill " << s.name << " ("
           << RelativePath(s.instruction->skill_file, project.folder) << "), " << sm.states.size()
           << " states, as W3C SCXML (ecmascript data model, event `sample`)\n";
    const SkillSpecExport e = ToSkillSpec(sm);
    if (e.spec) {
      files.push_back({"skills/" + s.name + ".skill.xml", TidyNumbers(WriteSkillSpec(*e.spec))});
      readme << "skills/" << s.name << ".skill.xml\n  the thesis' SkillSpecification (6.4) of "
             << s.name << " with its bound frames and tools (mm, mm/s, N)\n";
    } else {
      skipped << "skills/" << s.name << ".skill.xml\n  not generated: the SkillSpecification holds one "
              << "guarded motion per state, one force\n  threshold to the next; " << s.name
              << " is not that: " << e.why_not << "\n";
    }
  }
  for (RapidModule& m : WriteRapidModules(project, skills)) {
    readme << m.file << "\n  ABB RAPID module of task " << m.task << " (" << m.arm
           << "): the position-controlled part,\n  sensor skills as Skill_<name> hand-over stubs\n";
    files.push_back({m.file, std::move(m.text)});
  }
  if (!skipped.str().empty()) readme << "\nNot generated\n\n" << skipped.str();
  files.push_back({"README.txt", readme.str()});
  return files;
}

void WriteGeneratedFiles(const std::vector<GeneratedFile>& files, const std::string& out_dir) {
  namespace fs = std::filesystem;
  for (const GeneratedFile& f : files) {
    const fs::path path = fs::path(out_dir) / f.path;
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw InputError(path.parent_path().string(), 0, "--out", "cannot create the folder: " + ec.message());
    std::ofstream o(path, std::ios::binary);
    o << f.content;
    o.close();
    if (!o) throw InputError(path.string(), 0, "--out", "cannot write the file");
  }
}

}  // namespace fc::codegen
