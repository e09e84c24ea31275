#include "app/main_window.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFormLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QTreeView>

#include "app/assembly_graph_view.h"
#include "app/jog_panel.h"
#include "app/library_browser.h"
#include "app/property_panel.h"
#include "app/run_panel.h"
#include "app/sequence_panel.h"
#include "app/skill_composer_widget.h"
#include "app/snapping.h"
#include "app/viewport.h"

namespace fc::studio {

namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }

// Small drawn icons for the kinds of station objects (the style's standard icons have none).
QIcon KindIcon(NewObjectKind k) {
  QPixmap pm(32, 32);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  const QPen outline(QColor("#30343a"), 1.6);
  p.setPen(outline);
  switch (k) {
    case NewObjectKind::kRobot:   // a base, two links and a gripper
      p.setBrush(QColor("#b8bec6"));
      p.drawRoundedRect(QRectF(6, 24, 20, 6), 2, 2);
      p.setPen(QPen(QColor("#5d6670"), 5, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(QPointF(16, 24), QPointF(12, 12));
      p.drawLine(QPointF(12, 12), QPointF(24, 8));
      p.setPen(outline);
      p.setBrush(QColor("#e8a33d"));
      p.drawEllipse(QPointF(12, 12), 3, 3);
      p.drawRect(QRectF(24, 5, 4, 7));
      break;
    case NewObjectKind::kSensor:  // a load cell with its force arrow
      p.setBrush(QColor("#e07b39"));
      p.drawRect(QRectF(7, 16, 18, 9));
      p.drawEllipse(QRectF(7, 12, 18, 7));
      p.setPen(QPen(QColor("#c01818"), 2.4));
      p.drawLine(QPointF(16, 2), QPointF(16, 11));
      p.drawLine(QPointF(12, 7), QPointF(16, 11));
      p.drawLine(QPointF(20, 7), QPointF(16, 11));
      break;
    case NewObjectKind::kFixture: {  // a plate with a corner wall
      p.setBrush(QColor("#aeb6c0"));
      QPolygonF plate({QPointF(3, 22), QPointF(19, 28), QPointF(29, 20), QPointF(13, 15)});
      p.drawPolygon(plate);
      p.setBrush(QColor("#7d8894"));
      p.drawPolygon(QPolygonF({QPointF(13, 15), QPointF(29, 20), QPointF(29, 12), QPointF(13, 7)}));
      break;
    }
    case NewObjectKind::kPart: {  // a cube
      p.setBrush(QColor("#7fa7d6"));
      p.drawPolygon(QPolygonF({QPointF(6, 10), QPointF(16, 5), QPointF(26, 10), QPointF(16, 15)}));
      p.setBrush(QColor("#4f7fb8"));
      p.drawPolygon(QPolygonF({QPointF(6, 10), QPointF(16, 15), QPointF(16, 28), QPointF(6, 23)}));
      p.setBrush(QColor("#3a6494"));
      p.drawPolygon(QPolygonF({QPointF(16, 15), QPointF(26, 10), QPointF(26, 23), QPointF(16, 28)}));
      break;
    }
    case NewObjectKind::kTool:    // a TCP: a cross in a circle
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(QColor("#24844a"), 2.2));
      p.drawEllipse(QPointF(16, 16), 9, 9);
      p.drawLine(QPointF(16, 3), QPointF(16, 29));
      p.drawLine(QPointF(3, 16), QPointF(29, 16));
      break;
    case NewObjectKind::kShape:  // a box with a plus
      p.setBrush(QColor("#aeb6c0"));
      p.drawRect(QRectF(4, 10, 16, 16));
      p.setPen(QPen(QColor("#24844a"), 2.6));
      p.drawLine(QPointF(24, 4), QPointF(24, 14));
      p.drawLine(QPointF(19, 9), QPointF(29, 9));
      break;
    case NewObjectKind::kMaterial:  // a swatch
      p.setBrush(QColor("#c9a26b"));
      p.drawRoundedRect(QRectF(5, 5, 22, 22), 4, 4);
      p.setPen(QPen(QColor("#8a6a3b"), 1.4));
      for (int i = 0; i < 3; ++i) p.drawLine(QPointF(8, 11 + 5 * i), QPointF(24, 9 + 5 * i));
      break;
  }
  return QIcon(pm);
}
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

  // unsaved edits are autosaved (a crash loses at most one period of work); Save removes them
  autosave_timer_ = new QTimer(this);
  autosave_timer_->setObjectName("autosave_timer");
  autosave_timer_->setInterval(kAutosavePeriod);
  connect(autosave_timer_, &QTimer::timeout, this, [this] {
    const EditResult r = doc_.Autosave();
    if (!r.ok) Log(Q(r.message), true);
  });
  autosave_timer_->start();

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
    recent_ = s.value("recent_projects").toStringList();
    UpdateRecentMenu();
    render::NamedView v = render::NamedView::kIso;
    if (render::ParseNamedView(s.value("view/named", "iso").toString().toStdString(), &v)) SetView(v);
    SetHandle(s.value("viewport/handle_mode").toString() == "rotate" ? GizmoMode::kRotate : GizmoMode::kMove,
              s.value("viewport/handle_space").toString() == "local" ? GizmoSpace::kLocal : GizmoSpace::kWorld);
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
  assembly_ = new AssemblyGraphPanel(&doc_, interactive_, this);
  assembly_->setObjectName("assembly_graph");
  auto* assembly_dock = new QDockWidget("Assembly graph", this);
  assembly_dock->setObjectName("dock_assembly_graph");
  assembly_dock->setWidget(assembly_);
  addDockWidget(Qt::BottomDockWidgetArea, assembly_dock);
  splitDockWidget(log_dock, assembly_dock, Qt::Horizontal);

  sequence_ = new SequencePanel(&doc_, this);
  sequence_->setObjectName("sequence");
  auto* sequence_dock = new QDockWidget("Sequence", this);
  sequence_dock->setObjectName("dock_sequence");
  sequence_dock->setWidget(sequence_);
  addDockWidget(Qt::BottomDockWidgetArea, sequence_dock);
  splitDockWidget(assembly_dock, sequence_dock, Qt::Horizontal);
  // messages share the sequence's place: the assembly graph gets the width
  tabifyDockWidget(sequence_dock, log_dock);
  sequence_dock->raise();
  connect(assembly_, &AssemblyGraphPanel::message, this, &MainWindow::OnPanelMessage);
  connect(sequence_, &SequencePanel::message, this, &MainWindow::OnPanelMessage);

  // the skill composer shares the bottom with the sequence; the library sits under the
  // properties; both follow the document's library and station
  composer_ = new SkillComposerWidget(this);
  composer_->setObjectName("skill_composer");
  composer_->SetInteractive(interactive_);
  auto* composer_dock = new QDockWidget("Skill composer", this);
  composer_dock->setObjectName("dock_skill_composer");
  // its tables and state machine want more height than a bottom dock has: it scrolls
  auto* composer_scroll = new QScrollArea(composer_dock);
  composer_scroll->setWidgetResizable(true);
  composer_scroll->setFrameShape(QFrame::NoFrame);
  composer_scroll->setWidget(composer_);
  composer_dock->setWidget(composer_scroll);
  addDockWidget(Qt::BottomDockWidgetArea, composer_dock);
  tabifyDockWidget(sequence_dock, composer_dock);
  // the Run dock: the simulation of the saved project, live plots, the viewport animated
  run_panel_ = new RunPanel(&doc_, viewport_, interactive_, this);
  run_panel_->setObjectName("run_panel");
  auto* run_dock = new QDockWidget("Run", this);
  run_dock->setObjectName("dock_run");
  run_dock->setWidget(run_panel_);
  addDockWidget(Qt::BottomDockWidgetArea, run_dock);
  tabifyDockWidget(sequence_dock, run_dock);
  connect(run_panel_, &RunPanel::message, this, &MainWindow::OnPanelMessage);
  // F5 raises the dock: the run is watched there
  connect(run_panel_->run_action(), &QAction::triggered, run_dock, &QDockWidget::raise);
  // the Jog dock: the arms moved joint by joint or Cartesian, positions taught as frames
  jog_ = new JogPanel(&doc_, this);
  jog_->setObjectName("jog_panel");
  auto* jog_dock = new QDockWidget("Jog", this);
  jog_dock->setObjectName("dock_jog");
  jog_dock->setWidget(jog_);
  addDockWidget(Qt::BottomDockWidgetArea, jog_dock);
  tabifyDockWidget(sequence_dock, jog_dock);
  connect(jog_, &JogPanel::message, this, &MainWindow::OnPanelMessage);
  sequence_dock->raise();
  library_ = new LibraryBrowser(this);
  library_->setObjectName("library_browser");
  auto* library_dock = new QDockWidget("Skill library", this);
  library_dock->setObjectName("dock_skill_library");
  auto* library_scroll = new QScrollArea(library_dock);
  library_scroll->setWidgetResizable(true);
  library_scroll->setFrameShape(QFrame::NoFrame);
  library_scroll->setWidget(library_);
  library_dock->setWidget(library_scroll);
  addDockWidget(Qt::RightDockWidgetArea, library_dock);
  tabifyDockWidget(props_dock, library_dock);
  props_dock->raise();
  composer_->SetLibrary(doc_.library_path());
  library_->SetLibrary(doc_.library_path());
  // "runnable on this station" and the composer's requirements follow the station's robots
  // (their URDFs are loaded for that, so not on every edit)
  auto follow_robots = [this, robots = std::make_shared<std::string>("-")] {
    std::string now;
    for (const RobotPlacementSpec& r : doc_.spec().robots) now += r.name + "=" + r.urdf + ";";
    if (now == *robots) return;
    *robots = now;
    library_->SetStation(doc_.spec());
    composer_->SetStation(doc_.spec());
  };
  follow_robots();
  connect(&doc_, &StudioDocument::changed, this, follow_robots);

  resizeDocks({tree_dock, props_dock}, {330, 320}, Qt::Horizontal);
  resizeDocks({assembly_dock, sequence_dock}, {560, 640}, Qt::Horizontal);
  resizeDocks({assembly_dock}, {370}, Qt::Vertical);
}

