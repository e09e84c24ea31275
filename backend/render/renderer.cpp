#include "backend/render/renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fc::render {
namespace {

constexpr int kMaxGeom = 4000;

// Background: a vertical light-grey gradient, composed where nothing was drawn. MuJoCo
// clears to kClear; edge pixels blended with it differ from the gradient by a few levels.
constexpr float kClear[3] = {0.86f, 0.87f, 0.89f};
constexpr float kSkyTop[3] = {0.93f, 0.94f, 0.96f};
constexpr float kSkyBottom[3] = {0.78f, 0.79f, 0.82f};

constexpr float kHighlight[3] = {1.0f, 0.55f, 0.1f};

Vector3 Forward(double az_deg, double el_deg) {
  const double az = az_deg * M_PI / 180.0, el = el_deg * M_PI / 180.0;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}
Vector3 Up(double az_deg, double el_deg) {
  const double az = az_deg * M_PI / 180.0, el = el_deg * M_PI / 180.0;
  return {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
}

uint8_t ToByte(float v) { return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

// Which OpenGL the context is made with. MuJoCo 2.2's GL loader (mjr_makeContext) takes
// the first of eglGetProcAddress, OSMesaGetProcAddress, glXGetProcAddressARB that the process
// has loaded (dlsym on dlopen(NULL)), so the context must be of that kind: in a process that
// links Qt6::Gui, libEGL (glvnd) is loaded and MuJoCo's GL calls go through EGL whatever the
// link order, and an OSMesa context gives "gladLoadGL error". There the renderer makes a
// surfaceless Mesa EGL context (the same llvmpipe software rasteriser, no display), with
// libEGL's functions looked up at run time so fc_render itself never loads it.
// Our own few GL calls use the matching GetProcAddress, never the gl* symbols.
struct Renderer::Gl {
  bool egl = false;
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> buffer;   // the OSMesa colour buffer (MuJoCo draws offscreen)
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext egl_ctx = EGL_NO_CONTEXT;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  using ClearColorFn = void (*)(float, float, float, float);
  ClearColorFn clear_color = nullptr;

  void CreateEgl() {
    void* lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_NOLOAD);
    if (lib == nullptr) throw std::runtime_error("renderer: libEGL is not loaded");
    auto get_proc = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(lib, "eglGetProcAddress"));
    auto initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(dlsym(lib, "eglInitialize"));
    auto bind_api = reinterpret_cast<PFNEGLBINDAPIPROC>(dlsym(lib, "eglBindAPI"));
    auto choose = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(dlsym(lib, "eglChooseConfig"));
    auto create = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(dlsym(lib, "eglCreateContext"));
    make_current = reinterpret_cast<PFNEGLMAKECURRENTPROC>(dlsym(lib, "eglMakeCurrent"));
    destroy_context = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(dlsym(lib, "eglDestroyContext"));
    if (!get_proc || !initialize || !bind_api || !choose || !create || !make_current || !destroy_context)
      throw std::runtime_error("renderer: libEGL lacks EGL 1.4 functions");
    auto platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
    if (platform_display == nullptr) throw std::runtime_error("renderer: EGL has no platform displays");
    display = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !initialize(display, &major, &minor) || !bind_api(EGL_OPENGL_API))
      throw std::runtime_error("renderer: no surfaceless Mesa EGL display");
    const EGLint attrs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                            EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;   // EGL_KHR_no_config_context when none matches
    EGLint n = 0;
    if (!choose(display, attrs, &config, 1, &n) || n < 1) config = nullptr;
    egl_ctx = create(display, config, EGL_NO_CONTEXT, nullptr);
    if (egl_ctx == EGL_NO_CONTEXT) throw std::runtime_error("renderer: eglCreateContext failed");
    if (!make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_ctx))
      throw std::runtime_error("renderer: eglMakeCurrent (surfaceless) failed");
    clear_color = reinterpret_cast<ClearColorFn>(get_proc("glClearColor"));
  }
};

