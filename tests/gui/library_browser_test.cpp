// The library browser over a temporary skill library with the default library imported:
// full-text search, the "runnable on this station" filter against box-in-fixture's station
// (a YuMi, a table F/T sensor, a fixture), the detail pane's parameters and provenance, a
// refused query, the drag payload and a screenshot (test artifact, checked not blank).

#include "app/library_browser.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>

#include <unistd.h>

#include <QCheckBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>
#include <QTableView>
#include <QTextBrowser>
#include <gtest/gtest.h>

#include "backend/library/default_library.h"
#include "backend/library/skill_library.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {

namespace fs = std::filesystem;
const std::string kStation = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture/station.xml";

bool Has(const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); }

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

class LibraryBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    dir = fs::temp_directory_path() / ("fc_gui_library_browser_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    path = (dir / "lib.db").string();
    {
      SkillLibrary lib(path);   // empty, then the default bundle imported
      const ImportReport rep = lib.ImportFile(DefaultBundlePath());
      total = static_cast<int>(rep.skills.size());
      ASSERT_GT(total, 10);
      all = lib.List();
    }
    b = std::make_unique<LibraryBrowser>();
    b->resize(1100, 760);
    b->show();
    ASSERT_TRUE(b->SetLibrary(path)) << b->error().toStdString();
  }
  fs::path dir;
  std::string path;
  int total = 0;
  std::vector<SkillRecord> all;
  std::unique_ptr<LibraryBrowser> b;
};

TEST_F(LibraryBrowserTest, ListsSearchesAndFilters) {
  EXPECT_EQ(b->model()->rowCount(), static_cast<int>(all.size()));
  EXPECT_FALSE(b->runnable_box()->isEnabled());   // no station yet

  b->SetSearchText("fixture");
  const std::vector<std::string> hits = b->ListedNames();
  ASSERT_FALSE(hits.empty());
  EXPECT_LT(hits.size(), all.size());
  EXPECT_TRUE(Has(hits, "box_in_fixture"));
  // every hit mentions the word in its name, description or a parameter name
  for (const SkillRecord& r : b->model()->records()) {
    std::string text = Lower(r.name + " " + r.description);
    for (const SkillParameter& p : r.parameters) text += " " + Lower(p.name);
    EXPECT_NE(text.find("fixture"), std::string::npos) << r.name;
  }
  // and every record that mentions it as a word in its description is a hit
  for (const SkillRecord& r : all) {
    if (Lower(" " + r.description + " ").find(" fixture ") != std::string::npos) {
      EXPECT_TRUE(Has(hits, r.name)) << r.name;
    }
  }

  // runnable on box-in-fixture's station: a YuMi with a table sensor and a fixture
  ASSERT_TRUE(b->SetStation(LoadStationSpec(kStation))) << b->error().toStdString();
  EXPECT_TRUE(b->runnable_box()->isEnabled());
  b->SetSearchText("");
  b->SetRunnableOnly(true);
  const std::vector<std::string> runnable = b->ListedNames();
  EXPECT_TRUE(Has(runnable, "box_in_fixture"));
  EXPECT_TRUE(Has(runnable, "guarded_motion"));     // any robot, any sensing, no fixture
  EXPECT_FALSE(Has(runnable, "estimate_grasp"));    // an IRB140 skill
  EXPECT_LT(runnable.size(), all.size());
  for (const SkillRecord& r : b->model()->records()) {
    const DeviceRequirements& q = r.requirements;
    EXPECT_TRUE(q.robot_kinds.empty() || Has(q.robot_kinds, "yumi")) << r.name;
    EXPECT_LE(q.arms, 2) << r.name;
  }
  // both together
  b->SetSearchText("fixture");
  for (const std::string& n : b->ListedNames()) {
    EXPECT_TRUE(Has(hits, n)) << n;
    EXPECT_TRUE(Has(runnable, n)) << n;
  }
  b->SetRunnableOnly(false);
  EXPECT_EQ(b->ListedNames(), hits);

  // a query FTS5 cannot parse is a message, not a crash
  b->SetSearchText("\"unclosed");
  EXPECT_TRUE(b->error().contains("query: ")) << b->error().toStdString();
  std::cout << "refused query: " << b->error().toStdString() << "\n";
  EXPECT_EQ(b->model()->rowCount(), 0);
  b->SetSearchText("snap*");
  EXPECT_TRUE(b->error().isEmpty());
  EXPECT_GT(b->model()->rowCount(), 0);
}

