#include "app/studio_document.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "station/errors.h"

namespace fc::studio {
namespace fs = std::filesystem;

namespace {

// The station file a project.xml names, and the project's name ("" when it has none).
void ReadProjectFile(const std::string& project_xml, std::string* station_file, std::string* name) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(project_xml.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(project_xml, doc.ErrorLineNum(), "", doc.ErrorStr() ? doc.ErrorStr() : "cannot read");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "project")
    throw InputError(project_xml, 1, "project", "expected a <project> root element");
  if (const char* n = root->Attribute("name")) *name = n;
  const tinyxml2::XMLElement* st = root->FirstChildElement("station");
  if (st == nullptr || st->Attribute("file") == nullptr)
    throw InputError(project_xml, root->GetLineNum(), "project/station/@file", "missing");
  *station_file = st->Attribute("file");
}

FrameSpec* FindFrame(StationSpec* s, const std::string& name) {
  for (FrameSpec& f : s->frames)
    if (f.name == name) return &f;
  throw InputError(s->source_file, 0, "frame", "no frame named '" + name + "'");
}

}  // namespace

Vector3 RotationToRpy(const Matrix3& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p
  const double p = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1.0 - 1e-12)  // gimbal lock: put all of the z turn into yaw
    return Vector3(0.0, p, std::atan2(-R(0, 1), R(1, 1)));
  return Vector3(std::atan2(R(2, 1), R(2, 2)), p, std::atan2(R(1, 0), R(0, 0)));
}

StationModel ValidateStationSpec(const StationSpec& spec) {
  // compiled as it is first, so that messages carry the lines of the file it was loaded
  // from; then the checks only the parser makes (duplicate names, value ranges) on the text
  // a save would write (their lines are that text's)
  StationModel model = CompileStation(spec);
  const std::string base = spec.source_file.empty() ? fs::current_path().string()
                                                    : fs::path(spec.source_file).parent_path().string();
  ParseStationSpec(WriteStationSpec(spec), spec.source_file, base);
  return model;
}

// ---- StudioDocument -------------------------------------------------------------------

StudioDocument::StudioDocument(QObject* parent) : QObject(parent) {
  connect(&undo_stack_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit dirtyChanged(!clean); });
  New();
}

void StudioDocument::Reset(StationSpec spec, std::shared_ptr<const StationModel> model,
                           std::string station_path, std::string project_folder) {
  undo_stack_.clear();
  spec_ = std::move(spec);
  model_ = std::move(model);
  station_path_ = std::move(station_path);
  project_folder_ = std::move(project_folder);
  undo_stack_.setClean();
  emit changed();
  emit dirtyChanged(false);
}

void StudioDocument::New() {
  StationSpec spec;
  spec.source_file = "untitled/station.xml";
  auto model = std::make_shared<const StationModel>(CompileStation(spec));
  Reset(std::move(spec), std::move(model), "", "");
}

EditResult StudioDocument::Open(const std::string& path) {
  try {
    if (!fs::exists(path)) throw InputError(path, 0, "", "no such file or folder");
    std::string station_path = path, folder;
    fs::path p(path);
    if (fs::is_directory(p)) p /= "project.xml";
    if (p.filename() == "project.xml") {
      std::string station_file, name;
      ReadProjectFile(p.string(), &station_file, &name);
      folder = fs::absolute(p.parent_path()).lexically_normal().string();
      station_path = (fs::path(folder) / station_file).lexically_normal().string();
    } else {
      station_path = fs::absolute(p).lexically_normal().string();
    }
    StationSpec spec = LoadStationSpec(station_path);
    auto model = std::make_shared<const StationModel>(CompileStation(spec));
    Reset(std::move(spec), std::move(model), station_path, folder);
    return EditResult::Ok();
  } catch (const InputError& e) {
    return EditResult::Error(e.what(), e.field());
  } catch (const std::exception& e) {
    return EditResult::Error(path + ": " + e.what());
  }
}