namespace {
// The first GetProcAddress MuJoCo's loader will find (see Renderer::Gl).
bool MujocoLoadsGlThroughEgl() {
  void* self = dlopen(nullptr, RTLD_LAZY);
  const bool egl = self != nullptr && dlsym(self, "eglGetProcAddress") != nullptr;
  if (self) dlclose(self);
  return egl;
}
}  // namespace

void OrbitCamera::Orbit(double dx, double dy) {
  azimuth_deg -= 180.0 * dx;
  elevation_deg = std::clamp(elevation_deg - 180.0 * dy, -89.99, 89.99);
  azimuth_deg = std::fmod(azimuth_deg, 360.0);
}

void OrbitCamera::Pan(double dx, double dy) {
  const Vector3 f = Forward(), u = Up();
  const Vector3 r = f.cross(u);
  const double h = 2.0 * distance * std::tan(22.5 * M_PI / 180.0);   // frustum height at lookat
  lookat += (-dx * r + dy * u) * h;
}

Vector3 OrbitCamera::Forward() const { return render::Forward(azimuth_deg, elevation_deg); }
Vector3 OrbitCamera::Up() const { return render::Up(azimuth_deg, elevation_deg); }

void OrbitCamera::Zoom(double dy) { distance = std::max(0.01, distance * std::exp(-dy)); }

bool ParseNamedView(const std::string& name, NamedView* view) {
  if (name == "iso") *view = NamedView::kIso;
  else if (name == "front") *view = NamedView::kFront;
  else if (name == "top") *view = NamedView::kTop;
  else if (name == "side") *view = NamedView::kSide;
  else return false;
  return true;
}

OrbitCamera ViewOfPoints(const std::vector<Vector3>& points, NamedView view, double aspect,
                         double fovy_deg) {
  OrbitCamera c;
  // The robot stands at the world origin facing +x (the stations' convention): front looks
  // back at it along -x, side along +y (from its right), iso from front-right and above.
  switch (view) {
    case NamedView::kIso: c.azimuth_deg = 145.0; c.elevation_deg = -28.0; break;
    case NamedView::kFront: c.azimuth_deg = 180.0; c.elevation_deg = -12.0; break;
    case NamedView::kTop: c.azimuth_deg = 180.0; c.elevation_deg = -89.99; break;
    case NamedView::kSide: c.azimuth_deg = 90.0; c.elevation_deg = -12.0; break;
  }
  if (points.empty()) return c;
  const Vector3 f = Forward(c.azimuth_deg, c.elevation_deg), u = Up(c.azimuth_deg, c.elevation_deg);
  const Vector3 r = f.cross(u);
  Vector3 lo = points[0], hi = points[0];
  for (const Vector3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  c.lookat = 0.5 * (lo + hi);
  // centre the points across the view, then back off until every one is inside the frustum
  double r_lo = 1e9, r_hi = -1e9, u_lo = 1e9, u_hi = -1e9;
  for (const Vector3& p : points) {
    const Vector3 v = p - c.lookat;
    r_lo = std::min(r_lo, v.dot(r));
    r_hi = std::max(r_hi, v.dot(r));
    u_lo = std::min(u_lo, v.dot(u));
    u_hi = std::max(u_hi, v.dot(u));
  }
  c.lookat += 0.5 * (r_lo + r_hi) * r + 0.5 * (u_lo + u_hi) * u;
  const double t = std::tan(0.5 * fovy_deg * M_PI / 180.0);
  double d = 0.05;
  for (const Vector3& p : points) {
    const Vector3 v = p - c.lookat;
    // inside when |v.u| <= (d + v.f) t and |v.r| <= (d + v.f) t aspect
    d = std::max(d, std::abs(v.dot(u)) / t - v.dot(f));
    d = std::max(d, std::abs(v.dot(r)) / (t * aspect) - v.dot(f));
  }
  c.distance = 1.04 * d;
  return c;
}

OrbitCamera ViewOfBox(const Vector3& lo, const Vector3& hi, NamedView view, double aspect,
                      double fovy_deg) {
  std::vector<Vector3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  return ViewOfPoints(corners, view, aspect, fovy_deg);
}

OrbitCamera ViewOfModel(const mjModel* m, const mjData* d, NamedView view, double aspect) {
  // the corners of every visible geom's box (the world plane left out)
  std::vector<Vector3> points;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_rbound[g] <= 0.0) continue;
    if (m->geom_rgba[4 * g + 3] == 0.0f) continue;
    const Vector3 p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
    Vector3 s = Vector3::Constant(m->geom_rbound[g]);
    if (m->geom_type[g] == mjGEOM_BOX) s = Vector3(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
    if (m->geom_type[g] == mjGEOM_CYLINDER)
      s = Vector3(m->geom_size[3 * g], m->geom_size[3 * g], m->geom_size[3 * g + 1]);
    for (int i = 0; i < 8; ++i) {
      const Vector3 corner((i & 1) ? s.x() : -s.x(), (i & 2) ? s.y() : -s.y(), (i & 4) ? s.z() : -s.z());
      Vector3 q = p + R * corner;
      q.z() = std::max(q.z(), 0.0);   // nothing below the table top is seen
      points.push_back(q);
    }
  }
  return ViewOfPoints(points, view, aspect, m->vis.global.fovy);
}

