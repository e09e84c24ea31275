#pragma once
// The 3D viewport: the cell rendered by fc::render::Renderer (OSMesa/EGL llvmpipe, never a
// QOpenGLWidget: Qt's offscreen platform has no GL) into a QImage this widget paints. The
// scene is the document's station compiled into a SimCell, settled by SimCellData::Start,
// rebuilt when the document changes. It re-renders only when the camera, the selection, the
// size or the document changed.
//
// Mouse: left-drag orbits, right- or middle-drag pans, the wheel zooms, a left click picks
// (the body under the pixel -> its part, fixture, sensor or robot). Station frames are drawn
// as RGB = xyz arrows; the selected part or fixture is highlighted, a selected frame drawn
// larger.
//
// The selected frame, part or fixture carries a move or rotate handle (app/gizmo.h): drag an
// arrow to move it along that axis, a ring to turn it about that axis (Ctrl: in steps of
// 5 mm or 15 degrees; Esc cancels). The scene follows the drag; the release is one undoable
// edit of the station (the frame's X_AF, the part's X_WP, the fixture's X_MF).
//
// A run (the Run dock) animates it: ShowRunPose draws the cell in a pose the run's worker
// copied (its qpos, mocap and body poses), in a model and data of the viewport's own; the
// station's frames are not drawn then (they would stand where the parts were at the start).

#include <memory>
#include <optional>
#include <string>

#include <QImage>
#include <QPoint>
#include <QWidget>

#include "app/gizmo.h"
#include "app/station_tree_model.h"
#include "app/studio_document.h"
#include "backend/render/renderer.h"
#include "backend/sim/sim_cell.h"

namespace fc::studio {

struct RunPose;

// The world point under pixel (x, y) (top-left origin, pixel centres at +0.5) seen by
// `camera` in an image of width x height: a ray cast into the model in the state of `d`
// (mj_ray over the visible geom groups, the table plane included). nullopt when the ray
// hits nothing; `body` (optional) gets the body hit.
std::optional<Vector3> PointUnderPixel(const mjModel* m, const mjData* d,
                                       const render::OrbitCamera& camera, int width, int height,
                                       double x, double y, int* body = nullptr);

// The station item a MuJoCo body of the cell belongs to (part, fixture, sensor, robot);
// kNone for the world and unknown bodies.
ItemRef ItemOfBody(const SimCell& cell, const mjModel* m, int body);

// The edit a handle drag makes: the item (frame, part, fixture) moved by the rigid motion that
// takes its world pose X_WO_before to X_WO_after (MovedLocalPose on its stored pose).
EditResult MoveItemInWorld(StudioDocument* doc, const ItemRef& item, const Isometry3& X_WO_before,
                           const Isometry3& X_WO_after);

class Viewport : public QWidget {
  Q_OBJECT

 public:
  explicit Viewport(StudioDocument* doc, QWidget* parent = nullptr);
  ~Viewport() override;

  void SetView(render::NamedView view);
  void SetSelection(const ItemRef& item);
  const render::OrbitCamera& camera() const { return camera_; }
  void SetCamera(const render::OrbitCamera& camera);

  // Renders now if anything changed (paintEvent does the same); the last image.
  const QImage& RenderNow();
  int render_count() const { return render_count_; }
  // The scene (null while the station cannot be simulated; scene_error() says why).
  const SimCellData* data() const { return data_.get(); }
  const render::Renderer* renderer() const { return renderer_.get(); }
  const std::string& scene_error() const { return scene_error_; }

  // Draws the cell in a run's pose; false (and the pose is not shown) when it comes from
  // another model than the scene's (the station was edited since the run was started).
  bool ShowRunPose(const RunPose& pose);
  // Back to the settled station.
  void ClearRunPose();
  bool showing_run_pose() const { return run_data_ != nullptr; }
  double run_pose_time() const { return run_pose_t_; }

