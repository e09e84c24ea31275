#pragma once
// The station document forcecell-studio edits (STYLE.md 2: the spec): a project folder (or a
// bare station.xml), the present StationSpec and its compiled StationModel, and an undo
// stack of edit commands. No widgets here: tests drive every edit without the GUI.
//
// Every edit is a StationEditCommand pushed through Execute(): the edited spec is validated
// as a file would be (written, parsed and compiled: duplicate names, dangling references,
// a mass <= 0 are InputErrors naming file:line:field) before it is applied; a refused edit
// leaves the document unchanged and returns the message.

#include <memory>
#include <string>

#include <QObject>
#include <QUndoCommand>
#include <QUndoStack>

#include "station/station.h"

namespace fc::studio {

// What an edit or a file operation did: ok, or the message (file:line: field: why) and the
// field it names (InputError::field(), e.g. "part[gray_box]/@mass").
struct EditResult {
  bool ok = true;
  std::string message;
  std::string field;
  static EditResult Ok() { return {}; }
  static EditResult Error(std::string message, std::string field = {}) {
    return {false, std::move(message), std::move(field)};
  }
};

// Roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (the station files' rpy_deg convention,
// XyzRpy's inverse) [rad].
Vector3 RotationToRpy(const Matrix3& R);

// Compiles `spec` the way loading its file would: written by WriteStationSpec, parsed and
// compiled. Throws InputError.
StationModel ValidateStationSpec(const StationSpec& spec);

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(QObject* parent = nullptr);

  // An empty station (no robots, no parts), not saved anywhere.
  void New();
  // A project folder, its project.xml or a station.xml. On failure the document is unchanged.
  EditResult Open(const std::string& path);
  // Writes the station file atomically (FILE.tmp, then renamed over FILE).
  EditResult Save();
  // Saves into FOLDER/station.xml (the folder is made); a project's other files (project.xml,
  // skills/) are copied along when FOLDER has none. The document then lives there.
  EditResult SaveAs(const std::string& folder);

  const StationSpec& spec() const { return spec_; }
  std::shared_ptr<const StationModel> model() const { return model_; }
  const std::string& station_path() const { return station_path_; }   // "" : never saved
  const std::string& project_folder() const { return project_folder_; }
  std::string DisplayName() const;
  bool dirty() const { return !undo_stack_.isClean(); }
  QUndoStack* undo_stack() { return &undo_stack_; }

  // ---- edits (each one undoable) ---------------------------------------------------
  EditResult AddFrame(const FrameSpec& frame);
  EditResult RemoveFrame(const std::string& name);
  // Renames a frame and every reference to it (attached frames, the assembly graph).
  EditResult RenameFrame(const std::string& old_name, const std::string& new_name);
  EditResult SetFrameAttachment(const std::string& name, const std::string& attached_to);
  EditResult MoveFrame(const std::string& name, const Isometry3& X_AF);
  EditResult SetPartMass(const std::string& part, double mass_kg);
  EditResult SetPartPose(const std::string& part, const Isometry3& X_WP);
  EditResult SetFixturePose(const std::string& fixture, const Isometry3& X_MF);

  // Validates the spec a command makes and, when it compiles, pushes the command (which
  // applies it). The command is deleted either way.
  EditResult Execute(class StationEditCommand* command);

  // Used by the commands: replaces spec and model (already validated).
  void ApplySpec(const StationSpec& spec, std::shared_ptr<const StationModel> model);

 signals:
  // The spec changed (edit, undo, redo, open, new).
  void changed();
  void dirtyChanged(bool dirty);

 private:
  EditResult SaveAsUnchecked(const std::string& folder);
  void Reset(StationSpec spec, std::shared_ptr<const StationModel> model, std::string station_path,
             std::string project_folder);

  StationSpec spec_;
  std::shared_ptr<const StationModel> model_;
  std::string station_path_;
  std::string project_folder_;
  QUndoStack undo_stack_;
};

// An edit: the spec before and after, the model compiled from `after` (filled by Execute).
class StationEditCommand : public QUndoCommand {
 public:
  StationEditCommand(StudioDocument* doc, const QString& text, StationSpec after);
  void undo() override;
  void redo() override;

  const StationSpec& after() const { return after_; }

 private:
  friend class StudioDocument;
  StudioDocument* doc_;
  StationSpec before_, after_;
  std::shared_ptr<const StationModel> before_model_, after_model_;
};

class AddFrameCommand : public StationEditCommand {
 public:
  AddFrameCommand(StudioDocument* doc, const FrameSpec& frame);
};
class RemoveFrameCommand : public StationEditCommand {
 public:
  RemoveFrameCommand(StudioDocument* doc, const std::string& name);
};
class RenameFrameCommand : public StationEditCommand {
 public:
  RenameFrameCommand(StudioDocument* doc, const std::string& old_name, const std::string& new_name);
};
class AttachFrameCommand : public StationEditCommand {
 public:
  AttachFrameCommand(StudioDocument* doc, const std::string& name, const std::string& attached_to);
};
class MoveFrameCommand : public StationEditCommand {
 public:
  MoveFrameCommand(StudioDocument* doc, const std::string& name, const Isometry3& X_AF);
};
class SetPartMassCommand : public StationEditCommand {
 public:
  SetPartMassCommand(StudioDocument* doc, const std::string& part, double mass_kg);
};
class SetPartPoseCommand : public StationEditCommand {
 public:
  SetPartPoseCommand(StudioDocument* doc, const std::string& part, const Isometry3& X_WP);
};
class SetFixturePoseCommand : public StationEditCommand {
 public:
  SetFixturePoseCommand(StudioDocument* doc, const std::string& fixture, const Isometry3& X_MF);
};

}  // namespace fc::studio