Renderer::Renderer(int width, int height) : width_(width), height_(height), gl_(new Gl) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("renderer: image size " + std::to_string(width) + "x" +
                             std::to_string(height) + " out of range (1..8192)");
  gl_->egl = MujocoLoadsGlThroughEgl();
  if (gl_->egl) {
    gl_->CreateEgl();
  } else {
    gl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (gl_->ctx == nullptr) throw std::runtime_error("renderer: OSMesaCreateContextExt failed");
    gl_->buffer.resize(4 * static_cast<size_t>(width) * height);
    MakeCurrent();
    gl_->clear_color = reinterpret_cast<Gl::ClearColorFn>(OSMesaGetProcAddress("glClearColor"));
  }
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  rgb_.resize(3 * static_cast<size_t>(width) * height);
}

Renderer::~Renderer() {
  if (!gl_->ctx && gl_->egl_ctx == EGL_NO_CONTEXT) return;
  MakeCurrent();
  if (have_context_) mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  if (gl_->egl) {
    gl_->make_current(gl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    gl_->destroy_context(gl_->display, gl_->egl_ctx);
  } else {
    OSMesaDestroyContext(gl_->ctx);
  }
}

void Renderer::MakeCurrent() {
  if (gl_->egl) {
    if (!gl_->make_current(gl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, gl_->egl_ctx))
      throw std::runtime_error("renderer: eglMakeCurrent failed");
    return;
  }
  if (!OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

void Renderer::EnsureContext(const mjModel* m) {
  if (have_context_ && m == m_ && m->nbody == model_nbody_ && m->nmesh == model_nmesh_ &&
      m->ngeom == model_ngeom_)
    return;
  if (have_context_) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    mjr_defaultContext(&context_);
    mjv_defaultScene(&scene_);
  }
  // The offscreen buffer takes its size from the model; a shallow copy with ours changed
  // (mjr_makeContext only reads the model).
  mjModel sized = *m;
  sized.vis.global.offwidth = width_;
  sized.vis.global.offheight = height_;
  sized.vis.quality.offsamples = 4;
  sized.vis.quality.shadowsize = 2048;
  sized.vis.quality.numslices = 20;  // cylinders and capsules: the robot is made of them
  sized.vis.quality.numstacks = 8;
  mjv_makeScene(m, &scene_, kMaxGeom);
  mjr_makeContext(&sized, &context_, width_ >= 1000 ? mjFONTSCALE_150 : mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("renderer: MuJoCo has no offscreen buffer on this OpenGL");
  have_context_ = true;
  m_ = m;
  model_nbody_ = m->nbody;
  model_nmesh_ = m->nmesh;
  model_ngeom_ = m->ngeom;
}

void Renderer::AddFrame(const FrameMarker& f) {
  const Vector3 o = f.X_WF.translation();
  const double width = std::max(0.0025, 0.07 * f.length);
  for (int k = 0; k < 3; ++k) {
    if (scene_.ngeom >= scene_.maxgeom) return;
    mjvGeom* g = &scene_.geoms[scene_.ngeom];
    float rgba[4] = {k == 0 ? 0.9f : 0.08f, k == 1 ? 0.8f : 0.08f, k == 2 ? 0.95f : 0.08f, 1.0f};
    if (k == 2) rgba[1] = 0.25f;   // a blue that reads as blue under the lights
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, rgba);
    const Vector3 e = o + f.length * f.X_WF.linear().col(k);
    mjv_makeConnector(g, mjGEOM_ARROW, width, o.x(), o.y(), o.z(), e.x(), e.y(), e.z());
    g->category = mjCAT_DECOR;
    g->objtype = mjOBJ_UNKNOWN;
    g->objid = -1;
    g->emission = 0.35f;
    g->specular = 0.2f;
    g->segid = scene_.ngeom;
    if (k == 0 && !f.label.empty()) {
      std::strncpy(g->label, f.label.c_str(), sizeof(g->label) - 1);
      g->label[sizeof(g->label) - 1] = '\0';
    }
    ++scene_.ngeom;
  }
}

void Renderer::AddLights() {
  // The headlight alone leaves the table flat and the robot without shape: a key light
  // from above front-left that casts the shadows, and a soft fill from the other side.
  for (int i = 0; i < scene_.nlight; ++i)
    if (scene_.lights[i].headlight) {
      mjvLight& h = scene_.lights[i];
      for (int k = 0; k < 3; ++k) {
        h.ambient[k] = 0.22f;
        h.diffuse[k] = 0.28f;
        h.specular[k] = 0.1f;
      }
    }
  struct L { float pos[3], dir[3], diffuse, specular; bool shadow; };
  const Vector3 c(camera_.lookat[0], camera_.lookat[1], camera_.lookat[2]);
  const L lights[] = {
      {{1.2f, 0.8f, 2.5f}, {-0.35f, -0.25f, -1.0f}, 0.45f, 0.2f, true},
      {{-0.5f, -1.5f, 1.5f}, {0.2f, 0.6f, -0.6f}, 0.18f, 0.05f, false},
  };
  for (const L& l : lights) {
    if (scene_.nlight >= mjMAXLIGHT) return;
    mjvLight& s = scene_.lights[scene_.nlight++];
    std::memset(&s, 0, sizeof(s));
    for (int k = 0; k < 3; ++k) {
      s.pos[k] = static_cast<float>(c[k]) + l.pos[k];
      s.dir[k] = l.dir[k];
      s.diffuse[k] = l.diffuse;
      s.specular[k] = l.specular;
    }
    s.attenuation[0] = 1.0f;
    s.cutoff = 60.0f;
    s.exponent = 2.0f;
    s.directional = 1;
    s.castshadow = l.shadow ? 1 : 0;
  }
}

Image Renderer::Render(const mjModel* m, mjData* d, const OrbitCamera& camera,
                       const SceneOptions& options) {
  MakeCurrent();
  EnsureContext(m);
  d_ = d;
  camera_.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) camera_.lookat[k] = camera.lookat[k];
  camera_.distance = camera.distance;
  camera_.azimuth = camera.azimuth_deg;
  camera_.elevation = camera.elevation_deg;
  option_.frame = mjFRAME_NONE;
  option_.label = mjLABEL_NONE;
  mjv_updateScene(m, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);

  // grippers and fingers dark grey, as on the real robots, so they read as tools
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom& g = scene_.geoms[i];
    if (g.objtype != mjOBJ_GEOM) continue;
    const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g.objid]);
    if (body && (std::strstr(body, "gripper") || std::strstr(body, "finger")) && std::strchr(body, '/')) {
      g.rgba[0] = 0.32f;
      g.rgba[1] = 0.33f;
      g.rgba[2] = 0.36f;
    }
  }
  if (options.highlight_body > 0) {
    for (int i = 0; i < scene_.ngeom; ++i) {
      mjvGeom& g = scene_.geoms[i];
      if (g.objtype != mjOBJ_GEOM) continue;
      // the body and everything hanging on it (a part's latches)
      int b = m->geom_bodyid[g.objid];
      while (b > 0 && b != options.highlight_body) b = m->body_parentid[b];
      if (b != options.highlight_body) continue;
      for (int k = 0; k < 3; ++k) g.rgba[k] = 0.35f * g.rgba[k] + 0.65f * kHighlight[k];
      g.emission = 0.3f;
    }
  }
  for (const FrameMarker& f : options.frames) AddFrame(f);
  if (!options.labels)
    for (int i = 0; i < scene_.ngeom; ++i) scene_.geoms[i].label[0] = '\0';
  AddLights();
  scene_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;

  const mjrRect viewport{0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (gl_->clear_color) gl_->clear_color(kClear[0], kClear[1], kClear[2], 1.0f);
  mjr_render(viewport, &scene_, &context_);
  std::vector<float> depth(static_cast<size_t>(width_) * height_);
  mjr_readPixels(rgb_.data(), depth.data(), viewport, &context_);

  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(4 * static_cast<size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    const int src = height_ - 1 - y;   // GL rows are bottom first
    const float t = static_cast<float>(y) / std::max(1, height_ - 1);
    uint8_t sky[3];
    for (int k = 0; k < 3; ++k) sky[k] = ToByte((1.0f - t) * kSkyTop[k] + t * kSkyBottom[k]);
    const uint8_t* in = rgb_.data() + 3 * static_cast<size_t>(src) * width_;
    const float* z = depth.data() + static_cast<size_t>(src) * width_;
    uint8_t* out = img.rgba.data() + 4 * static_cast<size_t>(y) * width_;
    for (int x = 0; x < width_; ++x) {
      const bool background = z[x] >= 1.0f;
      for (int k = 0; k < 3; ++k) out[4 * x + k] = background ? sky[k] : in[3 * x + k];
      out[4 * x + 3] = 255;
    }
  }
  return img;
}

