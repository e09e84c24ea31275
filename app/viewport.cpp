#include "app/viewport.h"

#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "app/run_controller.h"
#include "app/studio_document.h"
#include "app/snapping.h"
#include "backend/render/cell_scene.h"

namespace fc::studio {

std::optional<Vector3> PointUnderPixel(const mjModel* m, const mjData* d,
                                       const render::OrbitCamera& c, int width, int height,
                                       double x, double y, int* body) {
  if (m == nullptr || d == nullptr || width <= 0 || height <= 0) return std::nullopt;
  PixelView v{c, m->vis.global.fovy, width, height};
  Vector3 eye, dir;
  v.Ray(x, y, &eye, &dir);
  mjtNum pnt[3] = {eye.x(), eye.y(), eye.z()}, vec[3] = {dir.x(), dir.y(), dir.z()};
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};   // mjv_defaultOption's visible groups
  int geom = -1;
  const mjtNum dist = mj_ray(m, d, pnt, vec, groups, 1, -1, &geom);
  if (dist < 0 || geom < 0) return std::nullopt;
  if (body) *body = m->geom_bodyid[geom];
  return eye + dist * dir;
}

ItemRef ItemOfBody(const SimCell& cell, const mjModel* m, int body) {
  const StationSpec& s = cell.station().spec;
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    for (const PartSpec& p : s.parts)
      if (cell.FindPartBody(p.name) == b) return {ItemKind::kPart, p.name};
    for (const FixtureSpec& f : s.fixtures)
      if (cell.FindFixtureBody(f.name) == b) return {ItemKind::kFixture, f.name};
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    const std::string name = n ? n : "";
    for (const SensorSpec& x : s.sensors)
      if (name == "sensor/" + x.name) return {ItemKind::kSensor, x.name};
    for (const RobotPlacementSpec& r : s.robots)
      if (name.rfind(r.name + "/", 0) == 0 || name == r.name) return {ItemKind::kRobot, r.name};
  }
  return {};
}

EditResult MoveItemInWorld(StudioDocument* doc, const ItemRef& item, const Isometry3& X_WO_before,
                           const Isometry3& X_WO_after) {
  const StationSpec& s = doc->spec();
  switch (item.kind) {
    case ItemKind::kFrame:
      for (const FrameSpec& f : s.frames)
        if (f.name == item.name) return doc->MoveFrame(f.name, MovedLocalPose(f.X_AF, X_WO_before, X_WO_after));
      break;
    case ItemKind::kPart:   // its world pose is X_WP as the scene settled it: moved in the world
      for (const PartSpec& p : s.parts)
        if (p.name == item.name) return doc->SetPartPose(p.name, MovedWorldPose(p.X_WP, X_WO_before, X_WO_after));
      break;
    case ItemKind::kFixture:
      for (const FixtureSpec& f : s.fixtures)
        if (f.name == item.name) return doc->SetFixturePose(f.name, MovedLocalPose(f.X_MF, X_WO_before, X_WO_after));
      break;
    default:
      return EditResult::Error(std::string("a ") + ItemKindName(item.kind) + " cannot be moved by the handle");
  }
  return EditResult::Error("no " + std::string(ItemKindName(item.kind)) + " '" + item.name + "' in the station");
}

Viewport::Viewport(StudioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
  connect(doc_, &StudioDocument::changed, this, &Viewport::RebuildScene);
  RebuildScene();
}

Viewport::~Viewport() = default;

void Viewport::Invalidate() {
  stale_ = true;
  update();
}

void Viewport::RebuildScene() {
  CancelHandleDrag();
  if (placement_) {
    placement_.reset();
    emit placementChanged();
  }
  run_data_.reset();
  run_model_.reset();
  data_.reset();
  cell_.reset();
  scene_error_.clear();
  try {
    std::shared_ptr<const StationModel> model = doc_->model();
    if (model) {
      cell_ = SimCell::Create(*model);
      data_ = std::make_unique<SimCellData>(cell_, 1);
      data_->Start();
    }
  } catch (const std::exception& e) {
    data_.reset();
    cell_.reset();
    scene_error_ = e.what();
    emit log(QString("viewport: cannot build the scene: ") + e.what(), true);
  }
  if (!camera_set_ && data_) SetView(view_);
  Invalidate();
}

