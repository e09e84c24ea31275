#include "backend/library/assembly_planner.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "backend/library/skill_parameters.h"
#include "backend/library/station_capabilities.h"
#include "backend/skills/skill_spec.h"
#include "backend/skills/state_machine.h"
#include "station/errors.h"
#include "station/xml_util.h"

namespace fc {
namespace {

namespace fs = std::filesystem;
using xmlio::FormatNumber;
using xmlio::FormatPoseAttributes;

std::string Field(const AssemblyOperationSpec& op) { return "assembly/operation[" + op.id + "]"; }

// A part lies in a well-defined place (a tray, thesis 6.2) when its pose is known this well:
// what open parallel fingers closing on it centre (they open 10 mm wider than the part).
constexpr double kWellDefinedPosition = 0.005;                 // [m], each axis
constexpr double kWellDefinedAngle = 5.0 * std::numbers::pi / 180.0;  // [rad], each axis

// A position-based pick needs the moved part in a well-defined place; an InputError naming
// the part's line otherwise (a sensor-based pick, as the estop's nut push, is programmed by hand).
void CheckPickable(const StationModel& model, const AssemblyOperationSpec& op) {
  const PartSpec* part = model.FindPart(op.moved);
  if (part == nullptr || op.base == op.moved) return;
  const PoseUncertaintySpec& u = part->uncertainty;
  const double dx = u.xyz.cwiseAbs().maxCoeff(), da = u.rpy.cwiseAbs().maxCoeff();
  if (dx <= kWellDefinedPosition + 1e-12 && da <= kWellDefinedAngle + 1e-12) return;
  throw InputError(model.spec.source_file, part->line, "part[" + part->name + "]/uncertainty",
                   "operation " + op.id + " picks " + part->name + " by position, but it lies within +-" +
                       FormatNumber(dx * 1000.0) + " mm, +-" + FormatNumber(da * 180.0 / std::numbers::pi) +
                       " deg: a position-based pick needs a well-defined place (a tray: within +-" +
                       FormatNumber(kWellDefinedPosition * 1000.0) + " mm and +-" +
                       FormatNumber(kWellDefinedAngle * 180.0 / std::numbers::pi) + " deg)");
}

// Operations in an order that respects the partial order: an operation comes after the ones
// named in its `after`, after the one whose result is its base, and after the one that moved
// its base part; among the ready ones, document order.
std::vector<const AssemblyOperationSpec*> Order(const StationSpec& s) {
  const std::vector<AssemblyOperationSpec>& ops = s.assembly.operations;
  std::map<std::string, int> index;
  for (size_t i = 0; i < ops.size(); ++i) index[ops[i].id] = static_cast<int>(i);
  std::vector<std::set<int>> before(ops.size());
  for (size_t i = 0; i < ops.size(); ++i) {
    for (const std::string& a : ops[i].after) {
      const auto it = index.find(a);
      if (it == index.end())
        throw InputError(s.source_file, ops[i].line, Field(ops[i]) + "/@after",
                         "no operation named '" + a + "'");
      before[i].insert(it->second);
    }
    for (size_t j = 0; j < ops.size(); ++j)
      if (j != i && (ops[j].result == ops[i].base || ops[j].moved == ops[i].base))
        before[i].insert(static_cast<int>(j));
  }
  std::vector<const AssemblyOperationSpec*> order;
  std::vector<bool> done(ops.size(), false);
  while (order.size() < ops.size()) {
    bool progress = false;
    for (size_t i = 0; i < ops.size(); ++i) {
      if (done[i]) continue;
      bool ready = true;
      for (int j : before[i]) ready &= done[j];
      if (!ready) continue;
      done[i] = true;
      order.push_back(&ops[i]);
      progress = true;
      break;
    }
    if (!progress) {
      for (size_t i = 0; i < ops.size(); ++i)
        if (!done[i])
          throw InputError(s.source_file, ops[i].line, Field(ops[i]),
                           "the operations' order has a cycle through '" + ops[i].id + "'");
    }
  }
  return order;
}

// The skill's frame and tool ids, as its states and chains use them.
void SkillIds(const StateMachine& sm, std::set<std::string>* frames, std::set<std::string>* tools) {
  for (const SkillState& st : sm.states) {
    if (!st.motionframe.empty()) frames->insert(st.motionframe);
    if (!st.tool.empty()) tools->insert(st.tool);
  }
}

StateMachine ParseRecord(const SkillRecord& r) {
  const std::string label = "library skill " + r.name + "@" + std::to_string(r.version);
  if (r.format == kFormatForcecellSkill) return ParseStateMachineSkill(r.specification, label);
  SkillParseResult p = ParseSkillSpecString(r.specification, label);
  if (!p.spec) throw InputError(label, 0, "specification", "does not parse");
  return GenerateStateMachine(*p.spec);
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

void WriteAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw InputError(tmp.string(), 0, "", "cannot write");
    f << text;
    if (!f) throw InputError(tmp.string(), 0, "", "write failed");
  }
  fs::rename(tmp, path);
}

// The named skill of an operation, checked against the station.
SkillRecord NamedSkill(const StationModel& model, const StationCapabilities& caps, SkillLibrary& library,
                       const AssemblyOperationSpec& op) {
  const std::string& file = model.spec.source_file;
  const std::string f = Field(op);
  const std::optional<SkillRecord> rec = library.Find(op.skill, op.skill_version);
  if (!rec)
    throw InputError(file, op.line, f + "/skill/@name",
                     "no skill '" + op.skill + "'" +
                         (op.skill_version ? " version " + std::to_string(op.skill_version) : "") +
                         " in the library " + library.path());
  if (!CanRun(caps, rec->requirements))
    throw InputError(file, op.line, f + "/skill/@name",
                     "skill '" + op.skill + "' needs what this station lacks: " +
                         Join(UnmetRequirements(caps, rec->requirements)));
  if (ParseRecord(*rec).two_arm())
    throw InputError(file, op.line, f + "/skill/@name",
                     "'" + op.skill + "' is a two-arm skill: not supported in assembly operations yet");
  return *rec;
}

// Why `r` cannot make the operation's mating here ("" : it can): one arm, the station can run
// it, and its frames and tools bind (the explicit binds, or one frame and one tool).
std::string Unfit(const SkillRecord& r, const StationCapabilities& caps, const AssemblyOperationSpec& op) {
  if (!CanRun(caps, r.requirements)) return Join(UnmetRequirements(caps, r.requirements));
  const StateMachine sm = ParseRecord(r);
  if (sm.two_arm()) return "a two-arm skill";
  std::set<std::string> frames, tools;
  SkillIds(sm, &frames, &tools);
  if (op.binds.empty())
    return frames.size() == 1 && tools.size() == 1 ? "" : "several frames or tools: bind them";
  for (const AssemblyBindSpec& b : op.binds)
    if (b.frame.empty() ? !tools.count(b.tool) : !frames.count(b.frame))
      return "has no " + (b.frame.empty() ? "tool '" + b.tool : "frame '" + b.frame) + "'";
  return "";
}

// An operation without a named skill: the library's skills for its mating that this station
// can run (without a mating: an error offering them all); of several, the best proven one
// (success rate over its recorded runs, then more runs, then the name). The choice and the
// alternatives go into `notes`; none fits is an InputError that says why for each candidate.
SkillRecord ChooseSkill(const StationModel& model, const StationCapabilities& caps, SkillLibrary& library,
                        const AssemblyOperationSpec& op, std::vector<std::string>* notes) {
  const std::string& file = model.spec.source_file;
  const std::string f = Field(op);
  std::vector<SkillRecord> fit;
  std::vector<std::string> unfit;
  std::set<std::string> matings;
  for (SkillRecord& r : library.List()) {
    matings.insert(r.matings.begin(), r.matings.end());
    if (r.matings.empty()) continue;
    if (!op.mating.empty() && std::find(r.matings.begin(), r.matings.end(), op.mating) == r.matings.end()) continue;
    const std::string why = Unfit(r, caps, op);
    if (why.empty()) fit.push_back(std::move(r));
    else unfit.push_back(r.name + " v" + std::to_string(r.version) + " (" + why + ")");
  }
  if (op.mating.empty()) {
    // Which mating the operation makes is the user's to say (thesis 6.2): the choice offered.
    std::vector<std::string> offer;
    for (const SkillRecord& r : fit) offer.push_back(r.name + " (" + JoinWords(r.matings) + ")");
    throw InputError(file, op.line, f + "/skill",
                     "name the skill, or the operation's mating= to choose one by; assembly skills this station (" +
                         Describe(caps) + ") can run: " + (offer.empty() ? std::string("none") : Join(offer)));
  }
  const std::string what = "skill for mating '" + op.mating + "'";
  if (fit.empty()) {
    if (unfit.empty())
      throw InputError(file, op.line, f + "/@mating",
                       "the library " + library.path() + " has no " + what + " (matings it has: " +
                           Join({matings.begin(), matings.end()}) + ")");
    throw InputError(file, op.line, f + "/skill", "no " + what + " fits this station (" + Describe(caps) + "): " + Join(unfit));
  }
  std::stable_sort(fit.begin(), fit.end(), [](const SkillRecord& a, const SkillRecord& b) {
    const bool ra = a.provenance.runs > 0, rb = b.provenance.runs > 0;
    if (ra != rb) return ra;
    if (a.success_rate() != b.success_rate()) return a.success_rate() > b.success_rate();
    if (a.provenance.runs != b.provenance.runs) return a.provenance.runs > b.provenance.runs;
    return a.name < b.name;
  });
  const SkillRecord& c = fit.front();
  std::string note = op.id + ": chose " + c.name + " v" + std::to_string(c.version) + " from the library for mating " + op.mating;
  if (c.provenance.runs > 0)
    note += " (" + std::to_string(c.provenance.successes) + "/" + std::to_string(c.provenance.runs) + " runs succeeded)";
  if (fit.size() > 1) {
    std::vector<std::string> others;
    for (size_t i = 1; i < fit.size(); ++i) others.push_back(fit[i].name + " v" + std::to_string(fit[i].version));
    note += "; also runnable: " + Join(others) + " (name one in <skill name=...> to pin it)";
  }
  notes->push_back(note);
  return c;
}

std::vector<ParameterValue> ParamValues(const AssemblyOperationSpec& op) {
  std::vector<ParameterValue> v;
  for (const AssemblyParamSpec& p : op.params) v.push_back({p.name, p.value, p.line});
  return v;
}

// The station's only force sensor (or estimator), for an operation that names none.
std::string OnlySensor(const StationSpec& in, const AssemblyOperationSpec& op) {
  std::vector<std::string> names;
  for (const SensorSpec& s : in.sensors) names.push_back(s.name);
  for (const ForceEstimatorSpec& e : in.force_estimators) names.push_back(e.name);
  if (names.size() != 1)
    throw InputError(in.source_file, op.line, Field(op) + "/skill/@sensor",
                     names.empty() ? std::string("the station has no force sensor for the skill")
                                   : "name the sensor: the station has " + Join(names));
  return names.front();
}

}  // namespace

