#include "app/main_window.h"

#include <algorithm>
#include <filesystem>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QTreeView>

#include "app/property_panel.h"
#include "app/viewport.h"

namespace fc::studio {

namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

MainWindow::MainWindow(bool use_settings, bool interactive, QWidget* parent)
    : QMainWindow(parent), use_settings_(use_settings), interactive_(interactive) {
  setObjectName("forcecell_studio");
  tree_model_ = new StationTreeModel(&doc_, this);
  viewport_ = new Viewport(&doc_, this);
  viewport_->setObjectName("viewport");
  setCentralWidget(viewport_);
  BuildDocks();
  BuildActions();

  message_ = new QLabel(this);
  cursor_ = new QLabel("cursor: -", this);
  cursor_->setMinimumWidth(330);
  units_ = new QLabel("units: mm, deg  (SI inside)", this);
  statusBar()->addWidget(message_, 1);
  statusBar()->addPermanentWidget(cursor_);
  statusBar()->addPermanentWidget(units_);

  connect(viewport_, &Viewport::cursorInfo, cursor_, &QLabel::setText);
  connect(viewport_, &Viewport::picked, this, [this](const ItemRef& item) {
    SelectItem(item);
    if (item.Valid()) Log(QString("picked %1 %2").arg(ItemKindName(item.kind), Q(item.name)));
  });
  connect(viewport_, &Viewport::log, this, [this](const QString& t, bool e) { Log(t, e); });
  connect(props_, &PropertyPanel::message, this, [this](const QString& t, bool e) {
    ShowMessage(t, e);
    Log(t, e);
  });
  connect(props_, &PropertyPanel::renamed, this, [this](const QString&, const QString& to) {
    SelectItem({ItemKind::kFrame, to.toStdString()});
  });
  connect(tree_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this] { OnTreeSelection(); });
  connect(tree_model_, &QAbstractItemModel::modelAboutToBeReset, this, [this] { resetting_ = true; });
  connect(tree_model_, &QAbstractItemModel::modelReset, this, [this] {
    tree_->expandAll();
    FitTreeColumns();
    resetting_ = false;
    const ItemRef keep = selected_;
    selected_ = {};
    SelectItem(keep);  // gone (an undone add): nothing selected
  });
  connect(&doc_, &StudioDocument::dirtyChanged, this, [this] { UpdateTitle(); });
  connect(&doc_, &StudioDocument::changed, this, [this] { UpdateTitle(); });

  resize(1600, 1000);
  if (use_settings_) {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
  }
  tree_->expandAll();
  FitTreeColumns();
  UpdateTitle();
  ShowMessage("ready", false);
}

MainWindow::~MainWindow() {
  // the widgets and the tree model use doc_, a member that dies before QObject deletes the
  // children: delete them first (a focused field applies its edit when it loses focus)
  for (QDockWidget* d : findChildren<QDockWidget*>()) delete d;
  delete viewport_;
  delete tree_model_;
}

void MainWindow::BuildDocks() {
  tree_ = new QTreeView(this);
  tree_->setObjectName("station_tree");
  tree_->setModel(tree_model_);
  tree_->setHeaderHidden(false);
  tree_->setUniformRowHeights(true);
  tree_->setAlternatingRowColors(true);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Interactive);
  tree_->header()->setStretchLastSection(true);
  auto* tree_dock = new QDockWidget("Station", this);
  tree_dock->setObjectName("dock_station");
  tree_dock->setWidget(tree_);
  addDockWidget(Qt::LeftDockWidgetArea, tree_dock);

  props_ = new PropertyPanel(&doc_, this);
  props_->setObjectName("properties");
  auto* props_dock = new QDockWidget("Properties", this);
  props_dock->setObjectName("dock_properties");
  props_dock->setWidget(props_);
  addDockWidget(Qt::RightDockWidgetArea, props_dock);

  log_ = new QPlainTextEdit(this);
  log_->setObjectName("log");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  QFont mono("DejaVu Sans Mono");
  mono.setStyleHint(QFont::Monospace);
  mono.setPointSizeF(9);
  log_->setFont(mono);
  auto* log_dock = new QDockWidget("Messages", this);
  log_dock->setObjectName("dock_messages");
  log_dock->setWidget(log_);
  addDockWidget(Qt::BottomDockWidgetArea, log_dock);
  resizeDocks({tree_dock, props_dock}, {330, 320}, Qt::Horizontal);
  resizeDocks({log_dock}, {150}, Qt::Vertical);
}

void MainWindow::FitTreeColumns() {
  tree_->resizeColumnToContents(0);
  tree_->setColumnWidth(0, std::min(tree_->columnWidth(0), 200));
}

