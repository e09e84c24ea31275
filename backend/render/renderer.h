#pragma once
// The 3D renderer the GUI viewport, report snapshots and `forcecell render` share
// (STACK-NOTES "Rendering"): MuJoCo's own visualisation drawn by OSMesa (software OpenGL)
// into a pixel buffer, the same headless and in the GUI. No Qt here: the GUI wraps the
// RGBA buffer in a QImage (Format_RGBA8888, no mirroring: rows are top first).
//
// One Renderer owns one OSMesa context and its MuJoCo render context. The render context
// holds the model's meshes, so it is remade when a different mjModel is rendered. A
// Renderer is not thread-safe and its context is made current on the calling thread by
// every call.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "station/transforms.h"

namespace fc::render {

// An 8-bit RGBA image, rows top first, 4 * width bytes a row.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
  std::array<uint8_t, 4> Pixel(int x, int y) const {
    const size_t i = 4 * (static_cast<size_t>(y) * width + x);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

// An orbit camera (MuJoCo's free camera): it looks at `lookat` from `distance`, turned by
// `azimuth` about the world z axis (0: looking along +x, 90: along +y) and raised by
// `elevation` (negative: looking down). Angles in degrees as MuJoCo keeps them.
struct OrbitCamera {
  Vector3 lookat = Vector3::Zero();   // [m], world
  double distance = 2.0;              // [m]
  double azimuth_deg = 135.0;
  double elevation_deg = -30.0;

  // GUI mouse moves, in fractions of the viewport height (MuJoCo's mjv_moveCamera scale).
  void Orbit(double dx, double dy);   // drag: turn about lookat
  void Pan(double dx, double dy);     // shift-drag: move lookat in the view plane
  void Zoom(double dy);               // wheel: > 0 moves closer

  // The view direction, the image's up direction and the eye point, world (mjv_updateCamera).
  Vector3 Forward() const;
  Vector3 Up() const;
  Vector3 Eye() const { return lookat - distance * Forward(); }
};

enum class NamedView { kIso, kFront, kTop, kSide };
// "iso", "front", "top", "side"; false for anything else.
bool ParseNamedView(const std::string& name, NamedView* view);

// A coordinate frame drawn as three arrows, x red, y green, z blue (thesis Fig. 6.3).
struct FrameMarker {
  std::string label;                  // drawn next to the origin; empty: none
  Isometry3 X_WF = Isometry3::Identity();
  double length = 0.05;               // [m] arrow length
};

struct SceneOptions {
  std::vector<FrameMarker> frames;
  int highlight_body = -1;            // mjModel body id drawn highlighted; -1: none
  bool shadows = true;
  bool labels = true;                 // the frames' labels
};

class Renderer {
 public:
  // Throws std::runtime_error when OSMesa cannot make a context of that size.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Draws the model in the state of `d` (positions as mj_forward / mj_step left them) seen
  // from `camera`. `d` is not changed (MuJoCo's scene update takes it non-const).
  Image Render(const mjModel* m, mjData* d, const OrbitCamera& camera,
               const SceneOptions& options = {});

  // The body under pixel (x, y) (top-left origin) in the scene last rendered, -1 for the
  // background and the world body (the table plane).
  int Pick(int x, int y) const;

  // Pixel coordinates (x right, y down, top-left origin; pixel centres at +0.5) of a world
  // point in the scene last rendered; false when it lies behind the camera.
  bool Project(const Vector3& p_W, double* x, double* y) const;

 private:
  struct Gl;
  void MakeCurrent();
  void EnsureContext(const mjModel* m);
  void AddFrame(const FrameMarker& f);
  void AddLights();

  int width_, height_;
  std::unique_ptr<Gl> gl_;
  const mjModel* m_ = nullptr;       // the model the render context was made for
  mjData* d_ = nullptr;              // data of the last render (Pick)
  int model_nbody_ = -1, model_nmesh_ = -1, model_ngeom_ = -1;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
  bool have_context_ = false;
  std::vector<uint8_t> rgb_;          // mjr_readPixels output, rows bottom first
};

// A camera showing the whole cell (the world-attached plane excluded) from a named view.
OrbitCamera ViewOfModel(const mjModel* m, const mjData* d, NamedView view, double aspect);
// A named view framing the world points (centred across the view, all inside it).
OrbitCamera ViewOfPoints(const std::vector<Vector3>& points, NamedView view, double aspect,
                         double fovy_deg = 45.0);
// A named view framing the axis-aligned box [lo, hi] (world) in an image of aspect w/h.
OrbitCamera ViewOfBox(const Vector3& lo, const Vector3& hi, NamedView view, double aspect,
                      double fovy_deg = 45.0);

// Writes `image` as an 8-bit RGBA PNG (libpng), to PATH.tmp first and then renamed.
// Throws std::runtime_error naming the path.
void WritePng(const Image& image, const std::string& path);

}  // namespace fc::render
