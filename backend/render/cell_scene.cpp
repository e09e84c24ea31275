#include "backend/render/cell_scene.h"

#include "station/errors.h"

namespace fc::render {

Isometry3 FramePoseNow(const SimCellData& data, const std::string& frame) {
  if (frame == "world") return Isometry3::Identity();
  const SimCell& cell = data.cell();
  const StationModel& st = cell.station();
  const FrameSpec* f = st.FindFrame(frame);
  if (f == nullptr)
    throw InputError(st.spec.source_file, 0, "frame", "no frame named '" + frame + "'");
  const std::string& a = f->attached_to;
  if (a == "world") return f->X_AF;
  if (st.FindFrame(a) != nullptr) return FramePoseNow(data, a) * f->X_AF;  // no cycles: compiled
  const int body = FindBody(cell, a);
  if (body >= 0 && st.FindSensor(a) == nullptr) return data.TrueBodyPose(body) * f->X_AF;
  return st.NominalFramePose(frame);
}

std::vector<FrameMarker> FrameMarkers(const SimCellData& data, const std::vector<std::string>& frames,
                                      double length) {
  std::vector<FrameMarker> out;
  for (const std::string& name : frames) {
    FrameMarker m;
    m.label = name;
    m.X_WF = FramePoseNow(data, name);
    m.length = name == "world" ? 2.0 * length : length;
    out.push_back(m);
  }
  return out;
}

int FindBody(const SimCell& cell, const std::string& name) {
  const StationModel& st = cell.station();
  if (st.FindPart(name)) return cell.FindPartBody(name);
  if (st.FindFixture(name)) return cell.FindFixtureBody(name);
  for (const char* prefix : {"", "sensor/"}) {
    const int b = mj_name2id(cell.mj(), mjOBJ_BODY, (prefix + name).c_str());
    if (b >= 0) return b;
  }
  return -1;
}

Image RenderSnapshot(Renderer* renderer, SimCellData* data, const SnapshotOptions& o) {
  const mjModel* m = data->mj_model();
  SceneOptions so;
  so.frames = FrameMarkers(*data, o.frames);
  if (!o.highlight.empty()) {
    so.highlight_body = FindBody(data->cell(), o.highlight);
    if (so.highlight_body < 0)
      throw InputError(data->cell().station().spec.source_file, 0, "highlight",
                       "no part, fixture or robot link named '" + o.highlight + "'");
  }
  const double aspect = static_cast<double>(renderer->width()) / renderer->height();
  OrbitCamera cam;
  if (o.focus.empty()) {
    cam = ViewOfModel(m, data->mj(), o.view, aspect);
  } else {
    const int body = FindBody(data->cell(), o.focus);
    if (body < 0)
      throw InputError(data->cell().station().spec.source_file, 0, "focus",
                       "no part, fixture or robot link named '" + o.focus + "'");
    // The body's shapes where they are now, each as its bounding sphere.
    const mjData* d = data->mj();
    Vector3 lo = Vector3::Constant(1e9), hi = Vector3::Constant(-1e9);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      const Vector3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
      lo = lo.cwiseMin(c - Vector3::Constant(m->geom_rbound[g]));
      hi = hi.cwiseMax(c + Vector3::Constant(m->geom_rbound[g]));
    }
    const Vector3 margin = Vector3::Constant(o.focus_margin);
    cam = ViewOfBox(lo - margin, hi + margin, o.view, aspect);
  }
  return renderer->Render(m, data->mutable_mj(), cam, so);
}

}  // namespace fc::render