void MainWindow::BuildActions() {
  QStyle* st = style();
  QMenu* file = menuBar()->addMenu("&File");
  QAction* a_new = file->addAction(st->standardIcon(QStyle::SP_FileIcon), "&New", QKeySequence::New, this, [this] {
    if (!MaybeDiscard()) return;
    doc_.New();
    Log("new station");
  });
  QAction* a_open = file->addAction(st->standardIcon(QStyle::SP_DialogOpenButton), "&Open...", QKeySequence::Open,
                                    this, [this] {
    if (!MaybeDiscard()) return;
    const QString f = QFileDialog::getOpenFileName(this, "Open a project (project.xml) or station",
                                                   {}, "forcecell (project.xml station.xml *.xml)");
    if (!f.isEmpty()) OpenProject(f);
  });
  QAction* a_save = file->addAction(st->standardIcon(QStyle::SP_DialogSaveButton), "&Save", QKeySequence::Save,
                                    this, [this] {
    if (doc_.station_path().empty()) {
      const QString d = QFileDialog::getExistingDirectory(this, "Save the station into a folder");
      if (!d.isEmpty()) SaveProjectAs(d);
    } else {
      SaveProject();
    }
  });
  file->addAction("Save &As...", QKeySequence::SaveAs, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, "Save the project into a folder");
    if (!d.isEmpty()) SaveProjectAs(d);
  });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* a_undo = doc_.undo_stack()->createUndoAction(this, "&Undo");
  a_undo->setShortcut(QKeySequence::Undo);
  a_undo->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
  QAction* a_redo = doc_.undo_stack()->createRedoAction(this, "&Redo");
  a_redo->setShortcut(QKeySequence::Redo);
  a_redo->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
  edit->addAction(a_undo);
  edit->addAction(a_redo);
  edit->addSeparator();
  edit->addAction("Add &Frame", QKeySequence(Qt::CTRL | Qt::Key_F), this, [this] { AddFrame(); });
  edit->addAction("Remove Frame", QKeySequence::Delete, this, [this] { RemoveFrame(); });

  QMenu* view = menuBar()->addMenu("&View");
  QToolBar* tb = addToolBar("Main");
  tb->setObjectName("toolbar_main");
  tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tb->addAction(a_new);
  tb->addAction(a_open);
  tb->addAction(a_save);
  tb->addSeparator();
  tb->addAction(a_undo);
  tb->addAction(a_redo);
  tb->addSeparator();
  auto* views = new QActionGroup(this);
  struct V {
    const char* text;
    render::NamedView view;
    Qt::Key key;
  };
  for (const V& v : {V{"Front", render::NamedView::kFront, Qt::Key_1}, V{"Top", render::NamedView::kTop, Qt::Key_2},
                     V{"Iso", render::NamedView::kIso, Qt::Key_3}, V{"Side", render::NamedView::kSide, Qt::Key_4}}) {
    QAction* a = view->addAction(v.text, QKeySequence(v.key), this, [this, w = v.view] { SetView(w); });
    a->setCheckable(true);
    a->setChecked(v.view == render::NamedView::kIso);
    a->setToolTip(QString("%1 view (%2)").arg(v.text).arg(QKeySequence(v.key).toString()));
    views->addAction(a);
    view_actions_[static_cast<int>(v.view)] = a;
    tb->addAction(a);
  }
  menuBar()->addMenu("&Help")->addAction("&About", this, [this] {
    QMessageBox::about(this, "forcecell studio",
                       "forcecell studio: the station editor of forcecell, force-controlled robotic assembly.");
  });
}

QString MainWindow::status_message() const { return message_->text(); }
QString MainWindow::cursor_text() const { return cursor_->text(); }

void MainWindow::ShowMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? "color: #c01818; font-weight: bold;" : "");
}

void MainWindow::Log(const QString& text, bool error) {
  const QString line = QDateTime::currentDateTime().toString("hh:mm:ss") + (error ? "  error  " : "         ") + text;
  log_->appendPlainText(line);
}

void MainWindow::UpdateTitle() {
  setWindowTitle(Q(doc_.DisplayName()) + "[*] - forcecell studio");
  setWindowModified(doc_.dirty());
}

