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
#include <optional>
#include <string>

#include <QObject>
#include <QUndoCommand>
#include <QUndoStack>

#include "backend/library/skill_record.h"
#include "station/kinematics.h"
#include "station/station.h"

namespace fc {
class InputError;
class SkillLibrary;
}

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

// One step of the planned sequence (thesis Fig. 6.5): an operation of the assembly graph and
// the library skill that does its mating, as PlanAssembly made it.
struct SequenceStep {
  std::string operation;                   // assembly operation id
  std::string moved, base;                 // the part brought and what it goes onto
  std::string part_frame, target_frame;    // the relation: these frames coincide
  std::string skill;                       // library skill name
  int skill_version = 0;                   // the version the plan uses (resolved, >= 1)
  std::string text;                        // the planner's line for the step
  bool operator==(const SequenceStep&) const = default;
};

// The operation sequence the document holds: what PlanAssembly returned for the station as
// it was when planned (the steps in execution order, the project it makes). Its order and
// skills are kept in the station itself (the operations' document order, which the planner
// follows among operations the graph leaves unordered, and each operation's <skill>), so a
// saved station plans to the same sequence again.
struct AssemblySequence {
  std::vector<SequenceStep> steps;
  std::string project_xml;                 // the planned program (AssemblyPlan::project_xml)
  bool stale = false;                      // the station changed after it was planned
  bool Empty() const { return steps.empty(); }
  int Find(const std::string& operation) const;  // step index, -1 when absent
  bool operator==(const AssemblySequence&) const = default;
};

// Roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (the station files' rpy_deg convention,
// XyzRpy's inverse) [rad].
Vector3 RotationToRpy(const Matrix3& R);

// Compiles `spec` the way loading its file would: written by WriteStationSpec, parsed and
// compiled. Throws InputError.
StationModel ValidateStationSpec(const StationSpec& spec);