bool Viewport::ShowRunPose(const RunPose& pose) {
  if (!data_) return false;
  const mjModel* m = data_->mj_model();
  if (pose.nq != m->nq || pose.nmocap != m->nmocap || pose.nbody != m->nbody ||
      static_cast<int>(pose.qpos.size()) != m->nq || static_cast<int>(pose.body_pos.size()) != 3 * m->nbody ||
      static_cast<int>(pose.body_quat.size()) != 4 * m->nbody)
    return false;
  if (!run_model_) {
    CancelHandleDrag();   // a run is shown: nothing is moved or placed by the handle
    EndPlacement();
    run_model_.reset(mj_copyModel(nullptr, m));
    run_data_.reset(mj_makeData(run_model_.get()));
  }
  mjModel* rm = run_model_.get();
  mjData* rd = run_data_.get();
  std::copy(pose.body_pos.begin(), pose.body_pos.end(), rm->body_pos);
  std::copy(pose.body_quat.begin(), pose.body_quat.end(), rm->body_quat);
  std::copy(pose.qpos.begin(), pose.qpos.end(), rd->qpos);
  std::copy(pose.mocap_pos.begin(), pose.mocap_pos.end(), rd->mocap_pos);
  std::copy(pose.mocap_quat.begin(), pose.mocap_quat.end(), rd->mocap_quat);
  mj_forward(rm, rd);
  run_pose_t_ = pose.t;
  Invalidate();
  return true;
}

void Viewport::ClearRunPose() {
  if (!run_data_) return;
  run_data_.reset();
  run_model_.reset();
  Invalidate();
}

void Viewport::SetView(render::NamedView view) {
  view_ = view;
  if (data_) {
    const double aspect = static_cast<double>(std::max(1, width())) / std::max(1, height());
    camera_ = render::ViewOfModel(data_->mj_model(), data_->mj(), view, aspect);
    camera_set_ = true;
  }
  Invalidate();
}

void Viewport::SetCamera(const render::OrbitCamera& camera) {
  camera_ = camera;
  camera_set_ = true;
  Invalidate();
}

void Viewport::SetSelection(const ItemRef& item) {
  if (item == selection_) return;
  CancelHandleDrag();
  if (placement_ && !(item.kind == ItemKind::kPart && item.name == placement_->part)) {
    placement_.reset();
    emit placementChanged();
  }
  selection_ = item;
  hover_axis_ = -1;
  Invalidate();
}

void Viewport::SetGizmoMode(GizmoMode mode) {
  if (mode == gizmo_mode_) return;
  CancelHandleDrag();
  gizmo_mode_ = mode;
  update();
}

void Viewport::SetGizmoSpace(GizmoSpace space) {
  if (space == gizmo_space_) return;
  CancelHandleDrag();
  gizmo_space_ = space;
  update();
}

PixelView Viewport::pixel_view() const {
  return PixelView{camera_, data_ ? data_->mj_model()->vis.global.fovy : 45.0, std::max(16, width()),
                   std::max(16, height())};
}


std::optional<Isometry3> Viewport::SelectionPose() const {
  if (!data_ || run_data_) return std::nullopt;
  try {
    if (selection_.kind == ItemKind::kFrame) return render::FramePoseNow(*data_, selection_.name);
    if (selection_.kind == ItemKind::kPart || selection_.kind == ItemKind::kFixture) {
      const int b = render::FindBody(*cell_, selection_.name);
      if (b > 0) return data_->TrueBodyPose(b);   // what the scene shows
    }
  } catch (const std::exception&) {   // a frame the scene does not know (yet): no handle
  }
  return std::nullopt;
}

std::optional<Gizmo> Viewport::gizmo() const {
  std::optional<Isometry3> X_WO = SelectionPose();
  if (!X_WO) return std::nullopt;
  if (placement_) X_WO = placement_->X_WO_now;
  Gizmo g;
  g.mode = gizmo_mode_;
  g.space = gizmo_space_;
  g.X_WO = drag_ ? drag_->X_WO : *X_WO;
  return g;
}

bool Viewport::BeginPlacement(const std::string& part) {
  if (!cell_ || !data_ || run_data_) return false;
  const int b = render::FindBody(*cell_, part);
  if (b <= 0 || cell_->FindPartBody(part) != b) return false;
  CancelHandleDrag();
  SetSelection({ItemKind::kPart, part});
  const Isometry3 X = data_->TrueBodyPose(b);
  placement_ = Placement{part, X, X};
  Invalidate();
  emit placementChanged();
  return true;
}

