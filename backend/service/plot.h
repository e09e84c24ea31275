#pragma once
// Report plots rendered to PNG with QPainter on a QImage (no window system needed: a
// QGuiApplication on the offscreen platform is created on first use if none exists).
// Signal plots (curves against time, states as bands) and state-sequence plots (one row per
// state, time on x: a Gantt chart of a run, or several runs as step lines like thesis
// Fig. 4.3). Qt stays inside backend/service (STYLE.md 5): this header has no Qt types.
// A PNG is written to "<path>.tmp" and renamed, so a reader never sees half a file.

#include <cstdint>
#include <string>
#include <vector>

namespace fc {

// Text only renders with a QGuiApplication: makes one on the offscreen platform (with a
// private XDG_RUNTIME_DIR) when the process has none, kept for the life of the process. The
// plots call it; so does the service before its HTTP thread starts. Throws when the process
// made a plain QCoreApplication.
void EnsureGuiApplication();

struct PlotSeries {
  std::string label;                 // legend text, e.g. "F_z"
  std::vector<double> t;             // [s]
  std::vector<double> v;             // same length as t
  uint32_t rgb = 0x1f77b4;           // 0xRRGGBB
  bool markers = false;              // draw each sample as a dot instead of a line (few points)
};

// A time interval shaded behind the curves, labelled at the top (state of a state machine).
struct PlotBand {
  std::string label;
  double t0 = 0.0, t1 = 0.0;         // [s]
};

// A horizontal dashed line over [t0, t1], e.g. a transition threshold.
struct PlotThreshold {
  std::string label;
  double value = 0.0;
  double t0 = 0.0, t1 = 0.0;
  uint32_t rgb = 0xd62728;
};

struct PlotPanel {
  std::string y_label;               // e.g. "force [N]"
  std::vector<PlotSeries> series;
  std::vector<PlotThreshold> thresholds;
};

struct PlotSpec {
  std::string title;
  std::string x_label = "time [s]";
  std::vector<PlotPanel> panels;     // stacked vertically, sharing the time axis
  std::vector<PlotBand> bands;       // drawn in every panel
  int width = 1400, height = 1000;   // [px]
};

// Renders the plot and writes a PNG. Throws std::runtime_error naming the path on failure.
// Non-finite samples leave a gap in the curve; a threshold with t1 <= t0 spans the whole
// time axis. Same spec -> same bytes.
void RenderPlotPng(const PlotSpec& spec, const std::string& png_path);

// ---- state-sequence plots ----------------------------------------------------------------

// One row of a state plot, top to bottom.
struct StateRow {
  std::string label;     // at the left, e.g. "z-search"
  bool heading = false;  // a skill's heading row: bold label, not indented
  int group = -1;        // consecutive rows with the same group >= 0 share a shaded
                         // block; indented when the group has a heading
};

// A time interval on one row: a bar (kBars) or one level of a step line (kSteps).
struct StateInterval {
  int row = 0;                // index into StatePlotSpec::rows
  double t0 = 0.0, t1 = 0.0;  // [s]
  std::string note;           // kBars: written beside the bar, e.g. "0.33 s"
  bool alert = false;         // kBars: the note in red (the step that failed)
  bool summary = false;       // kBars: a thin light bar (a skill's whole span)
};

// Bars of one colour (kBars: one arm) or one step line (kSteps: one run).
struct StateTrace {
  std::string label;                     // legend text, e.g. "yumi/left" or "with learning"
  uint32_t rgb = 0x1f77b4;               // 0xRRGGBB
  std::vector<StateInterval> intervals;  // kSteps: in time order, joined by vertical steps
};

// A dashed vertical line labelled above the plot, e.g. where a run finishes.
struct TimeMarker {
  std::string label;
  double t = 0.0;  // [s]
  uint32_t rgb = 0x555555;
};

struct StatePlotSpec {
  enum class Style { kBars, kSteps };
  Style style = Style::kBars;
  std::string title;
  std::string x_label = "time [s]";
  std::vector<StateRow> rows;
  std::vector<StateTrace> traces;
  std::vector<TimeMarker> markers;
  int width = 1400;  // [px]
  int height = 0;    // [px]; 0: as high as the rows need (up to 8192)
};

// Where a state plot put things, in image pixels (for tests and image maps).
struct StatePlotLayout {
  int width = 0, height = 0;       // of the image
  double plot_left = 0.0, plot_right = 0.0, plot_top = 0.0, plot_bottom = 0.0;  // data area
  double t_lo = 0.0, t_hi = 1.0;  // time at plot_left and plot_right [s]
  std::vector<double> row_y;      // centre line of each row
  double row_height = 0.0;        // [px]
  double XOf(double t) const {
    return plot_left + (t - t_lo) / (t_hi - t_lo) * (plot_right - plot_left);
  }
};

// Renders a state plot and writes a PNG. Bars are filled with exactly their trace colour.
// Throws std::runtime_error naming the path on failure; an interval naming a missing row is
// an InternalError. Same spec -> same bytes.
StatePlotLayout RenderStatePlotPng(const StatePlotSpec& spec, const std::string& png_path);

// A decoded PNG, for tests and report checks that must not include Qt.
struct PngPixels {
  int width = 0, height = 0;
  std::vector<uint32_t> argb;        // row-major, top row first, 0xAARRGGBB
  uint32_t At(int x, int y) const { return argb[static_cast<size_t>(y) * width + x]; }
  int DistinctColors() const;
};

// Reads a PNG. Throws std::runtime_error naming the path if it cannot be decoded.
PngPixels LoadPngPixels(const std::string& png_path);

}  // namespace fc