// A mesh file (STL, OBJ, DAE, glTF, ...: assimp) as a shape of a part or fixture: `scale`
// takes the file's units to m (0.001 for mm). bottom_centre: shifted so the centre of the
// bottom of its bounding box is at the object's frame (it stands on the frame), else at the
// file's origin. InputError naming the file when it does not load or has no triangles.
ShapeSpec MeshShape(const std::string& file, double scale, bool bottom_centre);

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

  // Autosave and recovery after a crash. Autosave() writes the unsaved station (atomically)
  // to autosave_path(): beside a saved station as .<file>.autosave, for an untitled one in
  // the user's data folder (autosave/untitled-<pid>.station.xml); with nothing unsaved it
  // removes that file. Save removes it; DiscardAutosave() too (the user chose to lose the
  // edits). Open finds an autosave newer than the station file: has_recovery() and
  // recovery_time(); Recover() loads it as one undoable edit (undo gives the saved station).
  EditResult Autosave();
  void DiscardAutosave();
  std::string autosave_path() const;
  bool has_recovery() const { return !recovery_path_.empty(); }
  const std::string& recovery_time() const { return recovery_time_; }   // "2026-12-18 14:02:11"
  EditResult Recover();

  const StationSpec& spec() const { return spec_; }
  const AssemblySequence& sequence() const { return sequence_; }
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
  // Moves the frame's origin (its orientation kept) to the nearest vertex or face centre of
  // the part or fixture it is on (app/snapping.h); one undoable move. `snapped`: the point,
  // in that object's frame.
  EditResult SnapFrame(const std::string& name, bool to_face_centre, Vector3* snapped = nullptr);
  EditResult SetPartMass(const std::string& part, double mass_kg);
  EditResult SetPartPose(const std::string& part, const Isometry3& X_WP);
  EditResult SetFixturePose(const std::string& fixture, const Isometry3& X_MF);
  // Jogging (app/jog.h): the arm's configuration in the station (its <initial q_deg>) [rad],
  // refused outside the joint limits naming the joint.
  EditResult SetArmConfiguration(const std::string& robot, const std::string& arm, const ArmVector& q);

  // Authoring a station from empty. Each object takes a name no other object has (the
  // station's one namespace). A robot's urdf may be "resource:robots/..." or a path
  // (relative: to the station's folder); it is stored resolved.
  EditResult AddMaterial(const MaterialSpec& material);
  EditResult AddRobot(const RobotPlacementSpec& robot);
  EditResult AddSensor(const SensorSpec& sensor);                // F/T: world or robot/arm
  EditResult AddSensor(const ForceEstimatorSpec& estimated);     // estimated: robot/arm
  EditResult AddFixture(const FixtureSpec& fixture);
  EditResult AddPart(const PartSpec& part);
  EditResult AddTool(const ToolSpec& tool);
  // One more shape on part or fixture `object` (its pose in the object's frame).
  EditResult AddShape(const std::string& object, const ShapeSpec& shape);
  // Removes the object of that name, whatever it is (material, robot, sensor, fixture, part,
  // frame, tool, thread). Refused while something refers to it: the message and the field
  // name the referrer (e.g. "fixture[corner_fixture]/@mount").
  EditResult RemoveObject(const std::string& name);

  // The assembly graph (thesis 6.2, StationSpec::assembly).
  EditResult SetProduct(const std::string& product);
  // Adds the grasp of grasp.part, or replaces the one it has.
  EditResult SetGrasp(const AssemblyGraspSpec& grasp);
  EditResult RemoveGrasp(const std::string& part);
  // An operation; its result defaults to its id. With `grasp`, the moved part's grasp is set
  // in the same edit (one undo step).
  EditResult AddOperation(const AssemblyOperationSpec& operation, const AssemblyGraspSpec* grasp = nullptr);
  // Replaces operation `id` (the new one may have another id: `after` lists and bases that
  // name the old id or result follow it).
  EditResult EditOperation(const std::string& id, const AssemblyOperationSpec& operation,
                           const AssemblyGraspSpec* grasp = nullptr);
  // Refused while another operation builds on it (its base or its after).
  EditResult RemoveOperation(const std::string& id);
  // A relation defined by moving the part into its assembled place (thesis Fig. 6.4): with
  // the part placed at X_WP_placed (world), a frame `target_frame` is made on `base` (a
  // fixture or another part) where the part's frame `part_frame` then is, and operation
  // `operation` gets the relation part_frame = target_frame (made when there is none: moved
  // = the part, base = `base`). The part itself stays where it was. One undoable edit.
  struct RelationByPlacement {
    std::string operation;      // "" : "<part>_onto_<base>"
    std::string part_frame;     // a frame on the moved part
    std::string base;           // fixture or part
    Isometry3 X_WP_placed = Isometry3::Identity();
    std::string target_frame;   // "" : "<base>_<part_frame>"
    std::string TargetFrame() const { return target_frame.empty() ? base + "_" + part_frame : target_frame; }
  };
  EditResult DefineRelationByPlacement(const RelationByPlacement& r);

  // ---- the operation sequence (thesis 6.2-6.4, backend/library/assembly_planner) --------
  // The skill library the planner takes skills from ("" : the user's default library).
  void SetLibraryPath(const std::string& path) { library_path_ = path; }
  const std::string& library_path() const { return library_path_; }
  // Plans the current station's assembly graph with the library (as `forcecell plan` does)
  // and, when it plans, makes the result the document's sequence (undoable). The planner's
  // refusal (no operations, a cycle, no skill chosen, a skill the station cannot run) is
  // returned with its field and leaves the document as it was.
  EditResult GenerateSequence();
  // Moves a step of the sequence to position `to` (0-based). Refused when the assembly
  // graph orders the operations otherwise (naming the operation that must come first).
  EditResult MoveSequenceStep(int from, int to);
  // Picks the library skill of an operation (version 0: the latest) and plans again.
  // Bindings naming frame or tool ids the new skill lacks are dropped, so that the planner
  // binds its only frame to the relation's target and its only tool to the held part.
  EditResult SetOperationSkill(const std::string& operation, const std::string& skill, int version = 0);
  // Skills of the library this station can run (names, sorted), for the sequence's combos.
  std::vector<std::string> RunnableSkills() const;
  // Sets a typed parameter of the operation's library skill (<param>): value "" takes the
  // library's default again. Replans: a value of the wrong type or out of range is refused
  // with the planner's message (field .../skill/param[NAME]/@value).
  EditResult SetOperationParameter(const std::string& operation, const std::string& name, const std::string& value);
  // The library record of the sequence step's skill (the version planned), or nullopt.
  std::optional<SkillRecord> StepSkillRecord(int step) const;

  // Validates the spec a command makes and, when it compiles, pushes the command (which
  // applies it). The command is deleted either way.
  EditResult Execute(class StationEditCommand* command);

  // Used by the commands: replaces spec, model (already validated) and sequence.
  void ApplySpec(const StationSpec& spec, std::shared_ptr<const StationModel> model,
                 const AssemblySequence& sequence);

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
  AssemblySequence sequence_;
  std::string library_path_;
  std::string station_path_;
  std::string project_folder_;
  std::string recovery_path_, recovery_time_;   // an autosave newer than the station file
  QUndoStack undo_stack_;
};

