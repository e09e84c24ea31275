#pragma once
// The property form of the selected station item: name, attached_to (mount), position in mm
// and roll-pitch-yaw in degrees (the GUI's units; SI in the document), a part's mass in kg.
// Return (or leaving a field) applies it through the document's commands; bad input (not a
// number, a negative mass, a dangling attachment) is refused with a message naming the
// field, the field turns red and the document stays as it was.

#include <array>
#include <string>

#include <QWidget>

#include "app/station_tree_model.h"
#include "app/studio_document.h"

class QLabel;
class QLineEdit;

namespace fc::studio {

class PropertyPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PropertyPanel(StudioDocument* doc, QWidget* parent = nullptr);
  ~PropertyPanel() override;

  void SetItem(const ItemRef& item);
  const ItemRef& item() const { return item_; }

  // The fields, by object name: "name", "attached_to", "x", "y", "z", "roll", "pitch",
  // "yaw", "mass" (tests type into them).
  QLineEdit* field(const QString& object_name) const;
  // The message of the last refused edit ("" after a good one).
  const QString& last_error() const { return last_error_; }

 signals:
  // For the status bar and the log: an applied edit or a refusal (error = true).
  void message(const QString& text, bool error);
  // A frame was renamed (the selection follows it).
  void renamed(const QString& from, const QString& to);

 private:
  void Refresh();
  void Apply(QLineEdit* edited);
  void ApplyPose(QLineEdit* edited);
  void Refuse(QLineEdit* field, const QString& text);
  void Accept(const QString& text);
  bool PoseOf(const ItemRef& item, Isometry3* X, QString* frame_label) const;

  StudioDocument* doc_;
  ItemRef item_;
  QLabel* kind_;
  QLabel* pose_label_;
  QLineEdit* name_;
  QLineEdit* attached_;
  std::array<QLineEdit*, 6> pose_{};     // x y z [mm], roll pitch yaw [deg]
  QLineEdit* mass_;
  std::array<QString, 6> shown_;          // the texts Refresh put into pose_
  std::array<double, 6> exact_{};         // the document's values behind them (SI)
  QString last_error_;
};

}  // namespace fc::studio
