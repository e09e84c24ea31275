#include "app/library_browser.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMimeData>
#include <QSplitter>
#include <QTableView>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "backend/library/default_library.h"
#include "backend/library/skill_library.h"
#include "backend/library/station_capabilities.h"

namespace fc::studio {

namespace {

QString Q(const std::string& s) { return QString::fromStdString(s); }
QString H(const std::string& s) { return Q(s).toHtmlEscaped(); }

QString Words(const std::vector<std::string>& w, const char* none) {
  return w.empty() ? QString(none) : Q(JoinWords(w)).replace(' ', ", ");
}

}  // namespace

QString RequirementsText(const DeviceRequirements& r) {
  QStringList l;
  l << (r.robot_kinds.empty() ? QString("any robot") : Words(r.robot_kinds, ""));
  l << QString("%1 arm%2").arg(r.arms).arg(r.arms == 1 ? "" : "s");
  const bool no_gripper = r.grippers.empty() || (r.grippers.size() == 1 && r.grippers[0] == "none");
  l << (no_gripper ? QString("no gripper") : Words(r.grippers, "") + " gripper");
  const bool any = r.force_sensing.empty() || (r.force_sensing.size() == 1 && r.force_sensing[0] == "any");
  l << (any ? QString("any force sensing") : Words(r.force_sensing, ""));
  if (r.fixture) l << "fixture";
  return l.join(" | ");
}

// ---- the table ------------------------------------------------------------------------

SkillTableModel::SkillTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void SkillTableModel::SetRecords(std::vector<SkillRecord> records, std::string library_path) {
  beginResetModel();
  records_ = std::move(records);
  library_path_ = std::move(library_path);
  endResetModel();
}

const SkillRecord* SkillTableModel::RecordAt(int row) const {
  return row >= 0 && row < static_cast<int>(records_.size()) ? &records_[row] : nullptr;
}

int SkillTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(records_.size());
}
int SkillTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

QVariant SkillTableModel::data(const QModelIndex& index, int role) const {
  const SkillRecord* r = index.isValid() ? RecordAt(index.row()) : nullptr;
  if (r == nullptr) return {};
  if (role == Qt::ToolTipRole) return Q(r->description);
  if (role == Qt::TextAlignmentRole && index.column() == kVersion) return int(Qt::AlignCenter);
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case kName: return Q(r->name);
    case kVersion: return r->version;
    case kDescription: {
      QString d = Q(r->description);
      return d.size() > 140 ? d.left(137) + "..." : d;
    }
    case kRequirements: return RequirementsText(r->requirements);
  }
  return {};
}

QVariant SkillTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (role != Qt::DisplayRole || o != Qt::Horizontal) return {};
  switch (section) {
    case kName: return "Skill";
    case kVersion: return "Version";
    case kDescription: return "Description";
    case kRequirements: return "Requires";
  }
  return {};
}

Qt::ItemFlags SkillTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.isValid()) f |= Qt::ItemIsDragEnabled;
  return f;
}

QStringList SkillTableModel::mimeTypes() const { return {kSkillMimeType}; }

QMimeData* SkillTableModel::mimeData(const QModelIndexList& indexes) const {
  const SkillRecord* r = nullptr;
  for (const QModelIndex& i : indexes)
    if ((r = RecordAt(i.row())) != nullptr) break;
  if (r == nullptr) return nullptr;
  QJsonObject o;
  o["name"] = Q(r->name);
  o["version"] = r->version;
  o["id"] = static_cast<qint64>(r->id);
  o["library"] = Q(library_path_);
  auto* m = new QMimeData;
  m->setData(kSkillMimeType, QJsonDocument(o).toJson(QJsonDocument::Compact));
  m->setText(Q(r->name + "@" + std::to_string(r->version)));   // a SkillSelector
  return m;
}

// ---- the browser ---------------------------------------------------------------------------