EditResult StudioDocument::Save() {
  if (station_path_.empty()) return EditResult::Error("the station was never saved: use Save As");
  const std::string tmp = station_path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << WriteStationSpec(spec_);
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return EditResult::Error(station_path_ + ": cannot write " + tmp);
    }
  }
  std::error_code ec;
  fs::rename(tmp, station_path_, ec);
  if (ec) return EditResult::Error(station_path_ + ": cannot replace: " + ec.message());
  undo_stack_.setClean();
  return EditResult::Ok();
}

EditResult StudioDocument::SaveAs(const std::string& folder) {
  try {
    return SaveAsUnchecked(folder);
  } catch (const std::exception& e) {  // a file system error while copying the project
    return EditResult::Error(folder + ": " + e.what());
  }
}

EditResult StudioDocument::SaveAsUnchecked(const std::string& folder_in) {
  std::error_code ec;
  const fs::path folder = fs::absolute(folder_in).lexically_normal();
  fs::create_directories(folder, ec);
  if (ec) return EditResult::Error(folder.string() + ": cannot make the folder: " + ec.message());
  const std::string file = station_path_.empty() ? "station.xml" : fs::path(station_path_).filename().string();
  const bool was_project = !project_folder_.empty();
  if (was_project && !fs::exists(folder / "project.xml") &&
      fs::absolute(project_folder_).lexically_normal() != folder) {
    for (const fs::directory_entry& e : fs::directory_iterator(project_folder_)) {
      const fs::path to = folder / e.path().filename();
      if (e.path().filename() == file || fs::exists(to)) continue;
      fs::copy(e.path(), to, fs::copy_options::recursive, ec);
      if (ec) return EditResult::Error(to.string() + ": cannot copy: " + ec.message());
    }
  }
  const std::string old_path = station_path_, old_folder = project_folder_;
  station_path_ = (folder / file).string();
  if (was_project || fs::exists(folder / "project.xml")) project_folder_ = folder.string();
  EditResult r = Save();
  if (!r.ok) {
    station_path_ = old_path;
    project_folder_ = old_folder;
    return r;
  }
  spec_.source_file = station_path_;
  emit changed();  // the title names the new place
  return r;
}

std::string StudioDocument::DisplayName() const {
  if (!project_folder_.empty()) {
    std::string station_file, name;
    try {
      ReadProjectFile((fs::path(project_folder_) / "project.xml").string(), &station_file, &name);
    } catch (const InputError&) {
    }
    return name.empty() ? fs::path(project_folder_).filename().string() : name;
  }
  if (!station_path_.empty()) return fs::path(station_path_).filename().string();
  return "untitled";
}

void StudioDocument::ApplySpec(const StationSpec& spec, std::shared_ptr<const StationModel> model) {
  spec_ = spec;
  model_ = std::move(model);
  emit changed();
}

EditResult StudioDocument::Execute(StationEditCommand* command) {
  std::unique_ptr<StationEditCommand> owned(command);
  try {
    owned->after_model_ = std::make_shared<const StationModel>(ValidateStationSpec(owned->after_));
  } catch (const InputError& e) {
    return EditResult::Error(e.what(), e.field());
  } catch (const std::exception& e) {
    return EditResult::Error(e.what());
  }
  owned->before_ = spec_;
  owned->before_model_ = model_;
  undo_stack_.push(owned.release());  // applies it (redo)
  return EditResult::Ok();
}

namespace {
template <class Command, class... Args>
EditResult Run(StudioDocument* doc, Args&&... args) {
  StationEditCommand* c = nullptr;
  try {
    c = new Command(doc, std::forward<Args>(args)...);
  } catch (const InputError& e) {
    return EditResult::Error(e.what(), e.field());
  }
  return doc->Execute(c);
}
}  // namespace