EditResult MainWindow::OpenProject(const QString& path) {
  const EditResult r = doc_.Open(path.toStdString());
  if (!r.ok) {
    ShowMessage(Q(r.message), true);
    Log(Q(r.message), true);
    if (interactive_ && isVisible()) QMessageBox::warning(this, "Cannot open", Q(r.message));
    return r;
  }
  const StationSpec& s = doc_.spec();
  Log(QString("opened %1: %2 robots, %3 sensors, %4 fixtures, %5 parts, %6 frames, %7 tools")
          .arg(Q(doc_.station_path()))
          .arg(s.robots.size())
          .arg(s.sensors.size())
          .arg(s.fixtures.size())
          .arg(s.parts.size())
          .arg(s.frames.size())
          .arg(s.tools.size()));
  if (!viewport_->scene_error().empty()) Log(Q(viewport_->scene_error()), true);
  viewport_->SetView(render::NamedView::kIso);
  ShowMessage("opened " + Q(doc_.DisplayName()), false);
  if (use_settings_) QSettings().setValue("last_project", path);
  return r;
}

EditResult MainWindow::SaveProject() {
  const EditResult r = doc_.Save();
  ShowMessage(r.ok ? "saved " + Q(doc_.station_path()) : Q(r.message), !r.ok);
  Log(r.ok ? "saved " + Q(doc_.station_path()) : Q(r.message), !r.ok);
  return r;
}

EditResult MainWindow::SaveProjectAs(const QString& folder) {
  const EditResult r = doc_.SaveAs(folder.toStdString());
  ShowMessage(r.ok ? "saved " + Q(doc_.station_path()) : Q(r.message), !r.ok);
  Log(r.ok ? "saved " + Q(doc_.station_path()) : Q(r.message), !r.ok);
  if (r.ok && use_settings_)
    QSettings().setValue("last_project", Q(doc_.project_folder().empty() ? doc_.station_path() : doc_.project_folder()));
  return r;
}

void MainWindow::OpenLastProject() {
  const QString last = QSettings().value("last_project").toString();
  if (!last.isEmpty() && std::filesystem::exists(last.toStdString())) OpenProject(last);
}

void MainWindow::SetView(render::NamedView view) {
  if (QAction* a = view_actions_[static_cast<int>(view)]) a->setChecked(true);
  viewport_->SetView(view);
}

void MainWindow::SelectItem(const ItemRef& item) {
  const QModelIndex i = tree_model_->IndexOf(item);
  if (!i.isValid()) {
    tree_->selectionModel()->clearSelection();
    selected_ = {};
    props_->SetItem({});
    viewport_->SetSelection({});
    return;
  }
  tree_->selectionModel()->setCurrentIndex(i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  tree_->scrollTo(i);
  OnTreeSelection();
}

void MainWindow::OnTreeSelection() {
  if (resetting_) return;
  const ItemRef item = tree_model_->RefAt(tree_->selectionModel()->currentIndex());
  if (item == selected_ && props_->item() == item) return;
  selected_ = item;
  props_->SetItem(item);
  viewport_->SetSelection(item);
}

void MainWindow::AddFrame() {
  FrameSpec f;
  f.attached_to = "world";
  if (selected_.kind == ItemKind::kFrame || selected_.kind == ItemKind::kPart ||
      selected_.kind == ItemKind::kFixture || selected_.kind == ItemKind::kSensor)
    f.attached_to = selected_.name;
  for (int i = 1;; ++i) {
    f.name = "frame_" + std::to_string(i);
    bool used = false;
    for (const FrameSpec& x : doc_.spec().frames) used |= x.name == f.name;
    if (!used) break;
  }
  const EditResult r = doc_.AddFrame(f);
  ShowMessage(r.ok ? "added frame " + Q(f.name) + " on " + Q(f.attached_to) : Q(r.message), !r.ok);
  Log(r.ok ? "added frame " + Q(f.name) + " on " + Q(f.attached_to) : Q(r.message), !r.ok);
  if (r.ok) SelectItem({ItemKind::kFrame, f.name});
}

void MainWindow::RemoveFrame() {
  if (selected_.kind != ItemKind::kFrame) {
    ShowMessage("select a frame to remove", true);
    return;
  }
  const std::string name = selected_.name;
  const EditResult r = doc_.RemoveFrame(name);
  ShowMessage(r.ok ? "removed frame " + Q(name) : Q(r.message), !r.ok);
  Log(r.ok ? "removed frame " + Q(name) : Q(r.message), !r.ok);
}

bool MainWindow::MaybeDiscard() {
  if (!doc_.dirty() || !interactive_) return true;
  const auto b = QMessageBox::question(this, "Unsaved changes",
                                       "The station has unsaved changes. Save them first?",
                                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (b == QMessageBox::Cancel) return false;
  if (b == QMessageBox::Save) return SaveProject().ok;
  return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!MaybeDiscard()) {
    e->ignore();
    return;
  }
  if (use_settings_) {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
  }
  e->accept();
}

}  // namespace fc::studio