void Viewport::EndPlacement() {
  if (!placement_) return;
  CancelHandleDrag();
  placement_.reset();
  Invalidate();
  emit placementChanged();
}

std::optional<Isometry3> Viewport::placement() const {
  // the part's frame is its body's: where the part and its frames are drawn
  if (!placement_) return std::nullopt;
  return placement_->X_WO_now;
}

void Viewport::CancelHandleDrag() {
  const bool was = drag_axis_ >= 0;
  drag_axis_ = -1;
  drag_.reset();
  preview_data_.reset();
  preview_model_.reset();
  if (was) {
    dragged_ = false;
    press_button_ = Qt::NoButton;
    Invalidate();
  }
}

Isometry3 Viewport::MovedPose() const {
  // the rigid motion of the selection from the settled scene to where it is drawn
  Isometry3 X = Isometry3::Identity();
  if (placement_) X = placement_->X_WO_now * placement_->X_WO_start.inverse();
  if (drag_) X = drag_->X_WO * drag_start_.X_WO.inverse() * X;
  return X;
}

void Viewport::UpdatePreview() {
  const bool body = selection_.kind == ItemKind::kPart || selection_.kind == ItemKind::kFixture;
  const int b = body && data_ ? render::FindBody(*cell_, selection_.name) : -1;
  if ((!drag_ && !placement_) || b <= 0) {
    preview_data_.reset();
    preview_model_.reset();
    return;
  }
  const mjModel* m = data_->mj_model();
  const mjData* d = data_->mj();
  if (!preview_model_) {
    preview_model_.reset(mj_copyModel(nullptr, m));
    preview_data_.reset(mj_makeData(preview_model_.get()));
  }
  mjModel* pm = preview_model_.get();
  mjData* pd = preview_data_.get();
  std::copy(d->qpos, d->qpos + m->nq, pd->qpos);
  std::copy(d->mocap_pos, d->mocap_pos + 3 * m->nmocap, pd->mocap_pos);
  std::copy(d->mocap_quat, d->mocap_quat + 4 * m->nmocap, pd->mocap_quat);
  std::copy(m->body_pos, m->body_pos + 3 * m->nbody, pm->body_pos);
  std::copy(m->body_quat, m->body_quat + 4 * m->nbody, pm->body_quat);
  // the body moved by the drag's rigid motion, wherever its pose is kept
  const Isometry3 X_WB = MovedPose() * data_->TrueBodyPose(b);
  const Quaternion q(X_WB.rotation());
  const mjtNum pos[3] = {X_WB.translation().x(), X_WB.translation().y(), X_WB.translation().z()};
  const mjtNum quat[4] = {q.w(), q.x(), q.y(), q.z()};
  const int jnt = m->body_jntadr[b];
  if (m->body_jntnum[b] == 1 && m->jnt_type[jnt] == mjJNT_FREE) {
    std::copy(pos, pos + 3, pd->qpos + m->jnt_qposadr[jnt]);
    std::copy(quat, quat + 4, pd->qpos + m->jnt_qposadr[jnt] + 3);
  } else if (m->body_mocapid[b] >= 0) {
    std::copy(pos, pos + 3, pd->mocap_pos + 3 * m->body_mocapid[b]);
    std::copy(quat, quat + 4, pd->mocap_quat + 4 * m->body_mocapid[b]);
  } else {
    const Isometry3 X_PB = data_->TrueBodyPose(m->body_parentid[b]).inverse() * X_WB;
    const Quaternion qp(X_PB.rotation());
    for (int i = 0; i < 3; ++i) pm->body_pos[3 * b + i] = X_PB.translation()[i];
    pm->body_quat[4 * b] = qp.w();
    pm->body_quat[4 * b + 1] = qp.x();
    pm->body_quat[4 * b + 2] = qp.y();
    pm->body_quat[4 * b + 3] = qp.z();
  }
  mj_forward(pm, pd);
}

