#include "app/sequence_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMimeData>
#include <QStyle>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>

namespace fc::studio {

namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }
// the library browser's drag format (library_browser.h kSkillMimeType)
constexpr const char* kSkillMime = "application/x-forcecell-skill";
enum Column { kStep, kOperation, kMoves, kSkill, kPlan, kColumns };
enum ParamColumn { kParam, kValue, kUnit, kRange, kDefault, kAbout, kParamColumns };
}  // namespace

SequencePanel::SequencePanel(StudioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QToolBar(this);
  bar->setObjectName("sequence_toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->setIconSize(QSize(16, 16));
  generate_ = bar->addAction(style()->standardIcon(QStyle::SP_BrowserReload), "Generate");
  generate_->setObjectName("generate_sequence");
  generate_->setShortcut(QKeySequence(Qt::Key_F7));
  generate_->setShortcutContext(Qt::WindowShortcut);
  generate_->setToolTip("Plan the assembly graph into a sequence of operations with the skill library (F7)");
  bar->addSeparator();
  up_ = bar->addAction(style()->standardIcon(QStyle::SP_ArrowUp), "Up");
  up_->setObjectName("step_up");
  up_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Up));
  up_->setToolTip("Move the selected step earlier (Ctrl+Shift+Up); refused where the assembly graph orders it");
  down_ = bar->addAction(style()->standardIcon(QStyle::SP_ArrowDown), "Down");
  down_->setObjectName("step_down");
  down_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Down));
  down_->setToolTip("Move the selected step later (Ctrl+Shift+Down)");
  for (QAction* a : {up_, down_}) a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  layout->addWidget(bar);

  table_ = new QTableWidget(0, kColumns, this);
  table_->setObjectName("sequence_table");
  table_->setHorizontalHeaderLabels({"#", "Operation", "Moves", "Mating skill", "Plan"});
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAcceptDrops(true);
  table_->viewport()->setAcceptDrops(true);
  table_->viewport()->installEventFilter(this);
  layout->addWidget(table_, 1);
  params_title_ = new QLabel(this);
  params_title_->setObjectName("parameters_title");
  layout->addWidget(params_title_);
  params_ = new QTableWidget(0, kParamColumns, this);
  params_->setObjectName("parameter_table");
  params_->setHorizontalHeaderLabels({"Parameter", "Value", "Unit", "Range", "Default", "What it sets"});
  params_->verticalHeader()->setVisible(false);
  params_->setSelectionMode(QAbstractItemView::SingleSelection);
  params_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::AnyKeyPressed);
  params_->setAlternatingRowColors(true);
  params_->horizontalHeader()->setStretchLastSection(true);
  params_->setToolTip("Edit a value to set it for this operation (an empty cell: the library's default)");
  layout->addWidget(params_, 1);
  status_ = new QLabel(this);
  status_->setObjectName("sequence_status");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);

  connect(generate_, &QAction::triggered, this, [this] { Generate(); });
  connect(up_, &QAction::triggered, this, [this] { MoveCurrent(-1); });
  connect(down_, &QAction::triggered, this, [this] { MoveCurrent(+1); });
  connect(table_, &QTableWidget::currentCellChanged, this, [this] {
    UpdateActions();
    if (!rebuilding_) ShowParameters();
  });
  connect(params_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* it) {
    if (rebuilding_ || it->column() != kValue) return;
    SetParameter(params_->item(it->row(), kParam)->data(Qt::UserRole).toString(), it->text().trimmed());
  });
  connect(doc_, &StudioDocument::changed, this, [this] {
    error_.clear();
    Rebuild();
  });
  Rebuild();
}

QComboBox* SequencePanel::skill_combo(int row) const {
  return qobject_cast<QComboBox*>(table_->cellWidget(row, kSkill));
}

QString SequencePanel::status() const { return status_->text(); }
int SequencePanel::current_step() const { return table_->currentRow(); }

void SequencePanel::ShowResult(const EditResult& r, const QString& ok_text) {
  if (r.ok) {
    emit message(ok_text, false);
    return;
  }
  error_ = Q(r.message);
  Rebuild();
  emit message(error_, true);
}

EditResult SequencePanel::Generate() {
  const EditResult r = doc_->GenerateSequence();
  const size_t n = doc_->sequence().steps.size();
  ShowResult(r, QString("planned %1 step%2").arg(n).arg(n == 1 ? "" : "s"));
  return r;
}