EditResult StudioDocument::AddFrame(const FrameSpec& f) { return Run<AddFrameCommand>(this, f); }
EditResult StudioDocument::RemoveFrame(const std::string& n) { return Run<RemoveFrameCommand>(this, n); }
EditResult StudioDocument::RenameFrame(const std::string& a, const std::string& b) {
  return Run<RenameFrameCommand>(this, a, b);
}
EditResult StudioDocument::SetFrameAttachment(const std::string& n, const std::string& a) {
  return Run<AttachFrameCommand>(this, n, a);
}
EditResult StudioDocument::MoveFrame(const std::string& n, const Isometry3& X) {
  return Run<MoveFrameCommand>(this, n, X);
}
EditResult StudioDocument::SetPartMass(const std::string& p, double m) {
  return Run<SetPartMassCommand>(this, p, m);
}
EditResult StudioDocument::SetPartPose(const std::string& p, const Isometry3& X) {
  return Run<SetPartPoseCommand>(this, p, X);
}
EditResult StudioDocument::SetFixturePose(const std::string& f, const Isometry3& X) {
  return Run<SetFixturePoseCommand>(this, f, X);
}

// ---- commands ---------------------------------------------------------------------------

StationEditCommand::StationEditCommand(StudioDocument* doc, const QString& text, StationSpec after)
    : QUndoCommand(text), doc_(doc), after_(std::move(after)) {}

void StationEditCommand::undo() { doc_->ApplySpec(before_, before_model_); }
void StationEditCommand::redo() { doc_->ApplySpec(after_, after_model_); }

namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }

// Station names share one namespace (the parser's rule): a new name must be unused.
void RequireNewName(const StationSpec& s, const std::string& name, const std::string& field, int line = 0) {
  auto clash = [&](const std::string& n, int at, const char* what) {
    if (n == name)
      throw InputError(s.source_file, line, field,
                       "duplicated name '" + name + "' (a " + what + (at > 0 ? " at line " + std::to_string(at) : "") + ")");
  };
  for (const FrameSpec& x : s.frames) clash(x.name, x.line, "frame");
  for (const PartSpec& x : s.parts) clash(x.name, x.line, "part");
  for (const FixtureSpec& x : s.fixtures) clash(x.name, x.line, "fixture");
  for (const SensorSpec& x : s.sensors) clash(x.name, x.line, "sensor");
  for (const ToolSpec& x : s.tools) clash(x.name, x.line, "tool");
  for (const RobotPlacementSpec& x : s.robots) clash(x.name, x.line, "robot");
}