int Renderer::Pick(int x, int y) const {
  if (d_ == nullptr || m_ == nullptr) return -1;
  mjtNum selpnt[3];
  int geom = -1, skin = -1;
  const mjtNum relx = (x + 0.5) / width_, rely = 1.0 - (y + 0.5) / height_;
  const int body = mjv_select(m_, d_, &option_, static_cast<mjtNum>(width_) / height_, relx, rely,
                              &scene_, selpnt, &geom, &skin);
  return body > 0 ? body : -1;
}

bool Renderer::Project(const Vector3& p_W, double* x, double* y) const {
  const mjvGLCamera c = mjv_averageCamera(&scene_.camera[0], &scene_.camera[1]);
  const Vector3 pos(c.pos[0], c.pos[1], c.pos[2]), f(c.forward[0], c.forward[1], c.forward[2]),
      u(c.up[0], c.up[1], c.up[2]);
  const Vector3 r = f.cross(u);
  const Vector3 v = p_W - pos;
  const double depth = v.dot(f);
  if (depth <= 0.0) return false;
  // the frustum mjr_render sets: [center -+ halfwidth] x [bottom, top] at `near`
  const double xn = v.dot(r) * c.frustum_near / depth, yn = v.dot(u) * c.frustum_near / depth;
  const double h = c.frustum_top - c.frustum_bottom;
  const double half = 0.5 * h * width_ / height_;
  *x = (xn - (c.frustum_center - half)) / (2.0 * half) * width_;
  *y = (c.frustum_top - yn) / h * height_;
  return true;
}

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != 4 * static_cast<size_t>(image.width) * image.height)
    throw std::runtime_error("cannot write PNG '" + path + "': empty or malformed image");
  const std::string tmp = path + ".tmp";
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (fp == nullptr) throw std::runtime_error("cannot write PNG '" + path + "': cannot open " + tmp);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot write PNG '" + path + "': libpng error");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgba.data() + 4 * static_cast<size_t>(y) * image.width);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  const bool ok = std::fclose(fp) == 0;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write PNG '" + path + "'");
  }
}

}  // namespace fc::render
