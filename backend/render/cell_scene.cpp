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
  const OrbitCamera cam = ViewOfModel(m, data->mj(), o.view,
                                      static_cast<double>(renderer->width()) / renderer->height());
  return renderer->Render(m, data->mutable_mj(), cam, so);
}

}  // namespace fc::render