  // The handle on the selection: its kind and axes, and where it is (nullopt: nothing that
  // can be moved is selected, or a run is shown).
  void SetGizmoMode(GizmoMode mode);
  void SetGizmoSpace(GizmoSpace space);
  GizmoMode gizmo_mode() const { return gizmo_mode_; }
  GizmoSpace gizmo_space() const { return gizmo_space_; }
  std::optional<Gizmo> gizmo() const;
  // The camera as a pinhole view of this widget's size.
  PixelView pixel_view() const;
  bool dragging_handle() const { return drag_axis_ >= 0; }

  // Placing a part to define a relation (thesis Fig. 6.4): the part is selected and its
  // handle drags move only a placement drawn in the scene (each drag goes on from the last);
  // the station is not edited. placement() is the part's X_WP placed there (nullopt when not
  // placing). Selecting something else or an edit of the station ends it.
  bool BeginPlacement(const std::string& part);
  void EndPlacement();
  bool placing() const { return placement_.has_value(); }
  std::optional<Isometry3> placement() const;

  // What a click at widget pixel (x, y) picks (as mouseReleaseEvent does).
  ItemRef PickAt(int x, int y);
  // The world point under widget pixel (x, y), if any.
  std::optional<Vector3> PointAt(int x, int y, int* body = nullptr) const;
  // Emits cursorInfo for widget pixel (x, y) (what a mouse move there shows).
  void ReportCursor(int x, int y);

 signals:
  void picked(const fc::studio::ItemRef& item);
  // Text for the status bar: the world point under the cursor, in mm.
  void cursorInfo(const QString& text);
  // A placement began, moved or ended.
  void placementChanged();
  void log(const QString& text, bool error);

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void keyPressEvent(QKeyEvent*) override;

 private:
  void RebuildScene();
  void Invalidate();
  // The world pose of the selected item in the settled scene (frames, parts, fixtures).
  std::optional<Isometry3> SelectionPose() const;
  // The rigid motion (world) of the selection from the settled scene to where the placement
  // and the drag put it.
  Isometry3 MovedPose() const;
  // The scene with the dragged part or fixture where the drag puts it (preview_*).
  void UpdatePreview();
  void PaintGizmo(QPainter* p) const;
  void CancelHandleDrag();

  StudioDocument* doc_;
  std::shared_ptr<const SimCell> cell_;
  std::unique_ptr<SimCellData> data_;
  std::unique_ptr<render::Renderer> renderer_;
  struct MjModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct MjDataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, MjModelDeleter> run_model_;   // a copy of the scene's, with the run's body poses
  std::unique_ptr<mjData, MjDataDeleter> run_data_;      // null: the settled station is drawn
  double run_pose_t_ = 0.0;
  render::OrbitCamera camera_;
  render::NamedView view_ = render::NamedView::kIso;
  bool camera_set_ = false;
  ItemRef selection_;
  QImage image_;
  bool stale_ = true;
  int render_count_ = 0;
  std::string scene_error_;
  QPoint press_pos_, last_pos_;
  Qt::MouseButton press_button_ = Qt::NoButton;
  bool dragged_ = false;
  // the handle
  GizmoMode gizmo_mode_ = GizmoMode::kMove;
  GizmoSpace gizmo_space_ = GizmoSpace::kWorld;
  int hover_axis_ = -1;
  int drag_axis_ = -1;                      // >= 0: a handle is being dragged
  Vector2 drag_from_ = Vector2::Zero();
  Gizmo drag_start_;                        // the handle when the drag began
  std::optional<GizmoDrag> drag_;           // where the drag has it now
  struct Placement {
    std::string part;
    Isometry3 X_WO_start, X_WO_now;         // the part's body in the settled scene, and placed
  };
  std::optional<Placement> placement_;
  std::unique_ptr<mjModel, MjModelDeleter> preview_model_;   // the scene with the dragged body moved
  std::unique_ptr<mjData, MjDataDeleter> preview_data_;
};

}  // namespace fc::studio
