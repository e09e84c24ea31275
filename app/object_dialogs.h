#pragma once
// Dialogs that add a station object (robot, sensor, fixture, part, tool, material) or an
// assembly operation. Fields are in the GUI's units (mm, degrees, N/mm); Apply() converts to
// SI, calls the document's command and, when the document refuses, shows its message, turns
// the field it names red and stays open. OK is Apply() and, when it was taken, accept().

#include <map>
#include <string>

#include <QDialog>

#include "app/studio_document.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace fc::studio {

// kShape: one more shape (a box or a mesh) on an existing part or fixture.
enum class NewObjectKind { kRobot, kSensor, kFixture, kPart, kTool, kMaterial, kShape };
const char* NewObjectKindName(NewObjectKind k);

class AddObjectDialog : public QDialog {
  Q_OBJECT

 public:
  AddObjectDialog(StudioDocument* doc, NewObjectKind kind, QWidget* parent = nullptr);

  // Fields by object name (tests fill them): "name", "x", "y", "z" [mm], "roll", "pitch",
  // "yaw" [deg]; robot "urdf"; sensor "type" (combo ft|estimated), "mount" (combo, editable),
  // "force_noise" [N], "torque_noise" [Nm], "height" [mm], "cutoff_hz"; fixture "mount",
  // "material", "size_x/y/z" [mm] (one box standing on the frame); part "mass" [kg],
  // "material", "size_x/y/z", "unc_x/unc_y" [mm], "unc_yaw" [deg]; fixture and part "mesh"
  // (a mesh file instead of the box), combos "mesh_units" (mm|m|in), "mesh_place" (bottom
  // centre at the frame | file origin at the frame); tool "arm" (robot/arm);
  // material "stiffness" [N/mm], "damping" [N s/m], "friction"; shape: combo "object" (the
  // part or fixture it goes on, instead of "name"), "size_x/y/z", "rgba", the mesh fields.
  QLineEdit* field(const QString& name) const;
  QComboBox* combo(const QString& name) const;

  // Builds the object and runs the document's command; the result (also shown in the dialog).
  EditResult Apply();
  const QString& error() const { return error_; }
  NewObjectKind kind() const { return kind_; }
  std::string object_name() const;

 private:
  QLineEdit* AddField(const QString& name, const QString& label, const QString& value);
  void AddMeshFields();   // part and fixture: "mesh", "mesh_units", "mesh_place"
  QComboBox* AddCombo(const QString& name, const QString& label, const QStringList& items, bool editable);
  bool Number(const QString& name, double* v);
  bool Pose(Isometry3* X);
  void Refuse(const QString& text, const QString& field_name);

  StudioDocument* doc_;
  NewObjectKind kind_;
  QFormLayout* form_;
  QLabel* message_;
  std::map<QString, QLineEdit*> fields_;
  std::map<QString, QComboBox*> combos_;
  std::map<QString, QString> labels_;
  QString error_;
};

// An assembly operation: id, moved part, base, the relation's frames, tolerance [mm], skill
// (runnable library skills, or none), sensor. Adds one, or edits operation `id` when given.
class OperationDialog : public QDialog {
  Q_OBJECT

 public:
  OperationDialog(StudioDocument* doc, const std::string& id = {}, QWidget* parent = nullptr);
  // "id", "tolerance" [mm], "start_offset" ("x y z" [mm]); combos "moved", "base", "part_frame", "target_frame", "skill",
  // "sensor", "tool" (the grasp's tool), "grasp_frame".
  QLineEdit* field(const QString& name) const;
  QComboBox* combo(const QString& name) const;
  EditResult Apply();
  const QString& error() const { return error_; }

 private:
  StudioDocument* doc_;
  std::string id_;
  QLabel* message_;
  std::map<QString, QLineEdit*> fields_;
  std::map<QString, QComboBox*> combos_;
  QString error_;
};

}  // namespace fc::studio
