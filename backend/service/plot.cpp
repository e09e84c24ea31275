#include "backend/service/plot.h"

#include <QColor>
#include <QCoreApplication>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <unordered_set>

#include "station/errors.h"

namespace fc {

// argc/argv must outlive the application: statics.
void EnsureGuiApplication() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (QCoreApplication::instance() != nullptr) return;
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    // Qt warns on every start when a headless process has no runtime directory; give it a
    // private one (0700) under the temporary directory, as Qt itself would fall back to.
    if (!qEnvironmentVariableIsSet("XDG_RUNTIME_DIR")) {
      const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                        ("forcecell-runtime-" + std::to_string(::getuid()));
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      std::filesystem::permissions(dir, std::filesystem::perms::owner_all,
                                   std::filesystem::perm_options::replace, ec);
      if (!ec) qputenv("XDG_RUNTIME_DIR", QByteArray::fromStdString(dir.string()));
    }
    static int argc = 1;
    static char arg0[] = "forcecell";
    static char* argv[] = {arg0, nullptr};
    new QGuiApplication(argc, argv);  // never deleted: other statics may still paint at exit
  });
  if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
    throw std::runtime_error(
        "plot rendering needs a QGuiApplication, but the process created a plain "
        "QCoreApplication (create a QGuiApplication on the offscreen platform instead)");
  }
}

namespace {

QColor Rgb(uint32_t rgb) { return QColor::fromRgb(0xff000000u | (rgb & 0xffffffu)); }

QString Q(const std::string& s) { return QString::fromStdString(s); }

// Pastel shadings cycled over consecutive bands, with a darker tone for their labels.
constexpr uint32_t kBandFill[] = {0xdde9f6, 0xfbe4cf, 0xdcefd8, 0xebe2f3};
constexpr uint32_t kBandText[] = {0x2d4e72, 0x7a4617, 0x2f5e2a, 0x55386e};
constexpr int kBandColors = 4;

const QColor kText(0x26, 0x26, 0x26);
const QColor kAxisText(0x40, 0x40, 0x40);
const QColor kFrame(0x55, 0x55, 0x55);
const QColor kGrid(0, 0, 0, 30);

// An axis: data range [lo, hi] and ticks at multiples of a 1-2-5 step.
struct Axis {
  double lo = 0.0, hi = 1.0;
  double step = 0.1;
  std::vector<double> ticks;
  std::vector<QString> labels;
};

double NiceStep(double span, int target) {
  const double raw = span / std::max(target, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double f = norm < 1.5 ? 1.0 : (norm < 3.5 ? 2.0 : (norm < 7.5 ? 5.0 : 10.0));
  return f * mag;
}

Axis MakeAxis(double lo, double hi, int target_ticks) {
  Axis a;
  a.lo = lo;
  a.hi = hi;
  a.step = NiceStep(hi - lo, target_ticks);
  const double k0 = std::ceil(lo / a.step - 1e-9);
  const double k1 = std::floor(hi / a.step + 1e-9);
  const double big = std::max(std::abs(lo), std::abs(hi));
  const bool sci = a.step < 1e-4 || big >= 1e6;
  const int decimals = a.step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(a.step) - 1e-9));
  for (double k = k0; k <= k1 && a.ticks.size() < 64; k += 1.0) {
    double v = k * a.step;
    if (std::abs(v) < 1e-9 * a.step) v = 0.0;  // no "-0.0"
    a.ticks.push_back(v);
    a.labels.push_back(sci ? QString::number(v, 'g', 6) : QString::number(v, 'f', decimals));
  }
  return a;
}

// Data range of the finite values, widened so a flat signal still gets an axis.
void WidenRange(double* lo, double* hi) {
  if (!(*lo <= *hi)) {
    *lo = -1.0;
    *hi = 1.0;
  } else if (*hi - *lo <= 1e-12 * std::max(std::abs(*lo), std::abs(*hi))) {
    const double d = *lo == 0.0 ? 1.0 : 0.1 * std::abs(*lo);
    *lo -= d;
    *hi += d;
  }
}

// Samples beyond this magnitude are left out like non-finite ones: their axis spans would
// overflow.
bool Plottable(double v) { return std::isfinite(v) && std::abs(v) < 1e150; }

double MapX(const Axis& x, const QRectF& r, double t) {
  return r.left() + (t - x.lo) / (x.hi - x.lo) * r.width();
}
double MapY(const Axis& y, const QRectF& r, double v) {
  return r.bottom() - (v - y.lo) / (y.hi - y.lo) * r.height();
}
// Crisp 1 px lines with antialiasing: centre them on a pixel.
double Snap(double c) { return std::floor(c) + 0.5; }

// Polylines of a series in pixels, split at non-finite samples. With more samples than
// pixel columns, each column keeps its first, min, max and last sample (in time order),
// so spikes survive the decimation.
std::vector<QPolygonF> BuildPolylines(const PlotSeries& s, const Axis& x, const Axis& y,
                                      const QRectF& r) {
  std::vector<QPolygonF> out;
  const size_t n = std::min(s.t.size(), s.v.size());
  const bool decimate = static_cast<double>(n) > 2.0 * r.width();
  QPolygonF cur;
  auto flush_line = [&] {
    if (cur.size() >= 1) out.push_back(cur);
    cur.clear();
  };
  // column accumulator (indices into the series)
  long col = std::numeric_limits<long>::min();
  size_t i_first = 0, i_last = 0, i_min = 0, i_max = 0;
  bool have_col = false;
  auto point = [&](size_t i) { return QPointF(MapX(x, r, s.t[i]), MapY(y, r, s.v[i])); };
  auto flush_col = [&] {
    if (!have_col) return;
    size_t idx[4] = {i_first, i_min, i_max, i_last};
    std::sort(idx, idx + 4);
    for (int k = 0; k < 4; ++k) {
      if (k > 0 && idx[k] == idx[k - 1]) continue;
      cur << point(idx[k]);
    }
    have_col = false;
  };
  for (size_t i = 0; i < n; ++i) {
    if (!Plottable(s.t[i]) || !Plottable(s.v[i])) {
      flush_col();
      flush_line();
      continue;
    }
    if (!decimate) {
      cur << point(i);
      continue;
    }
    const long c = static_cast<long>(std::floor(MapX(x, r, s.t[i])));
    if (!have_col || c != col) {
      flush_col();
      col = c;
      have_col = true;
      i_first = i_last = i_min = i_max = i;
      continue;
    }
    i_last = i;
    if (s.v[i] < s.v[i_min]) i_min = i;
    if (s.v[i] > s.v[i_max]) i_max = i;
  }
  flush_col();
  flush_line();
  return out;
}

