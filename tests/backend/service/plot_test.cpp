#include "backend/service/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "station/errors.h"

namespace fc {
namespace {

namespace fs = std::filesystem;

// per process, so concurrent test runs from several build trees do not collide
std::string TempPath(const std::string& name) {
  return (fs::path(::testing::TempDir()) /
          ("fc_plot_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Two panels, three states, two thresholds, three series of 4000 samples.
PlotSpec MakeSpec() {
  PlotSpec spec;
  spec.title = "snap-fit insertion, arm 2";
  spec.width = 1200;
  spec.height = 800;
  const int n = 4000;
  PlotSeries fz{"F_z", {}, {}, 0x1f77b4}, fx{"F_x", {}, {}, 0xff7f0e}, z{"p_z", {}, {}, 0x2ca02c};
  for (int i = 0; i < n; ++i) {
    const double t = 10.0 * i / (n - 1);
    const double contact = t > 4.0 ? 1.0 - std::exp(-(t - 4.0) * 3.0) : 0.0;
    fz.t.push_back(t);
    fz.v.push_back(-8.0 * contact + 0.3 * std::sin(40.0 * t));
    fx.t.push_back(t);
    fx.v.push_back(2.0 * contact * std::sin(3.0 * t));
    z.t.push_back(t);
    z.v.push_back(t < 4.0 ? 30.0 - 5.0 * t : 10.0 - 1.5 * (t - 4.0));
  }
  PlotPanel force;
  force.y_label = "force [N]";
  force.series = {fz, fx};
  force.thresholds = {{"contact -5 N", -5.0, 4.0, 10.0, 0xd62728},
                      {"release 1 N", 1.0, 0.0, 0.0, 0x9467bd}};
  PlotPanel pos;
  pos.y_label = "position [mm]";
  pos.series = {z};
  spec.panels = {force, pos};
  spec.bands = {{"approach", 0.0, 4.0}, {"search", 4.0, 7.0}, {"insert", 7.0, 10.0}};
  return spec;
}

// Most frequent colour of a pixel column inside [y0, y1).
uint32_t ColumnMode(const PngPixels& img, int x, int y0, int y1) {
  std::map<uint32_t, int> count;
  for (int y = y0; y < y1; ++y) ++count[img.At(x, y)];
  uint32_t best = 0;
  int best_n = -1;
  for (const auto& [c, k] : count)
    if (k > best_n) best = c, best_n = k;
  return best;
}

constexpr uint32_t kWhite = 0xffffffffu;

TEST(Plot, WritesPngOfRequestedSizeWithManyColours) {
  const PlotSpec spec = MakeSpec();
  const std::string path = TempPath("basic.png");
  fs::remove(path);
  RenderPlotPng(spec, path);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 10000u);
  const PngPixels img = LoadPngPixels(path);
  EXPECT_EQ(img.width, spec.width);
  EXPECT_EQ(img.height, spec.height);
  ASSERT_EQ(img.argb.size(), static_cast<size_t>(spec.width) * spec.height);
  // curves, bands, text and antialiasing give many colours; a blank or 1-bit image does not
  EXPECT_GT(img.DistinctColors(), 200);
  // the series colours are drawn at full strength somewhere
  for (uint32_t rgb : {0x1f77b4u, 0xff7f0eu, 0x2ca02cu}) {
    bool found = false;
    for (uint32_t c : img.argb) found = found || c == (0xff000000u | rgb);
    EXPECT_TRUE(found) << std::hex << rgb;
  }
}

TEST(Plot, BandsShadeTheirTimeIntervals) {
  const PlotSpec spec = MakeSpec();
  PlotSpec plain = spec;
  plain.bands.clear();
  const std::string with = TempPath("bands.png"), without = TempPath("nobands.png");
  RenderPlotPng(spec, with);
  RenderPlotPng(plain, without);
  const PngPixels a = LoadPngPixels(with), b = LoadPngPixels(without);
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  // columns well inside each band whatever the margins: t ~ 1.5 s, 5.5 s, 9.2 s
  const int xs[3] = {a.width * 20 / 100, a.width * 55 / 100, a.width * 90 / 100};
  const int y0 = a.height * 15 / 100, y1 = a.height * 85 / 100;
  uint32_t modes[3];
  for (int k = 0; k < 3; ++k) {
    const int x = xs[k];
    // without bands the column is mostly plot background (white)
    EXPECT_EQ(ColumnMode(b, x, y0, y1), kWhite) << "x=" << x;
    // with bands most of the column is shaded, and the shade is a colour, not white or grey
    int differ = 0;
    for (int y = y0; y < y1; ++y) differ += a.At(x, y) != b.At(x, y);
    EXPECT_GT(differ, (y1 - y0) * 6 / 10) << "x=" << x;
    modes[k] = ColumnMode(a, x, y0, y1);
    const int r = (modes[k] >> 16) & 0xff, g = (modes[k] >> 8) & 0xff, bl = modes[k] & 0xff;
    EXPECT_NE(modes[k], kWhite);
    EXPECT_GT(std::max({r, g, bl}) - std::min({r, g, bl}), 8) << std::hex << modes[k];
    EXPECT_GT(std::min({r, g, bl}), 150) << "a light pastel, not a dark fill";
  }
  // consecutive states alternate their shading
  EXPECT_NE(modes[0], modes[1]);
  EXPECT_NE(modes[1], modes[2]);
}

TEST(Plot, RenderingIsDeterministic) {
  const PlotSpec spec = MakeSpec();
  const std::string p1 = TempPath("det1.png"), p2 = TempPath("det2.png");
  RenderPlotPng(spec, p1);
  RenderPlotPng(spec, p2);
  const std::string b1 = ReadBytes(p1), b2 = ReadBytes(p2);
  ASSERT_FALSE(b1.empty());
  EXPECT_TRUE(b1 == b2);
  // and the content depends on the input
  PlotSpec other = spec;
  other.panels[0].series[0].v[2000] += 5.0;
  const std::string p3 = TempPath("det3.png");
  RenderPlotPng(other, p3);
  EXPECT_FALSE(ReadBytes(p3) == b1);
}

TEST(Plot, BadPathThrowsNamingThePath) {
  const std::string bad = "/nonexistent-fc-dir/sub/plot.png";
  try {
    RenderPlotPng(MakeSpec(), bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadPngPixels("/nonexistent-fc-dir/x.png"), std::runtime_error);
}

// 200k samples on ~1100 pixel columns: a single-sample spike must stay visible.
TEST(Plot, DecimationKeepsSpikes) {
  PlotSpec spec;
  spec.width = 1200;
  spec.height = 600;
  PlotPanel panel;
  panel.y_label = "force [N]";
  PlotSeries s{"F", {}, {}, 0x1f77b4};
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    s.t.push_back(10.0 * i / (n - 1));
    s.v.push_back(i == 123457 ? 10.0 : 0.01 * std::sin(i * 0.01));
  }
  panel.series = {s};
  spec.panels = {panel};
  const std::string path = TempPath("spike.png");
  RenderPlotPng(spec, path);
  const PngPixels img = LoadPngPixels(path);
  // the baseline sits near the bottom, the spike reaches the top: series pixels in the
  // upper third of the image exist only if the spike was kept
  int upper = 0;
  for (int y = img.height / 8; y < img.height / 3; ++y)
    for (int x = 0; x < img.width; ++x) upper += img.At(x, y) == 0xff1f77b4u;
  EXPECT_GT(upper, 20);
}

TEST(Plot, NonFiniteSamplesAndEmptyInputsRender) {
  PlotSpec spec = MakeSpec();
  spec.panels[0].series[0].v[100] = NAN;
  spec.panels[0].series[1].v[200] = INFINITY;
  spec.panels[1].series[0].t[300] = NAN;
  spec.panels.push_back(PlotPanel{});  // an empty panel
  const std::string path = TempPath("nan.png");
  RenderPlotPng(spec, path);
  EXPECT_EQ(LoadPngPixels(path).width, spec.width);

  PlotSpec empty;
  empty.width = 400;
  empty.height = 300;
  RenderPlotPng(empty, path);
  EXPECT_EQ(LoadPngPixels(path).height, 300);
}

TEST(Plot, MismatchedSeriesIsRejected) {
  PlotSpec spec = MakeSpec();
  spec.panels[0].series[0].v.pop_back();
  EXPECT_THROW(RenderPlotPng(spec, TempPath("bad.png")), InternalError);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// A marker series shows each sample as a dot: a single sample is a blob of its colour.
TEST(Plot, MarkerSeriesDrawsDotsEvenForOneSample) {
  auto count_colour = [](const PngPixels& img, uint32_t rgb) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) n += (img.At(x, y) & 0xffffffu) == rgb;
    return n;
  };
  PlotSpec spec;
  spec.width = 600;
  spec.height = 400;
  PlotPanel panel;
  panel.y_label = "value";
  PlotSeries many{"many", {0.0, 10.0}, {0.0, 1.0}, 0x1f77b4};
  PlotSeries one{"one", {5.0}, {0.5}, 0xd62728};
  one.markers = true;
  panel.series = {many, one};
  spec.panels = {panel};
  const std::string with = TempPath("markers.png");
  RenderPlotPng(spec, with);
  spec.panels[0].series[1].markers = false;
  const std::string without = TempPath("no_markers.png");
  RenderPlotPng(spec, without);
  // legend sample + the dot, several pixels each, versus at most a pixel or two
  EXPECT_GT(count_colour(LoadPngPixels(with), 0xd62728), count_colour(LoadPngPixels(without), 0xd62728) + 10);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

// Three rows: two bars of one colour, one of another; a marker at the end.
StatePlotSpec MakeStateSpec() {
  StatePlotSpec spec;
  spec.title = "state sequence";
  spec.rows = {{"approach", false, -1}, {"skill insert", true, 0}, {"search", false, 0}};
  StateTrace a{"arm a", 0x1f77b4, {}};
  a.intervals = {{0, 0.0, 2.0, "2.00 s", false, false}, {2, 2.0, 5.0, "3.00 s", true, false}};
  StateTrace b{"arm b", 0xff7f0e, {}};
  b.intervals = {{1, 2.0, 5.0, "", false, true}};
  spec.traces = {a, b};
  spec.markers = {{"cycle 5.00 s", 5.0, 0x555555}};
  return spec;
}

TEST(StatePlot, BarsFillTheirRowsOverTheirTimes) {
  const StatePlotSpec spec = MakeStateSpec();
  const std::string path = TempPath("states.png");
  const StatePlotLayout L = RenderStatePlotPng(spec, path);
  const PngPixels img = LoadPngPixels(path);
  EXPECT_EQ(img.width, spec.width);
  EXPECT_EQ(img.height, L.height);
  ASSERT_EQ(L.row_y.size(), 3u);
  EXPECT_LT(L.plot_left, L.XOf(0.0) + 0.5);
  EXPECT_LE(L.t_lo, 0.0);
  EXPECT_GE(L.t_hi, 5.0);
  // rows top to bottom, inside the plot area
  EXPECT_GT(L.row_y[0], L.plot_top);
  EXPECT_LT(L.row_y[0], L.row_y[1]);
  EXPECT_LT(L.row_y[2], L.plot_bottom);
  auto at = [&](double t, int row) {
    return img.At(static_cast<int>(L.XOf(t)), static_cast<int>(L.row_y[row]));
  };
  EXPECT_EQ(at(1.0, 0), 0xff1f77b4u);
  EXPECT_EQ(at(3.5, 2), 0xff1f77b4u);
  EXPECT_NE(at(3.5, 0), 0xff1f77b4u);  // row 0 ends at 2 s
  EXPECT_NE(at(1.0, 2), 0xff1f77b4u);  // row 2 starts at 2 s
  // a summary bar is a light tone of its colour, not the colour itself
  const uint32_t light = at(3.5, 1);
  EXPECT_NE(light, 0xffff7f0eu);
  for (int shift : {16, 8, 0})  // every channel lighter (towards white)
    EXPECT_GE((light >> shift) & 0xff, (0xff7f0eu >> shift) & 0xff) << std::hex << light;
  EXPECT_GT((light >> 16) & 0xff, light & 0xff) << std::hex << light;  // still orange
  EXPECT_GT(light & 0xff, 0x0eu + 60);
  // the alert note is red text somewhere right of or left of its bar
  int red = 0;
  for (uint32_t c : img.argb) {
    const int r = (c >> 16) & 0xff, g = (c >> 8) & 0xff, b = c & 0xff;
    red += r > 150 && g < 80 && b < 80;
  }
  EXPECT_GT(red, 10);
  EXPECT_GT(img.DistinctColors(), 100);
}

TEST(StatePlot, StepLinesJoinTheirLevels) {
  StatePlotSpec spec;
  spec.style = StatePlotSpec::Style::kSteps;
  spec.rows = {{"a", false, -1}, {"b", false, -1}, {"c", false, -1}};
  StateTrace run{"run", 0xd62728, {}};
  run.intervals = {{0, 0.0, 1.0, "", false, false},
                   {1, 1.0, 2.0, "", false, false},
                   {2, 2.5, 4.0, "", false, false}};  // holds b until c starts
  spec.traces = {run};
  const std::string path = TempPath("steps.png");
  const StatePlotLayout L = RenderStatePlotPng(spec, path);
  const PngPixels img = LoadPngPixels(path);
  auto at = [&](double t, double y) {
    return img.At(static_cast<int>(L.XOf(t)), static_cast<int>(y));
  };
  EXPECT_EQ(at(0.5, L.row_y[0]), 0xffd62728u);
  EXPECT_EQ(at(2.25, L.row_y[1]), 0xffd62728u);  // level held over the gap
  EXPECT_EQ(at(3.0, L.row_y[2]), 0xffd62728u);
  EXPECT_EQ(at(1.0, 0.5 * (L.row_y[0] + L.row_y[1])), 0xffd62728u);  // the vertical step
  EXPECT_NE(at(3.0, L.row_y[0]), 0xffd62728u);
}

TEST(StatePlot, DeterministicAndRobustToEmptyAndBadInput) {
  const StatePlotSpec spec = MakeStateSpec();
  const std::string p1 = TempPath("sdet1.png"), p2 = TempPath("sdet2.png");
  RenderStatePlotPng(spec, p1);
  RenderStatePlotPng(spec, p2);
  EXPECT_TRUE(ReadBytes(p1) == ReadBytes(p2));
  StatePlotSpec empty;
  const StatePlotLayout L = RenderStatePlotPng(empty, p1);
  EXPECT_EQ(LoadPngPixels(p1).height, L.height);
  StatePlotSpec fixed = spec;
  fixed.height = 700;
  EXPECT_EQ(RenderStatePlotPng(fixed, p1).height, 700);
  EXPECT_EQ(LoadPngPixels(p1).height, 700);
  StatePlotSpec bad = spec;
  bad.traces[0].intervals[0].row = 3;
  EXPECT_THROW(RenderStatePlotPng(bad, p1), InternalError);
  EXPECT_THROW(RenderStatePlotPng(spec, "/nonexistent-fc-dir/s.png"), std::runtime_error);
  EXPECT_FALSE(fs::exists(p1 + ".tmp"));
}

}  // namespace
}  // namespace fc