const QImage& Viewport::RenderNow() {
  const int w = std::max(16, width()), h = std::max(16, height());
  if (!renderer_ || renderer_->width() != w || renderer_->height() != h) {
    renderer_.reset();
    try {
      renderer_ = std::make_unique<render::Renderer>(w, h);
    } catch (const std::exception& e) {
      scene_error_ = std::string("renderer: ") + e.what();
      emit log(QString::fromStdString(scene_error_), true);
    }
    stale_ = true;
  }
  if (!stale_) return image_;
  stale_ = false;
  if (!renderer_ || !data_) {
    image_ = QImage();
    return image_;
  }
  render::SceneOptions o;
  // Shadows cost half the frame on llvmpipe, the frames' labels a sixth: none while the camera
  // or a handle is being dragged (the frame then meets the 30 ms of issue 5), drawn again
  // when the drag ends.
  o.shadows = !dragged_;
  o.labels = !dragged_;
  std::vector<std::string> frames;
  for (const FrameSpec& f : cell_->station().spec.frames) frames.push_back(f.name);
  try {
    if (!run_data_) o.frames = render::FrameMarkers(*data_, frames, 0.03);
  } catch (const std::exception& e) {
    emit log(QString("viewport: frames: ") + e.what(), true);
  }
  UpdatePreview();
  const Isometry3 X_drag = MovedPose();
  const bool moving = drag_ || placement_;
  std::vector<render::FrameMarker> shown;
  for (render::FrameMarker& fm : o.frames) {
    bool moves = false;
    if (selection_.kind == ItemKind::kFrame && fm.label == selection_.name) {
      fm.length = 0.08;
      if (drag_) fm.X_WF = drag_->X_WO;
      moves = true;
    } else if (moving && selection_.kind != ItemKind::kFrame) {
      Isometry3 X_OF;   // frames on the dragged object go with it
      moves = FrameObject(cell_->station(), fm.label, &X_OF) == selection_.name;
      if (moves) fm.X_WF = X_drag * fm.X_WF;
    }
    // while a handle is dragged only the frames that move are drawn (a station's dozens of
    // arrows cost the frame its budget)
    if (drag_axis_ < 0 || moves) shown.push_back(std::move(fm));
  }
  o.frames = std::move(shown);
  if (selection_.kind == ItemKind::kPart || selection_.kind == ItemKind::kFixture)
    o.highlight_body = render::FindBody(*cell_, selection_.name);
  try {
    const render::Image img =
        run_data_       ? renderer_->Render(run_model_.get(), run_data_.get(), camera_, o)
        : preview_data_ ? renderer_->Render(preview_model_.get(), preview_data_.get(), camera_, o)
                        : renderer_->Render(data_->mj_model(), data_->mutable_mj(), camera_, o);
    image_ = QImage(img.rgba.data(), img.width, img.height, 4 * img.width, QImage::Format_RGBA8888).copy();
    ++render_count_;
  } catch (const std::exception& e) {  // the GUI never aborts (STYLE.md 4)
    image_ = QImage();
    scene_error_ = std::string("render: ") + e.what();
    emit log(QString::fromStdString(scene_error_), true);
  }
  return image_;
}

void Viewport::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QImage& img = RenderNow();
  if (img.isNull()) {
    p.fillRect(rect(), QColor(60, 64, 72));
    p.setPen(QColor(230, 230, 230));
    p.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap,
               scene_error_.empty() ? QString("empty station") : QString::fromStdString(scene_error_));
    return;
  }
  p.drawImage(0, 0, img);
  PaintGizmo(&p);
  static const char* kViewNames[] = {"Iso", "Front", "Top", "Side"};
  QString caption = QString("%1 view   |   left-drag orbit   right-drag pan   wheel zoom   click select")
                        .arg(kViewNames[static_cast<int>(view_)]);
  if (placement_)
    caption = QString("Placing %1: drag its handles to the assembled place, then Assembly > Define Relation Here "
                      "(Ctrl+Return); Esc cancels")
                  .arg(QString::fromStdString(placement_->part));
  else if (gizmo())
    caption += QString("   |   drag the %1 to %2 (W move, E rotate, L %3 axes)")
                   .arg(gizmo_mode_ == GizmoMode::kMove ? "arrows" : "rings")
                   .arg(gizmo_mode_ == GizmoMode::kMove ? "move" : "turn")
                   .arg(gizmo_space_ == GizmoSpace::kWorld ? "world" : "local");
  if (run_data_) caption += QString("   |   run  t = %1 s").arg(run_pose_t_, 0, 'f', 2);
  QFont f = font();
  f.setPointSizeF(9);
  p.setFont(f);
  const QRect box(8, 8, p.fontMetrics().horizontalAdvance(caption) + 16, p.fontMetrics().height() + 8);
  p.fillRect(box, QColor(20, 24, 30, 170));
  p.setPen(QColor(235, 238, 242));
  p.drawText(box, Qt::AlignCenter, caption);
}

