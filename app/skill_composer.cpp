#include "app/skill_composer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <system_error>

#include "backend/library/skill_library.h"
#include "station/errors.h"
#include "station/xml_util.h"

namespace fc::studio {

namespace fs = std::filesystem;

namespace {

constexpr double kDefaultSpeed = 0.01;        // [m/s] a new action's search speed
constexpr double kDefaultRotSpeed = 5.0 * std::numbers::pi / 180.0;  // [rad/s] after switching to a rotation
constexpr double kDefaultThreshold = 5.0;     // [N]
constexpr double kDefaultTorqueThreshold = 0.5;  // [Nm]
constexpr double kDefaultForce = 5.0;         // [N] a new force constraint
constexpr double kDefaultM = 10.0;            // [kg] the stock z-controller (0.01 N s^2/mm)
constexpr double kDefaultD = 200.0;           // [N s/m] (0.2 N s/mm)

bool Rotational(MotionDir d) { return static_cast<int>(d) >= 3; }

const char* kOutput[6] = {"x", "y", "z", "rx", "ry", "rz"};

bool SamePose(const Isometry3& a, const Isometry3& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-12;
}

// Frames, tools and controllers of a state machine's states, or why they do not fit one
// declaration per id.
struct Declarations {
  std::vector<SkillFrameSpec> frames;
  std::vector<ToolTransformSpec> tools;
  std::vector<ImpedanceParamsSpec> controllers;
  std::vector<std::string> problems;
};

template <typename T>
T* FindId(std::vector<T>& v, const std::string& id) {
  for (T& x : v)
    if (x.id == id) return &x;
  return nullptr;
}

Declarations Collect(const StateMachine& sm) {
  Declarations d;
  for (const SkillState& s : sm.states) {
    if (SkillFrameSpec* f = FindId(d.frames, s.motionframe)) {
      if (!SamePose(f->X_RF, s.X_RF1))
        d.problems.push_back("frame '" + s.motionframe + "' has another pose in state '" + s.name + "'");
    } else {
      d.frames.push_back({s.motionframe, s.X_RF1, 0});
    }
    if (ToolTransformSpec* t = FindId(d.tools, s.tool)) {
      if (!SamePose(t->X_ET, s.X_ET))
        d.problems.push_back("tool '" + s.tool + "' has another pose in state '" + s.name + "'");
    } else {
      d.tools.push_back({s.tool, s.X_ET, 0});
    }
    for (int i = 0; i < 6; ++i) {
      const OutputSpec& o = s.outputs[i];
      if (o.kind != OutputSpec::Kind::kForce) continue;
      const bool known = std::any_of(d.controllers.begin(), d.controllers.end(),
                                     [&](const ImpedanceParamsSpec& c) { return c.M == o.M && c.D == o.D; });
      if (known) continue;
      std::string id = std::string(kOutput[i]) + "-controller";
      for (int k = 2; FindId(d.controllers, id) != nullptr; ++k)
        id = std::string(kOutput[i]) + "-controller-" + std::to_string(k);
      d.controllers.push_back({id, o.M, o.D, 0});
    }
  }
  return d;
}

}  // namespace

std::string ActionIdOfField(const std::string& field) {
  const std::string prefix = "Action[";
  if (field.rfind(prefix, 0) != 0) return "";
  const size_t close = field.find(']', prefix.size());
  if (close == std::string::npos) return "";
  return field.substr(prefix.size(), close - prefix.size());
}

std::vector<std::string> ReasonsNotGuardedMotions(const StateMachine& sm) {
  std::vector<std::string> why;
  if (sm.two_arm()) why.push_back("it is a two-arm skill (kinematic chains)");
  if (sm.level != ControlLevel::kVelocity) why.push_back("it runs at the acceleration level");
  if (sm.states.empty()) why.push_back("it has no states");
  for (size_t k = 0; k < sm.states.size(); ++k) {
    const SkillState& s = sm.states[k];
    const std::string st = "state '" + s.name + "'";
    if (!s.grippers.empty()) why.push_back(st + " gives gripper commands");
    if (s.tare) why.push_back(st + " re-biases the sensor (tare)");
    if (s.estimate_grasp) why.push_back(st + " estimates the grasp");
    if (s.has_orientation) why.push_back(st + " turns toward an orientation");
    if (!s.v_W_F1.isZero()) why.push_back(st + " has a moving frame");
    int search = -1, velocities = 0;
    for (int i = 0; i < 6; ++i) {
      const OutputSpec& o = s.outputs[i];
      switch (o.kind) {
        case OutputSpec::Kind::kVelocity:
          ++velocities;
          if (search < 0) search = i;
          if (o.learn) why.push_back(st + " learns its search speed");
          if (o.v_max > 0 || o.a_max > 0) why.push_back(st + " sets speed or acceleration limits");
          break;
        case OutputSpec::Kind::kPosition:
          why.push_back(st + " has a position constraint on " + kOutput[i]);
          break;
        case OutputSpec::Kind::kForce:
          if (o.v_max > 0) why.push_back(st + " limits the speed of its force constraint on " + kOutput[i]);
          break;
        case OutputSpec::Kind::kHold:
          break;
      }
    }
    if (velocities != 1)
      why.push_back(st + " has " + std::to_string(velocities) +
                    " velocity outputs (a guarded motion searches along exactly one)");
    if (s.transitions.size() != 1) {
      why.push_back(st + " has " + std::to_string(s.transitions.size()) +
                    " transitions (a guarded motion has one, its force threshold)");
      continue;
    }
    const Transition& t = s.transitions.front();
    const Condition& c = t.when;
    if (c.kind != Condition::Kind::kForce) {
      why.push_back(st + "'s transition fires on " + c.Describe() + ", not on a force threshold");
    } else {
      if (search >= 0 && c.output != search)
        why.push_back(st + "'s threshold is on " + kOutput[c.output] + ", not on its search direction " +
                      kOutput[search]);
      if (c.threshold == 0.0 || c.greater != (c.threshold > 0))
        why.push_back(st + "'s condition " + c.Describe() +
                      " has no thesis form (F >= a positive or F <= a negative threshold)");
    }
    if (!t.increments.empty()) why.push_back(st + " increments counters");
    const std::string next = k + 1 < sm.states.size() ? sm.states[k + 1].name : "done";
    if (t.target != next) {
      const int target = sm.FindState(t.target);
      if (target >= 0 && target <= static_cast<int>(k))
        why.push_back(st + " loops back to '" + t.target + "'");
      else
        why.push_back(st + " goes to '" + t.target + "' instead of " +
                      (next == "done" ? std::string("done") : "the next state '" + next + "'"));
    }
  }
  for (std::string& p : Collect(sm).problems) why.push_back(std::move(p));
  return why;
}

SkillSpec GuardedMotionsToSpec(const StateMachine& sm) {
  FC_DEMAND(ReasonsNotGuardedMotions(sm).empty());
  Declarations d = Collect(sm);
  SkillSpec spec;
  spec.source_file = sm.source_file;
  spec.force_limit = sm.force_limit;
  spec.frames = d.frames;
  spec.tools = d.tools;
  spec.controllers = d.controllers;
  for (const SkillState& s : sm.states) {
    ActionSpec a;
    a.id = s.name;
    a.tool = s.tool;
    a.timeout_s = s.timeout_s;
    for (int i = 0; i < 6; ++i) {
      const OutputSpec& o = s.outputs[i];
      if (o.kind == OutputSpec::Kind::kVelocity) {
        a.direction.motiondir = static_cast<MotionDir>(i);
        a.direction.search_velocity = o.value;
        a.direction.motionframe = s.motionframe;
      } else if (o.kind == OutputSpec::Kind::kForce) {
        ConstraintSpec c;
        c.type = "forcecontrolled";
        c.motionframe = s.motionframe;
        c.motiondir = static_cast<MotionDir>(i);
        c.value = o.value;
        for (const ImpedanceParamsSpec& p : d.controllers)
          if (p.M == o.M && p.D == o.D) c.controller_id = p.id;
        a.constraints.push_back(c);
      }
    }
    a.direction.threshold = s.transitions.front().when.threshold;
    spec.actions.push_back(std::move(a));
  }
  return spec;
}

// ---- the composer ---------------------------------------------------------------------

SkillComposer::SkillComposer(QObject* parent) : QObject(parent) { New(); }

void SkillComposer::New() {
  ComposedSkill doc;
  doc.spec.frames.push_back({"f1", Isometry3::Identity(), 0});
  doc.spec.tools.push_back({"tool1", Isometry3::Identity(), 0});
  Reset(std::move(doc), "");
}

void SkillComposer::Reset(ComposedSkill doc, std::string path) {
  undo_stack_.clear();
  doc_ = std::move(doc);
  path_ = std::move(path);
  Revalidate();
  undo_stack_.setClean();
  emit changed();
}

std::string SkillComposer::Label() const {
  return path_.empty() ? doc_.name + ".xml" : fs::path(path_).filename().string();
}

std::string SkillComposer::Xml() const { return WriteSkillSpec(doc_.spec); }

void SkillComposer::Revalidate() {
  messages_.clear();
  machine_.reset();
  const SkillParseResult r = ParseSkillSpecString(Xml(), Label());
  auto action_index = [&](const std::string& field) {
    const std::string id = ActionIdOfField(field);
    if (id.empty()) return -1;
    for (size_t i = 0; i < doc_.spec.actions.size(); ++i)
      if (doc_.spec.actions[i].id == id) return static_cast<int>(i);
    return -1;
  };
  for (const SkillDiagnostic& d : r.diagnostics)
    messages_.push_back({d.field, d.message, d.ToString(), action_index(d.field)});
  if (!r.spec) return;
  try {
    StateMachine sm = GenerateStateMachine(*r.spec);
    sm.name = doc_.name;
    sm.description = doc_.description;
    machine_ = std::move(sm);
  } catch (const InputError& e) {
    const std::string text = e.what();
    const std::string head = InputError::Format(e.file(), e.line(), e.field(), "");
    messages_.push_back({e.field(), text.substr(std::min(head.size(), text.size())), text,
                         action_index(e.field())});
  }
}

void SkillComposer::Apply(const ComposedSkill& doc) {
  doc_ = doc;
  Revalidate();
  emit changed();
}

EditResult SkillComposer::OpenXml(const std::string& xml, const std::string& file_label) {
  const std::string format = DetectSpecificationFormat(xml);
  ComposedSkill doc;
  doc.name = fs::path(file_label).stem().string();
  if (doc.name.empty()) doc.name = "composed_skill";
  if (format == kFormatSkillSpecification) {
    SkillParseResult r = ParseSkillSpecString(xml, file_label);
    if (!r.diagnostics.empty()) {
      std::string m = r.diagnostics.front().ToString();
      for (size_t i = 1; i < r.diagnostics.size(); ++i) m += "\n" + r.diagnostics[i].ToString();
      return EditResult::Error(m, r.diagnostics.front().field);
    }
    doc.spec = std::move(*r.spec);
    Reset(std::move(doc), "");
    return EditResult::Ok();
  }
  if (format == kFormatForcecellSkill) {
    StateMachine sm;
    try {
      sm = ParseStateMachineSkill(xml, file_label);
    } catch (const InputError& e) {
      return EditResult::Error(e.what(), e.field());
    }
    const std::vector<std::string> why = ReasonsNotGuardedMotions(sm);
    if (!why.empty()) {
      std::string m = file_label + ": too general for the skill composer, which edits a chain of "
                      "guarded motions (one search direction and one force threshold per state, "
                      "each leading to the next): ";
      for (size_t i = 0; i < why.size(); ++i) m += (i ? "; " : "") + why[i];
      return EditResult::Error(m);
    }
    if (!sm.name.empty()) doc.name = sm.name;
    doc.description = sm.description;
    doc.spec = GuardedMotionsToSpec(sm);
    doc.spec.source_file = file_label;
    // saving writes the thesis format, so it never goes over the <skill> file
    Reset(std::move(doc), "");
    return EditResult::Ok();
  }
  return EditResult::Error(file_label + ": neither a <SkillSpecification> nor a <skill> file");
}

EditResult SkillComposer::Open(const std::string& path) {
  std::string xml;
  try {
    xml = xmlio::ReadFile(path);
  } catch (const InputError& e) {
    return EditResult::Error(e.what(), e.field());
  }
  const EditResult r = OpenXml(xml, path);
  // a thesis file is saved back where it came from; a <skill> file never (another format)
  if (r.ok && DetectSpecificationFormat(xml) == kFormatSkillSpecification) {
    path_ = path;
    Revalidate();
    emit changed();
  }
  return r;
}

EditResult SkillComposer::SaveXml(const std::string& path) {
  if (!valid())
    return EditResult::Error("not saved: the skill has " + std::to_string(messages_.size()) +
                                 " problem(s), the first: " + messages_.front().text,
                             messages_.front().field);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << Xml();
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return EditResult::Error(path + ": cannot write " + tmp);
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return EditResult::Error(path + ": cannot replace the file (" + ec.message() + ")");
  }
  path_ = path;
  doc_.spec.source_file = path;
  undo_stack_.setClean();
  Revalidate();
  emit changed();
  return EditResult::Ok();
}