// An edit: the spec before and after, the model compiled from `after` (filled by Execute),
// and the sequence before and after. A command that `replans` gets the sequence planned
// from `after` (a refusal of the planner refuses the edit); any other leaves the sequence as
// it was, marked stale when there is one.
class StationEditCommand : public QUndoCommand {
 public:
  StationEditCommand(StudioDocument* doc, const QString& text, StationSpec after, bool replans = false);
  void undo() override;
  void redo() override;

  const StationSpec& after() const { return after_; }

 protected:
  // Called by Execute with the sequence planned from `after` (replanning commands only);
  // throws InputError to refuse the edit.
  virtual void CheckSequence(const AssemblySequence&) const {}
  // Whether the planner's refusal refuses the edit; false: the edit is applied and the
  // sequence kept, marked stale (the plan fails on something else).
  virtual bool Refuses(const InputError&) const { return true; }

 private:
  friend class StudioDocument;
  StudioDocument* doc_;
  StationSpec before_, after_;
  std::shared_ptr<const StationModel> before_model_, after_model_;
  AssemblySequence before_sequence_, after_sequence_;
  bool replans_;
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

class AddObjectCommand : public StationEditCommand {
 public:
  // `what` names the kind for the undo text ("robot", "part", ...).
  AddObjectCommand(StudioDocument* doc, const QString& what, const std::string& name, StationSpec after);
};
class RemoveObjectCommand : public StationEditCommand {
 public:
  RemoveObjectCommand(StudioDocument* doc, const std::string& name);
};
class AssemblyEditCommand : public StationEditCommand {
 public:
  using StationEditCommand::StationEditCommand;
};
class GenerateSequenceCommand : public StationEditCommand {
 public:
  explicit GenerateSequenceCommand(StudioDocument* doc);
};
class MoveSequenceStepCommand : public StationEditCommand {
 public:
  MoveSequenceStepCommand(StudioDocument* doc, int from, int to);

 protected:
  void CheckSequence(const AssemblySequence& planned) const override;

 private:
  std::vector<std::string> wanted_;   // operation ids in the requested order
  std::string source_file_;
};
// A replanning edit of one operation: only the planner's refusal of this operation refuses it
// (another operation may still lack a skill).
class OperationCommand : public StationEditCommand {
 public:
  OperationCommand(StudioDocument* doc, const QString& text, StationSpec after, const std::string& operation);

 protected:
  bool Refuses(const InputError& e) const override;

 private:
  std::string field_prefix_;
};
class SetOperationSkillCommand : public OperationCommand {
 public:
  SetOperationSkillCommand(StudioDocument* doc, const std::string& operation, const std::string& skill,
                           int version, bool keep_binds);
};
class SetOperationParameterCommand : public OperationCommand {
 public:
  SetOperationParameterCommand(StudioDocument* doc, const std::string& operation, const std::string& name,
                               const std::string& value);
};

}  // namespace fc::studio