void MainWindow::OnPanelMessage(const QString& text, bool error) {
  ShowMessage(text, error);
  Log(text, error);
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
  recent_menu_ = file->addMenu("Open &Recent");
  recent_menu_->setObjectName("file_recent");
  UpdateRecentMenu();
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
  QAction* a_recover = file->addAction("&Recover Autosaved Edits", this, [this] { RecoverAutosave(); });
  a_recover->setObjectName("file_recover");
  a_recover->setToolTip("Load the unsaved edits a crashed session autosaved (an undoable edit)");
  a_recover->setEnabled(false);
  connect(&doc_, &StudioDocument::changed, a_recover, [this, a_recover] { a_recover->setEnabled(doc_.has_recovery()); });
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, [this] { close(); });

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* a_undo = doc_.undo_stack()->createUndoAction(this, "&Undo");
  a_undo->setShortcut(QKeySequence::Undo);
  a_undo->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
  QAction* a_redo = doc_.undo_stack()->createRedoAction(this, "&Redo");
  a_redo->setShortcut(QKeySequence::Redo);
  a_redo->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
  // the toolbar says Undo / Redo; the menu and the tooltip say what ("Undo Move gray_box")
  a_undo->setIconText("Undo");
  a_redo->setIconText("Redo");
  edit->addAction(a_undo);
  edit->addAction(a_redo);
  edit->addSeparator();
  QAction* a_frame = edit->addAction("Add &Frame", QKeySequence(Qt::CTRL | Qt::Key_F), this, [this] { AddFrame(); });
  a_frame->setObjectName("add_frame");
  for (const bool face : {false, true}) {
    QAction* a_snap = edit->addAction(face ? "Snap Frame to Face &Centre" : "Snap Frame to &Vertex",
                                      QKeySequence(Qt::CTRL | Qt::SHIFT | (face ? Qt::Key_C : Qt::Key_V)), this,
                                      [this, face] { SnapSelectedFrame(face); });
    a_snap->setObjectName(face ? "snap_face" : "snap_vertex");
    a_snap->setToolTip(QString("Move the selected frame's origin to the nearest %1 of its part or fixture")
                           .arg(face ? "face centre" : "vertex"));
  }
  a_frame->setToolTip("Add a frame on the selected part, fixture, sensor or frame (Ctrl+F)");
  QAction* a_remove = edit->addAction(st->standardIcon(QStyle::SP_TrashIcon), "&Remove Selected", QKeySequence::Delete,
                                      this, [this] { RemoveSelected(); });
  a_remove->setObjectName("remove_selected");
  a_remove->setIconText("Remove");
  a_remove->setToolTip("Remove the selected object (Del); refused while something refers to it");

  QMenu* station = menuBar()->addMenu("&Station");
  struct NewObject {
    NewObjectKind kind;
    const char* text;
    const char* tip;
    Qt::Key key;
  };
  std::vector<QAction*> add_actions;
  for (const NewObject& n :
       {NewObject{NewObjectKind::kRobot, "Add &Robot...", "Add a robot from a URDF (resource:robots/... or a file)",
                  Qt::Key_R},
        NewObject{NewObjectKind::kSensor, "Add &Sensor...",
                  "Add an F/T sensor (on the table or a wrist) or an estimated one (from an arm's torques)", Qt::Key_S},
        NewObject{NewObjectKind::kFixture, "Add F&ixture...", "Add a fixture (a box) on the table or a table sensor",
                  Qt::Key_X},
        NewObject{NewObjectKind::kPart, "Add &Part...", "Add a part (a box) with its mass, material and uncertainty",
                  Qt::Key_P},
        NewObject{NewObjectKind::kTool, "Add &Tool...", "Add a tool centre point on an arm's flange", Qt::Key_T},
        NewObject{NewObjectKind::kMaterial, "Add &Material...", "Add a contact material (stiffness, damping, friction)",
                  Qt::Key_M},
        NewObject{NewObjectKind::kShape, "Add S&hape...", "Add a box (or a mesh) to a part or fixture", Qt::Key_B}}) {
    const QKeySequence key(Qt::CTRL | Qt::ALT | n.key);
    QAction* a = station->addAction(KindIcon(n.kind), n.text, key, this, [this, k = n.kind] { AddObject(k); });
    a->setObjectName(QString("add_%1").arg(NewObjectKindName(n.kind)));
    a->setToolTip(QString("%1 (%2)").arg(n.tip, key.toString()));
    add_actions.push_back(a);
  }
  QAction* a_mesh = station->addAction("Import &Mesh...", QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_I), this, [this] {
    if (!interactive_) return;
    const QString f = QFileDialog::getOpenFileName(this, "Import a mesh as a part or fixture", {},
                                                   "Meshes (*.stl *.obj *.dae *.gltf *.glb *.ply *.3ds *.fbx);;All files (*)");
    if (f.isEmpty()) return;
    bool ok = false;
    const QString as = QInputDialog::getItem(this, "Import mesh", "Import as", {"part", "fixture"}, 0, false, &ok);
    if (ok) AddObject(as == "fixture" ? NewObjectKind::kFixture : NewObjectKind::kPart, f);
  });
  a_mesh->setObjectName("import_mesh");
  a_mesh->setToolTip("Import an STL/OBJ/DAE/glTF mesh as a part (mass, material) or fixture (Ctrl+Alt+I)");
  station->addSeparator();
  station->addAction(a_remove);

  QMenu* assembly = menuBar()->addMenu("&Assembly");
  QAction* a_op = assembly_->add_action();
  a_op->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_O));
  a_op->setShortcutContext(Qt::WindowShortcut);
  a_op->setToolTip(a_op->toolTip() + " (Ctrl+Alt+O)");
  assembly->addAction(a_op);
  assembly->addAction(assembly_->edit_action());
  assembly->addAction(assembly_->remove_action());
  assembly->addSeparator();
  QAction* a_place = assembly->addAction("Define Relation by &Placement...", this, [this] {
    // the selected frame on a part; the base and the operation from a small form
    Isometry3 X_PF;
    const std::string part = selected_.kind == ItemKind::kFrame && doc_.model()
                                 ? FrameObject(*doc_.model(), selected_.name, &X_PF) : std::string();
    if (part.empty() || doc_.model()->FindPart(part) == nullptr) {
      ShowMessage("select a frame on the part to place (the relation's frame on the moved part) first", true);
      return;
    }
    QDialog d(this);
    d.setWindowTitle("Define relation by placement");
    auto* form = new QFormLayout(&d);
    auto* base = new QComboBox(&d);
    for (const FixtureSpec& f : doc_.spec().fixtures) base->addItem(Q(f.name));
    for (const PartSpec& p : doc_.spec().parts)
      if (p.name != part) base->addItem(Q(p.name));
    auto* op = new QComboBox(&d);
    auto fill_ops = [this, op, base, part] {   // the operations that put the part onto that base
      op->clear();
      op->addItem("(a new operation)");
      for (const AssemblyOperationSpec& o : doc_.spec().assembly.operations)
        if (o.moved == part && Q(o.base) == base->currentText()) op->addItem(Q(o.id));
    };
    fill_ops();
    connect(base, &QComboBox::currentTextChanged, op, fill_ops);
    form->addRow("Part frame", new QLabel(Q(selected_.name) + " on " + Q(part), &d));
    form->addRow("Onto", base);
    form->addRow("Operation", op);
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    form->addRow(bb);
    connect(bb, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    connect(bb, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    if (!interactive_ || d.exec() != QDialog::Accepted) return;
    BeginRelationByPlacement(selected_.name, base->currentText().toStdString(),
                             op->currentIndex() == 0 ? std::string() : op->currentText().toStdString());
  });
  a_place->setObjectName("relation_by_placement");
  a_place->setToolTip("Move the selected frame's part into its assembled place with the handles: the relation "
                      "(thesis Fig. 6.4) is taken from there; the part stays where it is");
  QAction* a_here = assembly->addAction("Define Relation &Here", QKeySequence(Qt::CTRL | Qt::Key_Return), this,
                                        [this] { DefineRelationHere(); });
  a_here->setObjectName("relation_here");
  a_here->setEnabled(false);
  connect(viewport_, &Viewport::placementChanged, a_here, [this, a_here] {
    a_here->setEnabled(viewport_->placing());
    if (!viewport_->placing()) pending_relation_.reset();
  });
  assembly->addSeparator();
  assembly->addAction(sequence_->generate_action());
  assembly->addAction(sequence_->up_action());
  assembly->addAction(sequence_->down_action());

  QMenu* run = menuBar()->addMenu("&Run");
  for (QAction* a : {run_panel_->run_action(), run_panel_->pause_action(), run_panel_->step_action(),
                     run_panel_->stop_action()})
    run->addAction(a);
  run->addSeparator();
  run->addAction(run_panel_->report_action());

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
  QToolBar* tb_station = addToolBar("Station");
  tb_station->setObjectName("toolbar_station");
  tb_station->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  for (size_t i = 0; i < 4; ++i) {   // robot, sensor, fixture, part
    add_actions[i]->setIconText(add_actions[i]->text().remove('&').remove("...").remove("Add "));
    tb_station->addAction(add_actions[i]);
  }
  tb_station->addAction(a_remove);
  tb_station->addSeparator();
  tb_station->addAction(sequence_->generate_action());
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
  view->addSeparator();
  tb->addSeparator();
  auto* handles = new QActionGroup(this);
  struct H {
    const char* text;
    const char* icon_text;
    const char* name;
    Qt::Key key;
    const char* tip;
  };
  const H hs[3] = {{"&Move Handle", "Move", "view_handle_move", Qt::Key_W,
                    "Move handle on the selection: drag an arrow to move along it (Ctrl: 5 mm steps) (W)"},
                   {"&Rotate Handle", "Rotate", "view_handle_rotate", Qt::Key_E,
                    "Rotate handle on the selection: drag a ring to turn about its axis (Ctrl: 15 deg steps) (E)"},
                   {"Handle in &Local Axes", "Local", "view_handle_local", Qt::Key_L,
                    "The handle's axes: the object's own (checked) or the world's (L)"}};
  for (int i = 0; i < 3; ++i) {
    QAction* a = view->addAction(hs[i].text);
    a->setObjectName(hs[i].name);
    a->setIconText(hs[i].icon_text);
    a->setShortcut(QKeySequence(hs[i].key));
    a->setToolTip(hs[i].tip);
    a->setCheckable(true);
    // the keys act in the viewport only (the tree's type-ahead, the composer's tables keep them)
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    viewport_->addAction(a);
    if (i < 2) handles->addAction(a);
    handle_actions_[i] = a;
    tb->addAction(a);
  }
  handle_actions_[0]->setChecked(true);
  connect(handle_actions_[0], &QAction::triggered, this, [this] {
    SetHandle(GizmoMode::kMove, viewport_->gizmo_space());
  });
  connect(handle_actions_[1], &QAction::triggered, this, [this] {
    SetHandle(GizmoMode::kRotate, viewport_->gizmo_space());
  });
  connect(handle_actions_[2], &QAction::triggered, this, [this](bool local) {
    SetHandle(viewport_->gizmo_mode(), local ? GizmoSpace::kLocal : GizmoSpace::kWorld);
  });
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
  viewport_->SetView(view_);
  ShowMessage("opened " + Q(doc_.DisplayName()), false);
  RememberProject(path);
  OfferRecovery();
  return r;
}

void MainWindow::OfferRecovery() {
  if (QAction* a = action("file_recover")) a->setEnabled(doc_.has_recovery());
  if (!doc_.has_recovery()) return;
  const QString text = QString("%1 has unsaved edits autosaved at %2 (the session did not end normally)")
                           .arg(Q(doc_.DisplayName()), Q(doc_.recovery_time()));
  Log(text + ": File > Recover Autosaved Edits loads them", false);
  ShowMessage(text, false);
  if (!interactive_ || !isVisible()) return;
  const auto b = QMessageBox::question(this, "Recover autosaved edits", text + ".\nRecover them?",
                                       QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
  if (b == QMessageBox::Yes) RecoverAutosave();
}

EditResult MainWindow::RecoverAutosave() {
  const EditResult r = doc_.Recover();
  ShowMessage(r.ok ? "recovered the autosaved edits (Undo returns to the saved station)" : Q(r.message), !r.ok);
  Log(r.ok ? "recovered the autosaved edits of " + Q(doc_.station_path()) : Q(r.message), !r.ok);
  if (QAction* a = action("file_recover")) a->setEnabled(doc_.has_recovery());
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
  if (r.ok) RememberProject(Q(doc_.project_folder().empty() ? doc_.station_path() : doc_.project_folder()));
  return r;
}

void MainWindow::RememberProject(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  recent_.removeAll(abs);
  recent_.prepend(abs);
  while (recent_.size() > kRecentProjects) recent_.removeLast();
  // later: an Open Recent action may be the one running now, and the rebuild deletes it
  QMetaObject::invokeMethod(this, &MainWindow::UpdateRecentMenu, Qt::QueuedConnection);
  if (!use_settings_) return;
  QSettings s;
  s.setValue("last_project", abs);
  s.setValue("recent_projects", recent_);
}

void MainWindow::UpdateRecentMenu() {
  if (!recent_menu_) return;
  recent_menu_->clear();
  for (int i = 0; i < recent_.size(); ++i) {
    const QString path = recent_[i];
    QAction* a = recent_menu_->addAction(QString("&%1  %2").arg(i + 1).arg(path), this, [this, path] {
      if (MaybeDiscard()) OpenProject(path);
    });
    const bool there = std::filesystem::exists(path.toStdString());
    a->setEnabled(there);
    a->setToolTip(there ? path : path + " (no longer there)");
  }
  recent_menu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::SetHandle(GizmoMode mode, GizmoSpace space) {
  viewport_->SetGizmoMode(mode);
  viewport_->SetGizmoSpace(space);
  if (handle_actions_[0]) {
    handle_actions_[mode == GizmoMode::kMove ? 0 : 1]->setChecked(true);
    handle_actions_[2]->setChecked(space == GizmoSpace::kLocal);
  }
  if (!use_settings_) return;
  QSettings s;
  s.setValue("viewport/handle_mode", mode == GizmoMode::kMove ? "move" : "rotate");
  s.setValue("viewport/handle_space", space == GizmoSpace::kLocal ? "local" : "world");
}

void MainWindow::OpenLastProject() {
  const QString last = QSettings().value("last_project").toString();
  if (!last.isEmpty() && std::filesystem::exists(last.toStdString())) OpenProject(last);
}

void MainWindow::SetView(render::NamedView view) {
  if (QAction* a = view_actions_[static_cast<int>(view)]) a->setChecked(true);
  view_ = view;
  viewport_->SetView(view);
  static const char* kNames[] = {"iso", "front", "top", "side"};
  if (use_settings_) QSettings().setValue("view/named", kNames[static_cast<int>(view)]);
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

EditResult MainWindow::BeginRelationByPlacement(const std::string& part_frame, const std::string& base,
                                                const std::string& operation) {
  Isometry3 X_PF;
  const std::string part = doc_.model() ? FrameObject(*doc_.model(), part_frame, &X_PF) : std::string();
  EditResult r;
  if (part.empty() || doc_.model()->FindPart(part) == nullptr)
    r = EditResult::Error("'" + part_frame + "' is not a frame on a part", "part_frame");
  else if (SelectItem({ItemKind::kPart, part}); !viewport_->BeginPlacement(part))
    r = EditResult::Error("the viewport cannot place '" + part + "' (no scene, or a run is shown)", "part");
  if (!r.ok) {
    ShowMessage(Q(r.message), true);
    return r;
  }
  StudioDocument::RelationByPlacement rel;
  rel.part_frame = part_frame;
  rel.base = base;
  rel.operation = operation;
  pending_relation_ = rel;   // after BeginPlacement: its placementChanged clears a stale one
  ShowMessage(QString("placing %1: drag its handles to where it is assembled on %2, then Ctrl+Return")
                  .arg(Q(part), Q(base)),
              false);
  return r;
}

EditResult MainWindow::DefineRelationHere() {
  const std::optional<Isometry3> X_WP = viewport_->placement();
  if (!X_WP || !pending_relation_) {
    const EditResult r = EditResult::Error("no part is being placed (Assembly > Define Relation by Placement)");
    ShowMessage(Q(r.message), true);
    return r;
  }
  StudioDocument::RelationByPlacement rel = *pending_relation_;
  rel.X_WP_placed = *X_WP;
  const EditResult r = doc_.DefineRelationByPlacement(rel);   // ends the placement (the scene is rebuilt)
  if (r.ok) viewport_->EndPlacement();   // refused: the placement stays for another try
  ShowMessage(r.ok ? QString("relation %1 defined by placement").arg(Q(rel.part_frame)) : Q(r.message), !r.ok);
  Log(r.ok ? QString("relation %1 defined by placement onto %2").arg(Q(rel.part_frame), Q(rel.base)) : Q(r.message), !r.ok);
  if (r.ok) SelectItem({ItemKind::kFrame, rel.TargetFrame()});
  return r;
}

EditResult MainWindow::SnapSelectedFrame(bool to_face_centre) {
  if (selected_.kind != ItemKind::kFrame) {
    ShowMessage("select a frame on a part or fixture to snap it", true);
    return EditResult::Error("no frame selected");
  }
  Vector3 p = Vector3::Zero();
  const EditResult r = doc_.SnapFrame(selected_.name, to_face_centre, &p);
  const QString text = r.ok ? QString("snapped %1 to the %2 at (%3, %4, %5) mm")
                                  .arg(Q(selected_.name), to_face_centre ? "face centre" : "vertex")
                                  .arg(p.x() * 1000.0, 0, 'f', 2).arg(p.y() * 1000.0, 0, 'f', 2).arg(p.z() * 1000.0, 0, 'f', 2)
                            : Q(r.message);
  ShowMessage(text, !r.ok);
  Log(text, !r.ok);
  return r;
}

EditResult MainWindow::RemoveSelected() {
  if (!selected_.Valid() || selected_.kind == ItemKind::kArm) {
    ShowMessage("select a robot, sensor, fixture, part, frame or tool to remove", true);
    return EditResult::Error("nothing removable selected");
  }
  const std::string name = selected_.name;
  const EditResult r = doc_.RemoveObject(name);
  const QString what = QString("%1 %2").arg(ItemKindName(selected_.kind), Q(name));
  ShowMessage(r.ok ? "removed " + what : Q(r.message), !r.ok);
  Log(r.ok ? "removed " + what : Q(r.message), !r.ok);
  return r;
}

void MainWindow::AddObject(NewObjectKind kind, const QString& mesh_file) {
  if (!interactive_) return;   // tests drive AddObjectDialog and the document directly
  AddObjectDialog d(&doc_, kind, this);
  if (!mesh_file.isEmpty() && d.field("mesh") != nullptr) d.field("mesh")->setText(mesh_file);
  if (kind == NewObjectKind::kShape && (selected_.kind == ItemKind::kPart || selected_.kind == ItemKind::kFixture))
    d.combo("object")->setCurrentText(Q(selected_.name));   // on the selected object
  if (d.exec() != QDialog::Accepted) return;
  const QString what = QString("%1 %2").arg(NewObjectKindName(kind), Q(d.object_name()));
  ShowMessage("added " + what, false);
  Log("added " + what);
  const ItemKind k = kind == NewObjectKind::kRobot     ? ItemKind::kRobot
                     : kind == NewObjectKind::kSensor  ? ItemKind::kSensor
                     : kind == NewObjectKind::kFixture ? ItemKind::kFixture
                     : kind == NewObjectKind::kPart    ? ItemKind::kPart
                     : kind == NewObjectKind::kTool    ? ItemKind::kTool
                                                       : ItemKind::kNone;
  if (k != ItemKind::kNone) SelectItem({k, d.object_name()});
}

QAction* MainWindow::action(const QString& object_name) const {
  for (QAction* a : findChildren<QAction*>())
    if (a->objectName() == object_name) return a;
  return nullptr;
}

bool MainWindow::MaybeDiscard() {
  if (!doc_.dirty() || !interactive_) return true;
  const auto b = QMessageBox::question(this, "Unsaved changes",
                                       "The station has unsaved changes. Save them first?",
                                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (b == QMessageBox::Cancel) return false;
  if (b == QMessageBox::Save) return SaveProject().ok;
  doc_.DiscardAutosave();   // the user let the edits go: nothing to recover later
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
