#pragma once
// One QApplication for a GUI test process (offscreen unless the caller chose a platform),
// with the fonts and style forcecell-studio uses.

#include <QApplication>
#include <QFont>
#include <QStyleFactory>

namespace fc::studio::testing {

inline QApplication* App() {
  static QApplication* app = [] {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "fc_gui_tests";
    static char* argv[] = {name, nullptr};
    auto* a = new QApplication(argc, argv);
    QApplication::setStyle(QStyleFactory::create("Fusion"));
    QApplication::setFont(QFont("DejaVu Sans", 9));
    return a;
  }();
  return app;
}

}  // namespace fc::studio::testing
