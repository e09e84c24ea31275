#pragma once
// The library browser (a dock of forcecell-studio) over backend/library's SkillLibrary: a
// full-text search field (SkillLibrary::SearchText, FTS5 syntax), a "runnable on this
// station" filter (CanRun against the capabilities station_capabilities derives), a table of
// the latest version of each matching skill (name, version, description, requirements) and a
// detail pane with the parameters and the provenance (runs, success rate, mean cycle time,
// last run). Rows drag out as "application/x-forcecell-skill" (a sequence view takes them).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QAbstractTableModel>
#include <QWidget>

#include "backend/library/skill_record.h"
#include "station/station.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QTableView;
class QTextBrowser;

namespace fc {
class SkillLibrary;
}

namespace fc::studio {

// The mime type of a dragged skill: JSON {"name": .., "version": N, "id": row id, "library": path}.
inline constexpr const char* kSkillMimeType = "application/x-forcecell-skill";

// "yumi | 1 arm | parallel gripper | ft_table | fixture"
QString RequirementsText(const DeviceRequirements& r);

class SkillTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kName, kVersion, kDescription, kRequirements, kColumns };
  explicit SkillTableModel(QObject* parent = nullptr);

  void SetRecords(std::vector<SkillRecord> records, std::string library_path);
  const std::vector<SkillRecord>& records() const { return records_; }
  const SkillRecord* RecordAt(int row) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QStringList mimeTypes() const override;
  QMimeData* mimeData(const QModelIndexList& indexes) const override;
  Qt::DropActions supportedDragActions() const override { return Qt::CopyAction; }

 private:
  std::vector<SkillRecord> records_;
  std::string library_path_;
};

class LibraryBrowser : public QWidget {
  Q_OBJECT

 public:
  explicit LibraryBrowser(QWidget* parent = nullptr);
  ~LibraryBrowser() override;

  // Opens the library ("" : the user's default library, created and seeded on first use).
  // false (and error()) when it cannot be opened.
  bool SetLibrary(const std::string& path);
  // The station the "runnable" filter checks against (robots' URDFs are loaded to count
  // arms and grippers); SetCapabilities takes them as they are.
  bool SetStation(const StationSpec& station);
  void SetCapabilities(const StationCapabilities& caps);
  void SetSearchText(const QString& text);
  void SetRunnableOnly(bool on);
  // Re-reads the library (after a skill was added).
  void Refresh();
  // Selects the row of skill `name` (false: not listed).
  bool Select(const std::string& name);

  SkillTableModel* model() { return model_; }
  QTableView* table() { return table_; }
  QTextBrowser* details() { return details_; }
  QLineEdit* search_field() { return search_; }
  QCheckBox* runnable_box() { return runnable_; }
  const QString& error() const { return error_; }
  // The names listed, in order (tests).
  std::vector<std::string> ListedNames() const;

 signals:
  // A skill was double-clicked (open it in the composer).
  void skillActivated(const QString& name, int version);

 private:
  void ShowDetails(const SkillRecord* r);
  void SetError(const QString& text);

  std::unique_ptr<SkillLibrary> library_;
  std::optional<StationCapabilities> caps_;
  SkillTableModel* model_;
  QLineEdit* search_;
  QCheckBox* runnable_;
  QLabel* station_label_;
  QLabel* status_;
  QTableView* table_;
  QTextBrowser* details_;
  QString error_;
};

}  // namespace fc::studio