StationSpec WithFrameAdded(const StationSpec& s0, const FrameSpec& f) {
  StationSpec s = s0;
  if (f.name.empty()) throw InputError(s.source_file, 0, "frame/@name", "a frame needs a name");
  RequireNewName(s, f.name, "frame[" + f.name + "]/@name");
  s.frames.push_back(f);
  return s;
}
StationSpec WithFrameRemoved(const StationSpec& s0, const std::string& name) {
  StationSpec s = s0;
  FindFrame(&s, name);
  s.frames.erase(std::remove_if(s.frames.begin(), s.frames.end(),
                                [&](const FrameSpec& f) { return f.name == name; }),
                 s.frames.end());
  return s;
}
StationSpec WithFrameRenamed(const StationSpec& s0, const std::string& a, const std::string& b) {
  StationSpec s = s0;
  FrameSpec* f = FindFrame(&s, a);
  if (b.empty()) throw InputError(s.source_file, f->line, "frame[" + a + "]/@name", "a frame needs a name");
  if (a == b) return s;
  RequireNewName(s, b, "frame[" + a + "]/@name", f->line);
  f->name = b;
  for (FrameSpec& f : s.frames)
    if (f.attached_to == a) f.attached_to = b;
  auto ren = [&](std::string& x) {
    if (x == a) x = b;
  };
  for (AssemblyGraspSpec& g : s.assembly.grasps) ren(g.frame);
  for (AssemblyOperationSpec& op : s.assembly.operations) {
    ren(op.part_frame);
    ren(op.target_frame);
    ren(op.start);
    ren(op.retract);
    for (AssemblyBindSpec& bd : op.binds) {
      if (!bd.frame.empty()) ren(bd.to);
      ren(bd.part_frame);
    }
  }
  return s;
}
StationSpec WithFrameAttached(const StationSpec& s0, const std::string& n, const std::string& a) {
  StationSpec s = s0;
  FindFrame(&s, n)->attached_to = a;
  return s;
}
StationSpec WithFrameMoved(const StationSpec& s0, const std::string& n, const Isometry3& X) {
  StationSpec s = s0;
  FindFrame(&s, n)->X_AF = X;
  return s;
}
PartSpec* FindPart(StationSpec* s, const std::string& n) {
  for (PartSpec& p : s->parts)
    if (p.name == n) return &p;
  throw InputError(s->source_file, 0, "part", "no part named '" + n + "'");
}
StationSpec WithPartMass(const StationSpec& s0, const std::string& n, double m) {
  StationSpec s = s0;
  PartSpec* p = FindPart(&s, n);
  if (!std::isfinite(m) || m <= 0)
    throw InputError(s.source_file, p->line, "part[" + n + "]/@mass", "must be positive");
  p->mass = m;
  return s;
}
StationSpec WithPartPose(const StationSpec& s0, const std::string& n, const Isometry3& X) {
  StationSpec s = s0;
  FindPart(&s, n)->X_WP = X;
  return s;
}
StationSpec WithFixturePose(const StationSpec& s0, const std::string& n, const Isometry3& X) {
  StationSpec s = s0;
  for (FixtureSpec& f : s.fixtures)
    if (f.name == n) {
      f.X_MF = X;
      return s;
    }
  throw InputError(s.source_file, 0, "fixture", "no fixture named '" + n + "'");
}
}  // namespace

AddFrameCommand::AddFrameCommand(StudioDocument* d, const FrameSpec& f)
    : StationEditCommand(d, "Add frame " + Q(f.name), WithFrameAdded(d->spec(), f)) {}
RemoveFrameCommand::RemoveFrameCommand(StudioDocument* d, const std::string& n)
    : StationEditCommand(d, "Remove frame " + Q(n), WithFrameRemoved(d->spec(), n)) {}
RenameFrameCommand::RenameFrameCommand(StudioDocument* d, const std::string& a, const std::string& b)
    : StationEditCommand(d, "Rename frame " + Q(a) + " to " + Q(b), WithFrameRenamed(d->spec(), a, b)) {}
AttachFrameCommand::AttachFrameCommand(StudioDocument* d, const std::string& n, const std::string& a)
    : StationEditCommand(d, "Attach frame " + Q(n) + " to " + Q(a), WithFrameAttached(d->spec(), n, a)) {}
MoveFrameCommand::MoveFrameCommand(StudioDocument* d, const std::string& n, const Isometry3& X)
    : StationEditCommand(d, "Move frame " + Q(n), WithFrameMoved(d->spec(), n, X)) {}
SetPartMassCommand::SetPartMassCommand(StudioDocument* d, const std::string& n, double m)
    : StationEditCommand(d, "Set mass of " + Q(n), WithPartMass(d->spec(), n, m)) {}
SetPartPoseCommand::SetPartPoseCommand(StudioDocument* d, const std::string& n, const Isometry3& X)
    : StationEditCommand(d, "Move part " + Q(n), WithPartPose(d->spec(), n, X)) {}
SetFixturePoseCommand::SetFixturePoseCommand(StudioDocument* d, const std::string& n, const Isometry3& X)
    : StationEditCommand(d, "Move fixture " + Q(n), WithFixturePose(d->spec(), n, X)) {}

}  // namespace fc::studio