EditResult SkillComposer::AddToLibrary(SkillLibrary* library, const DeviceRequirements& requirements,
                                       int* version) {
  FC_DEMAND(library != nullptr);
  if (!valid())
    return EditResult::Error("not added: the skill has " + std::to_string(messages_.size()) +
                                 " problem(s), the first: " + messages_.front().text,
                             messages_.front().field);
  SkillRecord r;
  r.name = doc_.name;
  r.description = doc_.description;
  r.requirements = requirements;
  r.format = kFormatSkillSpecification;
  r.specification = Xml();
  const char* user = std::getenv("USER");
  r.provenance.author = user ? user : "";
  try {
    const int v = library->Add(r);
    if (version) *version = v;
  } catch (const InputError& e) {
    return EditResult::Error(e.what(), e.field());
  } catch (const std::exception& e) {
    return EditResult::Error(std::string("library ") + library->path() + ": " + e.what());
  }
  return EditResult::Ok();
}

// ---- edits ------------------------------------------------------------------------------

EditResult SkillComposer::Edit(const QString& text, ComposedSkill after) {
  if (after.name == doc_.name && after.description == doc_.description &&
      WriteSkillSpec(after.spec) == Xml())
    return EditResult::Ok();   // nothing changes: no command
  undo_stack_.push(new SkillEditCommand(this, text, doc_, std::move(after)));
  return EditResult::Ok();
}