void Viewport::PaintGizmo(QPainter* p) const {
  const std::optional<Gizmo> g = gizmo();
  if (!g) return;
  const PixelView v = pixel_view();
  static const QColor kAxis[3] = {QColor(222, 38, 38), QColor(34, 168, 52), QColor(40, 96, 232)};
  const int active = drag_axis_ >= 0 ? drag_axis_ : hover_axis_;
  p->save();
  p->setRenderHint(QPainter::Antialiasing);
  QFont f = font();
  f.setPointSizeF(9);
  f.setBold(true);
  p->setFont(f);
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<Vector2> pts = g->Handle(v, axis);
    if (pts.size() < 2) continue;
    const QColor c = axis == active ? QColor(255, 196, 0) : kAxis[axis];
    QPolygonF line;
    for (const Vector2& q : pts) line << QPointF(q.x(), q.y());
    // a dark outline first: the handle reads on light and dark parts alike
    p->setPen(QPen(QColor(20, 20, 24, 150), axis == active ? 6.5 : 5.0, Qt::SolidLine, Qt::RoundCap));
    p->drawPolyline(line);
    p->setPen(QPen(c, axis == active ? 4.0 : 2.6, Qt::SolidLine, Qt::RoundCap));
    p->drawPolyline(line);
    if (g->mode == GizmoMode::kMove) {
      const QPointF o = line.front(), tip = line.back();
      const QPointF d = tip - o;
      const double n = std::hypot(d.x(), d.y());
      if (n > 1.0) {
        const QPointF u = d / n, w(-u.y(), u.x());
        p->setPen(QPen(QColor(20, 20, 24, 150), 1.0));
        p->setBrush(c);
        p->drawPolygon(QPolygonF() << tip + 12.0 * u << tip - 2.0 * u + 5.5 * w << tip - 2.0 * u - 5.5 * w);
        p->setPen(c.darker(130));
        p->drawText(tip + 18.0 * u - QPointF(4, -5), QString("XYZ"[axis]));
      }
    }
  }
  if (std::optional<Vector2> o = v.Project(g->X_WO.translation())) {
    p->setPen(QPen(QColor(20, 20, 24), 1.2));
    p->setBrush(QColor(250, 250, 250));
    p->drawEllipse(QPointF(o->x(), o->y()), 4.0, 4.0);
  }
  p->restore();
}

void Viewport::resizeEvent(QResizeEvent*) { Invalidate(); }

void Viewport::mousePressEvent(QMouseEvent* e) {
  press_pos_ = last_pos_ = e->position().toPoint();
  press_button_ = e->button();
  dragged_ = false;
  setFocus();
  if (e->button() != Qt::LeftButton) return;
  const std::optional<Gizmo> g = gizmo();
  if (!g) return;
  const int axis = HitHandle(*g, pixel_view(), press_pos_.x() + 0.5, press_pos_.y() + 0.5);
  if (axis < 0) return;
  drag_axis_ = axis;
  drag_from_ = Vector2(press_pos_.x() + 0.5, press_pos_.y() + 0.5);
  drag_start_ = *g;
  drag_.reset();
  dragged_ = true;   // no pick on release; no shadows while dragging
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  const double h = std::max(1, height());
  const double dx = (pos.x() - last_pos_.x()) / h, dy = (pos.y() - last_pos_.y()) / h;
  last_pos_ = pos;
  if (drag_axis_ >= 0) {
    const bool move = gizmo_mode_ == GizmoMode::kMove;
    const double step = (e->modifiers() & Qt::ControlModifier) ? (move ? 0.005 : 15.0 * M_PI / 180.0) : 0.0;
    drag_ = DragHandle(drag_start_, drag_axis_, pixel_view(), drag_from_, Vector2(pos.x() + 0.5, pos.y() + 0.5), step);
    if (drag_)
      emit cursorInfo(move ? QString("move %1 %2 mm").arg(QChar("xyz"[drag_axis_])).arg(drag_->amount * 1000, 0, 'f', 1)
                           : QString("turn about %1 %2 deg")
                                 .arg(QChar("xyz"[drag_axis_]))
                                 .arg(drag_->amount * 180.0 / M_PI, 0, 'f', 1));
    Invalidate();
    return;
  }
  if (e->buttons() & (Qt::LeftButton | Qt::RightButton | Qt::MiddleButton)) {
    if ((pos - press_pos_).manhattanLength() > 3) dragged_ = true;
    if (!dragged_) return;
    if (e->buttons() & Qt::LeftButton) camera_.Orbit(dx, dy);
    else camera_.Pan(dx, dy);
    Invalidate();
    return;
  }
  const std::optional<Gizmo> g = gizmo();
  const int hover = g ? HitHandle(*g, pixel_view(), pos.x() + 0.5, pos.y() + 0.5) : -1;
  if (hover != hover_axis_) {
    hover_axis_ = hover;
    setCursor(hover >= 0 ? Qt::SizeAllCursor : Qt::ArrowCursor);
    update();   // the handle's highlight only: no new render
  }
  ReportCursor(pos.x(), pos.y());
}