struct Fonts {
  QFont title, axis_label, tick, small;
};

Fonts MakeFonts(int height) {
  const int base = std::clamp(static_cast<int>(std::lround(height / 58.0)), 10, 24);
  Fonts f;
  auto make = [](int px, bool bold) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(std::max(px, 8));
    font.setBold(bold);
    font.setHintingPreference(QFont::PreferFullHinting);
    return font;
  };
  f.title = make(base * 13 / 10, true);
  f.axis_label = make(base, false);
  f.tick = make(base * 9 / 10, false);
  f.small = make(base * 9 / 10, false);
  return f;
}

void DrawText(QPainter* p, const QRectF& rect, int flags, const QString& text, const QFont& font,
              const QColor& color) {
  p->setFont(font);
  p->setPen(color);
  p->drawText(rect, flags, text);
}

// A text box with a translucent white background, readable over curves.
void DrawLabelBox(QPainter* p, const QRectF& box, const QString& text, const QFont& font,
                  const QColor& color) {
  p->setPen(Qt::NoPen);
  p->setBrush(QColor(255, 255, 255, 215));
  p->drawRoundedRect(box, 2.0, 2.0);
  p->setBrush(Qt::NoBrush);
  DrawText(p, box, Qt::AlignCenter, text, font, color);
}

struct PanelGeometry {
  QRectF plot;  // data area
  Axis y;
};

// Finite value range of a panel (series and thresholds).
void PanelRange(const PlotPanel& panel, double* lo, double* hi) {
  *lo = std::numeric_limits<double>::infinity();
  *hi = -std::numeric_limits<double>::infinity();
  for (const PlotSeries& s : panel.series) {
    const size_t n = std::min(s.t.size(), s.v.size());
    for (size_t i = 0; i < n; ++i) {
      if (!Plottable(s.t[i]) || !Plottable(s.v[i])) continue;
      *lo = std::min(*lo, s.v[i]);
      *hi = std::max(*hi, s.v[i]);
    }
  }
  for (const PlotThreshold& th : panel.thresholds) {
    if (!Plottable(th.value)) continue;
    *lo = std::min(*lo, th.value);
    *hi = std::max(*hi, th.value);
  }
  WidenRange(lo, hi);
  const double pad = 0.06 * (*hi - *lo);
  *lo -= pad;
  *hi += pad;
}

void TimeRange(const PlotSpec& spec, double* lo, double* hi) {
  *lo = std::numeric_limits<double>::infinity();
  *hi = -std::numeric_limits<double>::infinity();
  for (const PlotPanel& panel : spec.panels) {
    for (const PlotSeries& s : panel.series) {
      const size_t n = std::min(s.t.size(), s.v.size());
      for (size_t i = 0; i < n; ++i) {
        if (!Plottable(s.t[i]) || !Plottable(s.v[i])) continue;
        *lo = std::min(*lo, s.t[i]);
        *hi = std::max(*hi, s.t[i]);
      }
    }
  }
  if (!(*lo <= *hi)) {  // no samples: fall back to the bands
    for (const PlotBand& b : spec.bands) {
      if (!Plottable(b.t0) || !Plottable(b.t1)) continue;
      *lo = std::min({*lo, b.t0, b.t1});
      *hi = std::max({*hi, b.t0, b.t1});
    }
  }
  WidenRange(lo, hi);
}

// Legend position: the candidate box whose surroundings (box grown by `clearance`) cover
// the fewest already drawn curve pixels.
QRectF PlaceLegend(const QImage& occupancy, const QRectF& plot, QSizeF size, double inset,
                   double clearance) {
  const double l = plot.left() + inset, r = plot.right() - inset - size.width();
  const double t = plot.top() + inset, b = plot.bottom() - inset - size.height();
  const double cx = plot.center().x() - 0.5 * size.width();
  const double cy = plot.center().y() - 0.5 * size.height();
  // in order of preference: ties keep the earlier one
  const QPointF candidates[] = {{r, t},  {l, t},  {r, b},  {l, b},  {r, cy},
                                {l, cy}, {cx, t}, {cx, b}, {cx, cy}};
  QRectF best;
  long best_cost = std::numeric_limits<long>::max();
  for (const QPointF& c : candidates) {
    const QRect box = QRectF(c, size)
                          .adjusted(-clearance, -clearance, clearance, clearance)
                          .toAlignedRect()
                          .intersected(occupancy.rect());
    long cost = 0;
    for (int yy = box.top(); yy <= box.bottom(); ++yy) {
      const uchar* row = occupancy.constScanLine(yy);
      for (int xx = box.left(); xx <= box.right(); ++xx) cost += row[xx] != 0;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best = QRectF(c, size);
    }
  }
  return best;
}

// A legend in the free corner of `area`: a framed box with one row per label, a sample drawn
// by draw_sample(row, left, centre_y, sample_width) and the (elided) label beside it. Rows
// that do not fit the area's height are left out.
void DrawLegend(QPainter* p, const QImage& occupancy, const QRectF& area,
                const std::vector<std::string>& labels, const QFontMetricsF& fm,
                const QFont& font, int background_alpha,
                const std::function<void(int, double, double, double)>& draw_sample) {
  if (labels.empty()) return;
  const double sample_w = 2.2 * fm.height();
  const double row_h = fm.height() + 2.0;
  const double max_text = 0.45 * area.width();
  double text_w = 0.0;
  for (const std::string& l : labels)
    text_w = std::max(text_w, std::min(max_text, fm.horizontalAdvance(Q(l))));
  const int rows = std::max(1, std::min(static_cast<int>(labels.size()),
                                        static_cast<int>((area.height() - 16.0) / row_h)));
  const QSizeF size(10.0 + sample_w + 6.0 + text_w + 10.0, 8.0 + rows * row_h);
  const QRectF box = PlaceLegend(occupancy, area, size, 6.0, 0.5 * row_h);
  p->setPen(QPen(QColor(0x9a, 0x9a, 0x9a), 1.0));
  p->setBrush(QColor(255, 255, 255, background_alpha));
  p->drawRect(QRectF(QPointF(Snap(box.left()), Snap(box.top())),
                     QPointF(Snap(box.right()), Snap(box.bottom()))));
  p->setBrush(Qt::NoBrush);
  for (int k = 0; k < rows; ++k) {
    const double cy = box.top() + 4.0 + (k + 0.5) * row_h;
    draw_sample(k, box.left() + 10.0, cy, sample_w);
    const QString text = fm.elidedText(Q(labels[k]), Qt::ElideRight, text_w);
    DrawText(p, QRectF(box.left() + 10.0 + sample_w + 6.0, cy - 0.5 * row_h, text_w + 2.0, row_h),
             Qt::AlignLeft | Qt::AlignVCenter, text, font, kText);
  }
}

