#include "backend/service/project_source.h"

#include <cstdio>
#include <filesystem>

#include "backend/library/assembly_planner.h"
#include "backend/library/skill_provenance.h"
#include "station/errors.h"

namespace fc {
namespace {
namespace fs = std::filesystem;
}  // namespace

bool IsGraphOnlyFolder(const std::string& path) {
  const fs::path dir(path);
  return fs::is_directory(dir) && !fs::exists(dir / "project.xml") && fs::exists(dir / "station.xml");
}

ProjectSource PlanIfGraphOnly(const std::string& path, SkillLibrary& library,
                              const std::string& planned_dir) {
  ProjectSource src;
  src.path = path;
  if (!IsGraphOnlyFolder(path)) return src;
  const std::string station_file = (fs::path(path) / "station.xml").string();
  const StationModel station = CompileStation(LoadStationSpec(station_file));
  if (station.spec.assembly.Empty())
    throw InputError(station_file, 0, "assembly",
                     "no project.xml beside it and no <assembly> to plan one from");
  const AssemblyPlan plan = PlanAssembly(station, library, fs::path(path).filename().string());
  src.path = WriteAssemblyPlan(plan, planned_dir);
  src.planned = true;
  src.sequence = plan.steps;
  src.notes = plan.notes;
  return src;
}

std::vector<std::string> RecordProvenance(SkillLibrary& library, const Project& project,
                                          const std::vector<RunResult>& runs) {
  const std::vector<LibrarySkillUse> uses = LibrarySkillsOf(project, library);
  RecordSkillRuns(library, uses, runs);
  std::vector<std::string> lines;
  for (const LibrarySkillUse& u : uses) {
    const SkillRecord r = library.Show(u.name, u.version);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s v%d: %d run%s, %.0f %% succeeded, mean %.2f s in the skill",
                  r.name.c_str(), r.version, r.provenance.runs, r.provenance.runs == 1 ? "" : "s",
                  100.0 * r.success_rate(), r.provenance.mean_cycle_time_s);
    lines.push_back(buf);
  }
  return lines;
}

}  // namespace fc
