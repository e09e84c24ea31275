// forcecell-studio [--project P] [--screenshot FILE] [--view iso|front|top|side]
// With --screenshot: loads, renders, grabs the whole main window into FILE and exits (works
// under QT_QPA_PLATFORM=offscreen; nothing is remembered in the settings).

#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QFont>
#include <QPixmap>
#include <QStyleFactory>
#include <QTimer>

#include "app/main_window.h"
#include "app/viewport.h"
#include "backend/render/renderer.h"
#include "backend/sim/sim_cell.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("forcecell");
  QApplication::setApplicationName("forcecell-studio");
  QApplication::setStyle(QStyleFactory::create("Fusion"));
  QApplication::setFont(QFont("DejaVu Sans", 9));

  QCommandLineParser cli;
  cli.setApplicationDescription("forcecell studio: the station editor");
  cli.addHelpOption();
  cli.addOption({"project", "Project folder, project.xml or station.xml to open.", "P"});
  cli.addOption({"screenshot", "Render, save the main window to FILE (PNG) and exit.", "FILE"});
  cli.addOption({"view", "Initial view: iso, front, top or side.", "VIEW", "iso"});
  cli.process(app);

  fc::render::NamedView view;
  if (!fc::render::ParseNamedView(cli.value("view").toStdString(), &view)) {
    std::fprintf(stderr, "forcecell-studio: --view: expected iso, front, top or side\n");
    return 2;
  }
  const bool screenshot = cli.isSet("screenshot");
  fc::studio::MainWindow w(/*use_settings=*/!screenshot, /*interactive=*/!screenshot);
  if (cli.isSet("project")) {
    const fc::studio::EditResult r = w.OpenProject(cli.value("project"));
    if (!r.ok) {
      std::fprintf(stderr, "forcecell-studio: %s\n", r.message.c_str());
      if (screenshot) return 2;
    }
  } else if (!screenshot) {
    w.OpenLastProject();
  }
  w.show();
  w.SetView(view);
  if (!screenshot) return app.exec();

  // select the first part so the property form shows something
  const auto parts = w.tree_model()->Items(fc::studio::ItemKind::kPart);
  if (!parts.empty()) w.SelectItem(parts.front());
  for (int i = 0; i < 5; ++i) QApplication::processEvents();
  // the status bar's cursor read-out as if the mouse rested on the selected part
  fc::studio::Viewport* v = w.viewport();
  v->RenderNow();
  if (!parts.empty() && v->data() && v->renderer()) {
    const int b = v->data()->cell().FindPartBody(parts.front().name);
    const mjData* d = v->data()->mj();
    double x = 0, y = 0;
    if (b >= 0 && v->renderer()->Project(fc::Vector3(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]), &x, &y))
      v->ReportCursor(static_cast<int>(x), static_cast<int>(y));
  }
  const QPixmap shot = w.grab();
  const QString file = cli.value("screenshot");
  if (!shot.save(file)) {
    std::fprintf(stderr, "forcecell-studio: cannot write %s\n", file.toLocal8Bit().constData());
    return 1;
  }
  std::printf("%s: %dx%d, %d renders\n", file.toLocal8Bit().constData(), shot.width(), shot.height(),
              w.viewport()->render_count());
  return 0;
}