std::string SkillComposer::FreshActionId(const std::string& stem) const {
  auto used = [&](const std::string& id) {
    return std::any_of(doc_.spec.actions.begin(), doc_.spec.actions.end(),
                       [&](const ActionSpec& a) { return a.id == id; });
  };
  std::string id = stem;
  for (int k = 2; used(id); ++k) id = stem + "-" + std::to_string(k);
  return id;
}

namespace {
EditResult BadIndex(const char* what, int index, size_t size) {
  return EditResult::Error(std::string("no ") + what + " " + std::to_string(index + 1) + " (there are " +
                           std::to_string(size) + ")");
}
QString Q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

EditResult SkillComposer::AddAction(ActionSpec a, int index) {
  ComposedSkill after = doc_;
  auto& actions = after.spec.actions;
  if (index < 0 || index > static_cast<int>(actions.size())) index = static_cast<int>(actions.size());
  if (a.id.empty()) {
    a.id = FreshActionId("z-search");
    a.tool = doc_.spec.tools.empty() ? "tool1" : doc_.spec.tools.front().id;
    a.direction.motionframe = doc_.spec.frames.empty() ? "f1" : doc_.spec.frames.front().id;
    a.direction.motiondir = MotionDir::kZ;
    a.direction.search_velocity = -kDefaultSpeed;
    a.direction.threshold = kDefaultThreshold;
  }
  const std::string id = a.id;
  actions.insert(actions.begin() + index, std::move(a));
  return Edit("Add action " + Q(id), std::move(after));
}

EditResult SkillComposer::RemoveAction(int index) {
  if (index < 0 || index >= static_cast<int>(doc_.spec.actions.size()))
    return BadIndex("action", index, doc_.spec.actions.size());
  ComposedSkill after = doc_;
  const std::string id = after.spec.actions[index].id;
  after.spec.actions.erase(after.spec.actions.begin() + index);
  return Edit("Remove action " + Q(id), std::move(after));
}

EditResult SkillComposer::MoveAction(int from, int to) {
  const int n = static_cast<int>(doc_.spec.actions.size());
  if (from < 0 || from >= n) return BadIndex("action", from, doc_.spec.actions.size());
  if (to < 0 || to >= n) return BadIndex("action", to, doc_.spec.actions.size());
  if (from == to) return EditResult::Ok();
  ComposedSkill after = doc_;
  auto& v = after.spec.actions;
  ActionSpec a = v[from];
  v.erase(v.begin() + from);
  v.insert(v.begin() + to, std::move(a));
  return Edit("Move action " + Q(doc_.spec.actions[from].id) + (to < from ? " up" : " down"), std::move(after));
}

EditResult SkillComposer::SetAction(int index, const ActionSpec& a) {
  if (index < 0 || index >= static_cast<int>(doc_.spec.actions.size()))
    return BadIndex("action", index, doc_.spec.actions.size());
  ComposedSkill after = doc_;
  after.spec.actions[index] = a;
  return Edit("Edit action " + Q(a.id), std::move(after));
}

EditResult SkillComposer::SetSearch(int index, MotionDir dir, int sign) {
  if (index < 0 || index >= static_cast<int>(doc_.spec.actions.size()))
    return BadIndex("action", index, doc_.spec.actions.size());
  ActionSpec a = doc_.spec.actions[index];
  DirectionSpec& d = a.direction;
  const int old_sign = d.search_velocity < 0 ? -1 : 1;
  const int new_sign = sign < 0 ? -1 : 1;
  if (Rotational(dir) != Rotational(d.motiondir)) {
    // m/s and rad/s, N and Nm do not carry over: the defaults of the new kind
    d.search_velocity = Rotational(dir) ? kDefaultRotSpeed : kDefaultSpeed;
    d.threshold = -old_sign * (Rotational(dir) ? kDefaultTorqueThreshold : kDefaultThreshold);
  }
  // the threshold keeps its relation to the motion (a contact pushes back against it)
  if (new_sign != old_sign) d.threshold = -d.threshold;
  d.search_velocity = new_sign * std::abs(d.search_velocity);
  d.motiondir = dir;
  ComposedSkill after = doc_;
  after.spec.actions[index] = a;
  return Edit("Search " + Q(a.id) + " in " + (new_sign < 0 ? "-" : "+") + ToString(dir), std::move(after));
}

EditResult SkillComposer::AddConstraint(int index) {
  if (index < 0 || index >= static_cast<int>(doc_.spec.actions.size()))
    return BadIndex("action", index, doc_.spec.actions.size());
  ComposedSkill after = doc_;
  ActionSpec& a = after.spec.actions[index];
  std::set<int> used = {static_cast<int>(a.direction.motiondir)};
  for (const ConstraintSpec& c : a.constraints) used.insert(static_cast<int>(c.motiondir));
  int free = -1;   // z first: the usual pressing direction, then y, then x
  for (int i : {2, 1, 0})
    if (!used.count(i)) {
      free = i;
      break;
    }
  if (free < 0)
    return EditResult::Error("action " + a.id + " has no free translational direction for a force constraint",
                             "Action[" + a.id + "]/Constraint");
  ConstraintSpec c;
  c.type = "forcecontrolled";
  c.motionframe = a.direction.motionframe;
  c.motiondir = static_cast<MotionDir>(free);
  c.value = kDefaultForce;
  if (after.spec.controllers.empty())
    after.spec.controllers.push_back({std::string(kOutput[free]) + "-controller", kDefaultM, kDefaultD, 0});
  c.controller_id = after.spec.controllers.front().id;
  a.constraints.push_back(c);
  const QString what = "Add force constraint to " + Q(a.id);
  return Edit(what, std::move(after));
}

EditResult SkillComposer::RemoveConstraint(int index, int constraint) {
  if (index < 0 || index >= static_cast<int>(doc_.spec.actions.size()))
    return BadIndex("action", index, doc_.spec.actions.size());
  ComposedSkill after = doc_;
  ActionSpec& a = after.spec.actions[index];
  if (constraint < 0 || constraint >= static_cast<int>(a.constraints.size()))
    return BadIndex("constraint", constraint, a.constraints.size());
  a.constraints.erase(a.constraints.begin() + constraint);
  const QString what = "Remove force constraint of " + Q(a.id);
  return Edit(what, std::move(after));
}

namespace {
template <typename T>
void Upsert(std::vector<T>& v, const T& item) {
  for (T& x : v)
    if (x.id == item.id) {
      x = item;
      return;
    }
  v.push_back(item);
}
template <typename T>
bool EraseId(std::vector<T>& v, const std::string& id) {
  const auto it = std::find_if(v.begin(), v.end(), [&](const T& x) { return x.id == id; });
  if (it == v.end()) return false;
  v.erase(it);
  return true;
}
}  // namespace

EditResult SkillComposer::SetFrame(const SkillFrameSpec& f) {
  ComposedSkill after = doc_;
  Upsert(after.spec.frames, f);
  return Edit("Set frame " + Q(f.id), std::move(after));
}
EditResult SkillComposer::SetTool(const ToolTransformSpec& t) {
  ComposedSkill after = doc_;
  Upsert(after.spec.tools, t);
  return Edit("Set tool " + Q(t.id), std::move(after));
}
EditResult SkillComposer::SetController(const ImpedanceParamsSpec& c) {
  ComposedSkill after = doc_;
  Upsert(after.spec.controllers, c);
  return Edit("Set controller " + Q(c.id), std::move(after));
}
EditResult SkillComposer::RemoveFrame(const std::string& id) {
  ComposedSkill after = doc_;
  if (!EraseId(after.spec.frames, id)) return EditResult::Error("no frame '" + id + "'");
  return Edit("Remove frame " + Q(id), std::move(after));
}
EditResult SkillComposer::RemoveTool(const std::string& id) {
  ComposedSkill after = doc_;
  if (!EraseId(after.spec.tools, id)) return EditResult::Error("no tool '" + id + "'");
  return Edit("Remove tool " + Q(id), std::move(after));
}
EditResult SkillComposer::RemoveController(const std::string& id) {
  ComposedSkill after = doc_;
  if (!EraseId(after.spec.controllers, id)) return EditResult::Error("no controller '" + id + "'");
  return Edit("Remove controller " + Q(id), std::move(after));
}
EditResult SkillComposer::SetName(const std::string& name) {
  ComposedSkill after = doc_;
  after.name = name;
  return Edit("Rename skill to " + Q(name), std::move(after));
}
EditResult SkillComposer::SetDescription(const std::string& description) {
  ComposedSkill after = doc_;
  after.description = description;
  return Edit("Edit description", std::move(after));
}

SkillEditCommand::SkillEditCommand(SkillComposer* composer, const QString& text, ComposedSkill before,
                                   ComposedSkill after)
    : QUndoCommand(text), composer_(composer), before_(std::move(before)), after_(std::move(after)) {}

void SkillEditCommand::undo() { composer_->Apply(before_); }
void SkillEditCommand::redo() { composer_->Apply(after_); }

}  // namespace fc::studio
