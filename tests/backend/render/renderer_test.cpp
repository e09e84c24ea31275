// backend/render: the OSMesa renderer of the simulated cell, checked on the pixels it gives
// for two stock projects (box-in-fixture, estop-red-button) at their settled start.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "backend/render/cell_scene.h"
#include "backend/render/renderer.h"
#include "backend/skills/program.h"
#include "station/errors.h"

namespace fc::render {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 360;

struct Case {
  std::string project;   // folder under projects/
  std::string part;      // a part to pick
  std::string fixture;   // a grey fixture
  std::string frame;     // a station frame in free space
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.project;
  for (char& c : n)
    if (c == '-') c = '_';
  return n;
}

fs::path ArtifactDir() {
  const fs::path dir = fs::absolute("render_artifacts");
  fs::create_directories(dir);
  return dir;
}

void Save(const Image& img, const std::string& name) {
  const fs::path p = ArtifactDir() / (name + ".png");
  WritePng(img, p.string());
  std::cout << "render artifact: " << p.string() << "\n";
}

bool Near(const Image& img, double x, double y, int r, bool (*pred)(const std::array<uint8_t, 4>&)) {
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int px = static_cast<int>(x) + dx, py = static_cast<int>(y) + dy;
      if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
      if (pred(img.Pixel(px, py))) return true;
    }
  return false;
}

bool Red(const std::array<uint8_t, 4>& p) { return p[0] > p[1] + 60 && p[0] > p[2] + 60; }
bool Green(const std::array<uint8_t, 4>& p) { return p[1] > p[0] + 60 && p[1] > p[2] + 40; }
bool Blue(const std::array<uint8_t, 4>& p) { return p[2] > p[0] + 60 && p[2] > p[1] + 40; }

class RendererTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Project project = LoadProject(std::string(FC_SOURCE_DIR) + "/projects/" + GetParam().project);
    cell_ = SimCell::Create(project.station);
    data_ = std::make_unique<SimCellData>(cell_, 1);
    data_->Start();
    for (const mjWarningStat& w : data_->mj()->warning) ASSERT_EQ(w.number, 0);
    renderer_ = std::make_unique<Renderer>(kWidth, kHeight);
  }
  Image Render(NamedView view, const SceneOptions& o = {}) {
    camera_ = ViewOfModel(data_->mj_model(), data_->mj(), view, double(kWidth) / kHeight);
    return renderer_->Render(data_->mj_model(), data_->mutable_mj(), camera_, o);
  }
  std::string Name(const std::string& what) const { return GetParam().project + "_" + what; }

  std::shared_ptr<const SimCell> cell_;
  std::unique_ptr<SimCellData> data_;
  std::unique_ptr<Renderer> renderer_;
  OrbitCamera camera_;
};

TEST_P(RendererTest, ImageShowsRobotAndFixture) {
  const Image img = Render(NamedView::kIso);
  Save(img, Name("iso"));
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  ASSERT_EQ(img.rgba.size(), 4u * kWidth * kHeight);
  std::set<uint32_t> colours;
  for (size_t i = 0; i < img.rgba.size(); i += 4)
    colours.insert(img.rgba[i] << 16 | img.rgba[i + 1] << 8 | img.rgba[i + 2]);
  EXPECT_GT(colours.size(), 500u);

  // the robot's body (YuMi's torso at the world origin, 0.2 m up) is drawn, not background:
  // the same pixel rendered with an empty scene is the background
  double x, y;
  ASSERT_TRUE(renderer_->Project(Vector3(0.0, 0.0, 0.2), &x, &y));
  ASSERT_GE(renderer_->Pick(int(x), int(y)), 1);
  const std::array<uint8_t, 4> robot = img.Pixel(int(x), int(y));
  const int top = img.Pixel(2, 2)[0];   // the background's top row
  EXPECT_GT(top, 200);
  EXPECT_TRUE(std::abs(robot[0] - top) > 10 || std::abs(robot[2] - img.Pixel(2, 2)[2]) > 10);

  // the fixture's top is grey (a neutral colour, not the background gradient)
  const int fixture = FindBody(*cell_, GetParam().fixture);
  ASSERT_GE(fixture, 0);
  const Vector3 p = data_->TrueBodyPose(fixture).translation() + Vector3(0, 0, 0.008);
  ASSERT_TRUE(renderer_->Project(p, &x, &y));
  const auto grey = [](const std::array<uint8_t, 4>& c) {
    const int lo = std::min({c[0], c[1], c[2]}), hi = std::max({c[0], c[1], c[2]});
    return hi - lo < 35 && hi > 70 && hi < 215;
  };
  EXPECT_TRUE(Near(img, x, y, 4, grey)) << "no grey at the fixture, pixel " << x << ", " << y;
}