void Viewport::ReportCursor(int x, int y) {
  int body = -1;
  const std::optional<Vector3> p = PointAt(x, y, &body);
  if (!p) {
    emit cursorInfo("cursor: -");
    return;
  }
  QString on;
  if (cell_ && data_) {
    const ItemRef it = ItemOfBody(*cell_, data_->mj_model(), body);
    on = it.Valid() ? QString(" on %1 %2").arg(ItemKindName(it.kind), QString::fromStdString(it.name))
                    : QString(" on the table");
  }
  emit cursorInfo(QString("cursor: x %1  y %2  z %3 mm%4")
                      .arg(p->x() * 1000, 0, 'f', 1)
                      .arg(p->y() * 1000, 0, 'f', 1)
                      .arg(p->z() * 1000, 0, 'f', 1)
                      .arg(on));
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  if (drag_axis_ >= 0 && e->button() == Qt::LeftButton) {
    const ItemRef item = selection_;
    const std::optional<GizmoDrag> d = drag_;
    const Isometry3 before = drag_start_.X_WO;
    const int axis = drag_axis_;
    CancelHandleDrag();
    if (d && placement_) {   // the placement goes on from here; the station is not edited
      placement_->X_WO_now = d->X_WO;
      Invalidate();
      emit placementChanged();
      return;
    }
    if (d && d->amount != 0.0) {
      const EditResult r = MoveItemInWorld(doc_, item, before, d->X_WO);   // rebuilds the scene
      const bool move = gizmo_mode_ == GizmoMode::kMove;
      emit log(r.ok ? QString("%1 %2 %3 %4 %5")
                          .arg(move ? "moved" : "turned", QString::fromStdString(item.name),
                               QString(move ? "along " : "about ") + QChar("xyz"[axis]))
                          .arg(move ? d->amount * 1000 : d->amount * 180.0 / M_PI, 0, 'f', 1)
                          .arg(move ? "mm" : "deg")
                    : QString::fromStdString(r.message),
               !r.ok);
    }
    return;
  }
  if (e->button() == Qt::LeftButton && press_button_ == Qt::LeftButton && !dragged_) {
    const QPoint pos = e->position().toPoint();
    emit picked(PickAt(pos.x(), pos.y()));
  }
  press_button_ = Qt::NoButton;
  if (dragged_) {
    dragged_ = false;
    Invalidate();  // with shadows again
  }
}

void Viewport::wheelEvent(QWheelEvent* e) {
  camera_.Zoom(0.1 * e->angleDelta().y() / 120.0);
  Invalidate();
}

void Viewport::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_1: SetView(render::NamedView::kFront); break;
    case Qt::Key_2: SetView(render::NamedView::kTop); break;
    case Qt::Key_3: SetView(render::NamedView::kIso); break;
    case Qt::Key_4: SetView(render::NamedView::kSide); break;
    case Qt::Key_Escape:
      if (drag_axis_ >= 0) {
        CancelHandleDrag();
        emit cursorInfo("handle drag cancelled");
        break;
      }
      if (placement_) {
        EndPlacement();
        emit cursorInfo("placement cancelled");
        break;
      }
      QWidget::keyPressEvent(e);
      break;
    default: QWidget::keyPressEvent(e);
  }
}

ItemRef Viewport::PickAt(int x, int y) {
  RenderNow();  // Pick reads the scene last rendered
  if (!renderer_ || !data_) return {};
  const int body = renderer_->Pick(x, y);
  if (body < 0) return {};
  return ItemOfBody(*cell_, data_->mj_model(), body);
}

std::optional<Vector3> Viewport::PointAt(int x, int y, int* body) const {
  if (!data_) return std::nullopt;
  return PointUnderPixel(data_->mj_model(), data_->mj(), camera_, std::max(16, width()),
                         std::max(16, height()), x + 0.5, y + 0.5, body);
}

}  // namespace fc::studio