AssemblyPlan PlanAssembly(const StationModel& model, SkillLibrary& library, const std::string& name) {
  const StationSpec& in = model.spec;
  const std::string& file = in.source_file;
  if (in.assembly.Empty())
    throw InputError(file, in.assembly.line, "assembly", "the station has no assembly operations");
  AssemblyPlan plan;
  plan.name = name;
  plan.station = in;
  plan.station.assembly = AssemblySpec();  // the generated project runs its program
  const StationCapabilities caps = DeriveCapabilities(in);
  std::map<std::string, std::string> skill_file_of;  // "name@version" -> file
  std::ostringstream program, success;

  auto add_frame = [&](const std::string& frame, const std::string& attached, const Isometry3& X) {
    FrameSpec f;
    f.name = frame;
    f.attached_to = attached;
    f.X_AF = X;
    plan.station.frames.push_back(f);
  };
  auto translate = [](double x, double y, double z) {
    Isometry3 X = Isometry3::Identity();
    X.translation() = Vector3(x, y, z);
    return X;
  };

  // Where the parts earlier operations moved are now (nominally): part -> (the frame it was
  // put at, its pose relative to that frame). Frames on them are re-expressed from there.
  std::map<std::string, std::pair<std::string, Isometry3>> assembled;
  // A frame as the plan must use it: itself, or, on a moved part, a generated frame attached
  // where that part now is.
  auto placed = [&](const std::string& frame, const std::string& op_id) -> std::string {
    Isometry3 X_P_F = Isometry3::Identity();
    const FrameSpec* fr = model.FindFrame(frame);
    while (fr != nullptr && model.FindFrame(fr->attached_to) != nullptr) {
      X_P_F = fr->X_AF * X_P_F;
      fr = model.FindFrame(fr->attached_to);
    }
    if (fr == nullptr) return frame;
    const auto it = assembled.find(fr->attached_to);
    if (it == assembled.end()) return frame;
    X_P_F = fr->X_AF * X_P_F;
    const std::string name = "gen_" + op_id + "_" + frame;
    for (const FrameSpec& g : plan.station.frames)
      if (g.name == name) return name;
    add_frame(name, it->second.first, it->second.second * X_P_F);
    return name;
  };

  for (const AssemblyOperationSpec* opp : Order(in)) {
    const AssemblyOperationSpec& op = *opp;
    const std::string f = Field(op);
    CheckPickable(model, op);
    plan.order.push_back(op.id);
    const std::string target = placed(op.target_frame, op.id);
    const AssemblyGraspSpec* grasp = nullptr;
    for (const AssemblyGraspSpec& g : in.assembly.grasps)
      if (g.part == op.moved) grasp = &g;
    const ToolSpec& tool = *model.FindTool(grasp->tool);
    const std::string arm = tool.robot + "/" + tool.arm;
    const FrameSpec& grasp_frame = *model.FindFrame(grasp->frame);
    const FrameSpec& part_frame = *model.FindFrame(op.part_frame);

    // The skill: the operation's, or chosen from the library for its mating; runnable here.
    const SkillRecord rec = op.skill.empty() ? ChooseSkill(model, caps, library, op, &plan.notes)
                                             : NamedSkill(model, caps, library, op);
    const StateMachine sm = ParseRecord(rec);
    const std::string skill_name = rec.name;
    plan.skill_of.emplace_back(rec.name, rec.version);
    // Its parameters set by value (a copy per operation that sets any).
    const std::string text = ApplyParameters(rec, ParamValues(op), file, f + "/skill");
    const std::string key = rec.name + "@" + std::to_string(rec.version) + (op.params.empty() ? "" : "#" + op.id);
    if (!skill_file_of.count(key)) {
      const std::string sf = rec.name + (rec.version > 1 ? "_v" + std::to_string(rec.version) : "") +
                             (op.params.empty() ? "" : "_" + op.id) + ".xml";
      skill_file_of[key] = sf;
      plan.skill_files.emplace_back(sf, text);
      const std::pair<std::string, int> used(rec.name, rec.version);
      if (std::find(plan.skills.begin(), plan.skills.end(), used) == plan.skills.end()) plan.skills.push_back(used);
    }
    // The sensor: the operation's, or the station's only one.
    const std::string sensor = op.sensor.empty() ? OnlySensor(in, op) : op.sensor;

    // Bindings: explicit ones, else the skill's only frame to the relation's target and its
    // only tool to the relation's frame on the held part.
    std::set<std::string> frame_ids, tool_ids;
    SkillIds(sm, &frame_ids, &tool_ids);
    std::vector<AssemblyBindSpec> binds = op.binds;
    if (binds.empty()) {
      if (frame_ids.size() != 1 || tool_ids.size() != 1)
        throw InputError(file, op.line, f + "/skill/bind",
                         "skill '" + skill_name + "' has frames {" +
                             Join({frame_ids.begin(), frame_ids.end()}) + "} and tools {" +
                             Join({tool_ids.begin(), tool_ids.end()}) + "}: bind them");
      AssemblyBindSpec bf, bt;
      bf.frame = *frame_ids.begin();
      bf.to = op.target_frame;  // placed() below
      bt.tool = *tool_ids.begin();
      bt.part_frame = op.part_frame;
      binds = {bf, bt};
    }
    std::ostringstream bind_xml;
    for (const AssemblyBindSpec& b : binds) {
      if (!b.frame.empty()) {
        if (!frame_ids.count(b.frame))
          throw InputError(file, b.line ? b.line : op.line, f + "/skill/bind/@frame",
                           "skill '" + skill_name + "' has no frame '" + b.frame + "'");
        bind_xml << "      <bind frame=\"" << b.frame << "\" to=\"" << placed(b.to, op.id) << "\"/>\n";
        continue;
      }
      if (!tool_ids.count(b.tool))
        throw InputError(file, b.line ? b.line : op.line, f + "/skill/bind/@tool",
                         "skill '" + skill_name + "' has no tool '" + b.tool + "'");
      std::string to = b.to;
      if (!b.part_frame.empty()) {
        // A tool at a frame on the held part: flange -> TCP -> (grasp)^-1 -> the part frame
        // (thesis 6.4: the tool transformation from the station).
        const FrameSpec& pf = *model.FindFrame(b.part_frame);
        ToolSpec t = tool;
        t.name = "gen_" + op.id + "_" + b.tool;
        t.X_ET = tool.X_ET * grasp_frame.X_AF.inverse() * pf.X_AF;
        t.line = 0;
        plan.station.tools.push_back(t);
        to = t.name;
      }
      bind_xml << "      <bind tool=\"" << b.tool << "\" to=\"" << to << "\"/>\n";
    }

    // Generated frames: above the grasp, the skill's start (the part's frame at the target,
    // shifted by start_offset in the target's axes) and above it, the retract.
    const std::string above = "gen_" + op.id + "_above_" + op.moved;
    add_frame(above, grasp->frame, translate(0, 0, -grasp->approach));
    std::string start = op.start.empty() ? "" : placed(op.start, op.id);
    if (start.empty()) {
      start = "gen_" + op.id + "_start";
      const Vector3& o = op.start_offset;
      add_frame(start, target,
                translate(o.x(), o.y(), o.z()) * part_frame.X_AF.inverse() * grasp_frame.X_AF);
    }
    const std::string start_above = "gen_" + op.id + "_start_above";
    add_frame(start_above, start, translate(0, 0, -0.04));
    std::string retract = op.retract.empty() ? "" : placed(op.retract, op.id);
    if (retract.empty()) {
      retract = "gen_" + op.id + "_retract";
      add_frame(retract, start, translate(0, 0, -0.06));
    }

    const std::string a = "arm=\"" + arm + "\"", t = "tool=\"" + grasp->tool + "\"";
    program << "    <!-- " << op.id << ": " << op.moved << " onto " << op.base << " ("
            << op.part_frame << " = " << op.target_frame << ") -->\n"
            << "    <movej " << a << " target=\"" << above << "\" " << t << " speed=\"0.5\"/>\n"
            << "    <movel " << a << " target=\"" << grasp->frame << "\" " << t << " speed=\"0.1\"/>\n"
            << "    <grip " << a << " part=\"" << op.moved << "\"/>\n"
            << "    <movel " << a << " target=\"" << above << "\" " << t << " speed=\"0.15\"/>\n"
            << "    <movel " << a << " target=\"" << start_above << "\" " << t << " speed=\"0.3\"/>\n"
            << "    <movel " << a << " target=\"" << start << "\" " << t << " speed=\"0.1\"/>\n"
            << "    <skill " << a << " file=\"skills/" << skill_file_of[key] << "\" sensor=\""
            << sensor << "\">\n"
            << bind_xml.str() << "    </skill>\n"
            << "    <release " << a << "/>\n"
            << "    <movel " << a << " target=\"" << retract << "\" " << t << " speed=\"0.1\"/>\n";
    success << "    <pose part_frame=\"" << op.part_frame << "\" target_frame=\"" << op.target_frame
            << "\" tolerance=\"" << FormatNumber(op.tolerance) << "\"/>\n";
    plan.steps.push_back(op.id + ": pick " + op.moved + " (position), move to " + start +
                         " (position), " + rec.name + " v" + std::to_string(rec.version) +
                         " (sensor skill, " + sensor + "), release, retract (position)");
    // Where the moved part is now: its relation frame at the target.
    assembled[op.moved] = {target, part_frame.X_AF.inverse()};
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<!-- Generated by forcecell plan from the assembly graph of " << file << " -->\n"
    << "<project version=\"1\" name=\"" << name << "\">\n"
    << "  <description>Generated from the assembly graph of the station (product "
    << in.assembly.product << "): " << Join(plan.order) << ".</description>\n"
    << "  <station file=\"station.xml\"/>\n  <program>\n"
    << program.str() << "  </program>\n  <success>\n"
    << success.str() << "  </success>\n</project>\n";
  plan.project_xml = x.str();
  return plan;
}

std::string WriteAssemblyPlan(const AssemblyPlan& plan, const std::string& dir) {
  const fs::path d(dir);
  fs::create_directories(d / "skills");
  WriteAtomically(d / "station.xml", "<?xml version=\"1.0\"?>\n" + WriteStationSpec(plan.station));
  for (const auto& [file, text] : plan.skill_files) WriteAtomically(d / "skills" / file, text);
  WriteAtomically(d / "project.xml", plan.project_xml);
  std::string seq;
  for (size_t i = 0; i < plan.steps.size(); ++i)
    seq += std::to_string(i + 1) + ". " + plan.steps[i] + "\n";
  WriteAtomically(d / "sequence.txt", seq);
  return d.string();
}

}  // namespace fc