TEST_P(RendererTest, ViewsDiffer) {
  const Image iso = Render(NamedView::kIso);
  for (NamedView v : {NamedView::kFront, NamedView::kTop, NamedView::kSide}) {
    const Image other = Render(v);
    Save(other, Name(v == NamedView::kFront ? "front" : v == NamedView::kTop ? "top" : "side"));
    size_t differ = 0;
    for (size_t i = 0; i < iso.rgba.size(); i += 4)
      differ += iso.rgba[i] != other.rgba[i] || iso.rgba[i + 1] != other.rgba[i + 1];
    EXPECT_GT(differ, iso.rgba.size() / 4 / 5) << "view " << int(v);
  }
}

TEST_P(RendererTest, FrameAxesAreRedGreenBlue) {
  SceneOptions o;
  o.frames = FrameMarkers(*data_, {GetParam().frame}, 0.06);
  const Image img = Render(NamedView::kIso, o);
  Save(img, Name("frames"));
  const Isometry3& X_WF = o.frames[0].X_WF;
  bool (*colour[3])(const std::array<uint8_t, 4>&) = {Red, Green, Blue};
  for (int k = 0; k < 3; ++k) {
    double x, y;
    ASSERT_TRUE(renderer_->Project(X_WF * (0.6 * 0.06 * Vector3::Unit(k)), &x, &y));
    EXPECT_TRUE(Near(img, x, y, 3, colour[k])) << "axis " << k << " at pixel " << x << ", " << y;
  }
  // without the markers those pixels have none of the axis colours
  const Image plain = Render(NamedView::kIso);
  for (int k = 0; k < 3; ++k) {
    double x, y;
    ASSERT_TRUE(renderer_->Project(X_WF * (0.6 * 0.06 * Vector3::Unit(k)), &x, &y));
    EXPECT_FALSE(Near(img, x, y, 0, colour[k]) && Near(plain, x, y, 0, colour[k])) << "axis " << k;
  }
}

TEST_P(RendererTest, PickReturnsThePartUnderItsCentre) {
  Render(NamedView::kIso);
  const int part = cell_->FindPartBody(GetParam().part);
  ASSERT_GE(part, 0);
  double x, y;
  ASSERT_TRUE(renderer_->Project(data_->TrueBodyPose(part).translation(), &x, &y));
  EXPECT_EQ(renderer_->Pick(int(x), int(y)), part) << "pixel " << x << ", " << y;
  EXPECT_EQ(renderer_->Pick(1, 1), -1);   // the background
}

TEST_P(RendererTest, HighlightRecoloursOnlyThePart) {
  const Image plain = Render(NamedView::kIso);
  SceneOptions o;
  o.highlight_body = cell_->FindPartBody(GetParam().part);
  const Image lit = Render(NamedView::kIso, o);
  Save(lit, Name("highlight"));
  double x, y;
  ASSERT_TRUE(renderer_->Project(data_->TrueBodyPose(o.highlight_body).translation(), &x, &y));
  const auto a = plain.Pixel(int(x), int(y)), b = lit.Pixel(int(x), int(y));
  EXPECT_NE(a, b);
  EXPECT_EQ(plain.Pixel(1, 1), lit.Pixel(1, 1));
}