QImage Render(const PlotSpec& spec_in) {
  PlotSpec spec = spec_in;
  FC_DEMAND(spec.width >= 200 && spec.height >= 150 && spec.width <= 8192 && spec.height <= 8192);
  for (const PlotPanel& panel : spec.panels)
    for (const PlotSeries& s : panel.series) FC_DEMAND(s.t.size() == s.v.size());
  if (spec.panels.empty()) spec.panels.emplace_back();  // an empty axis, not a blank image

  const int W = spec.width, H = spec.height;
  const Fonts fonts = MakeFonts(H);
  const QFontMetricsF fm_title(fonts.title), fm_label(fonts.axis_label), fm_tick(fonts.tick),
      fm_small(fonts.small);
  const double pad = fm_label.height() * 0.7;
  const double tick_len = std::max(3.0, fm_tick.height() * 0.25);
  const double line_w = std::max(1.5, 0.09 * fm_label.height());  // curves grow with the text

  // vertical layout
  double top = pad;
  QRectF title_rect;
  if (!spec.title.empty()) {
    title_rect = QRectF(0, top, W, fm_title.height());
    top += fm_title.height() + pad * 0.6;
  }
  const double strip_h = spec.bands.empty() ? 0.0 : fm_small.height() + 8.0;
  top += strip_h;
  const double bottom = H - pad - fm_label.height() - 0.4 * pad - fm_tick.height() - tick_len - 2;
  const int n_panels = static_cast<int>(spec.panels.size());
  const double gap = fm_tick.height() + 4.0;
  const double panel_h = std::max(20.0, (bottom - top - gap * (n_panels - 1)) / n_panels);

  // y axes, then the left margin from their widest tick label
  std::vector<PanelGeometry> geo(n_panels);
  double max_tick_w = 0.0;
  for (int i = 0; i < n_panels; ++i) {
    double lo, hi;
    PanelRange(spec.panels[i], &lo, &hi);
    const int target = std::clamp(static_cast<int>(panel_h / (fm_tick.height() * 2.6)), 2, 10);
    geo[i].y = MakeAxis(lo, hi, target);
    for (const QString& s : geo[i].y.labels)
      max_tick_w = std::max(max_tick_w, fm_tick.horizontalAdvance(s));
  }
  double t_lo, t_hi;
  TimeRange(spec, &t_lo, &t_hi);
  const double left = pad + fm_label.height() + 0.5 * pad + max_tick_w + tick_len + 4.0;
  // x ticks: spacing from a typical label width; the right margin holds half the last label
  const double plot_w_guess = W - left - 2.0 * pad;
  Axis x = MakeAxis(t_lo, t_hi, 2);
  {
    double widest = 0.0;
    for (const QString& s : MakeAxis(t_lo, t_hi, 10).labels)
      widest = std::max(widest, fm_tick.horizontalAdvance(s));
    const int target =
        std::clamp(static_cast<int>(plot_w_guess / (widest + 3.5 * fm_tick.height())), 2, 20);
    x = MakeAxis(t_lo, t_hi, target);
  }
  double right_margin = 1.5 * pad;
  if (!x.labels.empty())
    right_margin = std::max(right_margin, 0.5 * fm_tick.horizontalAdvance(x.labels.back()) + 4.0);
  const double right = W - right_margin;
  for (int i = 0; i < n_panels; ++i)
    geo[i].plot = QRectF(QPointF(Snap(left), Snap(top + i * (panel_h + gap))),
                         QPointF(Snap(right), Snap(top + i * (panel_h + gap) + panel_h)));

  QImage img(W, H, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);

  if (!spec.title.empty())
    DrawText(&p, title_rect, Qt::AlignHCenter | Qt::AlignVCenter,
             fm_title.elidedText(Q(spec.title), Qt::ElideRight, W - 2 * pad), fonts.title, kText);

  // band x extents, clipped to the axis
  struct BandPx {
    double x0, x1;
    size_t index;  // into spec.bands
    int color;
  };
  std::vector<BandPx> bands;
  for (size_t k = 0; k < spec.bands.size(); ++k) {
    const PlotBand& b = spec.bands[k];
    if (!Plottable(b.t0) || !Plottable(b.t1)) continue;
    const QRectF& r0 = geo[0].plot;
    const double x0 = std::clamp(MapX(x, r0, std::min(b.t0, b.t1)), r0.left(), r0.right());
    const double x1 = std::clamp(MapX(x, r0, std::max(b.t0, b.t1)), r0.left(), r0.right());
    bands.push_back({x0, x1, k, static_cast<int>(k % kBandColors)});
  }

  // state strip above the first panel: the band names
  if (strip_h > 0.0) {
    const QRectF& r0 = geo[0].plot;
    const QRectF strip(QPointF(r0.left(), Snap(r0.top() - strip_h)), QPointF(r0.right(), r0.top()));
    auto cell_of = [&](const BandPx& b) {
      return QRectF(QPointF(b.x0, strip.top()), QPointF(b.x1, strip.bottom()));
    };
    for (const BandPx& b : bands)
      if (b.x1 > b.x0) p.fillRect(cell_of(b), Rgb(kBandFill[b.color]).darker(106));
    // names that fit their band first; a too narrow band (a short "snap" state is often the
    // one that matters) then writes its name on a tab over free strip space centred on it,
    // and only when that space is taken is its name elided to the band
    struct StripLabel {
      QRectF rect;
      QString text;
      size_t band;
      bool spill;
    };
    std::vector<StripLabel> labels;
    std::vector<size_t> narrow;
    const double margin = 4.0;
    for (size_t k = 0; k < bands.size(); ++k) {
      const QString text = Q(spec.bands[bands[k].index].label);
      if (text.isEmpty() || bands[k].x1 <= bands[k].x0) continue;
      const QRectF cell = cell_of(bands[k]);
      const double w = fm_small.horizontalAdvance(text) + 2.0 * margin;
      if (w <= cell.width())
        labels.push_back(
            {QRectF(cell.center().x() - 0.5 * w, strip.top(), w, strip.height()), text, k, false});
      else
        narrow.push_back(k);
    }
    // the narrowest band chooses first: it has the fewest other ways to show its name
    std::stable_sort(narrow.begin(), narrow.end(), [&](size_t a, size_t b) {
      return bands[a].x1 - bands[a].x0 < bands[b].x1 - bands[b].x0;
    });
    auto clashes = [&](const QRectF& rect) {
      for (const StripLabel& l : labels)
        if (l.rect.adjusted(-3.0, 0.0, 3.0, 0.0).intersects(rect)) return true;
      return false;
    };
    for (size_t k : narrow) {
      const QRectF cell = cell_of(bands[k]);
      const QString text = fm_small.elidedText(Q(spec.bands[bands[k].index].label), Qt::ElideRight,
                                               strip.width() - 2.0 * margin);
      const double w = fm_small.horizontalAdvance(text) + 2.0 * margin;
      const double sx = std::clamp(cell.center().x() - 0.5 * w, strip.left(), strip.right() - w);
      const QRectF spill(sx, strip.top() + 1.0, w, strip.height() - 2.0);
      if (!clashes(spill)) {
        labels.push_back({spill, text, k, true});
        continue;
      }
      // the part of the band not covered by a neighbour's tab
      double x0 = cell.left(), x1 = cell.right();
      for (const StripLabel& l : labels) {
        if (l.rect.right() + 3.0 <= x0 || l.rect.left() - 3.0 >= x1) continue;
        if (l.rect.center().x() < cell.center().x())
          x0 = std::max(x0, l.rect.right() + 3.0);
        else
          x1 = std::min(x1, l.rect.left() - 3.0);
      }
      const double avail = x1 - x0 - 2.0;
      if (avail < fm_small.horizontalAdvance(QStringLiteral("M\u2026"))) continue;
      const QString short_text =
          fm_small.elidedText(Q(spec.bands[bands[k].index].label), Qt::ElideRight, avail);
      if (short_text.isEmpty() || short_text == QStringLiteral("\u2026"))
        continue;  // no room at all: the shading alone marks the state
      labels.push_back({QRectF(x0, strip.top(), x1 - x0, strip.height()), short_text, k, false});
    }
    for (const StripLabel& l : labels) {
      const BandPx& b = bands[l.band];
      if (l.spill) {
        QColor edge = Rgb(kBandText[b.color]);
        edge.setAlpha(160);
        p.setPen(QPen(edge, 1.0));
        p.setBrush(Rgb(kBandFill[b.color]).darker(106));
        p.drawRoundedRect(l.rect, 3.0, 3.0);
        p.setBrush(Qt::NoBrush);
      }
      DrawText(&p, l.rect, Qt::AlignCenter, l.text, fonts.small, Rgb(kBandText[b.color]));
    }
    p.setPen(QPen(kFrame, 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(strip);
  }

  for (int i = 0; i < n_panels; ++i) {
    const PlotPanel& panel = spec.panels[i];
    const QRectF& r = geo[i].plot;
    const Axis& y = geo[i].y;

    // bands and their edges
    for (const BandPx& b : bands)
      if (b.x1 > b.x0)
        p.fillRect(QRectF(QPointF(b.x0, r.top()), QPointF(b.x1, r.bottom())),
                   Rgb(kBandFill[b.color]));
    const double top_edge = i == 0 ? r.top() - strip_h : r.top();
    p.setPen(QPen(QColor(0x80, 0x80, 0x80, 150), 1.0));
    for (const BandPx& b : bands) {
      for (double e : {b.x0, b.x1}) {
        if (e <= r.left() + 0.5 || e >= r.right() - 0.5) continue;
        p.drawLine(QPointF(Snap(e), top_edge), QPointF(Snap(e), r.bottom()));
      }
    }

    // grid
    p.setPen(QPen(kGrid, 1.0));
    for (double v : y.ticks) {
      const double yy = Snap(MapY(y, r, v));
      p.drawLine(QPointF(r.left(), yy), QPointF(r.right(), yy));
    }
    for (double t : x.ticks) {
      const double xx = Snap(MapX(x, r, t));
      p.drawLine(QPointF(xx, r.top()), QPointF(xx, r.bottom()));
    }

    // occupancy mask for the legend placement (curves, thresholds and their labels)
    QImage occ(W, H, QImage::Format_Grayscale8);
    occ.fill(0);
    QPainter po(&occ);
    po.setPen(QPen(Qt::white, line_w + 1.0));
    po.setClipRect(r);

    // thresholds
    p.save();
    p.setClipRect(r);
    std::vector<QRectF> label_boxes;
    struct PendingLabel {
      QRectF box;
      QString text;
      QColor color;
    };
    std::vector<PendingLabel> pending;
    for (const PlotThreshold& th : panel.thresholds) {
      if (!Plottable(th.value)) continue;
      const bool whole = !(th.t1 > th.t0);
      const double x0 = whole ? r.left() : std::clamp(MapX(x, r, th.t0), r.left(), r.right());
      const double x1 = whole ? r.right() : std::clamp(MapX(x, r, th.t1), r.left(), r.right());
      if (x1 <= x0) continue;
      const double yy = MapY(y, r, th.value);
      QPen pen(Rgb(th.rgb), line_w);
      pen.setDashPattern({5.0, 3.5});  // in pen widths
      pen.setCapStyle(Qt::FlatCap);
      p.setPen(pen);
      p.drawLine(QPointF(x0, yy), QPointF(x1, yy));
      po.drawLine(QPointF(x0, yy), QPointF(x1, yy));
      if (th.label.empty()) continue;
      const QString text = fm_small.elidedText(Q(th.label), Qt::ElideRight, 0.4 * r.width());
      const QSizeF sz(fm_small.horizontalAdvance(text) + 8.0, fm_small.height() + 2.0);
      const double bx = std::max(r.left() + 2.0, x1 - 3.0 - sz.width());
      // above the line, else below, else further up until it overlaps no other label
      std::vector<double> tops = {yy - 2.0 - sz.height(), yy + 2.0};
      for (int k = 1; k <= 6; ++k) tops.push_back(yy - 2.0 - (k + 1) * sz.height());
      QRectF box;
      for (double ty : tops) {
        const QRectF cand(QPointF(bx, ty), sz);
        if (cand.top() < r.top() + 1.0 || cand.bottom() > r.bottom() - 1.0) continue;
        bool clash = false;
        for (const QRectF& o : label_boxes) clash = clash || o.intersects(cand);
        if (!clash) {
          box = cand;
          break;
        }
      }
      if (box.isNull()) continue;  // no room for the label; the dashed line is still drawn
      label_boxes.push_back(box);
      pending.push_back({box, text, Rgb(th.rgb).darker(115)});
      po.fillRect(box, Qt::white);
    }

    // curves
    for (const PlotSeries& s : panel.series) {
      if (s.markers) {
        p.setPen(QPen(Rgb(s.rgb).darker(130), 1.0));
        p.setBrush(Rgb(s.rgb));
        const double radius = 2.0 + line_w;
        for (size_t k = 0; k < s.t.size() && k < s.v.size(); ++k) {
          if (!std::isfinite(s.t[k]) || !std::isfinite(s.v[k])) continue;
          const QPointF c(MapX(x, r, s.t[k]), MapY(y, r, s.v[k]));
          if (!r.adjusted(-radius, -radius, radius, radius).contains(c)) continue;
          p.drawEllipse(c, radius, radius);
          po.drawEllipse(c, radius, radius);
        }
        p.setBrush(Qt::NoBrush);
        continue;
      }
      QPen pen(Rgb(s.rgb), line_w);
      pen.setJoinStyle(Qt::RoundJoin);
      pen.setCapStyle(Qt::RoundCap);
      p.setPen(pen);
      for (const QPolygonF& line : BuildPolylines(s, x, y, r)) {
        if (line.size() == 1) {
          p.drawPoint(line.front());
          po.drawPoint(line.front());
        } else {
          p.drawPolyline(line);
          po.drawPolyline(line);
        }
      }
    }
    for (const PendingLabel& l : pending) DrawLabelBox(&p, l.box, l.text, fonts.small, l.color);
    p.restore();
    po.end();

    // frame, ticks, tick labels, y label
    p.setPen(QPen(kFrame, 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    for (size_t k = 0; k < y.ticks.size(); ++k) {
      const double yy = Snap(MapY(y, r, y.ticks[k]));
      p.setPen(QPen(kFrame, 1.0));
      p.drawLine(QPointF(r.left() - tick_len, yy), QPointF(r.left(), yy));
      const QRectF lab(QPointF(r.left() - tick_len - 3.0 - max_tick_w - 2.0, yy - fm_tick.height()),
                       QPointF(r.left() - tick_len - 3.0, yy + fm_tick.height()));
      DrawText(&p, lab, Qt::AlignRight | Qt::AlignVCenter, y.labels[k], fonts.tick, kAxisText);
    }
    if (!panel.y_label.empty()) {
      const QString text = fm_label.elidedText(Q(panel.y_label), Qt::ElideRight, r.height());
      p.save();
      p.translate(pad, r.center().y());
      p.rotate(-90.0);
      DrawText(&p, QRectF(-0.5 * r.height(), 0.0, r.height(), fm_label.height()),
               Qt::AlignHCenter | Qt::AlignTop, text, fonts.axis_label, kText);
      p.restore();
    }
    p.setPen(QPen(kFrame, 1.0));
    for (double t : x.ticks) {
      const double xx = Snap(MapX(x, r, t));
      p.drawLine(QPointF(xx, r.bottom()), QPointF(xx, r.bottom() + tick_len));
    }

    // legend
    std::vector<const PlotSeries*> entries;
    std::vector<std::string> labels;
    for (const PlotSeries& s : panel.series)
      if (!s.label.empty()) {
        entries.push_back(&s);
        labels.push_back(s.label);
      }
    DrawLegend(&p, occ, r, labels, fm_small, fonts.small, 230,
               [&](int k, double x0, double cy, double sample_w) {
                 const PlotSeries& s = *entries[k];
                 if (s.markers) {
                   p.setPen(QPen(Rgb(s.rgb).darker(130), 1.0));
                   p.setBrush(Rgb(s.rgb));
                   p.drawEllipse(QPointF(x0 + 0.5 * sample_w, cy), 2.0 + line_w, 2.0 + line_w);
                   p.setBrush(Qt::NoBrush);
                 } else {
                   QPen pen(Rgb(s.rgb), 1.4 * line_w);
                   pen.setCapStyle(Qt::FlatCap);
                   p.setPen(pen);
                   p.drawLine(QPointF(x0, cy), QPointF(x0 + sample_w, cy));
                 }
               });
  }

  // time axis under the last panel
  const QRectF& rb = geo.back().plot;
  for (size_t k = 0; k < x.ticks.size(); ++k) {
    const double xx = MapX(x, rb, x.ticks[k]);
    const double w = fm_tick.horizontalAdvance(x.labels[k]) + 4.0;
    DrawText(&p, QRectF(xx - 0.5 * w, rb.bottom() + tick_len + 1.0, w, fm_tick.height()),
             Qt::AlignHCenter | Qt::AlignTop, x.labels[k], fonts.tick, kAxisText);
  }
  if (!spec.x_label.empty()) {
    DrawText(&p,
             QRectF(rb.left(), rb.bottom() + tick_len + 1.0 + fm_tick.height() + 0.4 * pad,
                    rb.width(), fm_label.height()),
             Qt::AlignHCenter | Qt::AlignTop, Q(spec.x_label), fonts.axis_label, kText);
  }
  p.end();
  return img;
}

// ---- state plots ------------------------------------------------------------------------

// rgb blended towards white by f in [0, 1]
QColor MixWhite(uint32_t rgb, double f) {
  auto m = [f](uint32_t c) { return static_cast<int>(std::lround(c + (255.0 - c) * f)); };
  return QColor(m((rgb >> 16) & 0xff), m((rgb >> 8) & 0xff), m(rgb & 0xff));
}

// Shaded blocks behind the rows of a skill, alternating between neighbouring skills.
constexpr uint32_t kGroupFill[] = {0xe9eff7, 0xf4eee3};
const QColor kAlert(0xb7, 0x1c, 0x1c);

QImage RenderStates(const StatePlotSpec& spec_in, StatePlotLayout* layout) {
  StatePlotSpec spec = spec_in;
  FC_DEMAND(spec.width >= 200 && spec.width <= 8192);
  FC_DEMAND(spec.height == 0 || (spec.height >= 150 && spec.height <= 8192));
  if (spec.rows.empty()) spec.rows.emplace_back();  // an empty axis, not a blank image
  const int n_rows = static_cast<int>(spec.rows.size());
  for (const StateTrace& tr : spec.traces)
    for (const StateInterval& iv : tr.intervals) FC_DEMAND(iv.row >= 0 && iv.row < n_rows);
  const bool bars = spec.style == StatePlotSpec::Style::kBars;

  // the fonts of a 1400 x 1000 signal plot, so both read alike side by side
  const Fonts fonts = MakeFonts(static_cast<int>(std::lround(spec.width / 1.4)));
  QFont heading_font = fonts.axis_label;
  heading_font.setBold(true);
  QFont alert_font = fonts.small;
  alert_font.setBold(true);
  const QFontMetricsF fm_title(fonts.title), fm_label(fonts.axis_label), fm_tick(fonts.tick),
      fm_small(fonts.small), fm_heading(heading_font), fm_alert(alert_font);
  const double pad = fm_label.height() * 0.7;
  const double tick_len = std::max(3.0, fm_tick.height() * 0.25);
  const double line_w = std::max(1.5, 0.09 * fm_label.height());
  const int W = spec.width;

  // time range of the intervals and markers, a little room after the last one
  double t_lo = std::numeric_limits<double>::infinity();
  double t_hi = -std::numeric_limits<double>::infinity();
  auto cover = [&](double t) {
    if (!Plottable(t)) return;
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
  };
  for (const StateTrace& tr : spec.traces)
    for (const StateInterval& iv : tr.intervals) {
      cover(iv.t0);
      cover(iv.t1);
    }
  for (const TimeMarker& m : spec.markers) cover(m.t);
  WidenRange(&t_lo, &t_hi);
  t_hi += 0.02 * (t_hi - t_lo);

  // left column: row labels, indented under their skill's heading
  const double indent = fm_label.height();
  std::unordered_set<int> headed;  // groups that have a heading row
  for (const StateRow& r : spec.rows)
    if (r.heading && r.group >= 0) headed.insert(r.group);
  auto indented = [&](const StateRow& r) { return !r.heading && headed.count(r.group) > 0; };
  double label_w = 0.0;
  for (const StateRow& r : spec.rows)
    label_w = std::max(label_w, (r.heading ? fm_heading : fm_label).horizontalAdvance(Q(r.label)) +
                                    (indented(r) ? indent : 0.0));
  label_w = std::min(label_w, 0.4 * W);
  const double left = pad + label_w + pad;

  // time axis: tick spacing from a typical label width, as in the signal plots
  const double plot_w_guess = W - left - 2.0 * pad;
  Axis x = MakeAxis(t_lo, t_hi, 2);
  {
    double widest = 0.0;
    for (const QString& s : MakeAxis(t_lo, t_hi, 10).labels)
      widest = std::max(widest, fm_tick.horizontalAdvance(s));
    const int target =
        std::clamp(static_cast<int>(plot_w_guess / (widest + 3.5 * fm_tick.height())), 2, 20);
    x = MakeAxis(t_lo, t_hi, target);
  }
  double right_margin = 1.5 * pad;
  if (!x.labels.empty())
    right_margin = std::max(right_margin, 0.5 * fm_tick.horizontalAdvance(x.labels.back()) + 4.0);
  const double plot_l = Snap(left), plot_r = Snap(W - right_margin);
  auto map_x = [&](double t) { return plot_l + (t - x.lo) / (x.hi - x.lo) * (plot_r - plot_l); };

  // marker labels on lines above the plot: each takes the first line where it clashes with
  // no other, right of its line if there is room, else left of it
  struct MarkerLabel {
    QRectF rect;  // x extent; y is set once the strip's position is known
    QString text;
    int line;
    size_t index;
  };
  std::vector<MarkerLabel> marker_labels;
  int strip_lines = 0;
  {
    std::vector<size_t> order;
    for (size_t k = 0; k < spec.markers.size(); ++k)
      if (Plottable(spec.markers[k].t)) order.push_back(k);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return spec.markers[a].t < spec.markers[b].t; });
    for (size_t k : order) {
      const QString text = fm_small.elidedText(Q(spec.markers[k].label), Qt::ElideRight, 0.4 * W);
      if (text.isEmpty()) continue;
      const double w = fm_small.horizontalAdvance(text) + 6.0;
      const double xm = map_x(spec.markers[k].t);
      const double x0 = xm + 4.0 + w <= W - 2.0 ? xm + 4.0 : xm - 4.0 - w;
      const QRectF rect(x0, 0.0, w, 1.0);
      int line = 0;
      for (;; ++line) {
        bool clash = false;
        for (const MarkerLabel& o : marker_labels)
          clash =
              clash || (o.line == line && o.rect.adjusted(-6.0, 0.0, 6.0, 0.0).intersects(rect));
        if (!clash) break;
      }
      marker_labels.push_back({rect, text, line, k});
      strip_lines = std::max(strip_lines, line + 1);
    }
  }
  const double strip_line_h = fm_small.height() + 4.0;

  // vertical layout
  double top = pad;
  QRectF title_rect;
  if (!spec.title.empty()) {
    title_rect = QRectF(0, top, W, fm_title.height());
    top += fm_title.height() + pad * 0.6;
  }
  const double strip_top = top;
  top += strip_lines * strip_line_h;
  const double below = tick_len + 1.0 + fm_tick.height() + 0.4 * pad +
                       (spec.x_label.empty() ? 0.0 : fm_label.height()) + pad;
  double row_h = std::round(fm_label.height() * 1.6);
  int H = static_cast<int>(std::ceil(top + n_rows * row_h + below));
  // a given height, or very many rows, squeeze the rows (a label may then overlap its
  // neighbours, the bars stay apart)
  if (spec.height > 0 || H > 8192) {
    H = spec.height > 0 ? spec.height : 8192;
    row_h = std::max(1.0, (H - top - below) / n_rows);
    H = std::max(H, static_cast<int>(std::ceil(top + n_rows * row_h + below)));
  }
  const QRectF plot(QPointF(plot_l, Snap(top)), QPointF(plot_r, Snap(top + n_rows * row_h)));
  auto row_top = [&](int i) { return plot.top() + i * row_h; };
  auto row_mid = [&](int i) { return plot.top() + (i + 0.5) * row_h; };

  QImage img(W, H, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
  // occupancy mask for the legend placement (bars, notes, lines)
  QImage occ(W, H, QImage::Format_Grayscale8);
  occ.fill(0);
  QPainter po(&occ);
  po.setPen(QPen(Qt::white, line_w + 1.0));
  po.setBrush(Qt::white);

  if (!spec.title.empty())
    DrawText(&p, title_rect, Qt::AlignHCenter | Qt::AlignVCenter,
             fm_title.elidedText(Q(spec.title), Qt::ElideRight, W - 2 * pad), fonts.title, kText);

  // skill blocks behind labels and plot
  int parity = 0;
  for (int i = 0; i < n_rows;) {
    int j = i + 1;
    const int g = spec.rows[i].group;
    while (g >= 0 && j < n_rows && spec.rows[j].group == g) ++j;
    if (g >= 0) {
      p.fillRect(QRectF(QPointF(0.5 * pad, row_top(i)), QPointF(plot.right(), row_top(j))),
                 Rgb(kGroupFill[parity % 2]));
      ++parity;
    }
    i = j;
  }

  // grid: a guide along every row, time ticks across
  p.setPen(QPen(kGrid, 1.0));
  for (int i = 0; i < n_rows; ++i) {
    const double yy = Snap(row_mid(i));
    p.drawLine(QPointF(plot.left(), yy), QPointF(plot.right(), yy));
  }
  for (double t : x.ticks) {
    const double xx = Snap(map_x(t));
    p.drawLine(QPointF(xx, plot.top()), QPointF(xx, plot.bottom()));
  }

  // row labels
  for (int i = 0; i < n_rows; ++i) {
    const StateRow& r = spec.rows[i];
    const double x0 = pad + (indented(r) ? indent : 0.0);
    const QFontMetricsF& fm = r.heading ? fm_heading : fm_label;
    const QString text = fm.elidedText(Q(r.label), Qt::ElideRight, label_w - (x0 - pad));
    DrawText(&p, QRectF(x0, row_top(i), label_w - (x0 - pad) + 2.0, row_h),
             Qt::AlignLeft | Qt::AlignVCenter, text, r.heading ? heading_font : fonts.axis_label,
             kText);
  }

  p.save();
  p.setClipRect(plot);
  po.setClipRect(plot);
  if (bars) {
    // bars first, then their notes on top
    struct Note {
      QRectF rect;
      QString text;
      bool alert;
      QColor color;
    };
    std::vector<Note> notes;
    for (const StateTrace& tr : spec.traces) {
      for (const StateInterval& iv : tr.intervals) {
        if (!Plottable(iv.t0) || !Plottable(iv.t1)) continue;
        const double x0 =
            std::round(std::clamp(map_x(std::min(iv.t0, iv.t1)), plot.left(), plot.right()));
        const double x1 = std::max(x0 + 2.0, std::round(std::clamp(map_x(std::max(iv.t0, iv.t1)),
                                                                   plot.left(), plot.right())));
        const double h = std::round((iv.summary ? 0.22 : 0.58) * row_h);
        const QRectF bar(QPointF(x0, std::round(row_mid(iv.row) - 0.5 * h)), QSizeF(x1 - x0, h));
        p.fillRect(bar, iv.summary ? MixWhite(tr.rgb, 0.45) : Rgb(tr.rgb));
        po.fillRect(bar, Qt::white);
        if (iv.note.empty()) continue;
        const QFontMetricsF& fm = iv.alert ? fm_alert : fm_small;
        const double gap = 0.35 * fm.height();
        const double nh = fm.height();
        const double room_r = plot.right() - 3.0 - (x1 + gap);
        const double room_l = x0 - gap - (plot.left() + 3.0);
        // beside the bar, right or left; else inside a long enough bar; else elided beside
        QString text = Q(iv.note);
        double w = fm.horizontalAdvance(text);
        double nx = x1 + gap;
        QColor color = iv.alert ? kAlert : kAxisText;
        if (w > room_r && w <= room_l) {
          nx = x0 - gap - w;
        } else if (w > room_r && !iv.summary && w + 2.0 * gap <= x1 - x0) {
          nx = x0 + gap;
          color = Qt::white;
        } else if (w > room_r) {
          text = fm.elidedText(text, Qt::ElideRight, std::max(room_r, room_l));
          w = fm.horizontalAdvance(text);
          if (room_r < room_l) nx = x0 - gap - w;
        }
        if (text.isEmpty()) continue;
        notes.push_back(
            {QRectF(nx, row_mid(iv.row) - 0.5 * nh, w + 2.0, nh), text, iv.alert, color});
        po.fillRect(notes.back().rect, Qt::white);
      }
    }
    for (const Note& n : notes)
      DrawText(&p, n.rect, Qt::AlignLeft | Qt::AlignVCenter, n.text,
               n.alert ? alert_font : fonts.small, n.color);
  } else {
    // step lines: hold each level until the next interval starts, then step to its row;
    // later traces are drawn narrower so an identical earlier one still shows around them
    for (size_t k = 0; k < spec.traces.size(); ++k) {
      const StateTrace& tr = spec.traces[k];
      QPolygonF line;
      for (const StateInterval& iv : tr.intervals) {
        if (!Plottable(iv.t0) || !Plottable(iv.t1)) continue;
        const double yy = row_mid(iv.row);
        if (!line.isEmpty()) line << QPointF(map_x(iv.t0), line.back().y());
        line << QPointF(map_x(iv.t0), yy) << QPointF(map_x(iv.t1), yy);
      }
      if (line.isEmpty()) continue;
      QPen pen(Rgb(tr.rgb), line_w * std::max(1.0, 1.9 - 0.45 * static_cast<double>(k)));
      pen.setJoinStyle(Qt::MiterJoin);
      pen.setCapStyle(Qt::FlatCap);
      p.setPen(pen);
      p.setBrush(Qt::NoBrush);
      p.drawPolyline(line);
      po.drawPolyline(line);
    }
  }
  p.restore();

  // markers: dashed lines from their label to the time axis
  for (MarkerLabel& l : marker_labels) {
    const TimeMarker& m = spec.markers[l.index];
    const double xm = Snap(map_x(m.t));
    l.rect = QRectF(l.rect.left(), strip_top + l.line * strip_line_h, l.rect.width(), strip_line_h);
    QPen pen(Rgb(m.rgb), std::max(1.0, 0.8 * line_w));
    pen.setDashPattern({5.0, 3.5});
    pen.setCapStyle(Qt::FlatCap);
    p.setPen(pen);
    p.drawLine(QPointF(xm, l.rect.center().y()), QPointF(xm, plot.bottom()));
    po.drawLine(QPointF(xm, plot.top()), QPointF(xm, plot.bottom()));
    DrawText(&p, l.rect, Qt::AlignCenter, l.text, fonts.small, Rgb(m.rgb).darker(115));
  }
  po.end();

  // frame, time ticks and labels
  p.setPen(QPen(kFrame, 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  for (size_t k = 0; k < x.ticks.size(); ++k) {
    const double xx = Snap(map_x(x.ticks[k]));
    p.setPen(QPen(kFrame, 1.0));
    p.drawLine(QPointF(xx, plot.bottom()), QPointF(xx, plot.bottom() + tick_len));
    const double w = fm_tick.horizontalAdvance(x.labels[k]) + 4.0;
    DrawText(&p, QRectF(xx - 0.5 * w, plot.bottom() + tick_len + 1.0, w, fm_tick.height()),
             Qt::AlignHCenter | Qt::AlignTop, x.labels[k], fonts.tick, kAxisText);
  }
  if (!spec.x_label.empty())
    DrawText(&p,
             QRectF(plot.left(), plot.bottom() + tick_len + 1.0 + fm_tick.height() + 0.4 * pad,
                    plot.width(), fm_label.height()),
             Qt::AlignHCenter | Qt::AlignTop, Q(spec.x_label), fonts.axis_label, kText);

  // legend: an arm's bar colour or a run's line
  std::vector<const StateTrace*> entries;
  std::vector<std::string> labels;
  for (const StateTrace& tr : spec.traces)
    if (!tr.label.empty()) {
      entries.push_back(&tr);
      labels.push_back(tr.label);
    }
  DrawLegend(&p, occ, plot, labels, fm_small, fonts.small, 235,
             [&](int k, double x0, double cy, double sample_w) {
               const StateTrace& tr = *entries[k];
               if (bars) {
                 const double h = std::round(0.6 * fm_small.height());
                 p.fillRect(QRectF(std::round(x0), std::round(cy - 0.5 * h), std::round(sample_w), h),
                            Rgb(tr.rgb));
               } else {
                 QPen pen(Rgb(tr.rgb), line_w * std::max(1.0, 1.9 - 0.45 * k));
                 pen.setCapStyle(Qt::FlatCap);
                 p.setPen(pen);
                 p.drawLine(QPointF(x0, cy), QPointF(x0 + sample_w, cy));
               }
             });
  p.end();

  layout->width = W;
  layout->height = H;
  layout->plot_left = plot.left();
  layout->plot_right = plot.right();
  layout->plot_top = plot.top();
  layout->plot_bottom = plot.bottom();
  layout->t_lo = x.lo;
  layout->t_hi = x.hi;
  layout->row_height = row_h;
  layout->row_y.clear();
  for (int i = 0; i < static_cast<int>(spec_in.rows.size()); ++i)
    layout->row_y.push_back(row_mid(i));
  return img;
}

// Saves opaque (no alpha) to "<path>.tmp", then renames over the path.
void SavePng(const QImage& image, const std::string& png_path) {
  if (png_path.empty()) throw std::runtime_error("cannot write plot PNG: no path given");
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  const std::string tmp = png_path + ".tmp";
  if (!img.save(Q(tmp), "PNG"))
    throw std::runtime_error("cannot write plot PNG '" + png_path + "'");
  std::error_code ec;
  std::filesystem::rename(tmp, png_path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write plot PNG '" + png_path + "'");
  }
}

}  // namespace

void RenderPlotPng(const PlotSpec& spec, const std::string& png_path) {
  EnsureGuiApplication();
  SavePng(Render(spec), png_path);
}

StatePlotLayout RenderStatePlotPng(const StatePlotSpec& spec, const std::string& png_path) {
  EnsureGuiApplication();
  StatePlotLayout layout;
  SavePng(RenderStates(spec, &layout), png_path);
  return layout;
}

int PngPixels::DistinctColors() const {
  return static_cast<int>(std::unordered_set<uint32_t>(argb.begin(), argb.end()).size());
}

PngPixels LoadPngPixels(const std::string& png_path) {
  EnsureGuiApplication();
  QImage img;
  if (!img.load(Q(png_path), "PNG")) throw std::runtime_error("cannot read PNG '" + png_path + "'");
  img = img.convertToFormat(QImage::Format_ARGB32);
  PngPixels out;
  out.width = img.width();
  out.height = img.height();
  out.argb.resize(static_cast<size_t>(out.width) * out.height);
  for (int yy = 0; yy < out.height; ++yy) {
    const auto* row = reinterpret_cast<const uint32_t*>(img.constScanLine(yy));
    std::copy(row, row + out.width, out.argb.begin() + static_cast<long>(yy) * out.width);
  }
  return out;
}

}  // namespace fc
