// The forcecell-studio command: --screenshot loads, renders, writes the window and exits 0;
// a bad project or view is refused with a message and a non-zero exit.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <QImage>
#include <gtest/gtest.h>

namespace {
namespace fs = std::filesystem;

int RunStudio(const std::string& args, std::string* out) {
  const std::string cmd = "QT_QPA_PLATFORM=offscreen '" FC_STUDIO_PATH "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  while (p && fgets(buf, sizeof buf, p)) *out += buf;
  const int status = p ? pclose(p) : -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(StudioCommand, ScreenshotOfAProject) {
  fs::create_directories(FC_GUI_ARTIFACT_DIR);
  const std::string png = std::string(FC_GUI_ARTIFACT_DIR) + "/studio_command_side.png";
  fs::remove(png);
  std::string out;
  ASSERT_EQ(RunStudio("--project '" FC_SOURCE_DIR "/projects/box-in-fixture' --view side --screenshot '" + png + "'", &out), 0)
      << out;
  std::printf("screenshot: %s\n", png.c_str());
  const QImage img(QString::fromStdString(png));
  ASSERT_FALSE(img.isNull()) << out;
  EXPECT_EQ(img.width(), 1600);
  EXPECT_EQ(img.height(), 1000);
}

TEST(StudioCommand, RefusesBadArguments) {
  std::string out;
  EXPECT_EQ(RunStudio("--project /no/such/project --screenshot /tmp/never.png", &out), 2);
  EXPECT_NE(out.find("/no/such/project"), std::string::npos) << out;
  out.clear();
  EXPECT_EQ(RunStudio("--view diagonal --screenshot /tmp/never.png", &out), 2);
  EXPECT_NE(out.find("--view"), std::string::npos) << out;
}

}  // namespace