TEST_P(RendererTest, FocusFitsTheViewToThePart) {
  // The part's highlight covers many more pixels when the view is fitted to it, and its centre
  // lies near the image's centre; an unknown body is refused naming the field.
  auto lit_pixels = [&](const std::string& focus) {
    SnapshotOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.focus = focus;
    const Image plain = RenderSnapshot(renderer_.get(), data_.get(), o);
    o.highlight = GetParam().part;
    const Image lit = RenderSnapshot(renderer_.get(), data_.get(), o);
    if (!focus.empty()) Save(lit, Name("focus"));
    int n = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) n += plain.Pixel(x, y) != lit.Pixel(x, y);
    return n;
  };
  const int whole = lit_pixels("");
  const int fitted = lit_pixels(GetParam().part);
  EXPECT_GT(fitted, 4 * whole) << whole << " vs " << fitted;
  double x, y;
  ASSERT_TRUE(renderer_->Project(data_->TruePartPose(GetParam().part).translation(), &x, &y));
  EXPECT_NEAR(x, kWidth / 2.0, 0.15 * kWidth);
  EXPECT_NEAR(y, kHeight / 2.0, 0.25 * kHeight);
  SnapshotOptions bad;
  bad.width = kWidth;
  bad.height = kHeight;
  bad.focus = "nothing_here";
  try {
    RenderSnapshot(renderer_.get(), data_.get(), bad);
    ADD_FAILURE() << "an unknown focus was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "focus");
  }
}

TEST_P(RendererTest, RendersAreDeterministic) {
  const Image a = Render(NamedView::kIso);
  const Image b = Render(NamedView::kIso);
  EXPECT_TRUE(a.rgba == b.rgba);
  Renderer fresh(kWidth, kHeight);
  const Image c = fresh.Render(data_->mj_model(), data_->mutable_mj(), camera_);
  EXPECT_TRUE(a.rgba == c.rgba);
}

TEST_P(RendererTest, WritesPng) {
  const Image img = Render(NamedView::kFront);
  const fs::path p = ArtifactDir() / (Name("write") + ".png");
  WritePng(img, p.string());
  std::ifstream in(p, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  EXPECT_THROW(WritePng(img, "/nonexistent-dir/x.png"), std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(Projects, RendererTest,
                         ::testing::Values(Case{"box-in-fixture", "gray_box", "corner_fixture", "fixture_above"},
                                           Case{"estop-red-button", "red_button", "case_fixture", "case_above"}),
                         CaseName);

TEST(OrbitCameraTest, ViewOfBoxKeepsTheBoxInside) {
  const Vector3 lo(-0.2, -0.4, 0.0), hi(0.6, 0.4, 0.6);
  for (NamedView v : {NamedView::kIso, NamedView::kFront, NamedView::kTop, NamedView::kSide}) {
    const OrbitCamera c = ViewOfBox(lo, hi, v, 16.0 / 9.0);
    EXPECT_NEAR((c.lookat - 0.5 * (lo + hi)).norm(), 0.0, 1e-12);
    EXPECT_GT(c.distance, 0.4);
    EXPECT_LT(c.distance, 4.0);
  }
  OrbitCamera c;
  const double d = c.distance;
  c.Zoom(0.5);
  EXPECT_LT(c.distance, d);
  c.Orbit(0.1, 0.0);
  EXPECT_NEAR(c.azimuth_deg, 135.0 - 18.0, 1e-12);
  NamedView v;
  EXPECT_TRUE(ParseNamedView("top", &v));
  EXPECT_EQ(v, NamedView::kTop);
  EXPECT_FALSE(ParseNamedView("bottom", &v));
}

}  // namespace
}  // namespace fc::render
