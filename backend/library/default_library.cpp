#include "backend/library/default_library.h"

#include <cstdlib>
#include <filesystem>

#include "station/errors.h"
#include "station/station.h"

namespace fc {

namespace fs = std::filesystem;

std::string UserDataDir(const std::string& option) {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "forcecell").string();
  const char* home = std::getenv("HOME");
  if (!home || !*home)
    throw InputError("", 0, "HOME", "neither XDG_DATA_HOME nor HOME is set: pass " + option);
  return (fs::path(home) / ".local" / "share" / "forcecell").string();
}

std::string DefaultLibraryPath() {
  return (fs::path(UserDataDir("--library PATH")) / "library.db").string();
}

std::string DefaultBundlePath() { return ResolvePath("resource:library/default.xml", ""); }

SkillLibrary OpenLibrary(const std::string& requested) {
  const std::string path = requested.empty() ? DefaultLibraryPath() : requested;
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
  const bool is_new = !fs::exists(path);
  if (!is_new) return SkillLibrary(path);
  try {
    SkillLibrary lib(path);
    lib.ImportFile(DefaultBundlePath());
    return lib;
  } catch (...) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
    throw;
  }
}

}  // namespace fc