EditResult SequencePanel::MoveCurrent(int delta) {
  const int row = current_step();
  if (row < 0) {
    const EditResult r = EditResult::Error("select a step to move", "sequence");
    ShowResult(r, {});
    return r;
  }
  const int to = row + delta;
  const EditResult r = doc_->MoveSequenceStep(row, to);
  ShowResult(r, QString("moved step %1 to %2").arg(row + 1).arg(to + 1));
  if (r.ok) table_->setCurrentCell(to, kOperation);
  return r;
}

EditResult SequencePanel::PickSkill(int row, const QString& skill, int version) {
  const auto& steps = doc_->sequence().steps;
  if (row < 0 || row >= static_cast<int>(steps.size())) return EditResult::Error("no such step", "sequence");
  const std::string op = steps[row].operation;
  const EditResult r = doc_->SetOperationSkill(op, skill.toStdString(), version);
  ShowResult(r, "skill of " + Q(op) + ": " + skill);
  if (!r.ok) Rebuild();   // the combo shows the skill the step has again
  return r;
}

EditResult SequencePanel::SetParameter(const QString& name, const QString& value) {
  const int row = current_step();
  const auto& steps = doc_->sequence().steps;
  if (row < 0 || row >= static_cast<int>(steps.size())) {
    const EditResult r = EditResult::Error("select a step to set its skill's parameters", "sequence");
    ShowResult(r, {});
    return r;
  }
  const std::string op = steps[row].operation;
  const EditResult r = doc_->SetOperationParameter(op, name.toStdString(), value.toStdString());
  ShowResult(r, name + " of " + Q(op) + ": " + (value.isEmpty() ? QString("default") : value));
  if (!r.ok) ShowParameters();   // the cell shows the value the operation has again
  return r;
}

void SequencePanel::ShowParameters() {
  const bool was = rebuilding_;
  rebuilding_ = true;
  params_->clearContents();
  params_->setRowCount(0);
  const int row = current_step();
  const std::optional<SkillRecord> rec = doc_->StepSkillRecord(row);
  if (!rec) {
    params_title_->setText(doc_->sequence().Empty() ? "Skill parameters: plan the sequence first"
                                                    : "Skill parameters: select a step");
    rebuilding_ = was;
    return;
  }
  const SequenceStep& st = doc_->sequence().steps[row];
  const AssemblyOperationSpec* op = nullptr;
  for (const AssemblyOperationSpec& o : doc_->spec().assembly.operations)
    if (o.id == st.operation) op = &o;
  params_title_->setText(QString("Parameters of %1 v%2 in %3").arg(Q(rec->name)).arg(rec->version).arg(Q(st.operation)));
  params_->setRowCount(static_cast<int>(rec->parameters.size()));
  for (int i = 0; i < static_cast<int>(rec->parameters.size()); ++i) {
    const SkillParameter& p = rec->parameters[i];
    std::string value = p.default_value;
    bool set = false;
    if (op != nullptr)
      for (const AssemblyParamSpec& v : op->params)
        if (v.name == p.name) {
          value = v.value;
          set = true;
        }
    auto cell = [&](int col, const QString& text, bool editable) {
      auto* it = new QTableWidgetItem(text);
      if (!editable) it->setFlags(it->flags() & ~Qt::ItemIsEditable);
      if (p.expert) it->setForeground(QColor("#6a6a6a"));
      QFont f = it->font();
      f.setBold(set && col == kValue);
      f.setItalic(p.expert && col == kParam);
      it->setFont(f);
      params_->setItem(i, col, it);
      return it;
    };
    QTableWidgetItem* name = cell(kParam, Q(p.name) + (p.expert ? " (expert)" : ""), false);
    name->setData(Qt::UserRole, Q(p.name));
    cell(kValue, Q(value), !p.at.empty())
        ->setToolTip(p.at.empty() ? "Set by the project's frame binding" : "Goes to " + Q(p.at));
    cell(kUnit, Q(p.unit), false);
    cell(kRange,
         p.min || p.max ? QString("[%1, %2]").arg(p.min ? Q(FormatDouble(*p.min)) : "", p.max ? Q(FormatDouble(*p.max)) : "")
                        : QString("-"),
         false);
    cell(kDefault, Q(p.default_value), false);
    cell(kAbout, Q(p.description), false);
  }
  params_->resizeColumnsToContents();
  rebuilding_ = was;
}