LibraryBrowser::LibraryBrowser(QWidget* parent) : QWidget(parent) {
  model_ = new SkillTableModel(this);
  auto* root = new QVBoxLayout(this);
  root->setContentsMargins(6, 6, 6, 6);
  auto* top = new QHBoxLayout;
  search_ = new QLineEdit(this);
  search_->setObjectName("search");
  search_->setClearButtonEnabled(true);
  search_->setPlaceholderText("Search names, descriptions, parameters (full text: fixture, snap*, \"guarded motion\")");
  runnable_ = new QCheckBox("Runnable on this station", this);
  runnable_->setEnabled(false);
  runnable_->setToolTip("Only the skills whose requirements the open station meets");
  top->addWidget(search_, 1);
  top->addWidget(runnable_);
  root->addLayout(top);
  station_label_ = new QLabel("No station: the runnable filter needs one.", this);
  station_label_->setStyleSheet("color: #55606b;");
  root->addWidget(station_label_);

  table_ = new QTableView(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setDragEnabled(true);
  table_->setDragDropMode(QAbstractItemView::DragOnly);
  table_->setDefaultDropAction(Qt::CopyAction);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(24);
  table_->horizontalHeader()->setHighlightSections(false);
  table_->horizontalHeader()->setSectionResizeMode(SkillTableModel::kName, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(SkillTableModel::kVersion, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(SkillTableModel::kDescription, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(SkillTableModel::kRequirements, QHeaderView::ResizeToContents);
  details_ = new QTextBrowser(this);
  details_->setOpenLinks(false);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(details_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 4);
  root->addWidget(split, 1);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  root->addWidget(status_);

  connect(search_, &QLineEdit::textChanged, this, [this] { Refresh(); });
  connect(runnable_, &QCheckBox::toggled, this, [this] { Refresh(); });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& i) { ShowDetails(model_->RecordAt(i.row())); });
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex& i) {
    if (const SkillRecord* r = model_->RecordAt(i.row())) emit skillActivated(Q(r->name), r->version);
  });
  ShowDetails(nullptr);
  resize(900, 700);
}

LibraryBrowser::~LibraryBrowser() = default;

void LibraryBrowser::SetError(const QString& text) {
  error_ = text;
  status_->setStyleSheet(text.isEmpty() ? "color: #55606b;" : "color: #8a1c1c;");
}

bool LibraryBrowser::SetLibrary(const std::string& path) {
  try {
    library_ = std::make_unique<SkillLibrary>(OpenLibrary(path));
  } catch (const std::exception& e) {
    library_.reset();
    SetError(Q(e.what()));
    status_->setText(error_);
    model_->SetRecords({}, "");
    return false;
  }
  SetError({});
  Refresh();
  return true;
}

bool LibraryBrowser::SetStation(const StationSpec& station) {
  try {
    SetCapabilities(DeriveCapabilities(station));
    return true;
  } catch (const std::exception& e) {
    caps_.reset();
    runnable_->setEnabled(false);
    station_label_->setText("Station: " + Q(e.what()));
    SetError(Q(e.what()));
    Refresh();
    return false;
  }
}

void LibraryBrowser::SetCapabilities(const StationCapabilities& caps) {
  caps_ = caps;
  runnable_->setEnabled(true);
  station_label_->setText("Station offers: " + Q(Describe(caps)));
  Refresh();
}

void LibraryBrowser::SetSearchText(const QString& text) { search_->setText(text); }   // refreshes
void LibraryBrowser::SetRunnableOnly(bool on) {
  if (runnable_->isChecked() == on) return Refresh();
  runnable_->setChecked(on);   // refreshes
}

void LibraryBrowser::Refresh() {
  if (!library_) return;
  const std::string selected = [&] {
    const SkillRecord* r = model_->RecordAt(table_->currentIndex().row());
    return r ? r->name : std::string();
  }();
  const std::string query = search_->text().trimmed().toStdString();
  std::vector<SkillRecord> hits;
  SetError({});
  try {
    hits = query.empty() ? library_->List() : library_->SearchText(query);
  } catch (const std::exception& e) {   // an InputError names the field "query"
    SetError(Q(e.what()));
  }
  const size_t found = hits.size();
  const bool filter = runnable_->isChecked() && caps_.has_value();
  if (filter) std::erase_if(hits, [&](const SkillRecord& r) { return !CanRun(*caps_, r.requirements); });
  model_->SetRecords(std::move(hits), library_->path());
  if (error_.isEmpty()) {
    QString s = QString("%1 skill(s)").arg(model_->rowCount());
    if (filter) s += QString(" runnable on this station (of %1 found)").arg(found);
    s += " in " + Q(library_->path());
    status_->setText(s);
  } else {
    status_->setText(error_);
  }
  if (!selected.empty() && Select(selected)) return;
  if (model_->rowCount() > 0) {
    table_->setCurrentIndex(model_->index(0, 0));
  } else {
    ShowDetails(nullptr);
  }
}

