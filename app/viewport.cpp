#include "app/viewport.h"

#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "app/run_controller.h"
#include "app/studio_document.h"
#include "backend/render/cell_scene.h"

namespace fc::studio {

std::optional<Vector3> PointUnderPixel(const mjModel* m, const mjData* d,
                                       const render::OrbitCamera& c, int width, int height,
                                       double x, double y, int* body) {
  if (m == nullptr || d == nullptr || width <= 0 || height <= 0) return std::nullopt;
  // MuJoCo's free camera (mjv_updateCamera) and the frustum Renderer::Project inverts
  const double az = c.azimuth_deg * M_PI / 180.0, el = c.elevation_deg * M_PI / 180.0;
  const Vector3 f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vector3 u(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  const Vector3 r = f.cross(u);
  const Vector3 eye = c.lookat - c.distance * f;
  const double t = std::tan(0.5 * m->vis.global.fovy * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  const Vector3 dir = (f + (2.0 * x / width - 1.0) * t * aspect * r + (1.0 - 2.0 * y / height) * t * u).normalized();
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
  selection_ = item;
  Invalidate();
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
  // Shadows cost half the frame on llvmpipe: none while the camera is being dragged (the
  // frame then meets the 30 ms of issue 5), drawn again when the drag ends.
  o.shadows = !dragged_;
  std::vector<std::string> frames;
  for (const FrameSpec& f : cell_->station().spec.frames) frames.push_back(f.name);
  try {
    if (!run_data_) o.frames = render::FrameMarkers(*data_, frames, 0.03);
  } catch (const std::exception& e) {
    emit log(QString("viewport: frames: ") + e.what(), true);
  }
  for (render::FrameMarker& fm : o.frames)
    if (selection_.kind == ItemKind::kFrame && fm.label == selection_.name) fm.length = 0.08;
  if (selection_.kind == ItemKind::kPart || selection_.kind == ItemKind::kFixture)
    o.highlight_body = render::FindBody(*cell_, selection_.name);
  try {
    const render::Image img = run_data_ ? renderer_->Render(run_model_.get(), run_data_.get(), camera_, o)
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
  static const char* kViewNames[] = {"Iso", "Front", "Top", "Side"};
  QString caption = QString("%1 view   |   left-drag orbit   right-drag pan   wheel zoom   click select")
                        .arg(kViewNames[static_cast<int>(view_)]);
  if (run_data_) caption += QString("   |   run  t = %1 s").arg(run_pose_t_, 0, 'f', 2);
  QFont f = font();
  f.setPointSizeF(9);
  p.setFont(f);
  const QRect box(8, 8, p.fontMetrics().horizontalAdvance(caption) + 16, p.fontMetrics().height() + 8);
  p.fillRect(box, QColor(20, 24, 30, 170));
  p.setPen(QColor(235, 238, 242));
  p.drawText(box, Qt::AlignCenter, caption);
}

void Viewport::resizeEvent(QResizeEvent*) { Invalidate(); }

void Viewport::mousePressEvent(QMouseEvent* e) {
  press_pos_ = last_pos_ = e->position().toPoint();
  press_button_ = e->button();
  dragged_ = false;
  setFocus();
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  const double h = std::max(1, height());
  const double dx = (pos.x() - last_pos_.x()) / h, dy = (pos.y() - last_pos_.y()) / h;
  last_pos_ = pos;
  if (e->buttons() & (Qt::LeftButton | Qt::RightButton | Qt::MiddleButton)) {
    if ((pos - press_pos_).manhattanLength() > 3) dragged_ = true;
    if (!dragged_) return;
    if (e->buttons() & Qt::LeftButton) camera_.Orbit(dx, dy);
    else camera_.Pan(dx, dy);
    Invalidate();
    return;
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