void SequencePanel::UpdateActions() {
  const int row = current_step(), n = table_->rowCount();
  const bool fresh = !doc_->sequence().Empty() && !doc_->sequence().stale;
  up_->setEnabled(fresh && row > 0);
  down_->setEnabled(fresh && row >= 0 && row + 1 < n);
}

void SequencePanel::Rebuild() {
  rebuilding_ = true;
  const int keep = table_->currentRow();
  const AssemblySequence& seq = doc_->sequence();
  table_->clearContents();
  table_->setRowCount(static_cast<int>(seq.steps.size()));
  QStringList runnable;
  if (!seq.Empty())
    for (const std::string& s : doc_->RunnableSkills()) runnable << Q(s);
  for (int i = 0; i < static_cast<int>(seq.steps.size()); ++i) {
    const SequenceStep& st = seq.steps[i];
    auto item = [&](int col, const QString& text) {
      auto* it = new QTableWidgetItem(text);
      it->setToolTip(Q(st.text));
      if (seq.stale) it->setForeground(QColor("#8a8a8a"));
      table_->setItem(i, col, it);
    };
    item(kStep, QString::number(i + 1));
    item(kOperation, Q(st.operation));
    item(kMoves, Q(st.moved + " \u2192 " + st.base));
    item(kPlan, Q(st.text.substr(st.text.find(": ") == std::string::npos ? 0 : st.text.find(": ") + 2)));
    auto* combo = new QComboBox(table_);
    combo->setObjectName(QString("skill_%1").arg(i));
    QStringList items = runnable;
    if (!items.contains(Q(st.skill))) items.prepend(Q(st.skill));
    combo->addItems(items);
    combo->setCurrentText(Q(st.skill));
    combo->setToolTip(QString("The library skill that does the mating of %1 (now %2 v%3)")
                          .arg(Q(st.operation), Q(st.skill))
                          .arg(st.skill_version));
    connect(combo, &QComboBox::activated, this, [this, i, combo] {
      if (!rebuilding_ && combo->currentText().toStdString() != doc_->sequence().steps[i].skill)
        PickSkill(i, combo->currentText());
    });
    table_->setCellWidget(i, kSkill, combo);
  }
  table_->resizeColumnsToContents();
  table_->setColumnWidth(kSkill, std::max(table_->columnWidth(kSkill), 150));
  if (keep >= 0 && keep < table_->rowCount()) table_->setCurrentCell(keep, kOperation);
  ShowParameters();
  QString text, colour = "#333";
  if (!error_.isEmpty()) {
    text = error_;
    colour = "#c01818";
  } else if (seq.Empty()) {
    text = "No sequence yet: Generate plans the assembly graph with the skill library.";
    colour = "#666";
  } else if (seq.stale) {
    text = "The station changed since this was planned: Generate again.";
    colour = "#b06000";
  } else {
    text = QString("%1 steps planned; each picks its part by position, runs its skill, releases and retracts.")
               .arg(seq.steps.size());
    colour = "#24844a";
  }
  status_->setText(text);
  status_->setStyleSheet(QString("color: %1; padding: 3px;").arg(colour));
  rebuilding_ = false;
  UpdateActions();
}

bool SequencePanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched != table_->viewport()) return QWidget::eventFilter(watched, event);
  if (event->type() == QEvent::DragEnter || event->type() == QEvent::DragMove) {
    auto* e = static_cast<QDropEvent*>(event);
    if (e->mimeData()->hasFormat(kSkillMime) && table_->rowAt(e->position().toPoint().y()) >= 0) {
      e->acceptProposedAction();
      return true;
    }
  } else if (event->type() == QEvent::Drop) {
    auto* e = static_cast<QDropEvent*>(event);
    const int row = table_->rowAt(e->position().toPoint().y());
    const QJsonObject o = QJsonDocument::fromJson(e->mimeData()->data(kSkillMime)).object();
    if (row >= 0 && o.contains("name")) {
      PickSkill(row, o.value("name").toString(), o.value("version").toInt());
      e->acceptProposedAction();
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace fc::studio