bool LibraryBrowser::Select(const std::string& name) {
  for (int i = 0; i < model_->rowCount(); ++i)
    if (model_->RecordAt(i)->name == name) {
      table_->setCurrentIndex(model_->index(i, 0));
      ShowDetails(model_->RecordAt(i));
      return true;
    }
  return false;
}

std::vector<std::string> LibraryBrowser::ListedNames() const {
  std::vector<std::string> v;
  for (const SkillRecord& r : model_->records()) v.push_back(r.name);
  return v;
}

void LibraryBrowser::ShowDetails(const SkillRecord* r) {
  if (r == nullptr) {
    details_->setHtml("<p style='color:#55606b'>Select a skill to see its parameters and provenance.</p>");
    return;
  }
  QString h;
  h += "<h3 style='margin-bottom:2px'>" + H(r->name) + " <span style='color:#55606b; font-weight:normal'>version " +
       QString::number(r->version) + "</span></h3>";
  if (library_) {
    QStringList vs;
    for (int v : library_->Versions(r->name)) vs << QString::number(v);
    if (vs.size() > 1) h += "<p style='color:#55606b; margin-top:0'>versions " + vs.join(", ") + "</p>";
  }
  h += "<p>" + H(r->description) + "</p>";
  h += "<p><b>Requires</b> " + RequirementsText(r->requirements).toHtmlEscaped();
  if (caps_) {
    const std::vector<std::string> unmet = UnmetRequirements(*caps_, r->requirements);
    if (unmet.empty()) {
      h += " &nbsp;<span style='color:#1b5e20'>&#10004; runnable on this station</span>";
    } else {
      QStringList u;
      for (const std::string& s : unmet) u << H(s);
      h += "<br><span style='color:#8a1c1c'>&#10008; not runnable here: " + u.join("; ") + "</span>";
    }
  }
  h += "</p>";
  if (!r->parameters.empty()) {
    h += "<p><b>Parameters</b></p><table cellspacing='0' cellpadding='3' border='1' style='border-color:#c9d2dc; "
         "border-collapse:collapse'><tr style='background:#eef2f7'><th align='left'>name</th><th align='left'>type</th>"
         "<th align='right'>default</th><th align='left'>range</th><th align='left'>visibility</th>"
         "<th align='left'>description</th></tr>";
    for (const SkillParameter& p : r->parameters) {
      QString range;
      if (p.min || p.max)
        range = "[" + (p.min ? Q(FormatDouble(*p.min)) : QString()) + ", " + (p.max ? Q(FormatDouble(*p.max)) : QString()) + "]";
      h += "<tr><td>" + H(p.name) + "</td><td>" + H(ToString(p.type)) + "</td><td align='right'>" + H(p.default_value) +
           (p.unit.empty() ? QString() : " " + H(p.unit)) + "</td><td>" + range + "</td><td>" +
           (p.expert ? "expert" : "basic") + "</td><td>" + H(p.description) + "</td></tr>";
    }
    h += "</table>";
  }
  const Provenance& pv = r->provenance;
  h += "<p><b>Provenance</b></p><table cellpadding='2'>";
  auto row = [&](const QString& k, const QString& v) { h += "<tr><td style='color:#55606b'>" + k + "</td><td>" + v + "</td></tr>"; };
  row("author", pv.author.empty() ? QString("-") : H(pv.author));
  row("created", H(pv.created));
  row("runs", QString::number(pv.runs));
  row("success rate", pv.runs ? QString("%1 % (%2 of %3)").arg(r->success_rate() * 100.0, 0, 'f', 0).arg(pv.successes).arg(pv.runs)
                              : QString("- (never run)"));
  row("mean cycle time", pv.successes ? QString("%1 s").arg(pv.mean_cycle_time_s, 0, 'f', 2) : QString("-"));
  row("last run", pv.last_run.empty() ? QString("-") : H(pv.last_run));
  row("format", H(r->format));
  row("content hash", "<tt>" + H(r->content_hash.substr(0, 16)) + "&hellip;</tt>");
  h += "</table>";
  details_->setHtml(h);
}

}  // namespace fc::studio