TEST_F(LibraryBrowserTest, DetailsShowParametersAndProvenance) {
  {
    SkillLibrary lib(path);
    lib.RecordRun("box_in_fixture", 1, true, 12.5);
    lib.RecordRun("box_in_fixture", 1, false, 0.0);
  }
  b->Refresh();
  ASSERT_TRUE(b->SetStation(LoadStationSpec(kStation)));
  ASSERT_TRUE(b->Select("box_in_fixture"));
  const QString html = b->details()->toPlainText();
  EXPECT_TRUE(html.contains("z_search_speed")) << html.toStdString();
  EXPECT_TRUE(html.contains("-30 mm/s"));
  EXPECT_TRUE(html.contains("Provenance"));
  EXPECT_TRUE(html.contains("50 % (1 of 2)")) << html.toStdString();
  EXPECT_TRUE(html.contains("12.50 s"));
  EXPECT_TRUE(html.contains("runnable on this station"));
  ASSERT_TRUE(b->Select("estimate_grasp"));
  EXPECT_TRUE(b->details()->toPlainText().contains("not runnable here"));
  EXPECT_TRUE(b->details()->toPlainText().contains("irb140")) << b->details()->toPlainText().toStdString();
  b->SetRunnableOnly(true);
  ASSERT_TRUE(b->Select("box_in_fixture"));

  const fs::path art = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(art);
  QApplication::processEvents();
  const QImage img = b->grab().toImage();
  const std::string png = (art / "library_browser.png").string();
  ASSERT_TRUE(img.save(QString::fromStdString(png)));
  std::cout << "screenshot: " << png << "\n";
  std::set<QRgb> colours;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) colours.insert(img.pixel(x, y));
  EXPECT_GT(colours.size(), 100u);
  // the table and the detail pane both have content
  std::set<QRgb> table_colours;
  const QImage t = b->table()->grab().toImage();
  for (int y = 0; y < t.height(); y += 2)
    for (int x = 0; x < t.width(); x += 2) table_colours.insert(t.pixel(x, y));
  EXPECT_GT(table_colours.size(), 30u);
}

TEST_F(LibraryBrowserTest, SkillsDragOutWithTheirIdAndVersion) {
  EXPECT_TRUE(b->table()->dragEnabled());
  ASSERT_TRUE(b->Select("box_in_fixture"));
  const QModelIndex i = b->table()->currentIndex();
  EXPECT_TRUE(b->model()->flags(i) & Qt::ItemIsDragEnabled);
  EXPECT_TRUE(b->model()->mimeTypes().contains(kSkillMimeType));
  std::unique_ptr<QMimeData> m(b->model()->mimeData({i}));
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->hasFormat(kSkillMimeType));
  const QJsonObject o = QJsonDocument::fromJson(m->data(kSkillMimeType)).object();
  EXPECT_EQ(o["name"].toString(), "box_in_fixture");
  EXPECT_EQ(o["version"].toInt(), 1);
  SkillLibrary lib(path);
  EXPECT_EQ(o["id"].toInteger(), lib.Find("box_in_fixture", 1)->id);
  EXPECT_EQ(o["library"].toString().toStdString(), path);
  EXPECT_EQ(m->text(), "box_in_fixture@1");
  const SkillSelector sel = ParseSkillSelector(m->text().toStdString());
  EXPECT_EQ(sel.name, "box_in_fixture");
  EXPECT_EQ(sel.version, 1);
}

}  // namespace
}  // namespace fc::studio
